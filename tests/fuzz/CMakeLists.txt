# Fuzz targets, one per reader. Each target also builds as a plain program that replays its
# saved corpus (corpus/NAME), registered as a test, so every input ever found keeps being
# checked. With HANDCODE_FUZZ (clang) each also builds as a libFuzzer binary, tested by a
# replay of the corpus and a short fuzzing run with its dictionary (NAME.dict).

set(HANDCODE_FUZZ_SECONDS 15 CACHE STRING "Length of each libFuzzer test run, in seconds")

if(HANDCODE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "HANDCODE_FUZZ needs clang (CXX=clang++); libFuzzer targets skipped")
endif()

# handcode_fuzz_target(NAME LABEL core|db LIBS targets... READERS sources... [SOURCES sources...])
# READERS are compiled into the libFuzzer binary again so that its coverage instrumentation
# sees them; the rest comes from the libraries as usual. SOURCES are a reader that lives in
# no library of the sanitizer build (which has no app/), compiled into both binaries.
function(handcode_fuzz_target name)
  cmake_parse_arguments(FUZZ "" "LABEL" "LIBS;READERS;SOURCES" ${ARGN})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})

  list(TRANSFORM FUZZ_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(fuzz_${name}_replay ${source} replay_main.cpp ${FUZZ_SOURCES})
  target_link_libraries(fuzz_${name}_replay PRIVATE ${FUZZ_LIBS})
  target_compile_definitions(fuzz_${name}_replay PRIVATE HANDCODE_FUZZ_CORPUS="${corpus}")
  add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name}_replay ${corpus})
  set_tests_properties(fuzz_${name}_replay PROPERTIES LABELS "${FUZZ_LABEL};fuzz")

  if(NOT HANDCODE_FUZZ OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    return()
  endif()
  set(flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  list(TRANSFORM FUZZ_READERS PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(fuzz_${name} ${source} ${FUZZ_READERS} ${FUZZ_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${FUZZ_LIBS})
  target_compile_options(fuzz_${name} PRIVATE ${flags})
  target_link_options(fuzz_${name} PRIVATE ${flags})
  # The libFuzzer binary itself: replay the corpus, then a short fuzzing run whose new
  # inputs go to the build tree (the first corpus directory), never into the sources.
  add_test(NAME fuzz_${name}_libfuzzer_replay COMMAND fuzz_${name} -runs=0 ${corpus})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_new/${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME fuzz_${name}_libfuzzer_run
    COMMAND fuzz_${name} -max_total_time=${HANDCODE_FUZZ_SECONDS}
            -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${work} ${corpus})
  set_tests_properties(fuzz_${name}_libfuzzer_replay fuzz_${name}_libfuzzer_run
    PROPERTIES LABELS "fuzz")
endfunction()

handcode_fuzz_target(code_parser LABEL core LIBS handcode_core
  READERS core/notation/code.cpp)
handcode_fuzz_target(animation_text LABEL core LIBS handcode_core
  READERS core/notation/animation_text.cpp core/notation/animation.cpp core/notation/code.cpp
          core/notation/text.cpp)
if(TARGET handcode_db)
  handcode_fuzz_target(library_text LABEL db LIBS handcode_db
    READERS db/library_format.cpp db/entry.cpp core/notation/text.cpp
            core/notation/animation_text.cpp core/notation/animation.cpp)
  handcode_fuzz_target(bookmarks LABEL db LIBS handcode_db
    READERS db/library_format.cpp db/entry.cpp core/notation/code.cpp core/notation/text.cpp)
  handcode_fuzz_target(results_csv LABEL db LIBS handcode_db
    READERS db/results_csv.cpp core/notation/text.cpp)
endif()
# The lesson pack reader (app/session/lessonpack_zip.cpp) needs only libarchive and core.
find_package(LibArchive)
if(TARGET handcode_db AND LibArchive_FOUND)
  handcode_fuzz_target(lesson_pack LABEL session LIBS handcode_db LibArchive::LibArchive
    SOURCES app/session/lessonpack_zip.cpp)
  target_include_directories(fuzz_lesson_pack_replay PRIVATE ${PROJECT_SOURCE_DIR}/app/session)
  if(TARGET fuzz_lesson_pack)
    target_include_directories(fuzz_lesson_pack PRIVATE ${PROJECT_SOURCE_DIR}/app/session)
  endif()
endif()

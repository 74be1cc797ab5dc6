# Fuzz targets (issue 2). Each target also builds as a plain program that replays its saved
# corpus, registered as a test, so every input ever found keeps being checked.

set(HANDCODE_CODE_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/code_parser)

add_executable(fuzz_code_parser_replay fuzz_code_parser.cpp replay_main.cpp)
target_link_libraries(fuzz_code_parser_replay PRIVATE handcode_core)
target_compile_definitions(fuzz_code_parser_replay PRIVATE
  HANDCODE_FUZZ_CORPUS="${HANDCODE_CODE_CORPUS}")
add_test(NAME fuzz_code_parser_replay COMMAND fuzz_code_parser_replay ${HANDCODE_CODE_CORPUS})
set_tests_properties(fuzz_code_parser_replay PROPERTIES LABELS "core;fuzz")

if(HANDCODE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "HANDCODE_FUZZ needs clang (CXX=clang++); libFuzzer targets skipped")
  else()
    # The parser is compiled into the target again so that libFuzzer's coverage
    # instrumentation sees it; the rest of core (the built-in ASL table too) comes from the
    # library as usual.
    set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
    add_executable(fuzz_code_parser fuzz_code_parser.cpp ${PROJECT_SOURCE_DIR}/core/notation/code.cpp)
    target_link_libraries(fuzz_code_parser PRIVATE handcode_core)
    target_compile_options(fuzz_code_parser PRIVATE ${fuzz_flags})
    target_link_options(fuzz_code_parser PRIVATE ${fuzz_flags})
    # The libFuzzer binary itself: replay the corpus, then a short fuzzing run whose new
    # inputs go to the build tree (the first corpus directory), never into the sources.
    add_test(NAME fuzz_code_parser_libfuzzer_replay
      COMMAND fuzz_code_parser -runs=0 ${HANDCODE_CODE_CORPUS})
    set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_new)
    file(MAKE_DIRECTORY ${fuzz_work})
    add_test(NAME fuzz_code_parser_libfuzzer_run
      COMMAND fuzz_code_parser -max_total_time=20 -dict=${CMAKE_CURRENT_SOURCE_DIR}/code_parser.dict
              -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${fuzz_work} ${HANDCODE_CODE_CORPUS})
    set_tests_properties(fuzz_code_parser_libfuzzer_replay fuzz_code_parser_libfuzzer_run
      PROPERTIES LABELS "fuzz")
  endif()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module: every *_test.cpp of tests/<module>/.
function(handcode_add_test_suite module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  # app_tests ends its process its own way: Qt 3D is never shut down (tests/app/test_main.cpp).
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_main.cpp)
    target_sources(${module}_tests PRIVATE ${module}/test_main.cpp)
    target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest)
  else()
    target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  endif()
  target_compile_definitions(${module}_tests PRIVATE
    HANDCODE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HANDCODE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # Suites that open windows on the one Xvfb display take turns: two renderers whose
  # windows overlap at the same place can starve each other of frames.
  # They also run with glibc filling freed memory (MALLOC_PERTURB_), so that a use of freed
  # memory (such as Qt 3D 6.4's own shutdown, which the app never runs) crashes every time
  # instead of once in many runs (docs/rendering.md, "Teardown").
  set(lock "")
  if(module STREQUAL "app" OR module STREQUAL "cli")
    set(lock RESOURCE_LOCK display ENVIRONMENT MALLOC_PERTURB_=165)
  endif()
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${module} ${lock})
endfunction()

handcode_add_test_suite(core handcode_core)
# The build-time fitting (core/mesh/fit): its own binary, the only test one that links it.
handcode_add_test_suite(mesh_fit handcode_mesh_fit handcode_core)
handcode_add_test_suite(scripting handcode_scripting handcode_core)
if(TARGET handcode_db)
  handcode_add_test_suite(db handcode_db handcode_core)
endif()
# Lesson packs (app/session/lessonpack.h); the tests build hostile zips with libarchive.
if(TARGET handcode_session)
  find_package(LibArchive REQUIRED)
  handcode_add_test_suite(session handcode_session LibArchive::LibArchive)
endif()
# The lessons pass luacheck with their configuration (lessons/.luacheckrc: the API's globals).
find_program(LUACHECK luacheck)
if(LUACHECK)
  add_test(NAME lessons.luacheck
    COMMAND ${LUACHECK} --no-color --config ${PROJECT_SOURCE_DIR}/lessons/.luacheckrc .
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/lessons)
  set_tests_properties(lessons.luacheck PROPERTIES LABELS scripting)
endif()
if(TARGET handcode_view)
  find_package(Qt6 COMPONENTS Test) # QTest drives the desktop widgets with key events
  handcode_add_test_suite(app $<TARGET_NAME_IF_EXISTS:handcode_desktop> handcode_view handcode_core
    $<TARGET_NAME_IF_EXISTS:Qt6::Test>)
endif()
# The workbench and student mode on the common laptop screens: app_tests' layout tests on Xvfb
# screens of those sizes, nested in the suite's display (tests/app/*_layout_test.cpp).
if(TARGET app_tests)
  foreach(screen 1366x768 1280x800)
    add_test(NAME app.student_layout_${screen}
      COMMAND xvfb-run -a -s "-screen 0 ${screen}x24" $<TARGET_FILE:app_tests>
              --gtest_filter=StudentLayout.*:WorkbenchLayout.*)
    set_tests_properties(app.student_layout_${screen} PROPERTIES
      LABELS app RESOURCE_LOCK display TIMEOUT 180
      ENVIRONMENT "HANDCODE_LAYOUT_SCREEN=${screen};MALLOC_PERTURB_=165")
  endforeach()
endif()
# A real X client types hotkeys into the app (xdotool); skipped without xdotool or a display.
if(TARGET handcode)
  add_test(NAME app.xdotool_hotkeys
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/xdotool_hotkeys.sh $<TARGET_FILE:handcode>)
  set_tests_properties(app.xdotool_hotkeys PROPERTIES
    LABELS app RESOURCE_LOCK display ENVIRONMENT MALLOC_PERTURB_=165 SKIP_RETURN_CODE 77
    TIMEOUT 120)
  # Nothing on stderr for --version, nor for a start and a quit.
  add_test(NAME app.quiet_start
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/quiet_start.sh $<TARGET_FILE:handcode>)
  set_tests_properties(app.quiet_start PROPERTIES
    LABELS app RESOURCE_LOCK display SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
if(TARGET handcode-cli)
  handcode_add_test_suite(cli)
  if(TARGET cli_tests)
    add_dependencies(cli_tests handcode-cli)
    target_compile_definitions(cli_tests PRIVATE HANDCODE_CLI="$<TARGET_FILE:handcode-cli>")
  endif()
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/interop/interop.cmake) # glTF and BVH export: interop_tests and third-party readers
# The Debian package built, validated, installed, run and removed (as root; skipped otherwise,
# and where handcode is already installed).
if(TARGET handcode AND TARGET handcode-cli)
  add_test(NAME package.deb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(package.deb PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
add_subdirectory(fuzz)
# tests/core/crease_test.cpp tests the crease stage, a private header of core/mesh; the fit's
# tests read the shipped poses as the skin tests do (tests/core/shipped_poses.h).
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/mesh/internal)
target_include_directories(mesh_fit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)

# The exporter's checks (tests/interop/README.md): interop_tests (C++, TinyGLTF's reader), and
# third-party readers of handcode-cli's files: the Khronos glTF validator and three.js's
# GLTFLoader and BVHLoader in Node, fetched at test time into a cache outside the clone.
find_package(TinyGLTF REQUIRED)
handcode_add_test_suite(interop handcode_interop TinyGLTF::TinyGLTF)

if(TARGET handcode-cli AND TARGET handcode_db)
  add_executable(handcode_export_expect ${CMAKE_CURRENT_SOURCE_DIR}/interop/export_expect.cpp)
  target_link_libraries(handcode_export_expect PRIVATE handcode_db handcode_hand)
  find_program(HANDCODE_NODE node)
  add_test(NAME interop.readers
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop/check_exports.sh $<TARGET_FILE:handcode-cli>
            $<TARGET_FILE:handcode_export_expect> ${CMAKE_CURRENT_BINARY_DIR}/interop_exports)
  set_tests_properties(interop.readers PROPERTIES LABELS interop TIMEOUT 600)
endif()

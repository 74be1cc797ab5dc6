file(GLOB HANDCODE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(handcode-cli ${HANDCODE_CLI_SOURCES})
target_link_libraries(handcode-cli PRIVATE handcode_core handcode_db handcode_scripting
                      handcode_session) # handcode_session: the lesson host (libraryhost.h)
target_link_libraries(handcode-cli PRIVATE handcode_interop) # export: glTF and BVH
if(TARGET handcode_view)
  target_link_libraries(handcode-cli PRIVATE handcode_view)
endif()
install(TARGETS handcode-cli RUNTIME DESTINATION bin)
target_compile_definitions(handcode-cli PRIVATE HANDCODE_VERSION="${PROJECT_VERSION}")

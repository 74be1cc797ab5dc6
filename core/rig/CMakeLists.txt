# rig: third-party rigged hands read from glTF 2.0 and retargeted to the 26 DOF (docs/rigs.md).
# tinygltf parses the file (Debian's libtinygltf-dev builds it as a shared library, so no
# TINYGLTF_IMPLEMENTATION here); rig_file.cpp validates everything it uses itself.
find_package(TinyGLTF REQUIRED)
file(GLOB HANDCODE_RIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(handcode_rig STATIC ${HANDCODE_RIG_SOURCES})
target_include_directories(handcode_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_rig PUBLIC handcode_hand PRIVATE TinyGLTF::TinyGLTF)

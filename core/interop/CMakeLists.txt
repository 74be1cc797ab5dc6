# interop: the hand and its motion for other 3D packages, glTF 2.0 (through TinyGLTF's writer)
# and BVH (docs/interop.md). Debian's libtinygltf-dev ships TinyGLTF as a shared library, so no
# source here defines TINYGLTF_IMPLEMENTATION.
find_package(TinyGLTF REQUIRED)
file(GLOB HANDCODE_INTEROP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(handcode_interop STATIC ${HANDCODE_INTEROP_SOURCES})
target_include_directories(handcode_interop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_interop PUBLIC handcode_mesh handcode_hand handcode_notation
  PRIVATE TinyGLTF::TinyGLTF)

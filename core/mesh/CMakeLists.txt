# mesh: the generated hand mesh and skinning. Only handmesh.h and skinning.h are public; the
# mesh_* internals (shape field, polygoniser, remesher, weights) stay private to the target.
file(GLOB HANDCODE_MESH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(handcode_mesh STATIC ${HANDCODE_MESH_SOURCES})
target_include_directories(handcode_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(handcode_mesh PUBLIC handcode_hand)

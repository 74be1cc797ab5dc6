# mesh: the generated hand mesh and skinning. Only handmesh.h, skinning.h and skin_quality.h
# are public; the mesh_* internals (shape field, polygoniser, remesher, weights, blob) stay
# private to the targets.
#
# handcode_mesh_builder: the procedural generator (generateHandMesh). handcode_mesh_generator
# runs it at build time for the default model and writes default_mesh.inc, which
# handcode_mesh embeds (buildHandMesh returns it without building). The custom command
# depends on the generator executable, so any change to the generator's sources regenerates it.
file(GLOB HANDCODE_MESH_INTERNAL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(handcode_mesh_builder STATIC handmesh.cpp mesh_key.cpp ${HANDCODE_MESH_INTERNAL})
target_include_directories(handcode_mesh_builder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(handcode_mesh_builder PUBLIC handcode_hand)

add_executable(handcode_mesh_generator generator/meshgen.cpp)
target_include_directories(handcode_mesh_generator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(handcode_mesh_generator PRIVATE handcode_mesh_builder)

set(HANDCODE_DEFAULT_MESH ${CMAKE_CURRENT_BINARY_DIR}/generated/default_mesh.inc)
add_custom_command(OUTPUT ${HANDCODE_DEFAULT_MESH}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND handcode_mesh_generator ${HANDCODE_DEFAULT_MESH}
  DEPENDS handcode_mesh_generator
  COMMENT "Generating the default hand mesh")

add_library(handcode_mesh STATIC skinning.cpp skin_quality.cpp mesh_cache.cpp
  ${HANDCODE_DEFAULT_MESH})
target_include_directories(handcode_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(handcode_mesh PUBLIC handcode_mesh_builder)
# The skinning runs once per pose on the UI thread (budget 0.5 ms, bench/core/skin_bench.cpp):
# -O3 vectorises its loops, FK + DQS + relaxation 0.56 ms -> 0.40-0.44 ms here. Without
# -ffast-math the results are the same floats (docs/rendering.md, "Skinning cost").
set_source_files_properties(skinning.cpp PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")

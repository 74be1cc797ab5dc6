# mesh: the generated hand mesh and skinning. Only handmesh.h, skinning.h, skin_quality.h,
# correctives.h and sample_poses.h are public; the mesh_* internals (shape field, polygoniser,
# remesher, weights, blob) stay private to the targets. The build-time fitting of the
# correctives is its own target in fit/ (handcode_mesh_fit), linked only by the generator and
# the tools.
#
# handcode_mesh_builder: the procedural generator (generateHandMesh). handcode_mesh_generator
# runs it at build time for the default model and writes default_mesh.inc, which
# handcode_mesh embeds (buildHandMesh returns it without building). The custom command
# depends on the generator executable, so any change to the generator's sources regenerates it.
file(GLOB HANDCODE_MESH_INTERNAL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(handcode_mesh_builder STATIC handmesh.cpp mesh_key.cpp ${HANDCODE_MESH_INTERNAL})
target_include_directories(handcode_mesh_builder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
# (The skinning's loops are shared with a helper thread: internal/mesh_parallel.h.)
find_package(Threads REQUIRED)
target_link_libraries(handcode_mesh_builder PUBLIC handcode_hand Threads::Threads)

add_executable(handcode_mesh_generator generator/meshgen.cpp)
target_include_directories(handcode_mesh_generator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(handcode_mesh_generator PRIVATE handcode_mesh_builder)

set(HANDCODE_DEFAULT_MESH ${CMAKE_CURRENT_BINARY_DIR}/generated/default_mesh.inc)
add_custom_command(OUTPUT ${HANDCODE_DEFAULT_MESH}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND handcode_mesh_generator ${HANDCODE_DEFAULT_MESH}
  DEPENDS handcode_mesh_generator
  COMMENT "Generating the default hand mesh")

# handcode_mesh_skin: the skinning, its measures, the correctives and the embedded mesh, as
# objects shared by handcode_mesh and handcode_corrective_generator, which fits the correctives
# at build time to the offline skin target (under a minute; core/mesh/generator/correctivegen.cpp,
# with handcode_mesh_fit) and writes default_correctives.inc for handcode_mesh to embed. The generator links its own
# defaultSkinCorrectives() (none), the library the embedded one.
add_library(handcode_mesh_skin OBJECT skinning.cpp untangle.cpp skin_quality.cpp mesh_cache.cpp
  correctives.cpp sample_poses.cpp ${HANDCODE_DEFAULT_MESH})
target_include_directories(handcode_mesh_skin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(handcode_mesh_skin PUBLIC handcode_mesh_builder)

add_subdirectory(fit)
add_executable(handcode_corrective_generator generator/correctivegen.cpp
  generator/no_correctives.cpp $<TARGET_OBJECTS:handcode_mesh_skin>)
target_link_libraries(handcode_corrective_generator PRIVATE handcode_mesh_fit handcode_mesh_builder)
target_include_directories(handcode_corrective_generator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

set(HANDCODE_DEFAULT_CORRECTIVES ${CMAKE_CURRENT_BINARY_DIR}/generated/default_correctives.inc)
# HANDCODE_PREBUILT_CORRECTIVES: a default_correctives.inc another build of the same sources
# fitted (the sanitizer build of tools/run-tests.sh takes the plain build's: the fit under
# ASan takes minutes, and both compilers generate the same mesh, which the embedded
# fingerprint checks at run time).
set(HANDCODE_PREBUILT_CORRECTIVES "" CACHE FILEPATH
  "default_correctives.inc to embed instead of fitting the correctives")
if(HANDCODE_PREBUILT_CORRECTIVES)
  add_custom_command(OUTPUT ${HANDCODE_DEFAULT_CORRECTIVES}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
    COMMAND ${CMAKE_COMMAND} -E copy ${HANDCODE_PREBUILT_CORRECTIVES} ${HANDCODE_DEFAULT_CORRECTIVES}
    DEPENDS ${HANDCODE_PREBUILT_CORRECTIVES}
    COMMENT "Taking the skin correctives of ${HANDCODE_PREBUILT_CORRECTIVES}")
else()
  add_custom_command(OUTPUT ${HANDCODE_DEFAULT_CORRECTIVES}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
    COMMAND handcode_corrective_generator ${HANDCODE_DEFAULT_CORRECTIVES}
    DEPENDS handcode_corrective_generator
    COMMENT "Fitting the skin correctives of the default hand mesh")
endif()

add_library(handcode_mesh STATIC $<TARGET_OBJECTS:handcode_mesh_skin> correctives_cache.cpp
  ${HANDCODE_DEFAULT_CORRECTIVES})
target_include_directories(handcode_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(handcode_mesh PUBLIC handcode_mesh_builder)
# The skinning runs once per pose on the UI thread (budget 0.5 ms, bench/core/skin_bench.cpp):
# -O3 vectorises its loops, FK + DQS + relaxation 0.56 ms -> 0.40-0.44 ms here. Without
# -ffast-math the results are the same floats (docs/skinning.md, "The same floats on every path").
set_source_files_properties(skinning.cpp untangle.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")

# handcode_mesh_fit: the build-time fitting of the skin correctives (correctives_fit.h) and the
# offline skin target they are fitted to (skin_target.h). Only the corrective generator
# (core/mesh/generator/correctivegen.cpp), the developer tools and their tests link it; the
# programs embed its result. The Skinner and SkinCorrectives it drives come from the program
# it is linked into: the generator's own skinning objects (handcode_mesh_skin, without the
# embedded correctives it is making) or handcode_mesh.
add_library(handcode_mesh_fit STATIC correctives_fit.cpp skin_target.cpp skin_target_solve.cpp
  skin_target_global.cpp)
target_include_directories(handcode_mesh_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handcode_mesh_fit PUBLIC handcode_mesh_builder)

# Developer tools, built with -DHANDCODE_TOOLS=ON (not part of the default build).
# common/seed_entries.h: their reader of seed and export files.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/common)
#   meshpreview  renders the default hand mesh skinned to a code with a small software
#                rasteriser (no GPU, no Qt 3D): a quick look at the mesh while tuning
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
add_executable(meshpreview meshpreview/meshpreview.cpp)
target_link_libraries(meshpreview PRIVATE handcode_mesh_fit handcode_core Qt6::Gui)
#   handcollisions  worst bone-capsule interpenetration of every entry of seed/export files;
#                   --fit CODE --dofs abcd searches a few DOF for a pose near a target point
#                   that stays within a collision tolerance and the joint limits
add_executable(handcollisions collisions/collisions.cpp)
target_link_libraries(handcollisions PRIVATE handcode_core)


#   handtune     scores the default hand against the paper's codes (the shape criteria of
#                tests/core/paper_shapes_test.cpp), compares the bend orders and runs a bounded,
#                seeded search over HandParameters (docs/handmodel.md, "Tuning method"),
#                optionally keeping shipped shapes free of collisions (--collide FILE)
add_executable(handtune tune/main.cpp tune/criteria.cpp tune/search.cpp)
target_link_libraries(handtune PRIVATE handcode_hand)
#   thumbfit     the nearest poses to a code (the thumb's four DOF varied) whose thumb-index
#                web stays within a bound, with the shipped skinning (docs/skinning.md)
add_executable(thumbfit thumbfit/thumbfit.cpp)
target_link_libraries(thumbfit PRIVATE handcode_mesh)
#   handtransitions  worst collision between fingerspelled letter pairs, straight vs planned
#                    (docs/fingerspelling.md)
add_executable(handtransitions transitions/transitions.cpp)
target_link_libraries(handtransitions PRIVATE handcode_hand)
#   skinfolds    the skin-quality measures of every entry of seed/export files for the shipped
#                skinning and for the fold corrections that were tried (docs/skinning.md)
add_executable(skinfolds skinfolds/skinfolds.cpp)
target_link_libraries(skinfolds PRIVATE handcode_mesh)
target_include_directories(skinfolds PRIVATE ${PROJECT_SOURCE_DIR}/core/mesh/internal)
#   skinhash     hashes of the skin's float bits (the still skin and the skin in motion of
#                every entry of seed/export files): two builds agree when they print the same
add_executable(skinhash skinhash/skinhash.cpp)
target_link_libraries(skinhash PRIVATE handcode_mesh)
#   correctives  how well the skin correctives (core/mesh/correctives.h) stand in for the
#                untangling over seed/export files and random poses; refits them with options
add_executable(correctives correctives/correctives.cpp)
target_link_libraries(correctives PRIVATE handcode_mesh_fit handcode_mesh)
#   skintarget   the offline skin target (core/mesh/fit/skin_target.h) of every entry
#                of seed/export files or of random poses: the skin measures before and after
add_executable(skintarget skintarget/skintarget.cpp)
target_link_libraries(skintarget PRIVATE handcode_mesh_fit handcode_mesh)
# meshpreview --target draws the skin target too (and the crease stage, an internal of mesh).
target_include_directories(meshpreview PRIVATE ${PROJECT_SOURCE_DIR}/core/mesh/internal)

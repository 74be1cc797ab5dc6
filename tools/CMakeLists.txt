# Developer tools, built with -DHANDCODE_TOOLS=ON (not part of the default build).
#   meshpreview  renders the default hand mesh skinned to a code with a small software
#                rasteriser (no GPU, no Qt 3D): a quick look at the mesh while tuning
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
add_executable(meshpreview meshpreview/meshpreview.cpp)
target_link_libraries(meshpreview PRIVATE handcode_core Qt6::Gui)
#   handcollisions  worst bone-capsule interpenetration of every entry of seed/export files
add_executable(handcollisions collisions/collisions.cpp)
target_link_libraries(handcollisions PRIVATE handcode_core)

# core: plain C++20, no Qt, SQLite or Lua (docs/style.md). Three layers, each its own target:
#   notation  DOF table, codes, profiles, animation and its text formats, fingerspelling (no GLM)
#   hand      skeleton, forward kinematics, joint limits (GLM)
#   mesh      mesh generation and skinning; the mesh_* internals are private to the target
# interop (glTF and BVH export) sits over all three and is not part of the umbrella.
# handcode_core is the umbrella that links all three.

add_subdirectory(notation)
add_subdirectory(hand)
add_subdirectory(mesh)
add_subdirectory(interop)

add_library(handcode_core INTERFACE)
target_link_libraries(handcode_core INTERFACE handcode_notation handcode_hand handcode_mesh)

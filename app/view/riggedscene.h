#pragma once
// Internal to HandView: a third-party rigged hand (core/rig, docs/rigs.md) drawn in place of
// the default hand. It is skinned on the CPU like ours: Qt 3D 6.4's RHI backend never uploads a
// skinning palette (docs/rendering.md, "CPU skinning").

#include "rigged_hand.h"
#include "scenegeometry.h"

#include <vector>

namespace hc::scene {

/// The rig posed and skinned into `out` (resized to its mesh) in the skin colour; `positions`
/// and `normals` receive the skinned mesh, `untangled` (if given) 0: a rig gets none of our
/// mesh's corrections (docs/rigs.md, "Skinning").
void fillRiggedVertices(const rig::RiggedHand& hand, const JointAngles& angles,
                        const SkinColors& colors, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>& normals, std::vector<ShadedVertex>& out,
                        std::size_t* untangled = nullptr);

} // namespace hc::scene

#pragma once
// Rigs the rig tests build themselves (written with tinygltf), the WebXR generic hand fetched
// into a cache outside the clone, and the handshape measures on a rig's posed joints.

#include "rig_file.h"
#include "rigged_hand.h"

#include <tiny_gltf.h>

#include <optional>
#include <string>
#include <vector>

namespace hc::rig::test {

/// How a built rig names its nodes.
enum class Naming { Mixamo, Vrm, WebXr, Custom };

/// A small rigged hand: our default hand's joints turned into another frame (metres), each
/// bone a box skinned to it, nodes turned every which way (their orientation must not matter).
/// Tips and metacarpals as each scheme has them (VRM: no tips; Mixamo: no metacarpals).
tinygltf::Model buildRigModel(Naming naming, Handedness side);
/// The model as .glb bytes.
std::vector<std::uint8_t> writeGlb(const tinygltf::Model& model);
/// The model as .gltf text (buffers embedded).
std::string writeGltf(const tinygltf::Model& model);
/// A built rig, loaded.
RiggedHand buildRig(Naming naming, Handedness side);

/// The WebXR generic hand's file for `side` (npm @webxr-input-profiles/assets, MIT), fetched
/// on first use into ${XDG_CACHE_HOME:-~/.cache}/handcode-tests/webxr; nullopt with `why` set
/// when the npm registry cannot be reached.
std::optional<std::string> webxrHand(Handedness side, std::string& why);

/// A pose's joints on a rig, measured like tests/core/hand_metrics.h measures ours.
class RigPose {
public:
    RigPose(const RiggedHand& hand, const PoseVector& pose);
    glm::vec3 at(JointId j) const;
    /// Base-to-tip chord over the sum of the bones: 1 = straight.
    float straightness(Digit d) const;
    /// Base-to-tip direction (the thumb's from its MCP).
    glm::vec3 direction(Digit d) const;
    float angleBetween(Digit a, Digit b) const;
    float tipDistance(Digit a, Digit b) const;

private:
    JointTransforms m_joints;
};

} // namespace hc::rig::test

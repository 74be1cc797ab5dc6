#pragma once
// Which node of a rig is which joint of ours: by name, never by index. The common naming
// schemes are recognised (WebXR hand joints, MediaPipe and OpenXR, Mixamo, VRM); any other rig
// is described by a mapping file (docs/rigs.md, "Mapping files").

#include "rig_file.h"
#include "skeleton.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc::rig {

/// The node of each of our joints (indexed by JointId), -1 where the rig has none.
struct JointMap {
    std::array<int, kJointCount> node{};
    /// The side the names (or the mapping file) say, if they say one.
    std::optional<Handedness> side;

    JointMap() { node.fill(-1); }
    int at(JointId j) const { return node[std::size_t(idx(j))]; }
};

/// A mapping file: `our_joint = their_node` lines, `model = FILE` and `side = left|right`.
struct MapFile {
    std::string model; ///< the glTF file, relative to the mapping file
    std::optional<Handedness> side;
    std::vector<std::pair<JointId, std::string>> joints;
};
/// Reads a mapping file; errors carry the line and column.
Result<MapFile> parseMapFile(std::string_view text);

/// The joint a node name stands for in one of the recognised schemes, with the side it names
/// (nullopt: not a hand joint of ours). `vrm0Thumb`: read VRM 0.x's thumb names (Proximal =
/// CMC, Intermediate = MCP) rather than VRM 1.0's (Metacarpal = CMC, Proximal = MCP).
struct NameMatch {
    JointId joint;
    std::optional<Handedness> side;
};
std::optional<NameMatch> recogniseName(std::string_view name, bool vrm0Thumb = false);

/// Maps the rig's joints: the mapping file's lines first (if given), then the names
/// recognised. Fails naming every joint that must move and has no node (the wrist and each
/// digit's three bending joints), or a node a file names that the rig does not have.
Result<JointMap> mapJoints(const RigFile& rig, const MapFile* file = nullptr);

/// True for the joints a rig must have: the wrist and each digit's base, mid and end joint.
bool requiredJoint(JointId j);

} // namespace hc::rig

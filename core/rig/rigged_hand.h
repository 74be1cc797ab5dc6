#pragma once
// A third-party rigged hand posed by our codes (docs/rigs.md). Its joints are found by name
// (joint_map.h); each bone's rest frame comes from the rig's rest pose (the bone's direction and
// the palm's normal), and a pose turns every bone from that frame into the frame our own hand's
// bone has in the pose: the same code gives the same handshape, on the rig's own bone lengths
// and palm. Joints with no DOF stay put relative to their parent; a left rig is posed as our
// left hand (the mirror image).

#include "joint_map.h"
#include "kinematics.h"
#include "rig_file.h"

#include <string>
#include <vector>

namespace hc::rig {

class RiggedHand {
public:
    /// Maps the rig's joints (the mapping file's lines first, if given) and measures its rest
    /// pose; fails when a joint that must move has no node.
    static Result<RiggedHand> create(RigFile file, const MapFile* map = nullptr);
    /// Reads a .gltf or .glb file, or a mapping file that names one (`model = FILE`).
    static Result<RiggedHand> load(const std::string& path);

    /// The side drawn: the rig's own, or the other one when mirrored.
    Handedness side() const;
    /// The rig's own side (from the mapping file, the node names or the thumb's place).
    Handedness rigSide() const { return m_side; }
    /// Draws the mirror image (a right rig as a left hand and the other way round).
    void setMirrored(bool mirrored);

    /// Our joints on the rig in a pose, in the frame of docs/spec.md §2.1 (mm, origin at the
    /// rest wrist): the mapped nodes' positions, and for joints the rig has no node for (a
    /// VRM hand's tips, a Mixamo hand's metacarpals) a point the rig's geometry gives.
    JointTransforms joints(const JointAngles& angles) const;
    /// The skinned mesh in a pose (linear blend skinning), in the same frame.
    void skin(const JointAngles& angles, std::vector<glm::vec3>& positions,
              std::vector<glm::vec3>& normals) const;
    /// Triangles of the skinned mesh (wound for the side drawn).
    const std::vector<std::uint32_t>& indices() const { return m_indices; }
    std::size_t vertexCount() const { return m_file.mesh.positions.size(); }

    /// The node mapped to each of our joints.
    const JointMap& map() const { return m_map; }
    const RigFile& file() const { return m_file; }
    /// Our default hand with the rig's phalanx lengths and side (the proportions its poses
    /// are measured against).
    const HandModel& proportions() const { return m_model; }

private:
    struct Posed {
        JointTransforms joints;
        std::vector<glm::mat4> nodes; // posed world transforms, our frame
    };
    Posed solve(const JointAngles& angles) const;
    glm::mat4 mirror(const glm::mat4& m) const;

    RigFile m_file;
    JointMap m_map;
    Handedness m_side = Handedness::Right;
    bool m_mirrored = false;
    HandModel m_model = HandModel::standard();
    std::vector<glm::mat4> m_restNodes;               // rest world transforms, our frame
    std::array<glm::vec3, kJointCount> m_restJoint{}; // our joints on the rig at rest
    std::array<glm::mat3, kJointCount> m_boneRest{};  // rest frame of each movable joint's bone
    std::array<glm::mat3, kJointCount> m_boneOurs{};  // the same bone's frame on our neutral hand
    JointTransforms m_ourNeutral{};
    std::vector<std::uint32_t> m_indices;
};

} // namespace hc::rig

#pragma once
// The kinematic hand: joints, bone lengths, neutral pose and rig setups.

#include "dof.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace hc {

/// Every joint of the full 26-joint setup. Tips are end sites (0 DOF).
enum class JointId : int {
    Forearm, Wrist,
    IndexCmc, MiddleCmc, RingCmc, PinkyCmc, // carpometacarpal joints of the fingers, 0 DOF
    ThumbCmc, ThumbMcp, ThumbIp, ThumbTip,
    IndexMcp, IndexPip, IndexDip, IndexTip,
    MiddleMcp, MiddlePip, MiddleDip, MiddleTip,
    RingMcp, RingPip, RingDip, RingTip,
    PinkyMcp, PinkyPip, PinkyDip, PinkyTip,
};
constexpr int kJointCount = 26;
constexpr int idx(JointId j) { return static_cast<int>(j); }

struct JointDef {
    std::string_view name; ///< e.g. "index_mcp"
    int parent;            ///< parent joint index, -1 for the root
    Digit digit;           ///< digit the joint belongs to (Wrist for forearm/wrist)
    bool movable;          ///< carries DOF (16 joints do)
};
const JointDef& jointDef(int joint);

/// The joints of one digit, base to tip: CMC, MCP, IP, tip for the thumb; MCP, PIP, DIP, tip for
/// a finger (`handcode-cli pose`'s <digit>_base, _mid, _end, _tip).
struct DigitJoints {
    JointId base, mid, end, tip;

    /// The joint at `level`: 0 base, 1 mid, 2 end, 3 tip.
    constexpr JointId at(int level) const {
        return level <= 0 ? base : level == 1 ? mid : level == 2 ? end : tip;
    }
};
/// The joints of a digit (thumb..pinky).
constexpr DigitJoints digitJoints(Digit d) {
    // JointId lists every digit's four joints consecutively from ThumbCmc on; this is the one
    // place that relies on it.
    const int first = idx(JointId::ThumbCmc) + 4 * static_cast<int>(d);
    return {JointId(first), JointId(first + 1), JointId(first + 2), JointId(first + 3)};
}
/// The fixed carpometacarpal joint a finger's MCP hangs from (index..pinky only).
constexpr JointId fingerCmc(Digit finger) {
    return JointId(idx(JointId::IndexCmc) + static_cast<int>(finger) - 1);
}

/// The paper's standard setups: the 16 movable joints only, or with the fixed ones.
/// 24: forearm, wrist, ring/pinky CMC (the mobile ones), 15 digit joints, 5 tips.
/// 26: as 24 plus the index and middle CMC joints.
enum class RigSetup { Joints16, Joints24, Joints26 };
std::vector<int> rigJoints(RigSetup setup);

enum class Handedness { Right, Left };
/// Which finger joint the first of a digit's three bend letters drives (docs/spec.md §2.4).
enum class BendOrder { BaseToTip, TipToBase };

/// The joint level (0 base, 1 mid, 2 end) that bend letter `level` of digit `d` drives. The
/// thumb's letters always go base to tip (a CMC, b MCP, c IP); a finger's follow `order`.
/// The mapping is its own inverse, so it also gives the letter level that bends a joint level.
constexpr int bentJointLevel(Digit d, int level, BendOrder order) {
    return isFinger(d) && order == BendOrder::TipToBase ? kBendLevels - 1 - level : level;
}
/// The DOF that bends joint level `jointLevel` (0 base, 1 mid, 2 end) of digit `d`.
constexpr int bendDofAtJoint(Digit d, int jointLevel, BendOrder order) {
    return bendDof(d, bentJointLevel(d, jointLevel, order));
}
/// Display name of a joint: "index DIP", "thumb CMC", "wrist".
std::string jointName(JointId joint);
/// The joint DOF `dof` moves under `order`: 'e' is the "index DIP" under TipToBase and the
/// "index MCP" under BaseToTip; a sideways turn names its digit's base joint; u..z "wrist".
std::string jointNameOfDof(int dof, BendOrder order);


/// The tunable neutral geometry of the default hand (docs/handmodel.md, tools/tune/): the
/// finger fan and flexion-axis obliquity, the thumb's neutral direction and axes. Angles in
/// degrees; defaults are the tuned values of HandModel::standard().
struct HandParameters {
    /// Neutral direction of each finger (index..pinky), + = radial (the fan of docs/spec.md §2.1).
    std::array<float, 4> fan{5, 0, -5, -10};
    /// Obliquity of each finger's flexion axes: + lets the flexed finger drift radially, so
    /// that curled fingertips converge toward the thumb's base.
    std::array<float, 4> convergence{-4.1f, -0.3f, 2.9f, 11.3f};
    float thumbAbduction = 42.4f;   ///< metacarpal from +y toward +x
    float thumbElevation = 8.4f;    ///< metacarpal out of the palm plane toward +z
    float thumbTwist = -58.2f;      ///< CMC flexion axis ('a') turned about the metacarpal
    float thumbDistalTwist = -20.1f; ///< MCP axis ('b') pronation relative to the CMC frame
    float thumbIpTwist = 7.5f;      ///< IP axis ('c') twist relative to the MCP axis
    float thumbMcpObliquity = 6.6f; ///< MCP flexion-axis obliquity (as `convergence`)
    float thumbIpObliquity = 1;     ///< IP flexion-axis obliquity
    float thumbSpreadTilt = 14.4f;  ///< 'd' axis tilt from the palm normal ...
    float thumbSpreadAzimuth = 135; ///< ... toward this palm-plane direction (from +x to +y)
    /// Thumb metacarpal, proximal and distal (with pulp) lengths, mm.
    std::array<float, 3> thumbLength{44, 30, 28.2f};
    BendOrder bendOrder = BendOrder::TipToBase;
};

/// A parameterised hand: bone lengths, neutral orientations, handedness, bend order.
/// Units are millimetres. Frame of the neutral right hand: origin at the wrist joint,
/// +y toward the fingers, +z out of the palm (toward the viewer), +x toward the thumb.
class HandModel {
public:
    /// The default adult hand (anthropometric mean lengths), right-handed.
    static HandModel standard();
    /// The default adult hand with other neutral geometry (for tuning, docs/handmodel.md).
    static HandModel fromParameters(const HandParameters& p);

    /// Length of the bone that ends at `joint` (from its parent), in mm.
    float boneLength(int joint) const { return m_length[static_cast<std::size_t>(joint)]; }
    void setBoneLength(int joint, float mm);
    /// Multiplies one bone's length.
    void scaleBone(int joint, float factor);
    /// Multiplies every bone (a bigger or smaller hand).
    void scale(float factor);

    /// Unit direction of the bone ending at `joint`, in its parent's frame (neutral pose).
    glm::vec3 restDirection(int joint) const { return m_direction[static_cast<std::size_t>(joint)]; }
    /// Orientation of the joint's frame relative to its parent in the neutral pose.
    glm::quat restRotation(int joint) const { return m_rotation[static_cast<std::size_t>(joint)]; }
    /// Offset of the joint from its parent, in the parent's frame.
    glm::vec3 restOffset(int joint) const { return restDirection(joint) * boneLength(joint); }

    Handedness handedness() const { return m_handedness; }
    void setHandedness(Handedness h) { m_handedness = h; }
    BendOrder bendOrder() const { return m_bendOrder; }
    void setBendOrder(BendOrder o) { m_bendOrder = o; }

    /// Radius of the digit/palm segment ending at `joint`, for meshes and contact tests (mm).
    float boneRadius(int joint) const { return m_radius[static_cast<std::size_t>(joint)] * m_scale; }
    /// Overall scale factor applied through scale().
    float overallScale() const { return m_scale; }
    /// Axis (wrist frame) of the thumb's sideways turn 'd'; + turns away from the index.
    glm::vec3 thumbSpreadAxis() const { return m_thumbSpreadAxis; }
    /// Unit flexion axis of a movable digit joint in its own frame: near +x, tilted toward +y
    /// where the joint's axis is oblique (flexed fingers converge toward the thumb's base).
    glm::vec3 flexionAxis(int joint) const { return m_flexAxis[static_cast<std::size_t>(joint)]; }

private:
    std::array<float, kJointCount> m_length{};
    std::array<float, kJointCount> m_radius{};
    std::array<glm::vec3, kJointCount> m_direction{};
    std::array<glm::quat, kJointCount> m_rotation{};
    Handedness m_handedness = Handedness::Right;
    BendOrder m_bendOrder = BendOrder::TipToBase;
    float m_scale = 1.0f;
    glm::vec3 m_thumbSpreadAxis{0, 0, 1};
    std::array<glm::vec3, kJointCount> m_flexAxis{};
};

/// The joint DOF `dof` moves in `model` (its bend order decides, see jointNameOfDof above).
std::string jointNameOfDof(const HandModel& model, int dof);

} // namespace hc

#pragma once
// Forward kinematics: world transforms of every joint for a pose.

#include "profile.h"
#include "skeleton.h"

#include <array>

namespace hc {

/// World transform (mm) of each joint, indexed by JointId. Columns: x, y, z axes, origin.
using JointTransforms = std::array<glm::mat4, kJointCount>;

/// FK for joint values in degrees / mm. Fixed composition order, so the result depends only
/// on the values, never on the order of keystrokes. Left hands are the mirror image (x -> -x).
JointTransforms forwardKinematics(const HandModel& model, const JointAngles& angles);
/// forwardKinematics(model, angles) for the wrist and the digits in `digits` (bit per Digit,
/// thumb = bit 0) only, written into `world`; the other joints keep what `world` holds. For
/// poses that differ from the one `world` was solved for only in those digits (the same
/// floats as solving them whole, far cheaper when few digits move).
void updateForwardKinematics(const HandModel& model, const JointAngles& angles, unsigned digits,
                             JointTransforms& world);
/// FK for a step vector under a quantization profile.
JointTransforms forwardKinematics(const HandModel& model, const PoseVector& pose,
                                  const Profile& profile = paperProfile());
/// World position of a joint (mm).
inline glm::vec3 jointPosition(const JointTransforms& t, JointId j) {
    return glm::vec3(t[static_cast<std::size_t>(idx(j))][3]);
}
/// The movable-joint index that DOF `dof` acts on (its letter's joint).
JointId dofJoint(int dof, BendOrder order);

} // namespace hc

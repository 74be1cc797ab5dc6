#pragma once
// Anatomical range of motion per DOF: which values of a pose a real hand cannot take.

#include "profile.h"
#include "skeleton.h"

#include <string>
#include <string_view>
#include <vector>

namespace hc {

/// Range of one DOF in degrees (or mm); unbounded DOFs have min = -inf, max = +inf.
struct DofRange {
    double min;
    double max;
    /// The motion of the joint the DOF moves under the bend order ("index DIP flexion" for 'e'
    /// under TipToBase, "index MCP flexion" under BaseToTip); static storage.
    std::string_view joint;
};

/// The range of DOF `dof` under a bend order (the order decides which joint a letter bends).
DofRange dofRange(int dof, BendOrder order);

struct LimitViolation {
    int dof;      ///< DOF index (letter = 'a' + dof)
    double value; ///< the pose's value, degrees or mm
    DofRange range;
};

/// The DOFs of `angles` outside their anatomical range, in letter order.
std::vector<LimitViolation> checkLimits(const JointAngles& angles, BendOrder order);
/// Joint values clamped into their ranges.
JointAngles clampToLimits(const JointAngles& angles, BendOrder order);
/// A step vector clamped into the ranges (to whole steps inside the range).
PoseVector clampToLimits(const PoseVector& pose, const Profile& profile, BendOrder order);
/// "f: 150° is outside index PIP flexion range 0..110" lines, one per violation.
std::string describe(const std::vector<LimitViolation>& violations);

} // namespace hc

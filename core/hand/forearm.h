#pragma once
// The drawn forearm (docs/spec.md §4.4, docs/handmodel.md "The forearm"): how a pose's wrist
// rotation is shared between the wrist and the forearm. Presentation only: the hand's frame in
// the world is the same whatever the share; only the forearm's direction depends on it.

#include "kinematics.h"

#include <glm/glm.hpp>

namespace hc {

/// The comfortable (functional) range of the wrist, degrees: what the wrist keeps of a pose's
/// pitch and yaw; the forearm takes the rest. The functional wrist motion of Ryu et al. (1991),
/// the range within which all their activities of daily living were done: 54 flexion,
/// 60 extension, 17 radial and 40 ulnar deviation (docs/handmodel.md, "The forearm").
struct WristComfort {
    double flexion = 54, extension = 60, radial = 17, ulnar = 40;
};
constexpr WristComfort kWristComfort{};

/// The visible wrist bend of pitch `v` and yaw `w` (degrees, + flexion, + radial): each the
/// angle itself up to half its comfortable limit, then easing toward the limit (smooth,
/// monotone, never past it).
struct WristBend {
    double flexion = 0, deviation = 0;
};
WristBend wristBend(double pitch, double yaw, const WristComfort& comfort = kWristComfort);

/// The forearm's turn at the wrist, in the rolled forearm frame, for pitch `v` and yaw `w`: the
/// rotation A with A * Rx(bend.flexion) * Rz(-bend.deviation) = Rx(v) * Rz(-w), so the hand's
/// frame is the pose's and the wrist shows exactly wristBend(v, w).
glm::mat4 forearmTurn(double pitch, double yaw, const WristComfort& comfort = kWristComfort);

/// A point on the drawn forearm's axis `mm` from the wrist joint toward the elbow (world, mm;
/// `handcode-cli pose`'s `forearm` is the one at 100 mm).
glm::vec3 forearmPoint(const JointTransforms& t, float mm);
/// Unit direction of the forearm's axis from the elbow toward the wrist (world).
glm::vec3 forearmDirection(const JointTransforms& t);

} // namespace hc

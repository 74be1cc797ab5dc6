#pragma once
// The poses the build fits the skin correctives over (core/mesh/fit/correctives_fit.h), which
// the skin's tests sample too, with other seeds. Here rather than beside the fitting, so that
// the runtime's tests need not link it.

#include "kinematics.h"

#include <cstdint>
#include <vector>

namespace hc {

/// `count` poses to fit correctives on, seeded. A share `natural` of them are hand shapes:
/// each finger's joints curled about one amount, spread a little, the thumb and wrist anywhere
/// in their ranges. The others move every rotational DOF independently: each is 0 with
/// probability 0.35, else uniform over its range (core/hand/joint_limits.h; +-90 degrees if
/// unbounded).
std::vector<JointAngles> correctiveSamplePoses(const HandModel& model, std::size_t count,
                                               std::uint32_t seed, double natural = 0.5);

} // namespace hc

#include "sample_poses.h"

#include "joint_limits.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace hc {

std::vector<JointAngles> correctiveSamplePoses(const HandModel& model, std::size_t count,
                                               std::uint32_t seed, double natural) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.15);
    auto range = [&](int dof) {
        const DofRange r = dofRange(dof, model.bendOrder());
        return std::pair(std::isfinite(r.min) ? r.min : -90.0, std::isfinite(r.max) ? r.max : 90.0);
    };
    std::vector<JointAngles> out(count);
    for (JointAngles& a : out) {
        a.fill(0.0);
        if (unit(random) >= natural) {
            // Every rotational DOF at 0 or uniform over its range (x, y, z only translate).
            for (int dof = 0; dof <= kWristYawDof; ++dof) {
                const auto [lo, hi] = range(dof);
                const double keep = unit(random), u = unit(random);
                a[static_cast<std::size_t>(dof)] =
                    keep < 0.35 ? std::clamp(0.0, lo, hi) : lo + (hi - lo) * u;
            }
            continue;
        }
        // A hand shape: each finger curled by one amount (each joint near it), spread a
        // little; the thumb and the wrist anywhere.
        for (Digit d : kDigits) {
            const double curl = unit(random);
            for (int level = 0; level < kBendLevels; ++level) {
                const int dof = bendDof(d, level);
                const auto [lo, hi] = range(dof);
                const double t =
                    d == Digit::Thumb ? unit(random) : std::clamp(curl + noise(random), 0.0, 1.0);
                a[static_cast<std::size_t>(dof)] = lo + (hi - lo) * t;
            }
            const int spread = spreadDof(d);
            const auto [lo, hi] = range(spread);
            const double t = unit(random);
            a[static_cast<std::size_t>(spread)] =
                d == Digit::Thumb ? lo + (hi - lo) * t
                                  : std::clamp(0.0, lo, hi) + 0.5 * (lo + (hi - lo) * t);
        }
        for (int dof : {kWristRollDof, kWristPitchDof, kWristYawDof}) {
            const auto [lo, hi] = range(dof);
            if (unit(random) < 0.5)
                a[static_cast<std::size_t>(dof)] = lo + (hi - lo) * unit(random);
        }
    }
    return out;
}

} // namespace hc

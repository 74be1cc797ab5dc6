#pragma once
// Quantization profiles: the size of one step of each DOF (docs/spec.md §2.5).

#include "dof.h"
#include "result.h"

#include <array>
#include <string>
#include <vector>

namespace hc {

struct Profile {
    std::string name;
    std::array<double, kDofCount> step{}; ///< degrees, or millimetres for x/y/z
};

/// The paper's default steps (10°, 5° sideways, 20° wrist, 10 mm).
const Profile& paperProfile();
/// A finer profile whose steps divide the paper's exactly (progressive refinement).
const Profile& fineProfile();
/// Validates a user-defined profile (positive, finite steps, a non-empty name).
Status validateProfile(const Profile& p);
/// Looks up a built-in profile by name ("paper", "fine").
const Profile* builtinProfile(std::string_view name);

/// Joint values in degrees / millimetres of a pose under a profile.
std::array<double, kDofCount> toAngles(const PoseVector& v, const Profile& p);

struct Conversion {
    PoseVector vector{};       ///< nearest representable pose in the target profile
    std::vector<int> rounded;  ///< DOF indices that did not convert exactly
    bool exact() const { return rounded.empty(); }
    std::string report;        ///< human-readable list of roundings ("" when exact)
};
/// Re-expresses a pose in another profile; exact where steps divide, rounding reported.
/// Errors when the result would exceed ±kMaxSteps.
Result<Conversion> convert(const PoseVector& v, const Profile& from, const Profile& to);

} // namespace hc

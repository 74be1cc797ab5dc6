#pragma once
// The tunable parameters of the default hand (HandParameters, core/hand/skeleton.h) with
// their search bounds, and a bounded, seeded random search over them.

#include "dof.h"
#include "skeleton.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace hc::tune {

/// One searched parameter: a field of HandParameters and the range it may take (degrees/mm).
struct Parameter {
    std::string_view name;
    float HandParameters::*field = nullptr;                 ///< scalar field, or
    std::array<float, 4> HandParameters::*finger = nullptr; ///< a per-finger array ...
    std::array<float, 3> HandParameters::*thumb = nullptr;  ///< ... or a thumb-length array
    int index = 0;                                          ///< element of the array
    float lo, hi;
};

/// Every searched parameter: finger fan and convergence, the thumb's direction, axes, lengths.
const std::vector<Parameter>& parameters();
float get(const HandParameters& p, const Parameter& q);
void set(HandParameters& p, const Parameter& q, float value);

struct SearchOptions {
    int iterations = 2000;
    std::uint32_t seed = 1;
    BendOrder order = BendOrder::TipToBase;
    float margin = 0.1f; ///< criteria must clear their bounds by this fraction (criteria.h)
    /// Poses (shipped shapes) that must not interpenetrate (core/hand/collision.h) deeper than
    /// collisionTolerance mm; each mm beyond weighs like a failed criterion.
    std::vector<PoseVector> collisionPoses;
    float collisionTolerance = 4.0f;
    /// Parameters whose names start with one of these are held at their start values.
    std::vector<std::string_view> frozen;
};

struct SearchResult {
    HandParameters best;
    float startObjective = 0;
    float bestObjective = 0;
    int accepted = 0;
};

/// Sum over options.collisionPoses of the depth (mm) beyond options.collisionTolerance.
float collisionExcess(const HandModel& model, const SearchOptions& options);

/// Adaptive random search from `start`: each step perturbs a few parameters (Gaussian, width
/// per parameter, widened on success and narrowed on failure) and keeps the result when the
/// score does not get worse: 100 x the violations plus the objective at `margin`
/// (tools/tune/criteria.h), plus 100 x the collision depth beyond the tolerance summed over
/// `collisionPoses`. Deterministic for a seed and build.
SearchResult search(const HandParameters& start, const SearchOptions& options);

} // namespace hc::tune

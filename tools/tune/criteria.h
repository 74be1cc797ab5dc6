#pragma once
// The shape criteria of the paper's codes (core/notation/paper_codes.h) as measured numbers,
// the same thresholds as tests/core/paper_shapes_test.cpp, so that a parameter set can be scored
// rather than only passed or failed.

#include "posed_hand.h"

#include <string>
#include <vector>

namespace hc::tune {

/// One measured criterion: `value` must be below (less) or above `bound`.
struct Check {
    std::string what;
    float value;
    float bound;
    bool less;

    bool passes() const { return less ? value < bound : value > bound; }
    /// How far short of clearing the bound by `margin` (a fraction of the bound's size, at
    /// least 1) the value is, relative to that size: 0 when it clears it.
    float violation(float margin = 0) const;
};

/// The checks of one named shape.
struct ShapeResult {
    std::string name;
    std::string code;
    std::vector<Check> checks;

    int passed() const;
};

/// Every Table 1 / Table 2 shape (plus the victory pose and the three Ten keys) on `model`.
std::vector<ShapeResult> evaluateShapes(const HandModel& model);
/// Sum of violations over all checks: 0 when every criterion holds (with `margin` to spare).
float objective(const std::vector<ShapeResult>& results, float margin = 0);

} // namespace hc::tune

#pragma once
// Grading a student's answer: typed text, and a hand shape made with the hotkeys.

#include "dof.h"

#include <string>
#include <string_view>

namespace hc::scripting {

/// Typed answers compare ignoring ASCII case and all white space ("thumbs up" = "Thumbs Up").
bool sameAnswer(std::string_view given, std::string_view expected);

/// How far a shape is from the target: the joint furthest off, by forward kinematics on the
/// standard hand (wrist and the base, middle, end joint and tip of every digit).
struct ShapeDistance {
    double worstMm = 0;
    std::string worstJoint; ///< "index tip", "thumb base joint", "wrist"
    /// "index tip is 24 mm off" (the distance rounded to whole millimetres).
    std::string hint() const;
};

ShapeDistance compareShapes(const PoseVector& target, const PoseVector& given);

/// Default tolerance of reproduce(): about one quantization step of a finger's base joint.
constexpr double kDefaultToleranceMm = 15.0;

} // namespace hc::scripting

#include "grading.h"

#include "kinematics.h"

#include <cctype>
#include <cmath>

namespace hc::scripting {
namespace {

std::string folded(std::string_view s) {
    std::string out;
    for (char c : s)
        if (!std::isspace(static_cast<unsigned char>(c)))
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

} // namespace

bool sameAnswer(std::string_view given, std::string_view expected) {
    return folded(given) == folded(expected);
}

std::string ShapeDistance::hint() const {
    return worstJoint + " is " + std::to_string(static_cast<long>(std::lround(worstMm))) +
           " mm off";
}

ShapeDistance compareShapes(const PoseVector& target, const PoseVector& given) {
    static const HandModel model = HandModel::standard();
    const JointTransforms a = forwardKinematics(model, target);
    const JointTransforms b = forwardKinematics(model, given);
    ShapeDistance worst;
    auto consider = [&](JointId joint, std::string name) {
        const double d = glm::length(jointPosition(a, joint) - jointPosition(b, joint));
        if (d > worst.worstMm || worst.worstJoint.empty()) {
            worst.worstMm = d;
            worst.worstJoint = std::move(name);
        }
    };
    consider(JointId::Wrist, "wrist");
    for (Digit digit : kDigits) {
        const DigitJoints j = digitJoints(digit);
        const std::string name(digitName(digit));
        consider(j.base, name + " base joint");
        consider(j.mid, name + " middle joint");
        consider(j.end, name + " end joint");
        consider(j.tip, name + " tip");
    }
    return worst;
}

} // namespace hc::scripting

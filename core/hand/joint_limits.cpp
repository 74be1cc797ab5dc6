#include "joint_limits.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace hc {
namespace {

// Active ranges of motion of adults (degrees), rounded, after the AAOS joint motion tables
// and Hume et al. 1990 for the fingers: MCP flexion ~90 (hyperextension ~30), PIP ~100-110,
// DIP ~80-90, MCP abduction/adduction ~20 either way; thumb CMC ~ 50 flexion/extension
// arc and ~45 abduction, thumb MCP ~60, IP ~80 (hyperextension ~10-20); forearm pronation and
// supination ~90 each; wrist flexion ~80, extension ~70, radial deviation ~20, ulnar ~30.
// Sideways ranges are relative to the neutral pose's slight fan.
struct Bounds {
    double min, max;
};
constexpr Bounds kMcp{-30, 90};
constexpr Bounds kPip{0, 110};
constexpr Bounds kDip{-10, 90};
constexpr Bounds kSpread{-25, 25};

constexpr double kInf = std::numeric_limits<double>::infinity();

// Which joint a bend letter drives depends on the order; the range belongs to the joint.
Bounds boundsOf(const DofInfo& info, BendOrder order) {
    switch (info.kind) {
    case DofKind::WristRoll:
        return {-90, 90};
    case DofKind::WristPitch:
        return {-70, 80};
    case DofKind::WristYaw:
        return {-30, 20};
    case DofKind::Translation:
        return {-kInf, kInf};
    case DofKind::Spread:
        return info.digit == Digit::Thumb ? Bounds{-30, 45} : kSpread;
    case DofKind::Bend:
        break;
    }
    static constexpr Bounds kThumb[kBendLevels] = {{-30, 60}, {-10, 60}, {-20, 80}};
    static constexpr Bounds kFinger[kBendLevels] = {kMcp, kPip, kDip};
    const int joint = bentJointLevel(info.digit, info.level, order);
    return info.digit == Digit::Thumb ? kThumb[joint] : kFinger[joint];
}

std::string makeMotionName(const DofInfo& info, int dof, BendOrder order) {
    switch (info.kind) {
    case DofKind::WristRoll:
        return "forearm supination/pronation";
    case DofKind::WristPitch:
        return "wrist flexion/extension";
    case DofKind::WristYaw:
        return "wrist radial/ulnar deviation";
    case DofKind::Translation:
        return "wrist translation";
    case DofKind::Spread:
        return jointNameOfDof(dof, order) + " abduction";
    case DofKind::Bend:
        break;
    }
    return jointNameOfDof(dof, order) + " flexion";
}

// The names of every DOF's motion under both orders, made once from the joint names so that
// the name always says the joint whose range it is.
std::string_view motionName(int dof, BendOrder order) {
    static const auto names = [] {
        std::array<std::array<std::string, kDofCount>, 2> n;
        for (BendOrder o : {BendOrder::BaseToTip, BendOrder::TipToBase})
            for (int d = 0; d < kDofCount; ++d)
                n[static_cast<std::size_t>(o)][static_cast<std::size_t>(d)] =
                    makeMotionName(dofInfo(d), d, o);
        return n;
    }();
    return names[static_cast<std::size_t>(order)][static_cast<std::size_t>(dof)];
}

} // namespace

DofRange dofRange(int dof, BendOrder order) {
    if (dof < 0 || dof >= kDofCount)
        return {-kInf, kInf, "unknown"};
    const Bounds b = boundsOf(dofInfo(dof), order);
    return {b.min, b.max, motionName(dof, order)};
}

std::vector<LimitViolation> checkLimits(const JointAngles& angles, BendOrder order) {
    std::vector<LimitViolation> out;
    for (int i = 0; i < kDofCount; ++i) {
        const DofRange r = dofRange(i, order);
        if (angles[i] < r.min || angles[i] > r.max)
            out.push_back({i, angles[i], r});
    }
    return out;
}

JointAngles clampToLimits(const JointAngles& angles, BendOrder order) {
    JointAngles out = angles;
    for (int i = 0; i < kDofCount; ++i) {
        const DofRange r = dofRange(i, order);
        out[i] = std::clamp(angles[i], r.min, r.max);
    }
    return out;
}

PoseVector clampToLimits(const PoseVector& pose, const Profile& profile, BendOrder order) {
    PoseVector out = pose;
    for (int i = 0; i < kDofCount; ++i) {
        const DofRange r = dofRange(i, order);
        const double step = profile.step[i];
        // Whole steps inside the range: round toward the range, never past it.
        const double lo = std::ceil(r.min / step - 1e-9);
        const double hi = std::floor(r.max / step + 1e-9);
        if (pose[i] < lo)
            out[i] = static_cast<int>(lo);
        else if (pose[i] > hi)
            out[i] = static_cast<int>(hi);
    }
    return out;
}

std::string describe(const std::vector<LimitViolation>& violations) {
    std::ostringstream s;
    for (const auto& v : violations) {
        const bool mm = isTranslation(v.dof);
        s << dofInfo(v.dof).letter << ": " << v.value << (mm ? " mm" : "\u00b0") << " is outside "
          << v.range.joint << " range " << v.range.min << ".." << v.range.max << '\n';
    }
    return s.str();
}

} // namespace hc

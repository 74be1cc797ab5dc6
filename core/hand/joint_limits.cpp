#include "joint_limits.h"

#include <algorithm>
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
constexpr DofRange kMcp{-30, 90, "MCP flexion"};
constexpr DofRange kPip{0, 110, "PIP flexion"};
constexpr DofRange kDip{-10, 90, "DIP flexion"};
constexpr DofRange kSpread{-25, 25, "MCP abduction"};

constexpr double kInf = std::numeric_limits<double>::infinity();

} // namespace

DofRange dofRange(int dof, BendOrder order) {
    if (dof < 0 || dof >= kDofCount)
        return {-kInf, kInf, "unknown"};
    const DofInfo& info = dofInfo(dof);
    switch (info.kind) {
    case DofKind::WristRoll:
        return {-90, 90, "forearm supination/pronation"};
    case DofKind::WristPitch:
        return {-70, 80, "wrist flexion/extension"};
    case DofKind::WristYaw:
        return {-30, 20, "wrist radial/ulnar deviation"};
    case DofKind::Translation:
        return {-kInf, kInf, "wrist translation"};
    case DofKind::Spread:
        return info.digit == Digit::Thumb ? DofRange{-30, 45, "thumb CMC abduction"} : kSpread;
    case DofKind::Bend:
        break;
    }
    // Which joint a bend letter drives depends on the order; the range belongs to the joint.
    static constexpr DofRange kThumb[kBendLevels] = {{-30, 60, "thumb CMC flexion"},
                                                     {-10, 60, "thumb MCP flexion"},
                                                     {-20, 80, "thumb IP flexion"}};
    static constexpr DofRange kFinger[kBendLevels] = {kMcp, kPip, kDip};
    const int joint = bentJointLevel(info.digit, info.level, order);
    return info.digit == Digit::Thumb ? kThumb[joint] : kFinger[joint];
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

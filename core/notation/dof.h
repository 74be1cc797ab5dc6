#pragma once
// The 26 degrees of freedom and their binding to the letters a..z (docs/spec.md §2.2).

#include <array>
#include <cstdint>
#include <string_view>

namespace hc {

constexpr int kDofCount = 26;
/// A pose: signed step counts per DOF, index 0 = 'a' ... 25 = 'z'.
using PoseVector = std::array<int, kDofCount>;
/// Joint values: degrees for rotations, millimetres for translations, indexed like PoseVector.
using JointAngles = std::array<double, kDofCount>;
/// Largest absolute step count a DOF may hold (docs/spec.md §4.1).
constexpr int kMaxSteps = 999;

enum class Digit : std::uint8_t { Thumb, Index, Middle, Ring, Pinky, Wrist };
constexpr int kDigitCount = 5; // thumb..pinky

enum class DofKind : std::uint8_t {
    Bend,        ///< flexion of a digit joint (degrees)
    Spread,      ///< sideways turn of a digit's base joint, + = radial (degrees)
    WristRoll,   ///< rotation about the forearm axis (degrees)
    WristPitch,  ///< flexion/extension (degrees)
    WristYaw,    ///< radial/ulnar deviation (degrees)
    Translation, ///< wrist translation along a scene axis (millimetres)
};

struct DofInfo {
    char letter;        ///< lower-case binding letter
    Digit digit;        ///< which digit (or the wrist) it moves
    DofKind kind;       ///< what kind of motion
    int level;          ///< bends: 0..2, the digit's first..third bend letter; translations: axis
    double defaultStep; ///< paper profile step, degrees or millimetres
    /// Order-free name: "index bend 1" (the digit's first bend letter, 'e'), "index MCP
    /// sideways", "wrist roll". The joint a bend drives: jointNameOfDof (core/hand/skeleton.h).
    std::string_view name;
};

/// The binding table entry of DOF i (0..25).
const DofInfo& dofInfo(int i);
/// DOF index of a letter in either case, or -1.
constexpr int dofIndex(char c) {
    if (c >= 'a' && c <= 'z')
        return c - 'a';
    if (c >= 'A' && c <= 'Z')
        return c - 'A';
    return -1;
}

// Layout questions ("which DOF bends the ring PIP?") are answered here and nowhere else.
// Each digit takes four consecutive letters: three bends, then the sideways turn of its base.

/// The five digits, thumb first.
constexpr Digit kDigits[kDigitCount] = {Digit::Thumb, Digit::Index, Digit::Middle, Digit::Ring,
                                        Digit::Pinky};
/// The four fingers, index first (the digits whose base joint is an MCP).
constexpr Digit kFingers[kDigitCount - 1] = {Digit::Index, Digit::Middle, Digit::Ring,
                                             Digit::Pinky};
/// True for index..pinky (not the thumb, not the wrist).
constexpr bool isFinger(Digit d) {
    return d != Digit::Thumb && d != Digit::Wrist;
}
/// Bend letters per digit (levels 0, 1, 2).
constexpr int kBendLevels = 3;
/// DOF of a digit's bend at `level` (0: the letter that comes first, e.g. 'e' for the index;
/// which joint it drives depends on the hand's BendOrder, see kinematics.h).
constexpr int bendDof(Digit d, int level) {
    return static_cast<int>(d) * 4 + level;
}
/// DOF of the sideways turn (yaw) of a digit's base joint ('d', 'h', 'l', 'p', 't').
constexpr int spreadDof(Digit d) {
    return static_cast<int>(d) * 4 + 3;
}
/// The wrist DOFs by name.
constexpr int kWristRollDof = 20;  ///< 'u'
constexpr int kWristPitchDof = 21; ///< 'v'
constexpr int kWristYawDof = 22;   ///< 'w'
/// DOF of the wrist translation along scene axis 0 (x), 1 (y) or 2 (z): 'x', 'y', 'z'.
constexpr int translationDof(int axis) {
    return 23 + axis;
}
/// True for the DOFs measured in millimetres rather than degrees.
constexpr bool isTranslation(int i) {
    return i >= translationDof(0);
}
/// Lower-case name of a digit ("thumb", "index", ...; "wrist").
std::string_view digitName(Digit d);

} // namespace hc

#pragma once
// The 26 degrees of freedom and their binding to the letters a..z (SPEC §2).

#include <array>
#include <cstdint>
#include <string_view>

namespace hc {

constexpr int kDofCount = 26;
/// A pose: signed step counts per DOF, index 0 = 'a' ... 25 = 'z'.
using PoseVector = std::array<int, kDofCount>;
/// Largest absolute step count a DOF may hold (SPEC §4.1).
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
    int level;          ///< bends: 0 base, 1 middle, 2 end joint; translations: axis 0..2
    double defaultStep; ///< paper profile step, degrees or millimetres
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
/// True for the DOFs measured in millimetres rather than degrees.
inline bool isTranslation(int i) {
    return i >= 23;
}
/// Lower-case name of a digit ("thumb", "index", ...; "wrist").
std::string_view digitName(Digit d);

} // namespace hc

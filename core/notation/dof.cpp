#include "dof.h"

namespace hc {
namespace {

// Bends are named by their place among the digit's three bend letters, not by a joint: which
// joint a letter bends is the hand model's bend order (jointNameOfDof, core/hand/skeleton.h).
// The sideways turn always acts on the base joint, so it keeps the joint's name.
constexpr std::array<DofInfo, kDofCount> kTable = {{
    {'a', Digit::Thumb, DofKind::Bend, 0, 10, "thumb bend 1"},
    {'b', Digit::Thumb, DofKind::Bend, 1, 10, "thumb bend 2"},
    {'c', Digit::Thumb, DofKind::Bend, 2, 10, "thumb bend 3"},
    {'d', Digit::Thumb, DofKind::Spread, 0, 5, "thumb CMC sideways"},
    {'e', Digit::Index, DofKind::Bend, 0, 10, "index bend 1"},
    {'f', Digit::Index, DofKind::Bend, 1, 10, "index bend 2"},
    {'g', Digit::Index, DofKind::Bend, 2, 10, "index bend 3"},
    {'h', Digit::Index, DofKind::Spread, 0, 5, "index MCP sideways"},
    {'i', Digit::Middle, DofKind::Bend, 0, 10, "middle bend 1"},
    {'j', Digit::Middle, DofKind::Bend, 1, 10, "middle bend 2"},
    {'k', Digit::Middle, DofKind::Bend, 2, 10, "middle bend 3"},
    {'l', Digit::Middle, DofKind::Spread, 0, 5, "middle MCP sideways"},
    {'m', Digit::Ring, DofKind::Bend, 0, 10, "ring bend 1"},
    {'n', Digit::Ring, DofKind::Bend, 1, 10, "ring bend 2"},
    {'o', Digit::Ring, DofKind::Bend, 2, 10, "ring bend 3"},
    {'p', Digit::Ring, DofKind::Spread, 0, 5, "ring MCP sideways"},
    {'q', Digit::Pinky, DofKind::Bend, 0, 10, "pinky bend 1"},
    {'r', Digit::Pinky, DofKind::Bend, 1, 10, "pinky bend 2"},
    {'s', Digit::Pinky, DofKind::Bend, 2, 10, "pinky bend 3"},
    {'t', Digit::Pinky, DofKind::Spread, 0, 5, "pinky MCP sideways"},
    {'u', Digit::Wrist, DofKind::WristRoll, 0, 20, "wrist roll"},
    {'v', Digit::Wrist, DofKind::WristPitch, 0, 20, "wrist pitch"},
    {'w', Digit::Wrist, DofKind::WristYaw, 0, 20, "wrist yaw"},
    {'x', Digit::Wrist, DofKind::Translation, 0, 10, "wrist x translation"},
    {'y', Digit::Wrist, DofKind::Translation, 1, 10, "wrist y translation"},
    {'z', Digit::Wrist, DofKind::Translation, 2, 10, "wrist z translation"},
}};

// The layout functions of dof.h and the table must agree.
constexpr bool layoutMatchesTable() {
    for (Digit d : kDigits) {
        for (int level = 0; level < kBendLevels; ++level) {
            const DofInfo& e = kTable[static_cast<std::size_t>(bendDof(d, level))];
            if (e.digit != d || e.kind != DofKind::Bend || e.level != level)
                return false;
        }
        const DofInfo& s = kTable[static_cast<std::size_t>(spreadDof(d))];
        if (s.digit != d || s.kind != DofKind::Spread)
            return false;
    }
    for (int axis = 0; axis < 3; ++axis) {
        const DofInfo& t = kTable[static_cast<std::size_t>(translationDof(axis))];
        if (t.kind != DofKind::Translation || t.level != axis)
            return false;
    }
    return kTable[kWristRollDof].kind == DofKind::WristRoll &&
           kTable[kWristPitchDof].kind == DofKind::WristPitch &&
           kTable[kWristYawDof].kind == DofKind::WristYaw;
}
static_assert(layoutMatchesTable(), "dof.h layout functions disagree with the binding table");

} // namespace

const DofInfo& dofInfo(int i) {
    return kTable[static_cast<std::size_t>(i)];
}

std::string_view digitName(Digit d) {
    switch (d) {
    case Digit::Thumb:
        return "thumb";
    case Digit::Index:
        return "index";
    case Digit::Middle:
        return "middle";
    case Digit::Ring:
        return "ring";
    case Digit::Pinky:
        return "pinky";
    case Digit::Wrist:
        return "wrist";
    }
    return "?";
}

} // namespace hc

#pragma once
// User text that moves the hand: one decision, made here, of whether a text is a pose (a code)
// or an animation (FRAME:CODE keys). The desktop app, the CLI and the library all call it.

#include "animation.h"
#include "code.h"
#include "result.h"

#include <string_view>
#include <variant>

namespace hc {

/// A pose or an animation, as parsed from user text.
class Motion {
public:
    Motion() = default;
    Motion(PoseVector pose) : m_v(pose) {}
    Motion(Animation animation) : m_v(std::move(animation)) {}

    bool isAnimation() const { return m_v.index() == 1; }
    /// The pose (requires !isAnimation()).
    const PoseVector& pose() const { return std::get<0>(m_v); }
    /// The animation (requires isAnimation()).
    const Animation& animation() const { return std::get<1>(m_v); }
    Animation& animation() { return std::get<1>(m_v); }
    /// The still picture: the pose itself, or representativePose() of the animation.
    PoseVector still() const;

private:
    std::variant<PoseVector, Animation> m_v;
};

/// True when `text` is animation text rather than one code. Code items are letters and digits
/// only, so a ':' can only come from a FRAME: prefix.
bool isAnimationText(std::string_view text);

struct MotionOptions {
    const AslResolver* resolver = nullptr; ///< nullptr: the built-in fingerspelling table
    /// UI text: white space inside a code is ignored. Stored/file text: a code is one token.
    bool ignoreWhitespace = true;
};

/// Parses a code or animation text. Errors carry the position: for one line of text only the
/// column (line 0), for animation text of several lines the line and the column.
Result<Motion> parseMotion(std::string_view text, const MotionOptions& options = {});

/// The key a still picture of an animation shows: the key that differs most from its first key
/// (the shape that tells 16 from 10, the raised finger of 11); the first of equals; neutral
/// when there are no keys.
PoseVector representativePose(const Animation& animation);

} // namespace hc

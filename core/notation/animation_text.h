#pragma once
// The animation text format (docs/spec.md §4.3).
//
//   # fps=30 interpolation=flat
//   0:A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu4w3
//   15:A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu6w3
//
// * Keys are white-space separated FRAME:CODE tokens, any number per line. FRAME is a
//   non-negative whole number (the paper stores 27 integers a key; no signs, no fractions),
//   at most kMaxFrame; frames strictly ascend. CODE is one white-space-free code in any form
//   the code grammar accepts (raw, compact, ASL references); an empty CODE is neutral.
// * FRAME~:CODE (a '~' between the frame and its ':') is a through key (Keyframe::through):
//   under flat interpolation the hand passes it without stopping, as the sequencer's via
//   poses are. Only such keys are written with it, so every other animation reads and
//   writes exactly as plain FRAME:CODE text.
// * A line whose first non-blank character is '#' is a comment, unless every word after the
//   '#' has the form key=value: then it is the header. Known keys: fps (a positive decimal
//   number such as 30 or 29.97, at most kMaxFps) and interpolation (flat, linear, stepped,
//   smooth). Unknown keys, bad values, a repeated key, a second header or a header after
//   the first key are errors. Without a header: 30 fps, flat.
// * Errors name the 1-based line and column (columns count UTF-8 characters).

#include "animation.h"
#include "code.h"
#include "result.h"

#include <string>
#include <string_view>

namespace hc {

/// Parses animation text; ASL references resolve through `resolver` (nullptr: built-in).
Result<Animation> parseAnimation(std::string_view text, const AslResolver* resolver = nullptr);

/// The header line, then one "FRAME:CODE" line per key ("FRAME~:CODE" for a through key) with
/// compact codes. Fractional frames (possible in memory only) are rounded to whole frames; of
/// keys that round to the same frame, the later one is written, so the output always parses
/// back.
std::string formatAnimation(const Animation& animation);

} // namespace hc

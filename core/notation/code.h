#pragma once
// Hand codes (docs/spec.md §1, §4.1): parsing any typed form, compaction, vector algebra.

#include "dof.h"
#include "result.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace hc {

/// Looks up the pose of an ASL reference name (the letters between the zeros of `0B0`).
/// Returns nullopt when the name is unknown.
using AslResolver = std::function<std::optional<PoseVector>(std::string_view name)>;

struct ParseOptions {
    int line = 0;                 ///< line number reported in errors (0 = none)
    bool ignoreWhitespace = true; ///< UI text: spaces ignored; file tokens: whitespace is an error
    const AslResolver* resolver = nullptr; ///< nullptr: the built-in fingerspelling table
};

/// Parses raw, compact, unsorted or mixed code text into a pose vector.
Result<PoseVector> parseCode(std::string_view text, const ParseOptions& options = {});
/// The standard compact form of a vector ("" for neutral).
std::string compact(const PoseVector& v);
/// Appends compact(v) to out (no allocation when out has the capacity; for streaming).
void appendCompact(std::string& out, const PoseVector& v);
/// parseCode + compact in one step.
Result<std::string> compactCode(std::string_view text, const ParseOptions& options = {});
/// "[v0,v1,...,v25]".
std::string formatVector(const PoseVector& v);

/// a + b (executing b starting from a); errors when a DOF leaves ±kMaxSteps.
Result<PoseVector> add(const PoseVector& a, const PoseVector& b);
/// The code that takes pose `from` to pose `to`: to - from.
Result<PoseVector> difference(const PoseVector& from, const PoseVector& to);
/// -v (always in range).
PoseVector negate(const PoseVector& v);
/// All-zero neutral pose.
constexpr PoseVector neutralPose() { return PoseVector{}; }

/// The built-in fingerspelling resolver (A..Z and the paper's named shapes), case-insensitive.
const AslResolver& builtinAslResolver();

} // namespace hc

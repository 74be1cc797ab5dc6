#pragma once
// Helpers shared by the handcode-cli commands.

#include "commands.h"

#include "code.h"
#include "fingerspelling.h"
#include "result.h"

namespace hc::cli {

/// The ASL resolver for a command: the library of --db (or the user's default library)
/// opened lazily on the first ASL reference (at once, and checked, when --db is given).
Result<AslResolver> openResolver(const Args& args);

/// A finite decimal number such as 2, 0.5 or 29.97 (no exponent); nullopt for anything else.
std::optional<double> parseNumber(const std::string& text);

/// --lps and --fps into `options`, with the collision-aware transition planner: how `spell`
/// and `export --spell` spell. On a bad value, reports it and returns the exit status.
std::optional<int> readSpellOptions(const Invocation& inv, SpellOptions& options);
/// Fingerspells `word` with the letters of the library of --db (openResolver()).
Result<Spelling> spellWord(const Args& args, const std::string& word, const SpellOptions& options);

} // namespace hc::cli

#pragma once
// Helpers shared by the handcode-cli commands.

#include "commands.h"

#include "code.h"
#include "result.h"

namespace hc::cli {

/// The ASL resolver for a command: the library of --db (or the user's default library)
/// opened lazily on the first ASL reference (at once, and checked, when --db is given).
Result<AslResolver> openResolver(const Args& args);

} // namespace hc::cli

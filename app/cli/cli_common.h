#pragma once
// Helpers shared by the handcode-cli subcommands.

#include "args.h"

#include "code.h"
#include "result.h"

#include <string>

namespace hc::cli {

/// Prints "handcode-cli CMD: MESSAGE" and the usage to stderr; returns kExitBadInput.
int usageError(const char* command, const std::string& message, const char* usage);
/// Prints "handcode-cli CMD: line L, column C: MESSAGE" to stderr; returns `status`.
int reportError(const char* command, const Error& error, int status = kExitFailure);
/// The ASL resolver for a subcommand: the library of --db (or the user's default library)
/// opened lazily on the first ASL reference (at once, and checked, when --db is given).
Result<AslResolver> openResolver(const Args& args);

} // namespace hc::cli

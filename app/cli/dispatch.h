#pragma once
// The command table of handcode-cli and the one prologue every command shares: parse the
// arguments against the command's row, answer --help, report a usage error with exit status 2.
// A command only ever sees arguments that passed its row (docs/spec.md §4.2).

#include "args.h"

#include "result.h"

#include <limits>
#include <span>
#include <string>

namespace hc::cli {

struct Invocation;

/// One row of a command table (after Lua's linit.c): a command, or a group of actions such as
/// `library`, whose --help is generated from its actions' rows.
struct Command {
    const char* name;
    const char* summary;     ///< one line, for the generated command lists
    const char* usage;       ///< the --help text; for a group, what follows the action list
    const char* valued = ""; ///< space-separated names of the options that take a value
    const char* flags = "";  ///< space-separated names of the options that do not
    int minOperands = 0;
    int maxOperands = std::numeric_limits<int>::max();
    const char* operands = ""; ///< what the operands are, for "expects ..." messages
    int (*run)(const Invocation&) = nullptr;
    std::span<const Command> actions = {}; ///< non-empty for a group
};

/// What a command runs with: its arguments, already checked against its row.
struct Invocation {
    const Command& command;
    std::string name; ///< the full command name, e.g. "library show"
    Args args;
    char* program = nullptr; ///< argv[0]

    /// "handcode-cli NAME: MESSAGE", a blank line and the usage on stderr; kExitBadInput.
    int usageError(const std::string& message) const;
    /// "handcode-cli NAME: MESSAGE" on stderr; returns `status`.
    int fail(const std::string& message, int status = kExitBadInput) const;
    /// "handcode-cli NAME: line L, column C: MESSAGE" on stderr; returns `status`.
    int fail(const Error& error, int status = kExitFailure) const;
};

/// Options every command accepts besides its own.
inline constexpr const char* kGlobalFlags = "verbose";

/// True when --verbose was given anywhere on the command line (set by runCommandLine).
bool verbose();

/// Runs the command line: argv[1..] names a row of the group `top` (and an action of it, for a
/// group row), whose arguments then pass the shared prologue. Returns the exit status.
int runCommandLine(const Command& top, int argc, char** argv);

/// The list of `table` as printed by a group's --help: "  name  summary" per row.
std::string commandList(std::span<const Command> table);

} // namespace hc::cli

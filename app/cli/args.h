#pragma once
// Minimal command-line parsing for handcode-cli subcommands.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hc::cli {

/// Positional arguments and `--name value` / `--flag` options of one subcommand.
struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::string> options; ///< flags map to ""
    bool help = false;

    bool has(const std::string& name) const { return options.count(name) != 0; }
    std::optional<std::string> get(const std::string& name) const {
        auto it = options.find(name);
        if (it == options.end())
            return std::nullopt;
        return it->second;
    }
};

/// Parses argv[first..]; `valued` lists the options that take a value.
/// Returns an error message for an unknown option or a missing value.
std::optional<std::string> parseArgs(int argc, char** argv, int first,
                                     const std::vector<std::string>& valued,
                                     const std::vector<std::string>& flags, Args& out);

/// Exit statuses: 0 ok, 1 failure (I/O, environment), 2 bad input / usage.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

} // namespace hc::cli

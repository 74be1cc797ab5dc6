#include "dispatch.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string_view>
#include <vector>

namespace hc::cli {
namespace {

bool g_verbose = false;

std::vector<std::string> words(const char* list) {
    std::vector<std::string> out;
    std::istringstream in(list);
    for (std::string w; in >> w;)
        out.push_back(w);
    return out;
}

std::string joined(const std::string& prefix, const char* name) {
    return prefix.empty() ? std::string(name) : prefix + " " + name;
}

bool isHelp(std::string_view a) {
    return a == "--help" || a == "-h";
}

// The --help of a group: its actions from the table, then the group's own text.
std::string groupHelp(const Command& group, const std::string& name) {
    const bool top = name.empty();
    std::string out =
        "usage: handcode-cli " + (top ? std::string() : name + " ") +
        (top ? "<command> [options]\n\ncommands:\n" : "ACTION [options]\n\nactions:\n");
    out += commandList(group.actions);
    return out + "\n" + group.usage;
}

// The index in argv of the group's action word: the first operand, skipping the options (and
// the values of the valued options) of any of its actions, so `library --db F list` works.
int findAction(const Command& group, int argc, char** argv, int first) {
    std::vector<std::string> valued;
    for (const Command& a : group.actions)
        for (std::string& w : words(a.valued))
            valued.push_back(std::move(w));
    for (int i = first; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--")
            return i + 1 < argc ? i + 1 : -1;
        if (a.size() < 2 || a[0] != '-')
            return i;
        const std::string_view option = a == "-o" ? "output" : a.substr(2);
        for (const std::string& v : valued)
            if (option == v) {
                ++i; // its value
                break;
            }
    }
    return -1;
}

int runCommand(const Command& c, const std::string& prefix, int argc, char** argv, int first);

int runGroup(const Command& group, const std::string& name, int argc, char** argv, int first) {
    const std::string help = groupHelp(group, name);
    const std::string who = name.empty() ? "handcode-cli" : "handcode-cli " + name;
    const int at = findAction(group, argc, argv, first);
    if (at < 0) {
        for (int i = first; i < argc; ++i)
            if (isHelp(argv[i])) {
                std::fputs(help.c_str(), stdout);
                return kExitOk;
            }
        std::string names;
        for (const Command& a : group.actions)
            names += std::string(names.empty() ? "" : ", ") + a.name;
        std::fprintf(stderr, "%s: missing %s (%s)\n\n%s", who.c_str(),
                     name.empty() ? "command" : "action", names.c_str(), help.c_str());
        return kExitBadInput;
    }
    for (const Command& a : group.actions) {
        if (argv[at] != std::string_view(a.name))
            continue;
        // The action word moves to the front; everything else is the action's own arguments.
        std::vector<char*> rest(argv, argv + argc);
        std::rotate(rest.begin() + first, rest.begin() + at, rest.begin() + at + 1);
        rest.push_back(nullptr);
        return runCommand(a, name, argc, rest.data(), first);
    }
    std::fprintf(stderr, "%s: unknown %s '%s'\n\n%s", who.c_str(),
                 name.empty() ? "command" : "action", argv[at], help.c_str());
    return kExitBadInput;
}

// Runs `c`, whose word is argv[first]; `prefix` names the enclosing group.
int runCommand(const Command& c, const std::string& prefix, int argc, char** argv, int first) {
    const std::string name = joined(prefix, c.name);
    if (!c.actions.empty())
        return runGroup(c, name, argc, argv, first + 1);

    Invocation inv{c, name, {}, argv[0]};
    std::vector<std::string> valued = words(c.valued), flags = words(c.flags);
    for (std::string& w : words(kGlobalFlags))
        flags.push_back(std::move(w));
    if (auto problem = parseArgs(argc, argv, first + 1, valued, flags, inv.args))
        return inv.usageError(*problem);
    g_verbose = g_verbose || inv.args.has("verbose");
    if (inv.args.help) {
        std::fputs(c.usage, stdout);
        return kExitOk;
    }
    const auto n = inv.args.positional.size();
    if (n < std::size_t(c.minOperands) || n > std::size_t(c.maxOperands))
        return inv.usageError("expects " + std::string(c.operands) + ", got " + std::to_string(n));
    return c.run(inv);
}

} // namespace

int runCommandLine(const Command& top, int argc, char** argv) {
    return runGroup(top, "", argc, argv, 1);
}

bool verbose() {
    return g_verbose;
}

int Invocation::usageError(const std::string& message) const {
    std::fprintf(stderr, "handcode-cli %s: %s\n\n%s", name.c_str(), message.c_str(), command.usage);
    return kExitBadInput;
}

int Invocation::fail(const std::string& message, int status) const {
    std::fprintf(stderr, "handcode-cli %s: %s\n", name.c_str(), message.c_str());
    return status;
}

int Invocation::fail(const Error& error, int status) const {
    return fail(error.describe(), status);
}

std::string commandList(std::span<const Command> table) {
    std::string out;
    char line[256];
    for (const Command& c : table) {
        std::snprintf(line, sizeof line, "  %-9s %s\n", c.name, c.summary);
        out += line;
    }
    return out;
}

} // namespace hc::cli

// handcode-cli: the headless tool over core/, db/ and the renderer.

#include "args.h"
#include "commands.h"

#include <cstdio>
#include <cstring>
#include <string_view>

namespace {

struct Command {
    const char* name;
    int (*run)(int, char**);
    const char* summary;
};

constexpr Command kCommands[] = {
    {"compact", hc::cli::runCompact, "print the compact code of each code (or stdin line)"},
    {"vector", hc::cli::runVector, "print the 26-integer vector of a code"},
    {"pose", hc::cli::runPose, "print a pose as JSON: code, vector, angles, joint positions"},
    {"render", hc::cli::runRender, "render the hand in a pose to a PNG"},
    {"sheet", hc::cli::runSheet, "render a labelled contact sheet of many poses"},
    {"library", hc::cli::runLibrary, "list, show, search, import, export, check the library"},
    {"spell", hc::cli::runSpell, "print the keyframe animation fingerspelling a word"},
    {"lesson", hc::cli::runLesson, "run a lesson script headless, or list the lessons"},
};

void usage(std::FILE* out) {
    std::fprintf(out, "usage: handcode-cli <command> [options]\n\ncommands:\n");
    for (const auto& c : kCommands)
        std::fprintf(out, "  %-9s %s\n", c.name, c.summary);
    std::fprintf(out, "\nRun 'handcode-cli <command> --help' for the options of a command.\n");
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        usage(stderr);
        return hc::cli::kExitBadInput;
    }
    std::string_view name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        usage(stdout);
        return hc::cli::kExitOk;
    }
    for (const auto& c : kCommands)
        if (name == c.name)
            return c.run(argc, argv);
    std::fprintf(stderr, "handcode-cli: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return hc::cli::kExitBadInput;
}

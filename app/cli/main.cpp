// handcode-cli: the headless tool over core/, db/ and the renderer. Every command is one row
// of the tables below (the linit.c pattern): its name, summary, --help text, options and
// operand count. app/cli/dispatch.cpp runs the shared prologue from the row, so --help,
// usage errors (exit status 2) and the generated command lists are the same for all.

#include "commands.h"

#include <cstdio>
#include <string_view>

#ifndef HANDCODE_VERSION
#define HANDCODE_VERSION "unknown"
#endif

namespace hc::cli {
namespace {

// `lesson ACTION`: lesson scripts run headless (docs/spec.md §4.2).
const Command kLessonActions[] = {
    {.name = "run",
     .summary = "run a lesson script headless and print its transcript",
     .usage = kLessonRunUsage,
     .valued = "answers seed db",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "one lesson FILE",
     .run = runLessonRun},
    {.name = "list",
     .summary = "list the lessons of DIR (default: the shipped lessons)",
     .usage = kLessonListUsage,
     .maxOperands = 1,
     .operands = "at most one DIR",
     .run = runLessonList},
    {.name = "pack",
     .summary = "write a lesson pack: lessons, their modules and library entries",
     .usage = kLessonPackUsage,
     .valued = "output db",
     .minOperands = 1,
     .operands = "the lesson FILEs",
     .run = runLessonPack},
    {.name = "install",
     .summary = "install a lesson pack (all or nothing)",
     .usage = kLessonInstallUsage,
     .valued = "db",
     .flags = "replace",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "one PACK",
     .run = runLessonInstall},
};

// `library ACTION`: every action reads or writes the library of --db.
const Command kLibraryActions[] = {
    {.name = "list",
     .summary = "one line per entry: name, category, code (tab-separated)",
     .usage = kLibraryListUsage,
     .valued = "db category",
     .maxOperands = 0,
     .operands = "no operands",
     .run = runLibraryList},
    {.name = "show",
     .summary = "every field of one entry (names are case-insensitive)",
     .usage = kLibraryShowUsage,
     .valued = "db",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "one NAME",
     .run = runLibraryShow},
    {.name = "search",
     .summary = "entries whose name, tags or notes have words starting with TEXT",
     .usage = kLibrarySearchUsage,
     .valued = "db",
     .minOperands = 1,
     .operands = "the TEXT to look for",
     .run = runLibrarySearch},
    {.name = "import",
     .summary = "add the entries of an export or bookmarks file (all or nothing)",
     .usage = kLibraryImportUsage,
     .valued = "db",
     .flags = "replace",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "one FILE",
     .run = runLibraryImport},
    {.name = "export",
     .summary = "write the library export format to stdout",
     .usage = kLibraryExportUsage,
     .valued = "db category",
     .maxOperands = 0,
     .operands = "no operands",
     .run = runLibraryExport},
    {.name = "check",
     .summary = "integrity check and validation of every stored code",
     .usage = kLibraryCheckUsage,
     .valued = "db",
     .maxOperands = 0,
     .operands = "no operands",
     .run = runLibraryCheck},
    {.name = "delete",
     .summary = "delete one entry (a shipped one stays deleted across updates)",
     .usage = kLibraryDeleteUsage,
     .valued = "db",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "one NAME",
     .run = runLibraryDelete},
    {.name = "rename",
     .summary = "rename one entry",
     .usage = kLibraryRenameUsage,
     .valued = "db",
     .minOperands = 2,
     .maxOperands = 2,
     .operands = "OLD and NEW names",
     .run = runLibraryRename},
};

const Command kCommands[] = {
    {.name = "compact",
     .summary = "print the compact code of each code (or stdin line)",
     .usage = kCompactUsage,
     .flags = "strict",
     .run = runCompact},
    {.name = "vector",
     .summary = "print the 26-integer vector of a code",
     .usage = kVectorUsage,
     .flags = "strict",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "one CODE",
     .run = runVector},
    {.name = "pose",
     .summary = "print a pose as JSON: code, vector, angles, joint positions",
     .usage = kPoseUsage,
     .valued = "profile db",
     .flags = "left clamp",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "exactly one CODE (quote codes with spaces)",
     .run = runPose},
    {.name = "render",
     .summary = "render the hand in a pose to a PNG",
     .usage = kRenderUsage,
     .valued = "output size background view tone db",
     .flags = "left joints",
     .minOperands = 1,
     .maxOperands = 1,
     .operands = "exactly one CODE (quote codes with spaces)",
     .run = runRender},
    {.name = "sheet",
     .summary = "render a labelled contact sheet of many poses",
     .usage = kSheetUsage,
     .valued = "output size columns title input category view tone db",
     .flags = "left joints",
     .run = runSheet},
    {.name = "library",
     .summary = "list, show, search, import, export, check, delete, rename entries",
     .usage = kLibraryUsage,
     .actions = kLibraryActions},
    {.name = "spell",
     .summary = "print the keyframe animation fingerspelling a word",
     .usage = kSpellUsage,
     .valued = "lps fps db",
     .minOperands = 1,
     .operands = "a WORD to fingerspell",
     .run = runSpell},
    {.name = "export",
     .summary = "write a pose, animation, spelled word or category as glTF or BVH",
     .usage = kExportUsage,
     .valued = "format output spell category db lps fps",
     .flags = "left",
     .maxOperands = 1,
     .operands = "at most one SOURCE (quote animation text)",
     .run = runExport},
    {.name = "lesson",
     .summary = "run, list, pack and install lessons",
     .usage = kLessonUsage,
     .actions = kLessonActions},
};

const Command kTop = {
    .name = "",
    .summary = "",
    .usage = "global options:\n"
             "  --verbose  let Qt and the renderer report on stderr (quiet by default)\n"
             "  --version  print the version of handcode-cli\n"
             "  --help     show this help\n"
             "\n"
             "Run 'handcode-cli <command> --help' for the options of a command.\n",
    .actions = kCommands,
};

} // namespace
} // namespace hc::cli

int main(int argc, char** argv) {
    if (argc == 2 && std::string_view(argv[1]) == "--version") {
        std::printf("handcode-cli %s\n", HANDCODE_VERSION);
        return hc::cli::kExitOk;
    }
    if (argc == 2 && std::string_view(argv[1]) == "help") {
        char help[] = "--help";
        char* args[] = {argv[0], help, nullptr};
        return hc::cli::runCommandLine(hc::cli::kTop, 2, args);
    }
    return hc::cli::runCommandLine(hc::cli::kTop, argc, argv);
}

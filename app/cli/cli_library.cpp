// `library` (SPEC §4.2): list, show, search, import, export and check the user's library.
#include "args.h"
#include "commands.h"

#include "animation_text.h"
#include "code.h"
#include "library.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>

namespace hc::cli {
namespace {

constexpr const char* kUsage =
    "usage: handcode-cli library ACTION [options]\n"
    "\n"
    "actions:\n"
    "  list [--category C]      one line per entry: name, category, code (tab-separated)\n"
    "  show NAME                every field of one entry (names are case-insensitive)\n"
    "  search TEXT...           entries whose name, tags or notes have words starting with\n"
    "                           every word of TEXT (\"fla\" finds \"Flattened O\")\n"
    "  import FILE [--replace]  adds the entries of a library export or bookmarks file\n"
    "                           (FILE - reads stdin). All or nothing: any bad line is\n"
    "                           reported and nothing is written. An existing name is an\n"
    "                           error unless --replace overwrites it. Bookmark entries are\n"
    "                           named after the file: codes of victory.txt become\n"
    "                           \"victory 1\", \"victory 2\", ... (category custom).\n"
    "  export [--category C]    writes the library export format to stdout\n"
    "  check                    integrity check and validation of every stored code\n"
    "\n"
    "options:\n"
    "  --db FILE        the library file (default: $XDG_DATA_HOME/handcode/library.sqlite\n"
    "                   or ~/.local/share/handcode/library.sqlite); a missing FILE is\n"
    "                   created and seeded with the shipped entries\n"
    "  --category C     fingerspelling, number, handshape, manipulative, gesture or custom\n"
    "  --replace        (import) overwrite entries of the same name\n"
    "  --help           show this help\n"
    "\n"
    "Exit status: 0 ok, 1 check found problems or I/O failed, 2 bad input (a bad import\n"
    "line, an unknown name, a file that is not a handcode library).\n";

// Most import problems printed before the rest are summarised.
constexpr std::size_t kMaxReported = 50;
// Larger files are refused rather than read into memory.
constexpr std::uintmax_t kMaxImportBytes = 512u << 20;

int fail(const std::string& message, int status = kExitBadInput) {
    std::fprintf(stderr, "handcode-cli library: %s\n", message.c_str());
    return status;
}

std::string isoTime(std::int64_t t) {
    std::time_t time = static_cast<std::time_t>(t);
    std::tm tm{};
    gmtime_r(&time, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

bool readInput(const std::string& file, std::string& out, std::string& error) {
    if (file == "-") {
        std::ostringstream s;
        s << std::cin.rdbuf();
        out = s.str();
        return true;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = "cannot read '" + file + "'";
        return false;
    }
    in.seekg(0, std::ios::end);
    auto size = in.tellg();
    if (size < 0 || static_cast<std::uintmax_t>(size) > kMaxImportBytes) {
        error = "'" + file + "' is too large to import (more than 512 MB)";
        return false;
    }
    in.seekg(0);
    out.resize(static_cast<std::size_t>(size));
    if (!in.read(out.data(), size)) {
        error = "cannot read '" + file + "'";
        return false;
    }
    return true;
}

bool writeStdout(const std::string& text) {
    return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() &&
           std::fflush(stdout) == 0;
}

std::string listLines(const std::vector<db::Entry>& entries) {
    std::string out;
    for (const auto& e : entries)
        out += e.name + "\t" + std::string(db::categoryName(e.category)) + "\t" + e.code + "\n";
    return out;
}

int show(db::Library& library, const std::string& name) {
    auto found = library.find(name);
    if (!found)
        return fail(found.error().message, kExitFailure);
    if (!*found) {
        std::string message = "no entry named '" + name + "'";
        if (auto similar = library.search(name, {}, 5); similar && !similar->empty()) {
            message += " (did you mean:";
            for (const auto& e : *similar)
                message += " '" + e.name + "'";
            message += "?)";
        }
        return fail(message);
    }
    const db::Entry& e = **found;
    AslResolver resolver = library.resolver();
    std::string out =
        "name: " + e.name + "\ncategory: " + std::string(db::categoryName(e.category));
    if (e.isAnimation()) {
        out += "\nanimation: " + e.code;
        if (auto a = parseAnimation(e.code, &resolver))
            out += "\nkeys: " + std::to_string(a->size());
    } else {
        out += "\ncode: " + e.code;
        ParseOptions options;
        options.ignoreWhitespace = false;
        options.resolver = &resolver;
        if (auto pose = parseCode(e.code, options))
            out += "\ncompact: " + compact(*pose) + "\nvector: " + formatVector(*pose);
    }
    out += "\nprofile: " + e.profile + "\ntags: " + db::joinTags(e.tags) + "\nauthor: " + e.author;
    out += "\nbuiltin: " +
           std::string(e.builtin ? "yes (content version " + std::to_string(e.contentVersion) + ")"
                                 : "no");
    out += "\ncreated: " + isoTime(e.created) + "\nmodified: " + isoTime(e.modified);
    out += "\nnotes: " + e.notes + "\n";
    return writeStdout(out) ? kExitOk : kExitFailure;
}

int import(db::Library& library, const std::string& file, bool replace) {
    std::string text, error;
    if (!readInput(file, text, error))
        return fail(error);
    db::ImportOptions options;
    options.replace = replace;
    if (const char* user = std::getenv("USER"))
        options.author = user;
    db::ImportReport report = library.importText(text, file == "-" ? "stdin" : file, options);
    if (!report.ok()) {
        std::size_t shown = std::min(report.problems.size(), kMaxReported);
        for (std::size_t i = 0; i < shown; ++i)
            std::fprintf(stderr, "%s: %s\n", file.c_str(), report.problems[i].describe().c_str());
        if (report.problems.size() > shown)
            std::fprintf(stderr, "%s: ... and %zu more problems\n", file.c_str(),
                         report.problems.size() - shown);
        return fail("nothing was imported (" + std::to_string(report.problems.size()) +
                    (report.problems.size() == 1 ? " problem)" : " problems)"));
    }
    std::printf("imported %d entries (%d new, %d replaced) into %s\n",
                report.added + report.replaced, report.added, report.replaced,
                library.path().c_str());
    return kExitOk;
}

int check(db::Library& library) {
    auto report = library.check();
    if (!report)
        return fail(report.error().message, kExitFailure);
    for (const auto& p : report->problems)
        std::printf("problem: %s\n", p.c_str());
    std::printf("%d entries checked, %zu problems\n", report->entries, report->problems.size());
    return report->ok() ? kExitOk : kExitFailure;
}

} // namespace

int runLibrary(int argc, char** argv) {
    Args args;
    if (auto error = parseArgs(argc, argv, 2, {"db", "category"}, {"replace"}, args))
        return fail(*error + " (see --help)");
    if (args.help) {
        std::fputs(kUsage, stdout);
        return kExitOk;
    }
    if (args.positional.empty())
        return fail("missing action: list, show, search, import, export or check (see --help)");
    const std::string action = args.positional[0];
    const std::size_t operands = args.positional.size() - 1;
    auto expect = [&](std::size_t n, const char* what) -> std::optional<int> {
        if (operands != n)
            return fail("'" + action + "' takes " + what + " (see --help)");
        return std::nullopt;
    };
    std::optional<db::Category> category;
    if (auto c = args.get("category")) {
        category = db::categoryFromName(*c);
        if (!category)
            return fail("unknown category '" + *c + "' (expected one of: " + db::categoryList() +
                        ")");
        if (action != "list" && action != "export")
            return fail("--category only applies to list and export");
    }
    if (args.has("replace") && action != "import")
        return fail("--replace only applies to import");

    std::optional<int> usageError;
    if (action == "list" || action == "export" || action == "check")
        usageError = expect(0, "no operands");
    else if (action == "show" || action == "import")
        usageError = expect(1, action == "show" ? "one NAME" : "one FILE");
    else if (action == "search") {
        if (operands == 0)
            usageError = fail("'search' needs the TEXT to look for (see --help)");
    } else
        usageError = fail("unknown action '" + action +
                          "' (expected list, show, search, import, export or check)");
    if (usageError)
        return *usageError;

    auto library = db::openLibrary(args.get("db"));
    if (!library)
        return fail(library.error().message);
    db::Library& lib = **library;

    if (action == "show")
        return show(lib, args.positional[1]);
    if (action == "import")
        return import(lib, args.positional[1], args.has("replace"));
    if (action == "check")
        return check(lib);
    if (action == "export") {
        auto text = lib.exportText(category);
        if (!text)
            return fail(text.error().message, kExitFailure);
        return writeStdout(*text) ? kExitOk : kExitFailure;
    }
    Result<std::vector<db::Entry>> entries = std::vector<db::Entry>();
    if (action == "list") {
        entries = lib.list(category);
    } else {
        std::string text;
        for (std::size_t i = 1; i < args.positional.size(); ++i)
            text += (i > 1 ? " " : "") + args.positional[i];
        entries = lib.search(text);
    }
    if (!entries)
        return fail(entries.error().message, kExitFailure);
    return writeStdout(listLines(*entries)) ? kExitOk : kExitFailure;
}

} // namespace hc::cli

// `library ACTION` (docs/spec.md §4.2): list, show, search, import, export and check the user's
// library. The actions' rows (options, operand counts) are kLibraryActions[] in
// app/cli/main.cpp.
#include "commands.h"

#include "code.h"
#include "library.h"
#include "library_format.h"
#include "motion.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

namespace hc::cli {

#define HC_DB_OPTION                                                                               \
    "  --db FILE        the library file (default: $XDG_DATA_HOME/handcode/library.sqlite\n"       \
    "                   or ~/.local/share/handcode/library.sqlite); a missing FILE is\n"           \
    "                   created and seeded with the shipped entries\n"
#define HC_CATEGORY_OPTION                                                                         \
    "  --category C     fingerspelling, number, handshape, manipulative, gesture or custom\n"

const char kLibraryUsage[] =
    "options:\n" HC_DB_OPTION "  --help           show this help (also after an ACTION)\n"
    "\n"
    "Exit status: 0 ok, 1 check found problems or I/O failed, 2 bad input (a bad import\n"
    "line, an unknown name, a file that is not a handcode library).\n";

const char kLibraryListUsage[] =
    "usage: handcode-cli library list [--category C] [--db FILE]\n"
    "\n"
    "One line per entry: name, category, code (tab-separated), numbers in counting order.\n"
    "\n"
    "options:\n" HC_CATEGORY_OPTION HC_DB_OPTION;

const char kLibraryShowUsage[] =
    "usage: handcode-cli library show NAME [--db FILE]\n"
    "\n"
    "Every field of one entry (names are case-insensitive); similar names are suggested\n"
    "when there is no such entry.\n"
    "\n"
    "options:\n" HC_DB_OPTION;

const char kLibrarySearchUsage[] =
    "usage: handcode-cli library search TEXT... [--db FILE]\n"
    "\n"
    "Entries whose name, tags or notes have words starting with every word of TEXT\n"
    "(\"fla\" finds \"Flattened O\"), one line per entry as for list.\n"
    "\n"
    "options:\n" HC_DB_OPTION;

const char kLibraryImportUsage[] =
    "usage: handcode-cli library import FILE [--replace] [--db FILE]\n"
    "\n"
    "Adds the entries of a library export or bookmarks file (FILE - reads stdin). All or\n"
    "nothing: any bad line is reported and nothing is written. An existing name is an\n"
    "error unless --replace overwrites it. Bookmark entries are named after the file:\n"
    "codes of victory.txt become \"victory 1\", \"victory 2\", ... (category custom).\n"
    "\n"
    "options:\n"
    "  --replace        overwrite entries of the same name\n" HC_DB_OPTION;

const char kLibraryExportUsage[] =
    "usage: handcode-cli library export [--category C] [--db FILE]\n"
    "\n"
    "Writes the library export format (UTF-8, tab-separated, versioned header) to stdout.\n"
    "\n"
    "options:\n" HC_CATEGORY_OPTION HC_DB_OPTION;

const char kLibraryCheckUsage[] =
    "usage: handcode-cli library check [--db FILE]\n"
    "\n"
    "Integrity check of the file and validation of every stored code; one line per problem.\n"
    "Exit status 1 when there are problems.\n"
    "\n"
    "options:\n" HC_DB_OPTION;

const char kLibraryDeleteUsage[] =
    "usage: handcode-cli library delete NAME [--db FILE]\n"
    "\n"
    "Deletes the entry NAME (case-insensitive). A shipped entry stays deleted when newer\n"
    "shipped content arrives, until an entry of that name is saved or imported again.\n"
    "\n"
    "options:\n" HC_DB_OPTION "\n"
    "Exit status: 0 ok, 2 when there is no entry NAME.\n";

const char kLibraryRenameUsage[] =
    "usage: handcode-cli library rename OLD NEW [--db FILE]\n"
    "\n"
    "Renames the entry OLD (case-insensitive) to NEW; it becomes the user's own entry, and\n"
    "a shipped entry's old name stays deleted as by `library delete`.\n"
    "\n"
    "options:\n" HC_DB_OPTION "\n"
    "Exit status: 0 ok, 2 when there is no entry OLD or NEW is taken or not a valid name.\n";

#undef HC_DB_OPTION
#undef HC_CATEGORY_OPTION

namespace {

// Most import problems printed before the rest are summarised.
constexpr std::size_t kMaxReported = 50;
// Larger files are refused rather than read into memory.
constexpr std::uintmax_t kMaxImportBytes = 512u << 20;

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
        out += e.name + "\t" + std::string(db::categoryName(e.category)) + "\t" +
               db::codeField(e.code) + "\n"; // one line, as the export writes it
    return out;
}

int show(const Invocation& inv, db::Library& library, const std::string& name) {
    auto found = library.find(name);
    if (!found)
        return inv.fail(found.error().message, kExitFailure);
    if (!*found) {
        std::string message = "no entry named '" + name + "'";
        if (auto similar = library.search(name, {}, 5); similar && !similar->empty()) {
            message += " (did you mean:";
            for (const auto& e : *similar)
                message += " '" + e.name + "'";
            message += "?)";
        }
        return inv.fail(message);
    }
    const db::Entry& e = **found;
    AslResolver resolver = library.resolver();
    std::string out =
        "name: " + e.name + "\ncategory: " + std::string(db::categoryName(e.category));
    MotionOptions options;
    options.ignoreWhitespace = false; // stored text: a code is one token
    options.resolver = &resolver;
    const auto motion = parseMotion(e.code, options);
    if (isAnimationText(e.code)) {
        out += "\nanimation: " + db::codeField(e.code);
        if (motion)
            out += "\nkeys: " + std::to_string(motion->animation().size());
    } else {
        out += "\ncode: " + e.code;
        if (motion)
            out += "\ncompact: " + compact(motion->pose()) +
                   "\nvector: " + formatVector(motion->pose());
    }
    out += "\nprofile: " + e.profile + "\ntags: " + db::joinTags(e.tags) + "\nauthor: " + e.author;
    out += "\nbuiltin: " +
           std::string(e.builtin ? "yes (content version " + std::to_string(e.contentVersion) + ")"
                                 : "no");
    out += "\ncreated: " + isoTime(e.created) + "\nmodified: " + isoTime(e.modified);
    out += "\nnotes: " + e.notes + "\n";
    return writeStdout(out) ? kExitOk : kExitFailure;
}

int import(const Invocation& inv, db::Library& library, const std::string& file, bool replace) {
    std::string text, error;
    if (!readInput(file, text, error))
        return inv.fail(error);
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
        return inv.fail("nothing was imported (" + std::to_string(report.problems.size()) +
                        (report.problems.size() == 1 ? " problem)" : " problems)"));
    }
    std::printf("imported %d entries (%d new, %d replaced) into %s\n",
                report.added + report.replaced, report.added, report.replaced,
                library.path().c_str());
    return kExitOk;
}

int check(const Invocation& inv, db::Library& library) {
    auto report = library.check();
    if (!report)
        return inv.fail(report.error().message, kExitFailure);
    for (const auto& p : report->problems)
        std::printf("problem: %s\n", p.c_str());
    std::printf("%d entries checked, %zu problems\n", report->entries, report->problems.size());
    return report->ok() ? kExitOk : kExitFailure;
}

// The library of --db, or an error already reported.
std::unique_ptr<db::Library> open(const Invocation& inv, int& status) {
    auto library = db::openLibrary(inv.args.get("db"));
    if (!library) {
        status = inv.fail(library.error().message);
        return nullptr;
    }
    return std::move(library).value();
}

// --category C: nullopt when absent; false (already reported) when unknown.
bool categoryOf(const Invocation& inv, std::optional<db::Category>& out, int& status) {
    const auto c = inv.args.get("category");
    if (!c)
        return true;
    out = db::categoryFromName(*c);
    if (!out)
        status =
            inv.fail("unknown category '" + *c + "' (expected one of: " + db::categoryList() + ")");
    return out.has_value();
}

int printEntries(const Invocation& inv, const Result<std::vector<db::Entry>>& entries) {
    if (!entries)
        return inv.fail(entries.error().message, kExitFailure);
    return writeStdout(listLines(*entries)) ? kExitOk : kExitFailure;
}

} // namespace

int runLibraryList(const Invocation& inv) {
    int status = kExitOk;
    std::optional<db::Category> category;
    if (!categoryOf(inv, category, status))
        return status;
    auto library = open(inv, status);
    return library ? printEntries(inv, library->list(category)) : status;
}

int runLibraryShow(const Invocation& inv) {
    int status = kExitOk;
    auto library = open(inv, status);
    return library ? show(inv, *library, inv.args.positional[0]) : status;
}

int runLibrarySearch(const Invocation& inv) {
    std::string text;
    for (const std::string& word : inv.args.positional)
        text += (text.empty() ? "" : " ") + word;
    int status = kExitOk;
    auto library = open(inv, status);
    return library ? printEntries(inv, library->search(text)) : status;
}

int runLibraryImport(const Invocation& inv) {
    int status = kExitOk;
    auto library = open(inv, status);
    return library ? import(inv, *library, inv.args.positional[0], inv.args.has("replace"))
                   : status;
}

int runLibraryExport(const Invocation& inv) {
    int status = kExitOk;
    std::optional<db::Category> category;
    if (!categoryOf(inv, category, status))
        return status;
    auto library = open(inv, status);
    if (!library)
        return status;
    auto text = library->exportText(category);
    if (!text)
        return inv.fail(text.error().message, kExitFailure);
    return writeStdout(*text) ? kExitOk : kExitFailure;
}

int runLibraryDelete(const Invocation& inv) {
    int status = kExitOk;
    auto library = open(inv, status);
    if (!library)
        return status;
    const std::string& name = inv.args.positional[0];
    if (Status s = library->remove(name); !s)
        return inv.fail(s.error(), kExitBadInput);
    std::printf("deleted '%s' from %s\n", name.c_str(), library->path().c_str());
    return kExitOk;
}

int runLibraryRename(const Invocation& inv) {
    int status = kExitOk;
    auto library = open(inv, status);
    if (!library)
        return status;
    const std::string& from = inv.args.positional[0];
    const std::string& to = inv.args.positional[1];
    if (Status s = library->rename(from, to); !s)
        return inv.fail(s.error(), kExitBadInput);
    std::printf("renamed '%s' to '%s' in %s\n", from.c_str(), to.c_str(), library->path().c_str());
    return kExitOk;
}

int runLibraryCheck(const Invocation& inv) {
    int status = kExitOk;
    auto library = open(inv, status);
    return library ? check(inv, *library) : status;
}

} // namespace hc::cli

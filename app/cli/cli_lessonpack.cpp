// `lesson pack|install` (docs/spec.md §4.2): lesson packs, one zip file of lessons, the modules
// they require and the user's own library entries they name (app/session/lessonpack.h).

#include "commands.h"
#include "dispatch.h"

#include "lesson_files.h"
#include "lessonpack.h"
#include "library.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

namespace hc::cli {

const char kLessonPackUsage[] =
    "usage: handcode-cli lesson pack FILE... -o PACK [--db FILE]\n"
    "\n"
    "Writes a lesson pack (a zip file) holding the lesson FILEs, every module they require\n"
    "and the library's own entries (not the shipped ones) that they name in a string or\n"
    "whose category they name. Every FILE must be a lesson that loads.\n"
    "\n"
    "options:\n"
    "  -o, --output PACK  the pack to write (required)\n"
    "  --db FILE          the library the entries come from\n"
    "  --help             show this help\n";

const char kLessonInstallUsage[] =
    "usage: handcode-cli lesson install PACK [--db FILE] [--replace]\n"
    "\n"
    "Installs a lesson pack: its lessons and modules into the user's lessons folder, its\n"
    "entries into the library. All or nothing: a pack that is not a safe, readable zip of\n"
    "lessons (a path leaving the folder, a link, too large, too many entries, a lesson that\n"
    "does not load, a library file that does not parse) is refused and nothing changes.\n"
    "Files and entries already there with the same content are left as they are; other\n"
    "versions are refused unless --replace.\n"
    "\n"
    "options:\n"
    "  --db FILE   the library the entries go into\n"
    "  --replace   replace lessons, modules and entries of the same name\n"
    "  --help      show this help\n";

namespace {

int packLessons(const Invocation& inv) {
    const Args& args = inv.args;
    if (!args.has("output"))
        return inv.usageError("-o PACK is required");
    auto library = db::openLibrary(args.get("db"));
    if (!library)
        return inv.fail(library.error(), kExitBadInput);
    auto pack = collectLessonPack(args.positional, library->get());
    if (!pack)
        return inv.fail(pack.error().message);
    auto zip = writeLessonPack(*pack);
    if (!zip)
        return inv.fail(zip.error().message, kExitFailure);
    const std::string out = *args.get("output");
    std::ofstream file(out, std::ios::binary | std::ios::trunc);
    file.write(zip->data(), static_cast<std::streamsize>(zip->size()));
    file.close();
    if (!file)
        return inv.fail("cannot write " + out, kExitFailure);
    const std::size_t entries = db::parseLibraryText(pack->library, "").entries.size();
    std::printf("%s: %zu lessons, %zu modules, %zu library entries\n", out.c_str(),
                pack->lessons.size(), pack->modules.size(),
                pack->library.empty() ? std::size_t(0) : entries);
    return kExitOk;
}

int installPack(const Invocation& inv) {
    const Args& args = inv.args;
    const std::string path = args.positional[0];
    const PackLimits limits;
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        return inv.fail(path + ": cannot read the pack (" + ec.message() + ")", kExitFailure);
    if (size > limits.maxPackBytes)
        return inv.fail(path + ": the pack is larger than " +
                        std::to_string(limits.maxPackBytes >> 20) + " MiB");
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof())
        return inv.fail(path + ": cannot read the pack", kExitFailure);
    auto pack = readLessonPack(bytes, path, limits);
    if (!pack)
        return inv.fail(pack.error().message);
    auto dir = scripting::userLessonsDir();
    if (!dir)
        return inv.fail(dir.error().message, kExitFailure);
    std::unique_ptr<db::Library> library;
    if (!pack->library.empty()) {
        auto opened = db::openLibrary(args.get("db"));
        if (!opened)
            return inv.fail(opened.error(), kExitBadInput);
        library = std::move(opened).value();
    }
    auto prepared = PackInstall::prepare(std::move(pack).value(), path, *dir, library.get());
    if (!prepared)
        return inv.fail(prepared.error().message);
    PackInstall install = std::move(prepared).value();
    std::string why;
    const auto decisions = install.defaultDecisions(args.has("replace"), &why);
    if (!decisions)
        return inv.fail(why);
    auto report = install.run(*decisions, args.has("replace"));
    if (!report)
        return inv.fail(report.error().message);
    std::printf("installed into %s: %d lessons, %d modules (%d files unchanged); library: %d "
                "added, %d replaced, %d skipped\n",
                dir->c_str(), report->lessons, report->modules, report->unchanged, report->added,
                report->replaced, report->skipped);
    return kExitOk;
}

} // namespace

int runLessonPack(const Invocation& inv) {
    return packLessons(inv);
}

int runLessonInstall(const Invocation& inv) {
    return installPack(inv);
}

} // namespace hc::cli

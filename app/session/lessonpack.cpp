// Making a lesson pack from lesson files and the library, and installing one all-or-nothing
// (lessonpack.h). The archive itself is read and written in lessonpack_zip.cpp.

#include "lessonpack.h"

#include "lesson_files.h"
#include "lesson_run.h"
#include "library.h"
#include "library_format.h"
#include "text.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <system_error>

namespace hc {
namespace {

namespace fs = std::filesystem;

/// A string literal of a Lua script and whether it is the argument of `require`.
struct Literal {
    std::string text;
    bool required = false;
};

// The length of the long bracket "[[", "[=[", ... at `at`, or 0.
std::size_t longBracket(std::string_view s, std::size_t at, int* level) {
    if (at >= s.size() || s[at] != '[')
        return 0;
    std::size_t i = at + 1;
    while (i < s.size() && s[i] == '=')
        ++i;
    if (i >= s.size() || s[i] != '[')
        return 0;
    *level = static_cast<int>(i - at - 1);
    return i - at + 1;
}

// Whether the code before `at` ends with `require` or `require(` (blanks allowed).
bool afterRequire(std::string_view s, std::size_t at) {
    std::size_t i = at;
    auto skipBlanks = [&] {
        while (i > 0 &&
               (s[i - 1] == ' ' || s[i - 1] == '\t' || s[i - 1] == '\n' || s[i - 1] == '\r'))
            --i;
    };
    skipBlanks();
    if (i > 0 && s[i - 1] == '(') {
        --i;
        skipBlanks();
    }
    constexpr std::string_view kWord = "require";
    if (i < kWord.size() || s.substr(i - kWord.size(), kWord.size()) != kWord)
        return false;
    const std::size_t start = i - kWord.size();
    const char before = start > 0 ? s[start - 1] : ' ';
    return !(std::isalnum(static_cast<unsigned char>(before)) || before == '_' || before == '.' ||
             before == ':');
}

// The string literals of a Lua script, comments skipped (escapes other than \\, \", \', \n
// and \t are kept as written: a name never holds one).
std::vector<Literal> stringLiterals(std::string_view s) {
    std::vector<Literal> out;
    for (std::size_t i = 0; i < s.size();) {
        int level = 0;
        if (s.compare(i, 2, "--") == 0) {
            if (const std::size_t open = longBracket(s, i + 2, &level)) {
                const std::string close = "]" + std::string(level, '=') + "]";
                const std::size_t end = s.find(close, i + 2 + open);
                i = end == s.npos ? s.size() : end + close.size();
            } else {
                const std::size_t end = s.find('\n', i);
                i = end == s.npos ? s.size() : end + 1;
            }
        } else if (const std::size_t open = longBracket(s, i, &level)) {
            const std::string close = "]" + std::string(level, '=') + "]";
            const std::size_t end = s.find(close, i + open);
            const std::size_t stop = end == s.npos ? s.size() : end;
            out.push_back({std::string(s.substr(i + open, stop - i - open)), false});
            i = end == s.npos ? s.size() : end + close.size();
        } else if (s[i] == '"' || s[i] == '\'') {
            const char quote = s[i];
            const bool required = afterRequire(s, i);
            std::string text;
            std::size_t j = i + 1;
            for (; j < s.size() && s[j] != quote && s[j] != '\n'; ++j) {
                if (s[j] == '\\' && j + 1 < s.size()) {
                    const char e = s[++j];
                    text += e == 'n' ? '\n' : e == 't' ? '\t' : e;
                } else {
                    text += s[j];
                }
            }
            out.push_back({std::move(text), required});
            i = j + 1;
        } else {
            ++i;
        }
    }
    return out;
}

// How a reference 0NAME0 matches an entry name: case and blanks ignored.
std::string referenceKey(std::string_view name) {
    std::string key = db::foldCase(name);
    std::erase(key, ' ');
    return key;
}

// The names (referenceKey) of the references 0NAME0 in a code or animation text.
std::vector<std::string> referencesIn(std::string_view code) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i + 2 < code.size(); ++i) {
        if (code[i] != '0' || !std::isalpha(static_cast<unsigned char>(code[i + 1])))
            continue;
        std::size_t j = i + 1;
        while (j < code.size() && std::isalpha(static_cast<unsigned char>(code[j])))
            ++j;
        if (j < code.size() && code[j] == '0') {
            out.push_back(referenceKey(code.substr(i + 1, j - i - 1)));
            i = j;
        }
    }
    return out;
}

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items)
        out += (out.empty() ? "" : ", ") + s;
    return out;
}

Result<std::string> readWholeFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Error{path.string() + ": cannot open the file"};
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad())
        return Error{path.string() + ": cannot read the file"};
    return text;
}

// The module NAME as require() finds it for a script at `scriptPath`; nullopt when none.
std::optional<fs::path> findModuleFile(const std::string& scriptPath, const std::string& name) {
    for (const std::string& dir : scripting::moduleFolders(scriptPath)) {
        const fs::path path = fs::path(dir) / (name + ".lua");
        std::error_code ec;
        if (fs::is_regular_file(fs::symlink_status(path, ec)))
            return path;
    }
    return std::nullopt;
}

// Adds `file` to `files` unless one of that name is there with the same text; an error when
// its text differs (two files of one name would be one file once installed).
Status addUnique(std::vector<PackFile>& files, PackFile file, const std::string& what) {
    for (const PackFile& f : files)
        if (f.name == file.name)
            return f.text == file.text
                       ? Status(Ok{})
                       : Status(Error{what + ": two different files named " + file.name});
    files.push_back(std::move(file));
    return Ok{};
}

} // namespace

Result<LessonPack> collectLessonPack(const std::vector<std::string>& lessonFiles,
                                     db::Library* library) {
    LessonPack pack;
    std::vector<std::pair<std::string, std::string>> scripts; // path, text: to scan
    for (const std::string& path : lessonFiles) {
        const std::string name = fs::path(path).filename().string();
        if (!validPackFileName(name, true))
            return Error{path + ": a lesson in a pack is named with letters, digits, '_', '-' "
                                "and '.', ending in .lua"};
        auto text = scripting::readLessonSource(path);
        if (!text)
            return text.error();
        auto header = scripting::readLessonHeader(*text, path);
        if (!header)
            return header.error();
        if (!*header)
            return Error{path + ":1: not a lesson (no lesson{...} header): a module is packed "
                                "with the lessons that require it"};
        if (Status s = addUnique(pack.lessons, {name, *text}, path); !s)
            return s.error();
        scripts.emplace_back(path, std::move(*text));
    }
    // Modules, breadth first: a module's own requires are found from its folder.
    for (std::size_t i = 0; i < scripts.size(); ++i) {
        const auto literals = stringLiterals(scripts[i].second);
        for (const Literal& l : literals) {
            if (!l.required)
                continue;
            const std::optional<fs::path> found = findModuleFile(scripts[i].first, l.text);
            if (!found)
                return Error{scripts[i].first + ": module '" + l.text + "' not found (looked in " +
                             joined(scripting::moduleFolders(scripts[i].first)) + ")"};
            const std::string name = found->filename().string();
            if (!validPackFileName(name, false))
                return Error{found->string() + ": a module is named with letters, digits and '_'"};
            if (std::any_of(pack.modules.begin(), pack.modules.end(),
                            [&](const PackFile& f) { return f.name == name; }) &&
                std::any_of(scripts.begin(), scripts.end(),
                            [&](const auto& s) { return s.first == found->string(); }))
                continue;
            auto text = scripting::readLessonSource(found->string());
            if (!text)
                return text.error();
            if (Status s = addUnique(pack.modules, {name, *text}, found->string()); !s)
                return s.error();
            scripts.emplace_back(found->string(), std::move(*text));
        }
    }
    for (const PackFile& m : pack.modules)
        for (const PackFile& l : pack.lessons)
            if (m.name == l.name)
                return Error{l.name + ": a lesson and a module of the same file name"};
    if (!library)
        return pack;
    // The user's own entries the scripts name, or all of a category they name.
    std::set<std::string> named;
    std::set<db::Category> categories;
    for (const auto& script : scripts)
        for (const Literal& l : stringLiterals(script.second)) {
            named.insert(db::foldCase(l.text));
            if (auto c = db::categoryFromName(l.text))
                categories.insert(*c);
        }
    auto entries = library->list();
    if (!entries)
        return entries.error();
    std::vector<db::Entry> used;
    std::vector<bool> taken(entries->size(), false);
    for (std::size_t i = 0; i < entries->size(); ++i) {
        const db::Entry& e = (*entries)[i];
        taken[i] =
            !e.builtin && (named.count(db::foldCase(e.name)) || categories.count(e.category));
    }
    // And the user's entries their codes refer to (0NAME0), which the import needs too.
    for (bool grew = true; grew;) {
        grew = false;
        std::set<std::string> referred;
        for (std::size_t i = 0; i < entries->size(); ++i)
            if (taken[i])
                for (const std::string& r : referencesIn((*entries)[i].code))
                    referred.insert(r);
        for (std::size_t i = 0; i < entries->size(); ++i)
            if (!taken[i] && !(*entries)[i].builtin &&
                referred.count(referenceKey((*entries)[i].name)))
                taken[i] = grew = true;
    }
    for (std::size_t i = 0; i < entries->size(); ++i)
        if (taken[i])
            used.push_back((*entries)[i]);
    if (!used.empty())
        pack.library = db::formatLibraryText(used);
    return pack;
}

// --- installing ----------------------------------------------------------------------------

Result<PackInstall> PackInstall::prepare(LessonPack pack, const std::string& packName,
                                         const std::string& lessonsDir, db::Library* library) {
    PackInstall install;
    install.m_name = packName;
    install.m_dir = lessonsDir;
    install.m_library = library;
    auto fail = [&packName](const std::string& why) {
        return Result<PackInstall>(Error{packName + ": " + why});
    };
    std::set<std::string> names;
    auto checkFile = [&](const PackFile& f, bool lesson) -> Status {
        if (!validPackFileName(f.name, lesson) || !names.insert(f.name).second)
            return Error{"bad or repeated file name " + f.name};
        const fs::path path = fs::path(lessonsDir) / f.name;
        auto header = scripting::readLessonHeader(f.text, path.string());
        if (!header)
            return Error{std::string(lesson ? "lessons/" : "modules/") + f.name +
                         " does not load: " + header.error().message};
        if (lesson && !*header)
            return Error{"lessons/" + f.name + " is not a lesson (no lesson{...} header)"};
        std::error_code ec;
        const auto status = fs::symlink_status(path, ec);
        if (!ec && fs::exists(status)) {
            if (!fs::is_regular_file(status))
                return Error{path.string() + " exists and is not a file"};
            auto old = readWholeFile(path);
            if (!old)
                return old.error();
            (*old == f.text ? install.m_unchanged : install.m_changed).push_back(f.name);
        }
        return Ok{};
    };
    for (const PackFile& f : pack.lessons)
        if (Status s = checkFile(f, true); !s)
            return fail(s.error().message);
    for (const PackFile& f : pack.modules)
        if (Status s = checkFile(f, false); !s)
            return fail(s.error().message);
    if (!pack.library.empty()) {
        if (!library)
            return fail("the pack has library entries and no library is open");
        install.m_parsed = db::parseLibraryText(pack.library, kPackLibraryFile);
        if (install.m_parsed.format != db::TextFormat::Library)
            return fail(std::string(kPackLibraryFile) + " is not a library export (no header)");
        if (!install.m_parsed.errors.empty())
            return fail(std::string(kPackLibraryFile) + ": " +
                        install.m_parsed.errors.front().describe());
        install.m_plan = ImportPlan::prepare(*library, pack.library, std::string(kPackLibraryFile));
        if (!install.m_plan.problems().empty())
            return fail(std::string(kPackLibraryFile) + ": " +
                        install.m_plan.problems().front().describe());
    }
    install.m_pack = std::move(pack);
    return install;
}

bool PackInstall::sameAsLibrary(const Duplicate& d) const {
    if (d.entry >= m_parsed.entries.size())
        return false;
    const db::Entry& e = m_parsed.entries[d.entry].entry;
    return e.category == d.existing.category && e.notes == d.existing.notes &&
           db::codeField(e.code) == db::codeField(d.existing.code);
}

std::optional<std::vector<DuplicateDecision>>
PackInstall::defaultDecisions(bool replace, std::string* why) const {
    std::vector<DuplicateDecision> out;
    for (const Duplicate& d : m_plan.duplicates()) {
        if (sameAsLibrary(d)) {
            out.push_back({DuplicateChoice::Skip, {}});
        } else if (replace) {
            out.push_back({DuplicateChoice::Replace, {}});
        } else {
            if (why)
                *why = m_name + ": the library already has an entry '" + d.existing.name +
                       "' that differs from the pack's (--replace replaces it)";
            return std::nullopt;
        }
    }
    return out;
}

Result<PackReport> PackInstall::run(const std::vector<DuplicateDecision>& decisions,
                                    bool replaceFiles) {
    if (!m_changed.empty() && !replaceFiles)
        return Error{m_name + ": the lessons folder already has other versions of " +
                     joined(m_changed) + " (--replace replaces them)"};
    std::error_code ec;
    const fs::path dir(m_dir);
    fs::create_directories(dir, ec);
    if (ec)
        return Error{m_dir + ": cannot create the folder (" + ec.message() + ")"};
    // Everything is written into a staging folder first, then renamed into place; the
    // replaced files wait in it until the library has taken the entries.
    const fs::path staging =
        dir / (".pack-install-" + std::to_string(std::random_device{}() & 0xffffff));
    fs::create_directories(staging / "replaced", ec);
    if (ec)
        return Error{staging.string() + ": cannot create the folder (" + ec.message() + ")"};
    std::vector<std::string> placed, backedUp;
    auto rollback = [&] {
        std::error_code ignored;
        for (const std::string& name : placed)
            fs::remove(dir / name, ignored);
        for (const std::string& name : backedUp)
            fs::rename(staging / "replaced" / name, dir / name, ignored);
        fs::remove_all(staging, ignored);
    };
    auto isUnchanged = [&](const std::string& name) {
        return std::find(m_unchanged.begin(), m_unchanged.end(), name) != m_unchanged.end();
    };
    PackReport report;
    std::vector<std::pair<const PackFile*, bool>> files; // the file, whether a lesson
    for (const PackFile& f : m_pack.lessons)
        files.emplace_back(&f, true);
    for (const PackFile& f : m_pack.modules)
        files.emplace_back(&f, false);
    for (const auto& [f, lesson] : files) {
        if (isUnchanged(f->name)) {
            ++report.unchanged;
            continue;
        }
        std::ofstream out(staging / f->name, std::ios::binary);
        out.write(f->text.data(), static_cast<std::streamsize>(f->text.size()));
        out.close();
        if (!out) {
            rollback();
            return Error{m_name + ": cannot write " + (staging / f->name).string()};
        }
    }
    for (const auto& [f, lesson] : files) {
        if (isUnchanged(f->name))
            continue;
        const bool replacing =
            std::find(m_changed.begin(), m_changed.end(), f->name) != m_changed.end();
        if (replacing) {
            fs::rename(dir / f->name, staging / "replaced" / f->name, ec);
            if (ec) {
                rollback();
                return Error{m_name + ": cannot replace " + (dir / f->name).string() + " (" +
                             ec.message() + ")"};
            }
            backedUp.push_back(f->name);
        }
        fs::rename(staging / f->name, dir / f->name, ec);
        if (ec) {
            rollback();
            return Error{m_name + ": cannot install " + (dir / f->name).string() + " (" +
                         ec.message() + ")"};
        }
        placed.push_back(f->name);
        ++(lesson ? report.lessons : report.modules);
    }
    if (!m_pack.library.empty() && m_library) {
        const db::ImportReport imported = m_plan.run(*m_library, decisions, &report.skipped);
        if (!imported.ok()) {
            rollback();
            return Error{m_name + ": " + std::string(kPackLibraryFile) + ": " +
                         imported.problems.front().describe() + " (nothing was installed)"};
        }
        report.added = imported.added;
        report.replaced = imported.replaced;
    }
    fs::remove_all(staging, ec);
    return report;
}

} // namespace hc

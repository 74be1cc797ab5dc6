#pragma once
// Lesson packs (docs/spec.md §4.2, `lesson pack`): one zip file a teacher hands out, holding
// lessons, the modules they require and the user's own library entries they name. Qt-free:
// handcode-cli's `lesson pack|install` and the desktop's File menu share it.
//
//   lessons/NAME.lua    a lesson (NAME: letters, digits, '_', '-', '.')
//   modules/NAME.lua    a module a lesson requires (NAME: letters, digits, '_')
//   library.tsv         the entries, in the library export format (db/library_format.h)
//
// Nothing else may be in it. Reading checks everything before anything is installed: entry
// paths and types (no folder escapes, no links), sizes, the compression ratio, the number of
// entries; installing then checks that every lesson loads and the library text parses, and
// either installs all of it or nothing.

#include "libraryimport.h"
#include "result.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc {

namespace db {
class Library;
} // namespace db

/// What a pack may hold; a pack over any limit is refused as a whole.
struct PackLimits {
    std::size_t maxEntries = 500;              ///< archive entries, folders included
    std::uint64_t maxPackBytes = 32u << 20;    ///< the zip file itself
    std::uint64_t maxFileBytes = 1u << 20;     ///< one lesson or module (a lesson's own limit)
    std::uint64_t maxLibraryBytes = 8u << 20;  ///< library.tsv
    std::uint64_t maxTotalBytes = 32u << 20;   ///< everything unpacked
    std::uint64_t maxRatio = 100;              ///< unpacked bytes per byte of the zip file
    std::uint64_t ratioAllowance = 256u << 10; ///< unpacked bytes the ratio does not count
};

struct PackFile {
    std::string name; ///< the file name, "02_alphabet.lua"
    std::string text;
};

/// The contents of a pack.
struct LessonPack {
    std::vector<PackFile> lessons;
    std::vector<PackFile> modules;
    std::string library; ///< library export text; empty when the pack has no entries
};

inline constexpr std::string_view kPackLibraryFile = "library.tsv";

/// Whether `name` may be the file name of a lesson (letters, digits, '_', '-', '.') or, with
/// `lesson` false, of a module (letters, digits, '_', as require() takes them) in a pack.
bool validPackFileName(std::string_view name, bool lesson);

/// Reads a pack from the bytes of its zip file. `packName` starts every message:
/// "class.zip: entry 3 (../x.lua): the path leaves the pack". Checks the archive only, not
/// whether the lessons load (see PackInstall).
Result<LessonPack> readLessonPack(std::string_view zip, const std::string& packName,
                                  const PackLimits& limits = {});
/// The zip file of a pack.
Result<std::string> writeLessonPack(const LessonPack& pack);

/// Gathers a pack: the lesson files, every module they require (found as require() finds it,
/// also the modules' own requires), and the user's own entries of `library` (not the shipped
/// ones) that a lesson or module names in a string literal, or all of a category it names, and
/// the user's entries their codes refer to (0NAME0), which importing them needs.
/// Errors name the lesson: a missing module, two lessons or modules of the same file name.
Result<LessonPack> collectLessonPack(const std::vector<std::string>& lessonFiles,
                                     db::Library* library);

/// How much was installed.
struct PackReport {
    int lessons = 0;   ///< lesson files written (new or replaced)
    int modules = 0;   ///< module files written
    int unchanged = 0; ///< files already there with the same text
    int added = 0;     ///< library entries added
    int replaced = 0;  ///< library entries replaced
    int skipped = 0;   ///< library entries skipped (already there, or the user's choice)
};

/// Installing a pack: checked first (prepare), run all-or-nothing.
class PackInstall {
public:
    /// Checks `pack` for installing into `lessonsDir` (created when missing) and `library`:
    /// every lesson loads and has a header, every module loads, the library text is a library
    /// export that parses. Errors start with `packName`.
    static Result<PackInstall> prepare(LessonPack pack, const std::string& packName,
                                       const std::string& lessonsDir, db::Library* library);

    /// The pack's entries whose names the library holds (ImportPlan::duplicates()).
    const ImportPlan& entries() const { return m_plan; }
    /// Duplicates whose category, code and notes are the library's: nothing to ask about.
    bool sameAsLibrary(const Duplicate& d) const;
    /// Files of the pack the lessons folder holds with other text.
    const std::vector<std::string>& changedFiles() const { return m_changed; }

    /// The CLI's choices: duplicates that equal the library's entry are skipped, others are
    /// replaced with `replace`, else refused (nullopt with the message in `why`).
    std::optional<std::vector<DuplicateDecision>> defaultDecisions(bool replace,
                                                                   std::string* why) const;
    /// Installs: the files (changed ones only with `replaceFiles`, else refused) and the
    /// entries with one decision per duplicate. All or nothing: on an error the lessons
    /// folder and the library are as they were.
    Result<PackReport> run(const std::vector<DuplicateDecision>& decisions, bool replaceFiles);

private:
    LessonPack m_pack;
    std::string m_name;
    std::string m_dir;
    db::Library* m_library = nullptr;
    ImportPlan m_plan;
    db::ParsedText m_parsed;
    std::vector<std::string> m_changed;
    std::vector<std::string> m_unchanged;
};

} // namespace hc

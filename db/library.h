#pragma once
// The user's library of named codes and animations, stored in one SQLite file.
//
// Opening never writes to a file before it is verified as a handcode library: an existing
// file is first opened read-only and its application_id and schema are checked. A missing
// or empty file becomes a new library, seeded with the content of db/seed/*.tsv.

#include "code.h"
#include "entry.h"
#include "result.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc::db {

class Connection;

struct OpenOptions {
    bool seed = true; ///< add and update the shipped entries (false: tests, empty libraries)
};

struct ImportOptions {
    bool replace = false; ///< overwrite entries of the same name instead of failing
    std::string author;   ///< recorded on every imported entry
};

/// The outcome of an import: all-or-nothing, so either problems is empty or nothing changed.
struct ImportReport {
    int added = 0;
    int replaced = 0;
    std::vector<Error> problems; ///< line-numbered, in line order
    bool ok() const { return problems.empty(); }
};

struct CheckReport {
    int entries = 0;
    std::vector<std::string> problems;
    bool ok() const { return problems.empty(); }
};

class Library {
public:
    /// Opens (creating and seeding when missing or empty) the library file at `path`.
    static Result<std::unique_ptr<Library>> open(const std::string& path,
                                                 const OpenOptions& options = {});
    ~Library();

    /// The library file.
    const std::string& path() const { return m_path; }
    /// Number of entries.
    Result<int> count();
    /// All entries (or those of one category), by category then name.
    Result<std::vector<Entry>> list(std::optional<Category> category = {});
    /// The entry of a name (case-insensitive), or nullopt.
    Result<std::optional<Entry>> find(std::string_view name);
    /// Entries whose name, tags or notes have words starting with every word of `text`, at
    /// most `limit`, of `category` only when given (filtered before the limit). Empty text
    /// with a category lists that category (as list() orders it); without one, finds nothing.
    Result<std::vector<Entry>> search(std::string_view text,
                                      std::optional<Category> category = {}, int limit = 100);
    /// Imports library export or bookmark text, all-or-nothing, in one transaction.
    ImportReport importText(std::string_view text, std::string_view sourceName,
                            const ImportOptions& options = {});
    /// The library (or one category) in the library export format.
    Result<std::string> exportText(std::optional<Category> category = {});
    /// Integrity check of the file and validation of every stored code.
    Result<CheckReport> check();
    /// Stores an entry the user made or edited (never overwritten by seed updates).
    Status save(const Entry& entry);
    /// Deletes the entry of a name (case-insensitive); a shipped one stays deleted when newer
    /// seed content arrives, until the user saves an entry of that name again.
    Status remove(std::string_view name);
    /// Renames an entry (case-insensitive `from`); it becomes the user's own, and a shipped
    /// entry's old name stays deleted as by remove().
    Status rename(std::string_view from, std::string_view to);

    /// An ASL reference resolver over the library's entries (then the built-in table).
    /// It caches what it looked up: make a new one after changing the library. It must not
    /// outlive this Library.
    AslResolver resolver();
    /// The stored code of a name (case-insensitive; blanks in stored names are ignored as a
    /// fallback, so 0FlattenedO0 finds "Flattened O"), or nullopt.
    std::optional<std::string> codeOf(std::string_view name);

private:
    Library(std::string path, std::unique_ptr<Connection> db);
    Status makeWritable();
    /// Runs `change` in one write transaction (a writable connection first), committing it
    /// when it succeeds.
    Status writing(const std::function<Status()>& change);
    /// The entry of a name (case-insensitive), or an error naming it.
    Result<Entry> existing(std::string_view name);
    /// Remembers a shipped entry's name as removed by the user (see remove()).
    Status rememberRemoved(const Entry& e);
    Status applySeeds();
    Status addSeeds(); ///< applySeeds() inside its transaction
    Status validateStored(const Entry& e, const AslResolver& resolver);
    Result<std::vector<Entry>> query(std::string_view sql, std::optional<Category> category);

    std::string m_path;
    std::unique_ptr<Connection> m_db;
};

/// Checks a code or animation field; errors carry the 1-based column within the text.
Status validateCodeText(std::string_view code, const AslResolver& resolver);

/// $XDG_DATA_HOME/handcode/library.sqlite, else ~/.local/share/handcode/library.sqlite.
Result<std::string> defaultLibraryPath();
/// Creates the folders above a file path (for the default location on first use).
Status createParentFolders(const std::string& path);
/// Opens `path`, or the default library (creating its folder) when `path` is nullopt: what
/// every `--db FILE` option of the command line means.
Result<std::unique_ptr<Library>> openLibrary(const std::optional<std::string>& path);

} // namespace hc::db

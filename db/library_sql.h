#pragma once
// Internal to db/: the SQL and row helpers shared by the Library's source files.

#include "entry.h"
#include "sqlite_db.h"

#include <cstdint>
#include <ctime>
#include <string>
#include <string_view>

namespace hc::db::dbsql {

inline constexpr std::string_view kSelectEntry =
    "SELECT name, category, code, profile, notes, tags, author, created, modified, builtin, "
    "content_version FROM entry ";
inline constexpr std::string_view kCategoryOrder =
    "CASE category WHEN 'fingerspelling' THEN 0 WHEN 'number' THEN 1 WHEN 'handshape' THEN 2 "
    "WHEN 'manipulative' THEN 3 WHEN 'gesture' THEN 4 ELSE 5 END";
inline constexpr std::string_view kInsert =
    "INSERT INTO entry(name, category, code, profile, notes, tags, author, created, modified, "
    "builtin, content_version) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?8, ?9, ?10) "
    "ON CONFLICT(name) DO NOTHING";
inline constexpr std::string_view kReplace =
    "UPDATE entry SET name = ?1, category = ?2, code = ?3, profile = ?4, notes = ?5, tags = ?6, "
    "author = ?7, modified = ?8, builtin = 0, content_version = 0 WHERE name = ?1";
/// Records that the shipped entry ?1 was removed by the user (time ?2).
inline constexpr std::string_view kRemoveBuiltin =
    "INSERT INTO removed_builtin(name, removed) VALUES (?1, ?2) "
    "ON CONFLICT(name) DO UPDATE SET removed = excluded.removed";
/// Forgets that ?1 was removed: the user stored an entry of that name again.
inline constexpr std::string_view kRestoreName = "DELETE FROM removed_builtin WHERE name = ?1";
/// Now, in Unix seconds.
inline std::int64_t now() {
    return static_cast<std::int64_t>(std::time(nullptr));
}
/// The Entry of the current row of a kSelectEntry query.
Entry readEntry(const Statement& st);
/// Binds ?1..?7 and ?8 (time) of kInsert / kReplace.
Statement& bindEntry(Statement& st, const Entry& e, std::int64_t time);
/// True when a seed file ships an entry of this name (case-insensitive).
bool isShippedName(std::string_view name);
/// A hash of the embedded seed files: a library stores the one it was last seeded with.
std::string seedSignature();
/// An error with the library path in front.
Error inFile(const std::string& path, const Error& e);

} // namespace hc::db::dbsql

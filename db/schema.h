#pragma once
// The library schema: versioned by PRAGMA user_version, one transactional migration per step.

#include "result.h"
#include "sqlite_db.h"

#include <cstdint>

namespace hc::db {

/// PRAGMA application_id of a handcode library ("HCLB"), set when the file is created.
constexpr std::int64_t kApplicationId = 0x48434c42;
/// The schema version this program writes.
constexpr int kSchemaVersion = 6;

/// The trigger that indexes new entries for search (dropped and re-created around bulk
/// imports, which index all their rows with one statement instead).
extern const char* const kFtsInsertTrigger;

/// Per-connection settings: foreign keys on, WAL sync level (writable connections only).
Status configureConnection(Connection& db);
/// Brings a writable library from its user_version up to `target`, one transaction per step.
/// A new (empty) file gets its application_id and WAL mode first.
Status migrate(Connection& db, int target = kSchemaVersion);
/// Verifies, reading only, that the connection holds a handcode library this program can use.
/// Returns its schema version, or 0 for an empty database that can be initialised.
Result<int> verifySchema(Connection& db);

} // namespace hc::db

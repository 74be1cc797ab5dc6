#include "schema.h"

#include <cstdio>
#include <string>

namespace hc::db {
namespace {

// Version 1: entries with their code and metadata; meta holds key/value facts about the file
// (e.g. the signature of the seed content last applied). No index on category: with six
// categories it would save little on listing and cost a random insert per imported entry.
Status migrateTo1(Connection& db) {
    return db.exec(R"sql(
        CREATE TABLE meta(
            key   TEXT PRIMARY KEY,
            value TEXT NOT NULL
        ) WITHOUT ROWID;
        CREATE TABLE entry(
            id       INTEGER PRIMARY KEY,
            name     TEXT NOT NULL UNIQUE COLLATE NOCASE,
            category TEXT NOT NULL CHECK (category IN ('fingerspelling', 'number',
                          'handshape', 'manipulative', 'gesture', 'custom')),
            code     TEXT NOT NULL,               -- static code, or "FRAME:CODE ..." keys
            profile  TEXT NOT NULL DEFAULT 'paper',
            notes    TEXT NOT NULL DEFAULT '',
            author   TEXT NOT NULL DEFAULT '',
            created  INTEGER NOT NULL,            -- Unix seconds, UTC
            modified INTEGER NOT NULL
        );
    )sql");
}

// Version 2: tags, the built-in flag with the seed content version, and full-text search over
// names, tags and notes (external-content FTS5 kept in sync by triggers). detail=column keeps
// the index small (searches are word prefixes, never phrases); the 1-3 character prefix
// indexes let short prefixes read one posting list instead of merging many.
Status migrateTo2(Connection& db) {
    auto s = db.exec(R"sql(
        ALTER TABLE entry ADD COLUMN tags TEXT NOT NULL DEFAULT '';     -- "a,b,c", lower-case
        ALTER TABLE entry ADD COLUMN builtin INTEGER NOT NULL DEFAULT 0
            CHECK (builtin IN (0, 1));                                  -- 1: unedited seed
        ALTER TABLE entry ADD COLUMN content_version INTEGER NOT NULL DEFAULT 0;
        CREATE VIRTUAL TABLE entry_fts USING fts5(
            name, tags, notes,
            content = 'entry', content_rowid = 'id',
            tokenize = 'unicode61 remove_diacritics 2', detail = column, prefix = '1 2 3');
        CREATE TRIGGER entry_fts_delete AFTER DELETE ON entry BEGIN
            INSERT INTO entry_fts(entry_fts, rowid, name, tags, notes)
                VALUES ('delete', old.id, old.name, old.tags, old.notes);
        END;
        CREATE TRIGGER entry_fts_update AFTER UPDATE OF name, tags, notes ON entry BEGIN
            INSERT INTO entry_fts(entry_fts, rowid, name, tags, notes)
                VALUES ('delete', old.id, old.name, old.tags, old.notes);
            INSERT INTO entry_fts(rowid, name, tags, notes)
                VALUES (new.id, new.name, new.tags, new.notes);
        END;
        INSERT INTO entry_fts(entry_fts) VALUES ('rebuild');
    )sql");
    return s ? db.exec(kFtsInsertTrigger) : s;
}

// Version 3: the names of shipped entries the user deleted (or renamed), so that seeding
// newer content does not bring them back. Saving an entry of such a name removes it again.
Status migrateTo3(Connection& db) {
    return db.exec(R"sql(
        CREATE TABLE removed_builtin(
            name    TEXT PRIMARY KEY COLLATE NOCASE,
            removed INTEGER NOT NULL              -- Unix seconds, UTC
        ) WITHOUT ROWID;
    )sql");
}

// Version 4: student progress and the review queue, per student profile so that several
// students can share one machine (db/progress.h). Every answered question and every record()
// of a lesson is an attempt; review holds each item's Leitner box and when it is due again
// (db/review.h); lesson_run one row per finished lesson. Speeds are stored as thousandths of
// a letter per second (0 = none) so that every column is an integer.
Status migrateTo4(Connection& db) {
    return db.exec(R"sql(
        CREATE TABLE student(
            id      INTEGER PRIMARY KEY,
            name    TEXT NOT NULL UNIQUE COLLATE NOCASE,
            created INTEGER NOT NULL              -- Unix seconds, UTC
        );
        CREATE TABLE attempt(
            id         INTEGER PRIMARY KEY,
            student_id INTEGER NOT NULL REFERENCES student(id) ON DELETE CASCADE,
            at         INTEGER NOT NULL,          -- Unix seconds, UTC
            lesson     TEXT NOT NULL,             -- title ("Review" for the review drill)
            item       TEXT NOT NULL,             -- a letter, a word, an entry name
            answer     TEXT NOT NULL DEFAULT '',
            correct    INTEGER NOT NULL CHECK (correct IN (0, 1)),
            lps_milli  INTEGER NOT NULL DEFAULT 0 -- letters per second x 1000, 0 = none
        );
        CREATE INDEX attempt_by_student ON attempt(student_id, at);
        CREATE TABLE review(
            student_id INTEGER NOT NULL REFERENCES student(id) ON DELETE CASCADE,
            item       TEXT NOT NULL COLLATE NOCASE,
            box        INTEGER NOT NULL CHECK (box BETWEEN 1 AND 5),
            due        INTEGER NOT NULL,          -- Unix seconds, UTC
            PRIMARY KEY (student_id, item)
        ) WITHOUT ROWID;
        CREATE TABLE lesson_run(
            id         INTEGER PRIMARY KEY,
            student_id INTEGER NOT NULL REFERENCES student(id) ON DELETE CASCADE,
            lesson     TEXT NOT NULL,
            correct    INTEGER NOT NULL,
            asked      INTEGER NOT NULL,
            finished   INTEGER NOT NULL           -- Unix seconds, UTC
        );
    )sql");
}

// Version 5: a right answer is called `ok` in the schema as in the Lua API (record(item, ok))
// and the C++ structs (db::Attempt::ok). RENAME COLUMN rewrites the CHECK constraint too.
Status migrateTo5(Connection& db) {
    return db.exec(R"sql(
        ALTER TABLE attempt RENAME COLUMN correct TO ok;
        ALTER TABLE lesson_run RENAME COLUMN correct TO ok;
    )sql");
}

// Version 6: answers imported from results CSVs exported on other machines (the Class view,
// db/progress.h). Kept apart from attempt: those students have no profile here and their
// answers are never replayed into this machine's review queue. An answer is keyed by its
// student, lesson, item and second, and `seq`, its place among answers of the same key in its
// file, so importing a file again, or a later export of the same student, adds only what is
// new, while two answers of one item in the same second both stay.
Status migrateTo6(Connection& db) {
    return db.exec(R"sql(
        CREATE TABLE imported_attempt(
            id        INTEGER PRIMARY KEY,
            student   TEXT NOT NULL COLLATE NOCASE,
            at        INTEGER NOT NULL,           -- Unix seconds, UTC
            lesson    TEXT NOT NULL,
            item      TEXT NOT NULL,
            seq       INTEGER NOT NULL DEFAULT 0,
            answer    TEXT NOT NULL DEFAULT '',
            ok        INTEGER NOT NULL CHECK (ok IN (0, 1)),
            lps_milli INTEGER NOT NULL DEFAULT 0, -- letters per second x 1000, 0 = none
            source    TEXT NOT NULL DEFAULT '',   -- the name of the file it came from
            imported  INTEGER NOT NULL,           -- Unix seconds, UTC
            UNIQUE (student, lesson, item, at, seq)
        );
    )sql");
}

using Migration = Status (*)(Connection&);
constexpr Migration kMigrations[kSchemaVersion] = {migrateTo1, migrateTo2, migrateTo3,
                                                   migrateTo4, migrateTo5, migrateTo6};

// The tables and views a library of each version must contain (checked before any write).
constexpr const char* kRequiredObjects[kSchemaVersion + 1] = {
    "",
    "'meta','entry'",
    "'meta','entry','entry_fts'",
    "'meta','entry','entry_fts','removed_builtin'",
    "'meta','entry','entry_fts','removed_builtin','student','attempt','review','lesson_run'",
    "'meta','entry','entry_fts','removed_builtin','student','attempt','review','lesson_run'",
    ("'meta','entry','entry_fts','removed_builtin','student','attempt','review','lesson_run',"
     "'imported_attempt'")};
constexpr int kRequiredCount[kSchemaVersion + 1] = {0, 2, 3, 4, 8, 8, 9};

std::string hex(std::int64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%08llx", static_cast<unsigned long long>(v) & 0xffffffffULL);
    return buf;
}

} // namespace

const char* const kFtsInsertTrigger = R"sql(
    CREATE TRIGGER entry_fts_insert AFTER INSERT ON entry BEGIN
        INSERT INTO entry_fts(rowid, name, tags, notes)
            VALUES (new.id, new.name, new.tags, new.notes);
    END;)sql";

Status configureConnection(Connection& db) {
    if (db.readOnly())
        return db.exec("PRAGMA foreign_keys = ON");
    // WAL + NORMAL: durable across application crashes, one fsync per checkpoint.
    // A 32 MB page cache (grown only as used) keeps big imports from spilling to the WAL.
    return db.exec("PRAGMA foreign_keys = ON; PRAGMA synchronous = NORMAL; "
                   "PRAGMA cache_size = -32768");
}

Status migrate(Connection& db, int target) {
    auto version = db.queryInteger("PRAGMA user_version");
    if (!version)
        return version.error();
    if (*version == 0) {
        // journal_mode cannot change inside a transaction; it persists in the file.
        if (auto s = db.exec("PRAGMA journal_mode = WAL"); !s)
            return s;
    }
    db.clearCache(); // cached statements may refer to the old schema
    for (int v = static_cast<int>(*version) + 1; v <= target; ++v) {
        auto tx = Transaction::begin(db);
        if (!tx)
            return tx.error();
        if (auto s = kMigrations[v - 1](db); !s)
            return Error{"upgrading the library to schema " + std::to_string(v) + ": " +
                         s.error().message};
        std::string stamp = "PRAGMA user_version = " + std::to_string(v);
        if (v == 1)
            stamp += "; PRAGMA application_id = " + std::to_string(kApplicationId);
        if (auto s = db.exec(stamp); !s)
            return s;
        if (auto s = (*tx)->commit(); !s)
            return s;
    }
    return Ok{};
}

Result<int> verifySchema(Connection& db) {
    auto appId = db.queryInteger("PRAGMA application_id");
    if (!appId)
        return appId.error();
    auto version = db.queryInteger("PRAGMA user_version");
    if (!version)
        return version.error();
    auto objects = db.queryInteger("SELECT count(*) FROM sqlite_schema");
    if (!objects)
        return objects.error();
    if (*appId != kApplicationId) {
        // An empty SQLite file holds nothing to lose: it becomes a new library.
        if (*appId == 0 && *version == 0 && *objects == 0)
            return 0;
        return Error{"not a handcode library (a SQLite database of another program: "
                     "application_id " +
                     hex(*appId) + ", " + std::to_string(*objects) + " schema objects)"};
    }
    if (*version > kSchemaVersion)
        return Error{"the library was made by a newer handcode (schema " +
                     std::to_string(*version) + "; this program knows up to " +
                     std::to_string(kSchemaVersion) + ")"};
    if (*version < 1)
        return Error{"the library is damaged (handcode application id but no schema version)"};
    int v = static_cast<int>(*version);
    auto present =
        db.queryInteger(std::string("SELECT count(*) FROM sqlite_schema WHERE name IN (") +
                        kRequiredObjects[v] + ")");
    if (!present)
        return present.error();
    if (*present != kRequiredCount[v])
        return Error{"the library is damaged (tables of schema " + std::to_string(v) +
                     " are missing)"};
    return v;
}

} // namespace hc::db

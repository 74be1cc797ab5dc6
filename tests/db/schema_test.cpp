// Schema creation and migrations of the library file.
#include "schema.h"
#include "test_util.h"

using namespace hc::db;
using namespace hc::db::test;

namespace {

std::int64_t queryInt(Connection& db, const char* sql) {
    auto v = db.queryInteger(sql);
    EXPECT_TRUE(v.ok()) << sql;
    return v.ok() ? *v : -1;
}

// A library as version 1 of the schema left it, with one entry a user made.
void makeVersion1File(const std::string& path) {
    auto db = rawConnection(path);
    ASSERT_TRUE(db);
    ASSERT_TRUE(configureConnection(*db).ok());
    ASSERT_TRUE(migrate(*db, 1).ok());
    ASSERT_TRUE(db->exec("INSERT INTO entry(name, category, code, notes, created, modified) "
                         "VALUES ('Bent', 'custom', 'e9', 'my own zorbish bend', 1, 2), "
                         "('Claw', 'custom', 'f3g3', 'claw hand', 1, 2)")
                    .ok());
}

} // namespace

TEST(Schema, NewLibraryHasLatestVersionApplicationIdAndWal) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("new.sqlite"));
    ASSERT_TRUE(library);
    library.reset();
    auto db = Connection::open(dir.file("new.sqlite"), Connection::Mode::ReadOnly);
    ASSERT_TRUE(db.ok());
    EXPECT_EQ(queryInt(**db, "PRAGMA user_version"), kSchemaVersion);
    EXPECT_EQ(queryInt(**db, "PRAGMA application_id"), kApplicationId);
    EXPECT_EQ(queryInt(**db, "SELECT count(*) FROM sqlite_schema WHERE name IN "
                             "('entry', 'meta', 'entry_fts', 'entry_fts_insert')"),
              4);
    auto& wal = (*db)->cached("PRAGMA journal_mode");
    ASSERT_TRUE(wal.step().ok());
    EXPECT_EQ(wal.text(0), "wal");
}

TEST(Schema, MigratesVersion1FileKeepingEntries) {
    // given a file of schema 1 holding user entries
    ScratchDir dir;
    std::string path = dir.file("v1.sqlite");
    makeVersion1File(path);
    // when it is opened
    auto library = openOrFail(path);
    ASSERT_TRUE(library);
    // then it is at the latest version, the entries are kept, and they are searchable
    auto claw = library->find("claw");
    ASSERT_TRUE(claw.ok() && claw->has_value());
    EXPECT_EQ((*claw)->code, "f3g3");
    EXPECT_FALSE((*claw)->builtin);
    EXPECT_TRUE((*claw)->tags.empty());
    auto found = library->search("zorb");
    ASSERT_TRUE(found.ok());
    ASSERT_FALSE(found->empty());
    EXPECT_EQ(found->front().name, "Bent"); // the v1 notes made it into the FTS index
    library.reset();
    auto db = Connection::open(path, Connection::Mode::ReadOnly);
    ASSERT_TRUE(db.ok());
    EXPECT_EQ(queryInt(**db, "PRAGMA user_version"), kSchemaVersion);
}

TEST(Schema, MigrationKeepsUserEntryOverSeedOfSameName) {
    ScratchDir dir;
    std::string path = dir.file("v1.sqlite");
    makeVersion1File(path);
    auto library = openOrFail(path);
    ASSERT_TRUE(library);
    auto bent = library->find("Bent");
    ASSERT_TRUE(bent.ok() && bent->has_value());
    EXPECT_EQ((*bent)->code, "e9"); // the user's, not the paper's a2bcD4g5Hk5o5ps5TU2
    EXPECT_FALSE((*bent)->builtin);
    auto open = library->find("Open"); // other seeds were added
    ASSERT_TRUE(open.ok() && open->has_value());
    EXPECT_TRUE((*open)->builtin);
}

TEST(Schema, EachMigrationStepRunsAlone) {
    ScratchDir dir;
    auto db = rawConnection(dir.file("steps.sqlite"));
    ASSERT_TRUE(db);
    for (int v = 1; v <= kSchemaVersion; ++v) {
        ASSERT_TRUE(migrate(*db, v).ok()) << v;
        EXPECT_EQ(queryInt(*db, "PRAGMA user_version"), v);
        auto verified = verifySchema(*db);
        ASSERT_TRUE(verified.ok()) << verified.error().describe();
        EXPECT_EQ(*verified, v);
    }
}

TEST(Schema, MigratingACurrentFileChangesNothing) {
    ScratchDir dir;
    std::string path = dir.file("current.sqlite");
    ASSERT_TRUE(openOrFail(path));
    std::string before = readBytes(path);
    ASSERT_TRUE(openOrFail(path));
    EXPECT_EQ(readBytes(path), before);
}

TEST(Schema, MigratesVersion2FileKeepingEntriesAndAllowingRemoval) {
    // given a file of schema 2 holding a user entry and a shipped-name entry
    ScratchDir dir;
    std::string path = dir.file("v2.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db);
        ASSERT_TRUE(migrate(*db, 2).ok());
        ASSERT_TRUE(db->exec("INSERT INTO entry(name, category, code, created, modified, "
                             "builtin, content_version) VALUES "
                             "('Claw', 'custom', 'f3g3', 1, 2, 0, 0), "
                             "('Open', 'handshape', 'abcD4Hpt2', 1, 2, 1, 1)")
                        .ok());
    }
    // when it is opened, an entry removed, and the file reopened
    {
        auto library = openOrFail(path);
        ASSERT_TRUE(library);
        auto claw = library->find("claw");
        ASSERT_TRUE(claw.ok() && claw->has_value());
        EXPECT_EQ((*claw)->code, "f3g3");
        ASSERT_TRUE(library->remove("Open").ok());
    }
    // then it is at the latest version and the removal held
    auto db = Connection::open(path, Connection::Mode::ReadOnly);
    ASSERT_TRUE(db.ok());
    EXPECT_EQ(queryInt(**db, "PRAGMA user_version"), kSchemaVersion);
    EXPECT_EQ(queryInt(**db, "SELECT count(*) FROM removed_builtin WHERE name = 'open'"), 1);
    EXPECT_EQ(queryInt(**db, "SELECT count(*) FROM entry WHERE name = 'Open'"), 0);
}

TEST(Schema, FileMissingTheRemovedTableOfItsVersionIsDamaged) {
    ScratchDir dir;
    std::string path = dir.file("damaged.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("DROP TABLE removed_builtin").ok());
    }
    auto library = Library::open(path);
    ASSERT_FALSE(library.ok());
    EXPECT_NE(library.error().message.find("damaged"), std::string::npos);
}

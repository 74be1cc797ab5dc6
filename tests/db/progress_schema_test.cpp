// Schema 5 calls a right answer `ok`: a library of schema 4 (its progress tables written here
// with that version's own DDL, `correct` columns and all) is migrated keeping every row.
#include "progress.h"
#include "schema.h"
#include "test_util.h"

namespace hc::db::test {
namespace {

// The progress tables exactly as schema 4 created them.
constexpr const char* kSchema4Progress = R"sql(
    CREATE TABLE student(
        id      INTEGER PRIMARY KEY,
        name    TEXT NOT NULL UNIQUE COLLATE NOCASE,
        created INTEGER NOT NULL
    );
    CREATE TABLE attempt(
        id         INTEGER PRIMARY KEY,
        student_id INTEGER NOT NULL REFERENCES student(id) ON DELETE CASCADE,
        at         INTEGER NOT NULL,
        lesson     TEXT NOT NULL,
        item       TEXT NOT NULL,
        answer     TEXT NOT NULL DEFAULT '',
        correct    INTEGER NOT NULL CHECK (correct IN (0, 1)),
        lps_milli  INTEGER NOT NULL DEFAULT 0
    );
    CREATE INDEX attempt_by_student ON attempt(student_id, at);
    CREATE TABLE review(
        student_id INTEGER NOT NULL REFERENCES student(id) ON DELETE CASCADE,
        item       TEXT NOT NULL COLLATE NOCASE,
        box        INTEGER NOT NULL CHECK (box BETWEEN 1 AND 5),
        due        INTEGER NOT NULL,
        PRIMARY KEY (student_id, item)
    ) WITHOUT ROWID;
    CREATE TABLE lesson_run(
        id         INTEGER PRIMARY KEY,
        student_id INTEGER NOT NULL REFERENCES student(id) ON DELETE CASCADE,
        lesson     TEXT NOT NULL,
        correct    INTEGER NOT NULL,
        asked      INTEGER NOT NULL,
        finished   INTEGER NOT NULL
    );
    INSERT INTO student(id, name, created) VALUES (1, 'Ann', 100), (2, 'Ben', 200);
    INSERT INTO attempt(student_id, at, lesson, item, answer, correct, lps_milli) VALUES
        (1, 1000, 'Alphabet', 'A', 'A', 1, 0),
        (1, 1010, 'Alphabet', 'B', 'S', 0, 0),
        (2, 2000, 'Words', 'CAT', 'CAT', 1, 2500);
    INSERT INTO review(student_id, item, box, due) VALUES (1, 'A', 2, 87400), (1, 'B', 1, 1010),
        (2, 'CAT', 2, 88400);
    INSERT INTO lesson_run(student_id, lesson, correct, asked, finished) VALUES
        (1, 'Alphabet', 1, 2, 1020), (2, 'Words', 1, 1, 2010);
    PRAGMA user_version = 4;
)sql";

std::int64_t count(Connection& db, const std::string& sql) {
    auto n = db.queryInteger(sql);
    EXPECT_TRUE(n.ok()) << sql;
    return n.ok() ? *n : -1;
}

TEST(ProgressSchema, MigratesASchema4LibraryKeepingEveryRow) {
    // given a library as schema 4 left it, with two students' answers, queue and runs
    ScratchDir dir;
    const std::string path = dir.file("v4.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db);
        ASSERT_TRUE(configureConnection(*db).ok());
        ASSERT_TRUE(migrate(*db, 3).ok());
        ASSERT_TRUE(db->exec(kSchema4Progress).ok());
    }
    // when the progress store opens it
    {
        auto store = ProgressStore::open(path);
        ASSERT_TRUE(store.ok()) << store.error().describe();
        // then every answer, run and queue item reads back, the right ones as `ok`
        auto attempts = (*store)->attempts(1);
        ASSERT_TRUE(attempts.ok());
        ASSERT_EQ(attempts->size(), 2u);
        EXPECT_TRUE((*attempts)[0].ok);
        EXPECT_FALSE((*attempts)[1].ok);
        EXPECT_EQ((*attempts)[1].answer, "S");
        auto ben = (*store)->attempts(2);
        ASSERT_TRUE(ben.ok());
        ASSERT_EQ(ben->size(), 1u);
        EXPECT_DOUBLE_EQ(ben->front().lettersPerSecond, 2.5);
        auto runs = (*store)->lessonSummaries(1);
        ASSERT_TRUE(runs.ok());
        ASSERT_EQ(runs->size(), 1u);
        EXPECT_EQ(runs->front().bestOk, 1);
        EXPECT_EQ(runs->front().bestAsked, 2);
        auto queue = (*store)->reviewQueue(1);
        ASSERT_TRUE(queue.ok());
        EXPECT_EQ(queue->size(), 2u);
        // and new answers are stored in the renamed columns
        EXPECT_TRUE((*store)->recordAttempt(2, Attempt{3000, "Words", "DOG", "DOG", true, 0}).ok());
    }
    auto db = rawConnection(path);
    ASSERT_TRUE(db);
    EXPECT_EQ(count(*db, "PRAGMA user_version"), kSchemaVersion);
    EXPECT_EQ(count(*db, "SELECT count(*) FROM student"), 2);
    EXPECT_EQ(count(*db, "SELECT count(*) FROM attempt"), 4);
    EXPECT_EQ(count(*db, "SELECT count(*) FROM attempt WHERE ok = 1"), 3);
    EXPECT_EQ(count(*db, "SELECT count(*) FROM review"), 4);
    EXPECT_EQ(count(*db, "SELECT sum(ok) FROM lesson_run"), 2);
    EXPECT_EQ(count(*db, "SELECT count(*) FROM pragma_table_info('attempt') "
                         "WHERE name = 'correct'"),
              0);
    // the CHECK constraint follows the rename: an `ok` of 2 is refused
    EXPECT_FALSE(db->exec("INSERT INTO attempt(student_id, at, lesson, item, ok) "
                          "VALUES (1, 1, 'x', 'y', 2)")
                     .ok());
}

TEST(ProgressSchema, ALibraryOfSchema4OpensAsALibrary) {
    ScratchDir dir;
    const std::string path = dir.file("v4.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db);
        ASSERT_TRUE(configureConnection(*db).ok());
        ASSERT_TRUE(migrate(*db, 3).ok());
        ASSERT_TRUE(db->exec(kSchema4Progress).ok());
    }
    auto library = openOrFail(path, false);
    ASSERT_TRUE(library);
    library.reset();
    auto db = rawConnection(path);
    ASSERT_TRUE(db);
    EXPECT_EQ(count(*db, "PRAGMA user_version"), kSchemaVersion);
    EXPECT_EQ(count(*db, "SELECT count(*) FROM attempt WHERE ok = 0"), 1);
}

} // namespace
} // namespace hc::db::test

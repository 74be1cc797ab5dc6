// The review queue (Leitner boxes), student progress across restarts, the migration from a
// schema-3 library, and the teacher's CSV export.
#include "progress.h"
#include "review.h"
#include "schema.h"
#include "test_util.h"

namespace hc::db::test {
namespace {

constexpr std::int64_t kNow = 1'700'000'000;
constexpr std::int64_t kDay = 24 * 60 * 60;

std::unique_ptr<ProgressStore> openStore(const std::string& path) {
    auto store = ProgressStore::open(path);
    EXPECT_TRUE(store.ok()) << (store.ok() ? "" : store.error().describe());
    return store.ok() ? std::move(store.value()) : nullptr;
}

Attempt answer(std::string item, bool ok, std::int64_t at = kNow, double lps = 0) {
    return Attempt{at, "The alphabet 1: A to I", std::move(item), ok ? "ok" : "no", ok, lps};
}

TEST(Leitner, WrongGoesBackToBoxOneAndIsDueAtOnce) {
    const ReviewItem r = nextReview("A", 4, false, kNow);
    EXPECT_EQ(r.box, 1);
    EXPECT_EQ(r.due, kNow);
}

TEST(Leitner, RightMovesUpOneBoxAndWaitsLonger) {
    EXPECT_EQ(nextReview("A", 0, true, kNow).box, 2); // new and known: box 2
    EXPECT_EQ(nextReview("A", 2, true, kNow).box, 3);
    EXPECT_EQ(nextReview("A", kLeitnerBoxes, true, kNow).box, kLeitnerBoxes);
    for (int box = 1; box < kLeitnerBoxes; ++box)
        EXPECT_LT(leitnerInterval(box), leitnerInterval(box + 1)) << "box " << box;
    EXPECT_EQ(nextReview("A", 2, true, kNow).due, kNow + 3 * kDay);
}

TEST(ReviewQueue, WrongAnswersComeBackSoonerThanRightOnes) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"), false);
    auto store = openStore(dir.file("lib.sqlite"));
    ASSERT_TRUE(store);
    auto ann = store->addStudent("Ann", kNow);
    ASSERT_TRUE(ann.ok()) << ann.error().describe();
    // given one item answered right and one wrong
    ASSERT_TRUE(store->recordAttempt(ann->id, answer("A", true)).ok());
    ASSERT_TRUE(store->recordAttempt(ann->id, answer("S", false)).ok());
    // then only the wrong one is due now, and it is due before the right one
    auto due = store->dueItems(ann->id, kNow);
    ASSERT_TRUE(due.ok());
    ASSERT_EQ(due->size(), 1u);
    EXPECT_EQ(due->front().item, "S");
    auto queue = store->reviewQueue(ann->id);
    ASSERT_TRUE(queue.ok());
    ASSERT_EQ(queue->size(), 2u);
    EXPECT_EQ((*queue)[0].item, "S");
    EXPECT_EQ((*queue)[1].item, "A");
    EXPECT_LT((*queue)[0].due, (*queue)[1].due);
    // and a day later the right one is due too
    auto later = store->dueItems(ann->id, kNow + kDay);
    ASSERT_TRUE(later.ok());
    EXPECT_EQ(later->size(), 2u);
}

TEST(ReviewQueue, ItemsAreMatchedIgnoringCase) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"), false);
    auto store = openStore(dir.file("lib.sqlite"));
    ASSERT_TRUE(store);
    auto ann = store->addStudent("Ann", kNow);
    ASSERT_TRUE(ann.ok());
    ASSERT_TRUE(store->recordAttempt(ann->id, answer("cat", true)).ok());
    ASSERT_TRUE(store->recordAttempt(ann->id, answer("CAT", true, kNow + kDay)).ok());
    auto queue = store->reviewQueue(ann->id);
    ASSERT_TRUE(queue.ok());
    ASSERT_EQ(queue->size(), 1u);
    EXPECT_EQ(queue->front().box, 3);
}

TEST(ReviewQueue, IsKeptPerStudent) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"), false);
    auto store = openStore(dir.file("lib.sqlite"));
    ASSERT_TRUE(store);
    auto ann = store->addStudent("Ann", kNow);
    auto bob = store->addStudent("Bob", kNow);
    ASSERT_TRUE(ann.ok() && bob.ok());
    ASSERT_TRUE(store->recordAttempt(ann->id, answer("S", false)).ok());
    auto bobs = store->dueItems(bob->id, kNow);
    ASSERT_TRUE(bobs.ok());
    EXPECT_TRUE(bobs->empty());
    EXPECT_FALSE(store->addStudent("ann", kNow).ok()); // names are unique, any case
    EXPECT_FALSE(store->addStudent("   ", kNow).ok());
}

TEST(Progress, SurvivesClosingAndReopeningTheLibrary) {
    ScratchDir dir;
    const std::string path = dir.file("lib.sqlite");
    std::int64_t id = 0;
    {
        auto library = openOrFail(path, false);
        auto store = openStore(path);
        ASSERT_TRUE(store);
        auto ann = store->addStudent("Ann", kNow);
        ASSERT_TRUE(ann.ok());
        id = ann->id;
        ASSERT_TRUE(store->recordAttempt(id, answer("S", false)).ok());
        ASSERT_TRUE(store->recordAttempt(id, answer("CAT", true, kNow + 1, 2.5)).ok());
        ASSERT_TRUE(store->finishLesson(id, "Words", 1, 2, kNow + 2).ok());
    }
    // when the program starts again
    auto library = openOrFail(path, false);
    auto store = openStore(path);
    ASSERT_TRUE(store);
    auto students = store->students();
    ASSERT_TRUE(students.ok());
    ASSERT_EQ(students->size(), 1u);
    EXPECT_EQ(students->front().name, "Ann");
    auto attempts = store->attempts(id);
    ASSERT_TRUE(attempts.ok());
    ASSERT_EQ(attempts->size(), 2u);
    EXPECT_EQ((*attempts)[1].item, "CAT");
    EXPECT_DOUBLE_EQ((*attempts)[1].lettersPerSecond, 2.5);
    auto due = store->dueItems(id, kNow);
    ASSERT_TRUE(due.ok());
    ASSERT_EQ(due->size(), 1u);
    EXPECT_EQ(due->front().item, "S");
    auto lessons = store->lessonSummaries(id);
    ASSERT_TRUE(lessons.ok());
    ASSERT_EQ(lessons->size(), 1u);
    EXPECT_EQ(lessons->front().bestOk, 1);
    EXPECT_EQ(lessons->front().bestAsked, 2);
}

TEST(Progress, LessonSummaryKeepsTheBestRun) {
    auto store = openStore("");
    ASSERT_TRUE(store);
    EXPECT_TRUE(store->inMemory());
    auto ann = store->addStudent("Ann", kNow);
    ASSERT_TRUE(ann.ok());
    ASSERT_TRUE(store->finishLesson(ann->id, "Numbers", 2, 5, kNow).ok());
    ASSERT_TRUE(store->finishLesson(ann->id, "Numbers", 4, 5, kNow + 10).ok());
    ASSERT_TRUE(store->finishLesson(ann->id, "Numbers", 1, 5, kNow + 20).ok());
    auto lessons = store->lessonSummaries(ann->id);
    ASSERT_TRUE(lessons.ok());
    ASSERT_EQ(lessons->size(), 1u);
    EXPECT_EQ(lessons->front().runs, 3);
    EXPECT_EQ(lessons->front().bestOk, 4);
    EXPECT_EQ(lessons->front().last, kNow + 20);
}

TEST(Progress, MigratesASchema3LibraryKeepingItsEntries) {
    // given a library file as schema 3 left it, with an entry of the user's
    ScratchDir dir;
    const std::string path = dir.file("v3.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db);
        ASSERT_TRUE(configureConnection(*db).ok());
        ASSERT_TRUE(migrate(*db, 3).ok());
        ASSERT_TRUE(db->exec("INSERT INTO entry(name, category, code, created, modified) "
                             "VALUES ('Claw', 'custom', 'f3g3', 1, 2)")
                        .ok());
    }
    // when it is opened
    auto library = openOrFail(path, false);
    ASSERT_TRUE(library);
    // then it is at the current schema, the entry is kept and progress can be stored
    auto claw = library->find("claw");
    ASSERT_TRUE(claw.ok() && claw->has_value());
    EXPECT_EQ((*claw)->code, "f3g3");
    auto store = openStore(path);
    ASSERT_TRUE(store);
    auto ann = store->addStudent("Ann", kNow);
    ASSERT_TRUE(ann.ok());
    EXPECT_TRUE(store->recordAttempt(ann->id, answer("B", true)).ok());
    library.reset();
    store.reset();
    auto db = Connection::open(path, Connection::Mode::ReadOnly);
    ASSERT_TRUE(db.ok());
    auto version = (*db)->queryInteger("PRAGMA user_version");
    ASSERT_TRUE(version.ok());
    EXPECT_EQ(*version, kSchemaVersion);
}

TEST(Progress, StoreMigratesASchema3FileItself) {
    ScratchDir dir;
    const std::string path = dir.file("v3.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db);
        ASSERT_TRUE(configureConnection(*db).ok());
        ASSERT_TRUE(migrate(*db, 3).ok());
    }
    auto store = openStore(path);
    ASSERT_TRUE(store);
    EXPECT_TRUE(store->addStudent("Ann", kNow).ok());
}

TEST(Progress, RefusesAFileThatIsNotALibrary) {
    ScratchDir dir;
    const std::string path = dir.file("other.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db);
        ASSERT_TRUE(db->exec("CREATE TABLE t(x)").ok());
    }
    EXPECT_FALSE(ProgressStore::open(path).ok());
    EXPECT_FALSE(ProgressStore::open(dir.file("missing.sqlite")).ok());
}

TEST(ExportCsv, HasOneQuotedLinePerAnswer) {
    auto store = openStore("");
    ASSERT_TRUE(store);
    auto ann = store->addStudent("Ann, Jr.", kNow);
    ASSERT_TRUE(ann.ok());
    ASSERT_TRUE(store->recordAttempt(ann->id, answer("S", false)).ok());
    Attempt word{kNow + 61, "Words", "CAT", "say \"cat\"", true, 2.5};
    ASSERT_TRUE(store->recordAttempt(ann->id, word).ok());
    auto csv = store->exportCsv(ann->id);
    ASSERT_TRUE(csv.ok()) << csv.error().describe();
    EXPECT_EQ(*csv, "date,student,lesson,item,answer,ok,speed\r\n"
                    "2023-11-14T22:13:20Z,\"Ann, Jr.\",The alphabet 1: A to I,S,no,no,\r\n"
                    "2023-11-14T22:14:21Z,\"Ann, Jr.\",Words,CAT,\"say \"\"cat\"\"\",yes,2.5\r\n");
    EXPECT_FALSE(store->exportCsv(ann->id + 100).ok());
}

} // namespace
} // namespace hc::db::test

// The Class view's figures (app/session/classresults.h): this machine's students and two other
// machines' results CSVs in one class, with the totals each cell and student should show.
#include "classresults.h"

#include "progress.h"
#include "results_csv.h"

#include <gtest/gtest.h>

namespace hc {
namespace {

constexpr std::int64_t kStart = 1'700'000'000; // 2023-11-14T22:13:20Z
constexpr std::int64_t kDay = 24 * 60 * 60;
const std::string kAlphabet = "The alphabet 1: A to I";
const std::string kNumbers = "Numbers 0 to 10";

std::unique_ptr<db::ProgressStore> memoryStore() {
    auto store = db::ProgressStore::open("");
    EXPECT_TRUE(store.ok());
    return store.ok() ? std::move(store.value()) : nullptr;
}

std::string line(std::int64_t at, const std::string& student, const std::string& lesson,
                 const std::string& item, bool ok) {
    return db::csvLine({db::isoDate(at), student, lesson, item, item, ok ? "yes" : "no", ""});
}

// Machine 1: Ann answers A, B (wrong), C in one sitting, and A again a day later.
std::string machineOne() {
    return std::string(db::kResultsCsvHeader) + "\r\n" + line(kStart, "Ann", kAlphabet, "A", true) +
           line(kStart + 10, "Ann", kAlphabet, "B", false) +
           line(kStart + 20, "Ann", kAlphabet, "C", true) +
           line(kStart + kDay, "Ann", kAlphabet, "A", true);
}

// Machine 2: Ann again (numbers) and Ben, whose answers are all wrong.
std::string machineTwo() {
    return std::string(db::kResultsCsvHeader) + "\r\n" + line(kStart, "Ann", kNumbers, "7", true) +
           line(kStart + 5, "Ben", kAlphabet, "A", false) +
           line(kStart + 6, "Ben", kAlphabet, "B", false);
}

const ClassStudent* find(const ClassResults& r, const std::string& name, bool imported) {
    for (const ClassStudent& s : r.students)
        if (s.name == name && s.imported == imported)
            return &s;
    return nullptr;
}

std::size_t lessonIndex(const ClassResults& r, const std::string& title) {
    for (std::size_t i = 0; i < r.lessons.size(); ++i)
        if (r.lessons[i] == title)
            return i;
    ADD_FAILURE() << "no lesson " << title;
    return 0;
}

class ClassResultsTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_store = memoryStore();
        ASSERT_TRUE(m_store);
        // this machine: Cleo finished the alphabet twice (2/3, then 3/3)
        auto cleo = m_store->addStudent("Cleo", kStart);
        ASSERT_TRUE(cleo.ok());
        for (const char* item : {"A", "B", "C"})
            ASSERT_TRUE(
                m_store
                    ->recordAttempt(cleo->id, db::Attempt{kStart, kAlphabet, item, item, true, 0})
                    .ok());
        ASSERT_TRUE(m_store->finishLesson(cleo->id, kAlphabet, 2, 3, kStart + 30).ok());
        ASSERT_TRUE(m_store->finishLesson(cleo->id, kAlphabet, 3, 3, kStart + 60).ok());
        ASSERT_TRUE(m_store->importCsv(machineOne(), "lab-1.csv", kStart).ok());
        ASSERT_TRUE(m_store->importCsv(machineTwo(), "lab-2.csv", kStart).ok());
    }
    ClassResults load(std::int64_t now) {
        auto r = loadClassResults(*m_store, {kAlphabet, kNumbers, "Numbers 11 to 20"}, now);
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
        return r.ok() ? *r : ClassResults{};
    }
    std::unique_ptr<db::ProgressStore> m_store;
};

TEST_F(ClassResultsTest, TwoMachinesCsvsMakeOneClassWithTheRightTotals) {
    const ClassResults r = load(kStart + kDay + 60);
    // then this machine's student comes first, the imported ones after, each once
    ASSERT_EQ(r.students.size(), 3u);
    EXPECT_EQ(r.students[0].name, "Cleo");
    EXPECT_FALSE(r.students[0].imported);
    EXPECT_EQ(r.lessons.size(), 3u);
    const ClassStudent* ann = find(r, "Ann", true);
    const ClassStudent* ben = find(r, "Ben", true);
    ASSERT_TRUE(ann && ben);
    EXPECT_EQ(ann->sources, "lab-1.csv,lab-2.csv");
    // Ann: 5 answers from both machines, 4 right
    EXPECT_EQ(ann->total.answers, 5);
    EXPECT_EQ(ann->total.ok, 4);
    const ClassCell& alphabet = ann->lessons[lessonIndex(r, kAlphabet)];
    EXPECT_EQ(alphabet.answers, 4);
    EXPECT_EQ(alphabet.runs, 2); // two sittings a day apart
    EXPECT_EQ(alphabet.bestOk, 1);
    EXPECT_EQ(alphabet.bestAsked, 1); // 1/1 beats 2/3
    EXPECT_EQ(alphabet.last, kStart + kDay);
    ASSERT_EQ(alphabet.items.size(), 3u);
    EXPECT_EQ(alphabet.items[0].item, "A");
    EXPECT_EQ(alphabet.items[0].answers, 2);
    EXPECT_EQ(alphabet.items[0].ok, 2);
    // the queue replayed: B (wrong) is due at once, C (right, box 2) a day after kStart + 20
    EXPECT_EQ(alphabet.items[1].box, 1);
    EXPECT_TRUE(alphabet.items[1].due);
    EXPECT_EQ(alphabet.items[0].box, 3);
    EXPECT_FALSE(alphabet.items[0].due);
    EXPECT_TRUE(alphabet.items[2].due);
    EXPECT_EQ(alphabet.due, 2);
    EXPECT_EQ(ann->lessons[lessonIndex(r, kNumbers)].answers, 1);
    EXPECT_FALSE(ann->lessons[2].taken());
    // Ben: two wrong answers, both due; Cleo: the best of her finished runs
    EXPECT_EQ(ben->total.ok, 0);
    EXPECT_EQ(ben->total.due, 2);
    const ClassCell& cleo = r.students[0].lessons[lessonIndex(r, kAlphabet)];
    EXPECT_EQ(cleo.runs, 2);
    EXPECT_EQ(cleo.bestOk, 3);
    EXPECT_EQ(cleo.bestAsked, 3);
    EXPECT_EQ(cleo.last, kStart + 60);
    EXPECT_EQ(r.students[0].total.due, 3); // answered right at kStart: box 2, due a day later
}

TEST_F(ClassResultsTest, AReimportChangesNoFigure) {
    const std::string before = classCsv(load(kStart + kDay));
    auto again = m_store->importCsv(machineOne(), "lab-1.csv", kStart + 100);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->added, 0);
    EXPECT_EQ(classCsv(load(kStart + kDay)), before);
}

TEST_F(ClassResultsTest, AMalformedCsvChangesNoFigure) {
    const std::string before = classCsv(load(kStart + kDay));
    auto bad = m_store->importCsv(machineTwo() + "2023-11-14T22:13:20Z,Dan,L,A,A,yes,-1\r\n",
                                  "bad.csv", kStart);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(
        bad.error().describe(),
        "line 5, column 7: speed field: expected letters per second (a number above 0, at most "
        "100) or nothing, found '-1'");
    EXPECT_EQ(classCsv(load(kStart + kDay)), before);
}

TEST_F(ClassResultsTest, TheClassCsvHasOneLinePerLessonTaken) {
    const std::string csv = classCsv(load(kStart + kDay + 60));
    EXPECT_EQ(csv.substr(0, csv.find("\r\n")),
              "student,machine,sources,lesson,runs,best_ok,best_asked,answers,ok,"
              "accuracy_percent,last_taken,due");
    EXPECT_NE(
        csv.find("Cleo,this,,The alphabet 1: A to I,2,3,3,3,3,100,2023-11-14T22:14:20Z,3\r\n"),
        std::string::npos)
        << csv;
    EXPECT_NE(csv.find("Ann,imported,\"lab-1.csv,lab-2.csv\",Numbers 0 to 10,1,1,1,1,1,100,"),
              std::string::npos)
        << csv;
    // Cleo, Ann twice, Ben: four lines after the header
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
}

TEST(ClassReplay, AnswersReplayedGiveTheQueueRecordingThemGives) {
    auto store = memoryStore();
    auto ann = store->addStudent("Ann", kStart);
    ASSERT_TRUE(ann.ok());
    std::vector<db::Attempt> attempts;
    for (int i = 0; i < 12; ++i)
        attempts.push_back(
            db::Attempt{kStart + i * kDay / 2, "L", i % 3 ? "a" : "B", "", i % 4 != 1, 0});
    for (const db::Attempt& a : attempts)
        ASSERT_TRUE(store->recordAttempt(ann->id, a).ok());
    auto stored = store->reviewQueue(ann->id);
    ASSERT_TRUE(stored.ok());
    const std::vector<db::ReviewItem> replayed = replayReviewQueue(attempts);
    ASSERT_EQ(replayed.size(), stored->size());
    for (std::size_t i = 0; i < replayed.size(); ++i) {
        EXPECT_EQ(replayed[i].box, (*stored)[i].box);
        EXPECT_EQ(replayed[i].due, (*stored)[i].due);
    }
}

} // namespace
} // namespace hc

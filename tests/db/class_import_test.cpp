// Results CSVs of other machines imported into one class (ProgressStore::importCsv): merged
// by student, never counted twice, refused whole with the line and column of a bad field.
#include "progress.h"
#include "results_csv.h"
#include "test_util.h"

namespace hc::db::test {
namespace {

constexpr std::int64_t kNow = 1'700'000'000;
const std::size_t kHeaderLine = std::string(kResultsCsvHeader).size() + 2; // with its CRLF

std::unique_ptr<ProgressStore> memoryStore() {
    auto store = ProgressStore::open("");
    EXPECT_TRUE(store.ok());
    return store.ok() ? std::move(store.value()) : nullptr;
}

// What "Export student results as CSV…" writes on a machine where `name` answered `items`.
std::string exportedOnAnotherMachine(const std::string& name,
                                     const std::vector<std::pair<std::string, bool>>& items,
                                     std::int64_t start) {
    auto store = memoryStore();
    auto student = store->addStudent(name, start);
    EXPECT_TRUE(student.ok());
    std::int64_t at = start;
    for (const auto& [item, ok] : items)
        EXPECT_TRUE(
            store->recordAttempt(student->id, Attempt{at++, "Alphabet", item, item, ok, 0}).ok());
    auto csv = store->exportCsv(student->id);
    EXPECT_TRUE(csv.ok());
    return csv.ok() ? *csv : "";
}

int importedCount(ProgressStore& store) {
    auto students = store.importedStudents();
    EXPECT_TRUE(students.ok());
    int n = 0;
    for (const ImportedStudent& s : *students)
        n += s.answers;
    return n;
}

TEST(ClassImport, TwoMachinesMergeIntoOneClass) {
    // given exports from two machines: Ann and Ben on one, Ann again and Cleo on the other
    const std::string one =
        exportedOnAnotherMachine("Ann", {{"A", true}, {"B", false}}, kNow) +
        exportedOnAnotherMachine("Ben", {{"A", true}}, kNow).substr(kHeaderLine); // one header
    const std::string two =
        exportedOnAnotherMachine("ann", {{"C", true}}, kNow + 100) +
        exportedOnAnotherMachine("Cleo", {{"A", false}}, kNow).substr(kHeaderLine);
    auto store = memoryStore();
    // when both are imported
    auto first = store->importCsv(one, "lab-1.csv", kNow);
    ASSERT_TRUE(first.ok()) << first.error().describe();
    auto second = store->importCsv(two, "lab-2.csv", kNow);
    ASSERT_TRUE(second.ok()) << second.error().describe();
    // then the class has three students, Ann's answers of both machines together
    EXPECT_EQ(first->answers, 3);
    EXPECT_EQ(first->added, 3);
    EXPECT_EQ(first->students, (std::vector<std::string>{"Ann", "Ben"}));
    auto students = store->importedStudents();
    ASSERT_TRUE(students.ok());
    ASSERT_EQ(students->size(), 3u);
    EXPECT_EQ((*students)[0].name.size(), 3u);
    EXPECT_EQ((*students)[0].answers, 3);
    EXPECT_EQ((*students)[0].sources, "lab-1.csv,lab-2.csv");
    EXPECT_EQ((*students)[1].name, "Ben");
    EXPECT_EQ((*students)[2].name, "Cleo");
    auto ann = store->importedAttempts("ANN");
    ASSERT_TRUE(ann.ok());
    ASSERT_EQ(ann->size(), 3u);
    EXPECT_EQ((*ann)[0].item, "A");
    EXPECT_TRUE((*ann)[0].ok);
    EXPECT_FALSE((*ann)[1].ok);
    EXPECT_EQ((*ann)[2].item, "C");
    EXPECT_EQ((*ann)[2].at, kNow + 100);
    EXPECT_EQ((*ann)[0].lesson, "Alphabet");
    // and none of them is a profile of this machine
    auto local = store->students();
    ASSERT_TRUE(local.ok());
    EXPECT_TRUE(local->empty());
}

TEST(ClassImport, ImportingAgainChangesNothing) {
    auto store = memoryStore();
    const std::string csv = exportedOnAnotherMachine("Ann", {{"A", true}, {"B", false}}, kNow);
    ASSERT_TRUE(store->importCsv(csv, "ann.csv", kNow).ok());
    auto again = store->importCsv(csv, "ann.csv", kNow + 60);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->answers, 2);
    EXPECT_EQ(again->added, 0);
    EXPECT_EQ(importedCount(*store), 2);
    // a later export of the same student adds only the answer that is new
    const std::string later =
        exportedOnAnotherMachine("Ann", {{"A", true}, {"B", false}, {"C", true}}, kNow);
    auto more = store->importCsv(later, "ann-later.csv", kNow + 120);
    ASSERT_TRUE(more.ok());
    EXPECT_EQ(more->added, 1);
    EXPECT_EQ(importedCount(*store), 3);
}

TEST(ClassImport, TwoAnswersOfOneItemInOneSecondBothStay) {
    const std::string csv = std::string(kResultsCsvHeader) +
                            "\r\n2023-11-14T22:13:20Z,Ann,Alphabet,A,S,no,\r\n"
                            "2023-11-14T22:13:20Z,Ann,Alphabet,A,A,yes,\r\n";
    auto store = memoryStore();
    auto first = store->importCsv(csv, "a.csv", kNow);
    ASSERT_TRUE(first.ok());
    EXPECT_EQ(first->added, 2);
    auto again = store->importCsv(csv, "a.csv", kNow);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->added, 0);
}

TEST(ClassImport, AMalformedFileIsRefusedWholeWithItsLine) {
    // given a file whose first answers are good and whose fourth line is not
    const std::string csv = std::string(kResultsCsvHeader) +
                            "\r\n2023-11-14T22:13:20Z,Ann,Alphabet,A,A,yes,\r\n"
                            "2023-11-14T22:13:21Z,Ann,Alphabet,B,B,yes,\r\n"
                            "2023-11-14T22:13:22Z,Ann,Alphabet,C,C,maybe,\r\n";
    auto store = memoryStore();
    auto result = store->importCsv(csv, "bad.csv", kNow);
    // then it is refused naming line 4, column 6, and nothing is imported
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().describe(),
              "line 4, column 6: ok field: expected yes or no, found 'maybe'");
    EXPECT_EQ(importedCount(*store), 0);
}

std::string problem(const std::string& body, const std::string& header = kResultsCsvHeader) {
    auto parsed = parseResultsCsv(header + "\n" + body);
    return parsed.ok() ? "accepted" : parsed.error().describe();
}

TEST(ResultsCsv, NamesTheLineAndColumnOfEveryKindOfProblem) {
    EXPECT_EQ(
        problem("2023-13-14T22:13:20Z,Ann,L,A,A,yes,\n"),
        "line 2, column 1: date field: expected a UTC date such as 2026-12-20T09:15:02Z, found "
        "'2023-13-14T22:13:20Z'");
    EXPECT_EQ(problem("2023-11-14T22:13:20Z,,L,A,A,yes,\n"),
              "line 2, column 2: student field: empty (every answer names its student)");
    EXPECT_EQ(problem("2023-11-14T22:13:20Z,Ann,L,,A,yes,\n"),
              "line 2, column 4: item field: empty (every answer names its item)");
    EXPECT_EQ(problem("2023-11-14T22:13:20Z,Ann,L,A,A,yes\n"),
              "line 2: 6 fields, expected 7 (date,student,lesson,item,answer,ok,speed)");
    EXPECT_EQ(problem("2023-11-14T22:13:20Z,Ann,L,A,A,yes,fast\n"),
              "line 2, column 7: speed field: expected letters per second (a number above 0, at "
              "most 100) or nothing, found 'fast'");
    EXPECT_EQ(problem("2023-11-14T22:13:20Z,Ann,L,A,\"A,yes,\n"),
              "line 2, column 5: answer field: a quoted field is not closed before the end of the "
              "file");
    EXPECT_EQ(problem("2023-11-14T22:13:20Z,Ann,L,A,\"A\"x,yes,\n"),
              "line 2, column 5: answer field: text after a quoted field's closing quote");
    // a NUL byte is refused quoted or not (the export would write it unquoted)
    EXPECT_EQ(problem(std::string("2023-11-14T22:13:20Z,Ann,L,A,\"a\0b\",yes,\n", 40)),
              "line 2, column 5: answer field: a NUL byte (is this a text file?)");
    EXPECT_EQ(problem(std::string("2023-11-14T22:13:20Z,Ann,L,A,a\0b,yes,\n", 38)),
              "line 2, column 5: answer field: a NUL byte (is this a text file?)");
    EXPECT_EQ(problem("", "date,name,lesson,item,answer,ok,speed"),
              "line 1, column 2: student field: expected the header "
              "date,student,lesson,item,answer,ok,speed, found 'name' (is this a file of Export "
              "student results as CSV?)");
    EXPECT_EQ(parseResultsCsv("").error().describe(),
              "line 1: the file is empty (expected the header "
              "date,student,lesson,item,answer,ok,speed)");
}

TEST(ResultsCsv, RefusesAFileLargerThanAnyResultsCsv) {
    const std::string huge(kMaxResultsCsvBytes + 1, '\n');
    EXPECT_EQ(parseResultsCsv(huge).error().describe(),
              "line 1: larger than 64 MiB: not a results CSV");
}

TEST(ResultsCsv, CountsLinesInsideQuotedFieldsAndSkipsBlankLines) {
    // an answer holding a line break spans lines 2-3; the bad line after it is line 5
    EXPECT_EQ(problem("2023-11-14T22:13:20Z,Ann,L,A,\"two\nlines\",yes,\n\n"
                      "2023-11-14T22:13:20Z,Ann,L,A,A,perhaps,\n"),
              "line 5, column 6: ok field: expected yes or no, found 'perhaps'");
    auto parsed = parseResultsCsv(std::string("\xEF\xBB\xBF") + kResultsCsvHeader +
                                  "\r\n2023-11-14T22:13:20Z,\"Ann, Jr.\",L,A,\"say \"\"a\"\"\",YES,"
                                  "2.5\r\n\r\n");
    ASSERT_TRUE(parsed.ok()) << parsed.error().describe();
    ASSERT_EQ(parsed->size(), 1u);
    EXPECT_EQ(parsed->front().student, "Ann, Jr.");
    EXPECT_EQ(parsed->front().attempt.answer, "say \"a\"");
    EXPECT_EQ(parsed->front().attempt.at, kNow);
    EXPECT_TRUE(parsed->front().attempt.ok);
    EXPECT_DOUBLE_EQ(parsed->front().attempt.lettersPerSecond, 2.5);
}

TEST(ResultsCsv, ReadsTheOldHeaderThatSaysRight) {
    auto parsed = parseResultsCsv("date,student,lesson,item,answer,right,speed\r\n"
                                  "2023-11-14T22:13:20Z,Ann,Alphabet,A,A,yes,\r\n"
                                  "2023-11-14T22:13:21Z,Ann,Alphabet,B,S,no,\r\n");
    ASSERT_TRUE(parsed.ok()) << parsed.error().describe();
    ASSERT_EQ(parsed->size(), 2u);
    EXPECT_TRUE((*parsed)[0].attempt.ok);
    EXPECT_FALSE((*parsed)[1].attempt.ok);
    EXPECT_EQ((*parsed)[1].line, 3);
}

TEST(ResultsCsv, WhatTheExportWritesReadsBackTheSame) {
    auto store = memoryStore();
    auto ann = store->addStudent("Ann, Jr.", kNow);
    ASSERT_TRUE(ann.ok());
    const Attempt word{kNow + 61, "Words", "CAT", "say \"cat\"\nthen", true, 2.5};
    ASSERT_TRUE(store->recordAttempt(ann->id, word).ok());
    auto csv = store->exportCsv(ann->id);
    ASSERT_TRUE(csv.ok());
    auto parsed = parseResultsCsv(*csv);
    ASSERT_TRUE(parsed.ok()) << parsed.error().describe();
    ASSERT_EQ(parsed->size(), 1u);
    const Attempt& a = parsed->front().attempt;
    EXPECT_EQ(parsed->front().student, "Ann, Jr.");
    EXPECT_EQ(a.at, word.at);
    EXPECT_EQ(a.lesson, word.lesson);
    EXPECT_EQ(a.item, word.item);
    EXPECT_EQ(a.answer, word.answer);
    EXPECT_EQ(a.ok, word.ok);
    EXPECT_DOUBLE_EQ(a.lettersPerSecond, word.lettersPerSecond);
}

} // namespace
} // namespace hc::db::test

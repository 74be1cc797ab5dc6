#pragma once
// Student progress in the library file (schema 6, db/schema.cpp): student profiles, every
// answer given, finished lessons, and the review queue (Leitner boxes, db/review.h). Several
// students can share one machine: everything is per student.
//
// The store has its own connection to the library file (WAL lets it write beside the
// Library's connection), so progress is saved whatever the Library is doing. Times are Unix
// seconds passed in by the caller, which keeps the spaced repetition testable.

#include "result.h"
#include "review.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hc::db {

class Connection;

struct Student {
    std::int64_t id = 0;
    std::string name;
};

/// One answer: to a lesson's question, a lesson's record(), or a review drill.
struct Attempt {
    std::int64_t at = 0; ///< Unix seconds
    std::string lesson;  ///< the lesson's title
    std::string item;    ///< what was asked: a letter, a word, an entry name
    std::string answer;  ///< as given ("" when skipped or recorded without one)
    bool ok = false;
    double lettersPerSecond = 0; ///< a word drill's speed, 0 for none
};

/// A student whose answers were imported from results CSVs of other machines.
struct ImportedStudent {
    std::string name;
    std::string sources; ///< the names of the files they came from, comma-separated
    int answers = 0;
};

/// What an import did.
struct ImportSummary {
    int answers = 0;                   ///< answers in the file
    int added = 0;                     ///< of them new (the rest were imported before)
    std::vector<std::string> students; ///< the students of the file, in order of appearance
};

/// The finished runs of one lesson.
struct LessonSummary {
    std::string lesson;
    int runs = 0;
    int bestOk = 0; ///< of the best run (most right, then fewest asked)
    int bestAsked = 0;
    std::int64_t last = 0; ///< when last finished
};

/// Counts one finished run of `sum`'s lesson: the best run is the one with the highest share
/// right, then the most asked.
void addLessonRun(LessonSummary& sum, int ok, int asked, std::int64_t finished);

class ProgressStore {
public:
    /// Opens the progress tables of the library file at `path` (migrating it to schema 6 when
    /// older); "" or ":memory:" keeps progress in memory only (the built-in library).
    static Result<std::unique_ptr<ProgressStore>> open(const std::string& path);
    ~ProgressStore();

    /// True when progress is kept in memory only and lost on exit.
    bool inMemory() const { return m_inMemory; }

    /// The student profiles, by name.
    Result<std::vector<Student>> students();
    /// Adds a profile; an error for an empty name or one already taken (case-insensitive).
    Result<Student> addStudent(std::string_view name, std::int64_t now);

    /// Stores an answer and moves its item in the review queue, in one transaction.
    Status recordAttempt(std::int64_t student, const Attempt& attempt);
    /// Every answer of a student, oldest first.
    Result<std::vector<Attempt>> attempts(std::int64_t student);
    /// Stores a finished lesson and its score.
    Status finishLesson(std::int64_t student, std::string_view lesson, int ok, int asked,
                        std::int64_t now);
    /// One summary per lesson the student finished, by title.
    Result<std::vector<LessonSummary>> lessonSummaries(std::int64_t student);

    /// The student's review queue, soonest due first.
    Result<std::vector<ReviewItem>> reviewQueue(std::int64_t student);
    /// The items due at `now`, soonest due first.
    Result<std::vector<ReviewItem>> dueItems(std::int64_t student, std::int64_t now);

    /// The student's answers as CSV for the teacher: a header line, then one line per answer:
    /// date (UTC, ISO 8601), student, lesson, item, answer, ok (yes/no), speed (letters per
    /// second, empty for none). Fields are quoted as RFC 4180 says.
    Result<std::string> exportCsv(std::int64_t student);

    /// Imports a results CSV exported on another machine (db/results_csv.h), all or nothing:
    /// a bad line refuses the file, the error giving its line and column. Answers imported before
    /// (the same student, lesson, item, second and place among such answers in the file) are not
    /// added again. `source` names the file.
    Result<ImportSummary> importCsv(std::string_view text, std::string_view source,
                                    std::int64_t now);
    /// The imported students, by name (case-insensitive: one student per name).
    Result<std::vector<ImportedStudent>> importedStudents();
    /// Every imported answer of `student`, oldest first.
    Result<std::vector<Attempt>> importedAttempts(std::string_view student);

private:
    ProgressStore(std::unique_ptr<Connection> db, bool inMemory);
    Result<std::string> studentName(std::int64_t student);

    std::unique_ptr<Connection> m_db;
    bool m_inMemory;
};

} // namespace hc::db

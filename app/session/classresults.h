#pragma once
// The Class view's figures, for the instructor: every student of this machine, and every
// student imported from another machine's results CSV (db/results_csv.h), against every
// lesson, with the best score, when it was last taken, the accuracy per item and the items
// due for review. Computed here from the progress store (db/progress.h); the widgets only lay
// these out. No Qt: the CSV of the class table is plain text too.
//
// An imported student has no finished runs nor review queue in the CSV, only answers, so both
// are read from the answers: the queue by replaying them through the Leitner boxes (exactly
// what recording them here would have done), and the runs as sittings (see sittings()).

#include "progress.h"
#include "result.h"
#include "review.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hc {

/// One item's answers (a letter, a word) in a lesson, or in all of a student's lessons.
struct ItemResult {
    std::string item;
    int answers = 0;
    int ok = 0;
    std::int64_t last = 0; ///< when last answered
    int box = 0;           ///< its Leitner box, 0 when not in the review queue
    bool due = false;      ///< due for review now
};

/// One student's results in one lesson (or, as ClassStudent::total, in all of them).
struct ClassCell {
    int runs = 0; ///< finished runs; sittings for an imported student
    int bestOk = 0;
    int bestAsked = 0;
    std::int64_t last = 0; ///< when last taken (finished, or answered)
    int answers = 0;
    int ok = 0;
    int due = 0;                   ///< of its items, those due for review now
    std::vector<ItemResult> items; ///< by item
    bool taken() const { return runs > 0 || answers > 0; }
    /// Answers right of those given, 0..1 (0 without answers).
    double accuracy() const { return answers > 0 ? double(ok) / answers : 0; }
};

struct ClassStudent {
    std::string name;
    bool imported = false;          ///< from another machine's results CSV
    std::string sources;            ///< an imported student's files, comma-separated
    ClassCell total;                ///< every lesson together; `due` is the whole review queue's
    std::vector<ClassCell> lessons; ///< one per ClassResults::lessons
};

struct ClassResults {
    /// Lesson titles: the lesson folders' (in their order), then other titles answered.
    std::vector<std::string> lessons;
    /// This machine's students by name, then the imported ones by name.
    std::vector<ClassStudent> students;
};

/// What classResults() reads of one student.
struct StudentRecord {
    std::string name;
    bool imported = false;
    std::string sources;
    std::vector<db::Attempt> attempts;   ///< oldest first
    std::vector<db::LessonSummary> runs; ///< finished runs by lesson
    std::vector<db::ReviewItem> queue;
};

/// The review queue that answers (oldest first) leave, replayed through the Leitner boxes.
std::vector<db::ReviewItem> replayReviewQueue(const std::vector<db::Attempt>& attempts);

/// Runs read from answers alone (oldest first): a sitting is a lesson's answers each at most
/// kSittingGap after the lesson's answer before (answers of other lessons in between, from
/// another machine or window, do not end it); its score is the answers right of those given.
constexpr std::int64_t kSittingGap = 30 * 60;
std::vector<db::LessonSummary> sittings(const std::vector<db::Attempt>& attempts);

/// The class table of `students` against `lessons` (titles answered but not listed are added).
ClassResults classResults(const std::vector<StudentRecord>& students,
                          std::vector<std::string> lessons, std::int64_t now);

/// Reads every student of `store`, this machine's and the imported ones.
Result<ClassResults> loadClassResults(db::ProgressStore& store, std::vector<std::string> lessons,
                                      std::int64_t now);

/// The titles of the shipped lessons, then of the user's lessons folder (unreadable files and
/// a missing folder are left out).
std::vector<std::string> classLessonTitles();

/// The class table as CSV (RFC 4180), one line per student and lesson taken:
/// student,machine,sources,lesson,runs,best_ok,best_asked,answers,ok,accuracy_percent,
/// last_taken,due. machine is `this` or `imported`; last_taken is UTC ISO 8601.
std::string classCsv(const ClassResults& results);

} // namespace hc

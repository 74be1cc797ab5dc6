#pragma once
// A student's progress over the session's open library, for every front end: the progress
// store kept in the library file (db/progress.h), the student profiles, and the figures the
// progress charts draw. Qt Core only: the widgets of student mode only lay these out.

#include "progress.h"
#include "result.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hc {

/// What the progress charts show, computed from a student's answers and review queue.
struct ProgressFigures {
    struct Bar {
        QString label;
        double value = 0; ///< accuracy 0..1, or a count
        int count = 0;    ///< answers behind an accuracy
    };
    std::vector<Bar> letterAccuracy; ///< A..Z, letters answered at least once
    std::vector<double> lettersPerSecond; ///< of the word drills answered right, in order
    std::vector<Bar> boxes;          ///< items per Leitner box
    int due = 0;                     ///< items due now
    int answers = 0;
    int ok = 0;
};

ProgressFigures progressFigures(const std::vector<db::Attempt>& attempts,
                                const std::vector<db::ReviewItem>& queue, std::int64_t now);

class StudentProgress {
public:
    StudentProgress();
    ~StudentProgress();

    /// Opens the progress kept in the library file at `libraryPath`; "" (the built-in shapes)
    /// or a file whose progress cannot be opened keeps it in memory until the app quits, and
    /// notice() says so. A first use creates one profile, so that a lesson can start at once.
    void open(const std::string& libraryPath);
    void close();
    db::ProgressStore* store() const { return m_store.get(); }
    /// Why progress is not saved in the library file ("" when it is).
    const QString& notice() const { return m_notice; }

    /// The student profiles (empty when no store is open or it cannot be read).
    std::vector<db::Student> students() const;
    /// Adds a profile; an error for an empty or taken name.
    Result<db::Student> addStudent(const std::string& name);
    /// The profile of that name (case-insensitive), added when there is none.
    Result<db::Student> studentNamed(const std::string& name);
    /// The figures of `student`'s charts now.
    Result<ProgressFigures> figures(std::int64_t student) const;
    /// The items due for review now.
    std::vector<std::string> dueItems(std::int64_t student) const;

    static std::int64_t now();

private:
    std::unique_ptr<db::ProgressStore> m_store;
    QString m_notice;
};

} // namespace hc

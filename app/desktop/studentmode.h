#pragma once
// Student mode's panel: a student profile picker ("New student"), the lesson list, the lesson
// player, the review drill and the progress charts, over the Session's open library. Widgets
// only: progress comes from StudentProgress and the lesson from LessonSession (app/session).

#include "studentprogress.h"

#include <QWidget>

#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QPushButton;
class QStackedWidget;

namespace hc {

class LessonPicker;
class LessonPlayer;
class LessonSession;
class ProgressView;
class Session;

class StudentMode : public QWidget {
    Q_OBJECT
public:
    explicit StudentMode(Session* session, QWidget* parent = nullptr);
    ~StudentMode() override;

    /// Lists the lessons of `dir` only (by default the shipped lessons and the user's own).
    void setLessonFolder(const QString& dir) { setLessonFolders(dir, {}); }
    /// Lists the lessons of `shipped`, then the user's own from `user` (marked as theirs).
    void setLessonFolders(const QString& shipped, const QString& user);
    /// Reads the lesson folders again (a lesson was saved).
    void reloadLessons();
    /// Plays a lesson from its text for a preview student (the lesson editor's Try it):
    /// nothing is recorded and the student list is locked until the preview ends. `fileName`
    /// names it in errors, and require() looks beside it.
    void startPreview(const QString& source, const QString& fileName);
    bool isPreviewing() const { return m_previewing; }
    /// Adds a student profile and makes it the current one; errors are returned.
    Status addStudent(const QString& name);
    /// Makes the student of that name current (false when there is none).
    bool selectStudent(const QString& name);
    /// Makes the student of that name current, adding the profile when it is new.
    Status selectOrAddStudent(const QString& name);
    /// Asks for a student among the profiles, or a new one (Student > Switch student).
    void switchStudentInteractively();
    /// The current student's id (0 when none).
    std::int64_t currentStudent() const;
    /// Starts a lesson file in the player; a broken lesson shows its error there.
    void startLesson(const QString& path);
    /// Runs the due items of the review queue as a drill.
    Status startReview();
    /// Shows the progress charts of the current student.
    void showProgress();
signals:
    /// A preview ended: its player was closed, student mode was left or the student changed.
    void previewEnded();

public:
    /// Back to the lesson list (the lesson, if any, is stopped).
    void showLessons();
    /// Writes the current student's answers as CSV to `path`.
    Status exportCsv(const QString& path);
    /// Asks for a file and exports (the File menu entry).
    void exportCsvInteractively();

    db::ProgressStore* store() const { return m_progressData.store(); }
    LessonSession* lessonSession() const { return m_lesson; }
    LessonPicker* picker() const { return m_picker; }
    LessonPlayer* player() const { return m_player; }
    ProgressView* progressView() const { return m_progress; }

private:
    void openStore();
    void reloadStudents(std::optional<std::int64_t> select = {});
    /// The student just added or found becomes current; its error is returned.
    Status makeCurrent(const Result<db::Student>& student);
    void studentChanged();
    void refresh();
    void newStudentInteractively();
    void endPreview();
    void useDefaultFolders(); ///< the shipped lessons and the user's own

    Session* m_session;
    StudentProgress m_progressData;
    LessonSession* m_lesson;
    QComboBox* m_students;
    QPushButton* m_newStudent;
    QLabel* m_notice;
    QStackedWidget* m_pages;
    LessonPicker* m_picker;
    LessonPlayer* m_player;
    QWidget* m_progressPage;
    ProgressView* m_progress;
    bool m_folderSet = false; ///< setLessonFolders() ran (the shipped lessons are read late)
    QString m_shippedDir;
    QString m_userDir;
    bool m_previewing = false;
};

} // namespace hc

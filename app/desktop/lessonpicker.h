#pragma once
// Student mode's lesson list: the shipped lessons and the user's own (saved from the lesson
// editor, marked "yours"), with their level and what the student has completed, and the
// buttons that start a lesson, the review drill or the progress view.

#include "lesson_files.h"
#include "progress.h"

#include <QWidget>

#include <vector>

class QLabel;
class QPushButton;
class QTreeWidget;

namespace hc {

class LessonPicker : public QWidget {
    Q_OBJECT
public:
    explicit LessonPicker(QWidget* parent = nullptr);

    /// Lists the lessons of `dir` (a header that cannot be read is listed with its error).
    void setFolder(const QString& dir) { setFolders(dir, {}); }
    /// Lists the lessons of `shipped`, then those of `user` marked as the user's own (a user
    /// folder that does not exist yet lists nothing).
    void setFolders(const QString& shipped, const QString& user);
    /// True when the lesson at `path` was listed from the user's folder.
    bool isUserLesson(const QString& path) const;
    /// Marks the lessons the student finished, with their best score.
    void setSummaries(const std::vector<db::LessonSummary>& summaries);
    /// Items of the review queue due now (the Review button says how many).
    void setDueCount(int due);
    /// The lesson files listed, in order.
    QStringList lessonPaths() const;
    QTreeWidget* tree() const { return m_tree; }
    QPushButton* reviewButton() const { return m_review; }

signals:
    void startRequested(const QString& path);
    void reviewRequested();
    void progressRequested();

private:
    void startSelected();

    QTreeWidget* m_tree;
    QLabel* m_notice;
    QPushButton* m_start;
    QPushButton* m_review;
    QPushButton* m_progress;
    std::vector<scripting::LessonFile> m_files;
    QStringList m_userPaths;
};

} // namespace hc

#pragma once
// The lesson editor (File > New lesson..., Open lesson...): a window of its own beside the
// workbench, for instructors to write a lesson and try it.
// * The Lua text (LuaEditor: highlighting, line numbers, find, undo) and the lesson API's list
//   (scripting/lesson_api_list.h); a double-click or Enter inserts a call at the cursor.
// * Check runs the lesson headless exactly as `handcode-cli lesson run` does
//   (scripting::runTranscript) over the open library: the transcript pane shows what a
//   student would see and be asked, and an error is marked at its line as FILE:LINE: message.
// * Try it plays the lesson in student mode for a preview student (nothing recorded), and
//   comes back here when the student's player is closed.
// * Save writes into the user's lessons folder (scripting::userLessonsDir()), where every
//   student's lesson list finds it.
// * Insert pose / Insert animation write the workbench's pose or timeline as show(...) or
//   play(...) at the cursor (app/session/lessonauthoring.h).

#include "result.h"

#include <QMainWindow>

#include <cstdint>
#include <optional>

class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPlainTextEdit;
class QToolButton;

namespace hc {

class LuaEditor;
class MainWindow;

class LessonEditor : public QMainWindow {
    Q_OBJECT
public:
    /// A window of `workbench` (Insert and Try it work on it).
    explicit LessonEditor(MainWindow* workbench);

    /// A new lesson from the template (unsaved changes are asked about first).
    void newLesson();
    /// Shows `source` as an unsaved lesson (the drill builder's output).
    void setSource(const QString& source, const QString& path = {});
    Status openFile(const QString& path);
    /// Asks for a lesson file and opens it.
    void openInteractively();
    /// Saves into the user's lessons folder: where it was opened from when that is the
    /// folder, else a new file named after the lesson's title.
    Status save();
    Status saveTo(const QString& path);

    /// Runs the lesson headless with the answers of the answers box; true when it ran to its
    /// end. Fills the transcript and marks the error's line.
    bool check();
    /// Seeds Check's random picks (nullopt, the default: a new seed each time, printed).
    void setSeed(std::optional<std::uint64_t> seed) { m_seed = seed; }
    /// Plays the lesson in student mode for a preview student; the editor hides until then.
    void tryIt();
    /// The workbench's pose, or timeline, as a line at the cursor; errors are returned.
    Status insertPose();
    Status insertAnimation();

    QString source() const;
    QString path() const { return m_path; }
    /// The name errors and the student's preview give the lesson ("untitled.lua" unsaved).
    QString fileName() const;
    bool isModified() const;
    LuaEditor* editor() const { return m_editor; }
    QListWidget* apiList() const { return m_api; }
    QPlainTextEdit* transcript() const { return m_transcript; }
    QLineEdit* answersBox() const { return m_answers; }
    QLineEdit* findBox() const { return m_find; }
    /// The line under the text: the error of the last Check, or what was done.
    QString statusText() const;
    /// Asks whether to save a changed lesson; false when the user cancels.
    bool confirmDiscard();
    /// Whether closing or replacing a changed lesson asks first (tests turn it off).
    void setPromptOnDiscard(bool on) { m_prompt = on; }

signals:
    /// A lesson was saved at `path` (the student's lesson list reads the folder again).
    void saved(const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    QWidget* buildSidePane();
    QWidget* buildFindBar();
    void buildToolBar();
    void insertCall(QListWidgetItem* item);
    void showFind();
    void findNext(bool backwards);
    void saveInteractively();
    void setStatus(const QString& text, bool error = false);
    void updateTitle();
    void previewEnded();
    QString modulePath() const;

    MainWindow* m_workbench;
    LuaEditor* m_editor;
    QListWidget* m_api;
    QLabel* m_apiHelp;
    QPlainTextEdit* m_transcript;
    QLineEdit* m_answers;
    QWidget* m_findBar;
    QLineEdit* m_find;
    QLabel* m_status;
    QString m_path;
    bool m_prompt = true;
    bool m_trying = false;
    std::optional<std::uint64_t> m_seed;
};

} // namespace hc

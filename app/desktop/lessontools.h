#pragma once
// The lesson authoring tools of the workbench, made by one line of MainWindow: the commands of
// File > New lesson..., Open lesson..., New drill... (rows of AppMenus::buildFileMenu) and
// Pose > Insert pose / animation into lesson, added here. The lesson editor window
// (lessoneditor.h) is made on first use.

#include "result.h"

#include <QObject>

class QAction;
class QMenu;

namespace hc {

class LessonEditor;
class MainWindow;

class LessonTools : public QObject {
    Q_OBJECT
public:
    /// Adds the Insert actions to `window`'s Pose menu (its child).
    explicit LessonTools(MainWindow* window);

    /// The editor window, made and shown on first use.
    LessonEditor* editor();
    /// The editor if it was made (null before).
    LessonEditor* existingEditor() const { return m_editor; }

    void newLesson();
    void openLesson();
    /// The drill builder; its lesson opens in the editor.
    void newDrill();
    /// The workbench's pose or timeline into the editor's lesson, at its cursor.
    Status insertPose();
    Status insertAnimation();

    QAction* insertPoseAction() const { return m_insertPose; }
    QAction* insertAnimationAction() const { return m_insertAnimation; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void report(const Status& s);

    MainWindow* m_window;
    LessonEditor* m_editor = nullptr;
    QAction* m_insertPose = nullptr;
    QAction* m_insertAnimation = nullptr;
    bool m_hiddenForStudent = false; ///< the editor hid when student mode came on
};

} // namespace hc

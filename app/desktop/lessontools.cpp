#include "lessontools.h"

#include "drillbuilderdialog.h"
#include "lessoneditor.h"
#include "mainwindow.h"
#include "qtext.h"
#include "studentmode.h"

#include <QAction>
#include <QEvent>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

namespace hc {
namespace {

// A top-level menu of the window by its title, without the mnemonic ("File").
QMenu* menuTitled(QMainWindow* window, const QString& title) {
    for (QAction* a : window->menuBar()->actions())
        if (a->menu() && a->menu()->title().remove(QLatin1Char('&')) == title)
            return a->menu();
    return nullptr;
}

} // namespace

LessonTools::LessonTools(MainWindow* window) : QObject(window), m_window(window) {
    setObjectName(QStringLiteral("lessonTools"));
    window->installEventFilter(this);
    window->studentMode()->installEventFilter(this);
    m_insertPose = new QAction(tr("&Insert pose into lesson"), window);
    m_insertPose->setShortcut(QKeySequence(QStringLiteral("Ctrl+I")));
    m_insertPose->setToolTip(
        tr("The pose as show(...) at the lesson editor's cursor: an entry by name, a new shape "
           "by its compact code"));
    connect(m_insertPose, &QAction::triggered, this, [this] { report(insertPose()); });
    m_insertAnimation = new QAction(tr("Insert &animation into lesson"), window);
    m_insertAnimation->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+I")));
    m_insertAnimation->setToolTip(tr("The timeline's animation as play(...) at the cursor"));
    connect(m_insertAnimation, &QAction::triggered, this, [this] { report(insertAnimation()); });
    if (QMenu* pose = menuTitled(window, tr("Pose"))) {
        pose->addSeparator();
        pose->addAction(m_insertPose);
        pose->addAction(m_insertAnimation);
    } else {
        window->addAction(m_insertPose);
        window->addAction(m_insertAnimation);
    }
}

LessonEditor* LessonTools::editor() {
    if (!m_editor) {
        m_editor = new LessonEditor(m_window);
        connect(m_editor, &LessonEditor::saved, m_window->studentMode(),
                &StudentMode::reloadLessons);
    }
    if (!m_editor->isVisible())
        m_editor->show();
    return m_editor;
}

void LessonTools::newLesson() {
    editor()->newLesson();
    m_editor->raise();
    m_editor->activateWindow();
}

void LessonTools::openLesson() {
    editor()->raise();
    m_editor->openInteractively();
}

bool LessonTools::eventFilter(QObject* watched, QEvent* event) {
    // Student mode is the student's screen: the editor steps aside while it is shown.
    if (watched == m_window->studentMode() && m_editor && !event->spontaneous()) {
        if (event->type() == QEvent::Show && m_editor->isVisible()) {
            m_hiddenForStudent = true;
            m_editor->hide();
        } else if (event->type() == QEvent::Hide && m_hiddenForStudent) {
            m_hiddenForStudent = false;
            m_editor->show();
        }
    }
    // Closing the workbench closes the editor too: its unsaved lesson is asked about first.
    if (watched == m_window && event->type() == QEvent::Close && m_editor &&
        !m_editor->confirmDiscard()) {
        event->ignore();
        return true;
    }
    return QObject::eventFilter(watched, event);
}

void LessonTools::newDrill() {
    DrillBuilderDialog dialog(m_window->session()->library(), m_window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    auto lua = dialog.lesson();
    if (!lua) // the dialog accepts only a drill it could write
        return;
    editor()->setSource(qstr(*lua));
    m_editor->raise();
    m_editor->activateWindow();
}

Status LessonTools::insertPose() {
    return editor()->insertPose();
}

Status LessonTools::insertAnimation() {
    return editor()->insertAnimation();
}

void LessonTools::report(const Status& s) {
    m_window->statusBar()->showMessage(s ? m_editor->statusText() : qstr(s.error().message), 5000);
}

} // namespace hc

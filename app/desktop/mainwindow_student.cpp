// MainWindow: student mode (kept apart from the workbench wiring of mainwindow.cpp). The
// student's layout is the same window with the workbench taken away: the library panel, the
// code and spell fields, the transport, the compact and vector lines, every dock and the pose
// status hide; the workbench's menus hide and their actions lose their shortcuts; the letter
// keys pose the hand only while a reproduce question waits. Leaving gives back the saved
// window state, splitter, pose and undo history.
#include "mainwindow.h"

#include "authoringui.h"
#include "classview.h"
#include "hotkeys.h"
#include "lessonplayer.h"
#include "lessonsession.h"
#include "posecommands.h"
#include "studentmode.h"

#include <QAction>
#include <QDockWidget>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWindow>

namespace hc {

namespace {

// The student panel's width: the lesson card's text and buttons in one column.
constexpr int kStudentPaneWidth = 430;

} // namespace

void MainWindow::buildStudentMode() {
    m_studentPane = new QWidget(m_split);
    auto* paneLayout = new QVBoxLayout(m_studentPane);
    paneLayout->setContentsMargins(4, 6, 8, 4);
    m_student = new StudentMode(m_session, m_studentPane);
    paneLayout->addWidget(m_student);
    m_studentPane->setMinimumWidth(360);
    m_split->addWidget(m_studentPane);
    m_split->setStretchFactor(2, 0);
    m_studentPane->hide();

    LessonSession* lesson = m_student->lessonSession();
    connect(lesson, &LessonSession::viewRequested, this, [this](const QString& name) {
        // Framed on the open hand, so that every letter that follows stays in view.
        if (auto v = viewPresetFromName(name.toStdString()))
            m_view->setViewPreset(*v, m_view->neutralBounds());
    });
    connect(lesson, &LessonSession::handRequested, this, [this](const QString& hand) {
        m_view->setHandedness(hand == QLatin1String("left") ? Handedness::Left : Handedness::Right);
    });
    connect(lesson, &LessonSession::handInputChanged, this, &MainWindow::updateStudentHandInput);
    // After a reproduce answer the shape asked for is drawn see-through over the student's.
    connect(lesson, &LessonSession::targetShown, this,
            [this](const PoseVector& target) { m_view->setTargetPose(target); });
    connect(lesson, &LessonSession::targetHidden, this, [this] { m_view->setTargetPose({}); });
    connect(lesson, &LessonSession::finished, this, [this] { m_view->setTargetPose({}); });
    // Enter on the hand checks a reproduce question, as Enter in the answer box does.
    connect(m_hotkeys, &HotkeyFilter::enterPressed, this, [this] {
        if (m_studentOn && m_student->lessonSession()->lettersPoseTheHand())
            m_student->player()->submit();
    });
    buildStudentMenu();
}

void MainWindow::buildStudentMenu() {
    QMenu* menu = menuBar()->addMenu(tr("&Student"));
    m_studentModeAction = menu->addAction(tr("&Student mode"));
    m_studentModeAction->setCheckable(true);
    m_studentModeAction->setShortcut(QKeySequence(Qt::Key_F9));
    m_studentModeAction->setToolTip(tr("The student's own screen: lessons, review, progress"));
    connect(m_studentModeAction, &QAction::toggled, this,
            [this](bool on) { on ? enterStudentMode() : leaveStudentMode(); });
    menu->addSeparator();
    QAction* start = menu->addAction(tr("Start &lesson\u2026"), this, [this] {
        enterStudentMode();
        m_student->showLessons();
    });
    QAction* review = menu->addAction(tr("&Review due items"), this, [this] {
        enterStudentMode();
        (void)m_student->startReview(); // "nothing to review" shows in the panel
    });
    QAction* progress = menu->addAction(tr("&Progress"), this, [this] {
        enterStudentMode();
        m_student->showProgress();
    });
    QAction* switchStudent = menu->addAction(tr("S&witch student\u2026"), this, [this] {
        enterStudentMode();
        m_student->switchStudentInteractively();
    });
    menu->addSeparator();
    QAction* csv = menu->addAction(tr("Export student results as &CSV\u2026"), m_student,
                                   &StudentMode::exportCsvInteractively);
    addClassResultsAction(menu, this, m_student,
                          m_session); // the instructor's, not in student mode
    menu->addSeparator();
    QAction* leave = menu->addAction(tr("L&eave student mode"), this,
                                     [this] { leaveStudentMode(); });
    leave->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+W")));
    m_studentActions = {m_studentModeAction, start, review, progress, switchStudent, csv, leave};
    // Quit stays within reach of a student: the File menu's own action, here too.
    for (QAction* a : findChildren<QAction*>())
        if (a->shortcut() == QKeySequence(QKeySequence::Quit)) {
            menu->addSeparator();
            menu->addAction(a);
            m_studentActions << a;
        }
    for (QAction* a : m_student->player()->keyActions())
        menu->insertAction(csv, a);
    menu->insertSeparator(csv);
    leave->setEnabled(false);
    m_leaveStudentAction = leave;
}

QByteArray MainWindow::workbenchState() const {
    return m_studentOn ? m_workbenchState : saveState();
}

void MainWindow::fitToScreen(const QRect& available) {
    QRect area = available;
    if (area.isEmpty()) {
        const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
        if (!s)
            return;
        area = s->availableGeometry();
    }
    // The frame the window manager adds (none under Xvfb) comes off the size.
    const QSize frame = frameGeometry().size() - geometry().size();
    const QSize most = area.size() - frame;
    if (width() > most.width() || height() > most.height())
        resize(std::min(width(), most.width()), std::min(height(), most.height()));
    QRect g = frameGeometry();
    if (!area.contains(g)) {
        g.moveLeft(std::clamp(g.left(), area.left(), std::max(area.left(), area.right() - g.width() + 1)));
        g.moveTop(std::clamp(g.top(), area.top(), std::max(area.top(), area.bottom() - g.height() + 1)));
        move(g.topLeft());
    }
}

// The workbench's menus and actions: hidden and without shortcuts in student mode, so that
// nothing but the lesson changes the hand. The View, Student and Help menus stay.
void MainWindow::setWorkbenchReachable(bool on) {
    if (on) {
        for (const GatedAction& g : m_gated) {
            g.action->setShortcuts(g.shortcuts);
            g.action->setEnabled(g.enabled);
        }
        m_gated.clear();
        for (QMenu* m : m_hiddenMenus)
            m->menuAction()->setVisible(true);
        m_hiddenMenus.clear();
        for (QAction* a : m_panelActions)
            a->setVisible(true);
        return;
    }
    for (QAction* a : m_panelActions) // the workbench's panels and their layout
        a->setVisible(false);
    QList<QAction*> keep = m_studentActions;
    keep += m_student->player()->keyActions();
    QList<QMenu*> kept;
    for (QAction* top : menuBar()->actions()) {
        QMenu* menu = top->menu();
        if (!menu)
            continue;
        const bool student = menu->actions().contains(m_studentModeAction);
        const bool view = menu->title() == tr("&View") || menu->title() == tr("&Help");
        if (student || view) {
            kept << menu;
            continue;
        }
        menu->menuAction()->setVisible(false);
        m_hiddenMenus << menu;
    }
    // Every action of the window outside the kept menus and the student's panel: the hidden
    // menus', the docks', the dock panels' buttons.
    for (QAction* a : findChildren<QAction*>()) {
        if (keep.contains(a) || a->menu())
            continue;
        bool inKeptMenu = false;
        for (QMenu* m : kept)
            inKeptMenu = inKeptMenu || m->actions().contains(a);
        for (QToolBar* bar : findChildren<QToolBar*>())
            inKeptMenu = inKeptMenu || bar->actions().contains(a);
        if (inKeptMenu)
            continue;
        m_gated.push_back({a, a->shortcuts(), a->isEnabled()});
        a->setShortcuts({});
        a->setEnabled(false);
    }
}

// The student's pane instead of the workbench's panel, fields, transport and status, and the
// Student menu's toggle and Leave entry to match.
void MainWindow::setStudentLayout(bool student) {
    m_studentOn = student;
    {
        const QSignalBlocker block(m_studentModeAction);
        m_studentModeAction->setChecked(student);
    }
    m_leaveStudentAction->setEnabled(student);
    for (QWidget* w : {m_panelBox, m_fieldsBox, m_transportBar, m_infoBox,
                       static_cast<QWidget*>(m_poseStatus)})
        w->setVisible(!student);
    m_studentPane->setVisible(student);
    setClassResultsReachable(this, !student);
}

void MainWindow::enterStudentMode() {
    if (m_studentOn)
        return;
    setStudentLayout(true);
    m_workbenchState = saveState();
    m_workbenchSplit = m_split->sizes();
    m_workbenchPose = m_session->pose();
    m_workbenchProfile = m_session->profile();
    m_workbenchRaw = m_authoring->rawText();
    m_authoring->history()->setPaused(true); // a lesson's poses are not the instructor's steps

    m_session->pause();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        dock->hide();
    setWorkbenchReachable(false);
    m_hotkeys->setEnabled(false);
    statusBar()->clearMessage();
    const int total = std::max(1, m_split->width());
    m_split->setSizes({0, total - kStudentPaneWidth, kStudentPaneWidth});
    m_session->changePose(relaxedRestPose(), paperProfile(), tr("Student mode"));
    fitToScreen();
    m_view->setViewPreset(m_view->appearance().view, m_view->neutralBounds());
    m_student->setFocus();
}

void MainWindow::leaveStudentMode() {
    if (!m_studentOn)
        return;
    m_student->showLessons(); // stops a lesson (its answers are saved)
    m_view->setTargetPose({});
    setStudentLayout(false);
    restoreState(m_workbenchState);
    m_split->setSizes(m_workbenchSplit);
    setWorkbenchReachable(true);
    m_hotkeys->setEnabled(true);
    m_session->changePose(m_workbenchPose, m_workbenchProfile, tr("Leave student mode"));
    m_authoring->setRawText(m_workbenchRaw);
    m_authoring->history()->setPaused(false);
    showPoseStatus();
}

// The letters pose the hand while a reproduce question waits, with the keyboard on the hand.
void MainWindow::updateStudentHandInput() {
    if (!m_studentOn)
        return;
    const bool on = m_student->lessonSession()->lettersPoseTheHand();
    m_hotkeys->setEnabled(on);
    if (on) {
        m_authoring->clearRaw();
        m_viewContainer->setFocus();
    }
}

Status MainWindow::startStudent(const QString& name, const QString& lessonFile) {
    enterStudentMode();
    if (Status s = m_student->selectOrAddStudent(name); !s)
        return s;
    if (!lessonFile.isEmpty())
        m_student->startLesson(lessonFile);
    return Ok{};
}

} // namespace hc

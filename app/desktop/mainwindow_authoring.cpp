// MainWindow: the keyboard-authoring parts (kept apart from the library, code and transport
// wiring of mainwindow.cpp): the hand-configuration and DOF docks, the letter hotkeys, the
// Edit (undo, copy, paste), Pose and Help menus, the permanent pose status, proportions.
#include "mainwindow.h"

#include "dofpanel.h"
#include "handconfigdock.h"
#include "hotkeys.h"
#include "joint_limits.h"
#include "keyboardreference.h"
#include "qtext.h"

#include <QAction>
#include <QClipboard>
#include <QFile>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QWindow>

#include <cmath>

namespace hc {

void MainWindow::buildAuthoring() {
    m_authoring = new Authoring(m_session, this);
    m_proportions = HandProportions::load();
    if (!m_proportions.isStandard())
        m_view->setHandModel(m_proportions.toModel());

    m_configDock = new HandConfigDock(m_authoring, this);
    addDockWidget(Qt::RightDockWidgetArea, m_configDock);
    m_dofPanel = new DofPanel(m_session, m_view->handModel().bendOrder(), this);
    addDockWidget(Qt::RightDockWidgetArea, m_dofPanel);

    // The letters pose the hand where no text is typed: the view and the authoring docks.
    m_hotkeys = new HotkeyFilter(m_authoring, this);
    const QList<QObject*> targets = {m_viewContainer,        m_view->window(), m_configDock,
                                     m_configDock->widget(), m_dofPanel,       m_dofPanel->tree()};
    for (QObject* target : targets)
        m_hotkeys->watch(target);

    m_poseStatus = new QLabel(this);
    m_poseStatus->setTextFormat(Qt::PlainText);
    statusBar()->addPermanentWidget(m_poseStatus);
    connect(m_session, &Session::anglesChanged, this, &MainWindow::showPoseStatus);
    connect(m_authoring, &Authoring::messageChanged, this, &MainWindow::showAuthoringMessage);

    m_poseFile = qEnvironmentVariable("HANDCODE_POSE_FILE");
    if (!m_poseFile.isEmpty())
        connect(m_session, &Session::poseChanged, this, &MainWindow::writePoseFile);
    showPoseStatus();
}

void MainWindow::buildEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QUndoStack* stack = m_authoring->undoStack();
    QAction* undo = stack->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = stack->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* copy = edit->addAction(tr("&Copy code"), this, &MainWindow::copyCode);
    copy->setShortcut(QKeySequence::Copy);
    QAction* paste = edit->addAction(tr("&Paste and execute code"), this, [this] { pasteCode(); });
    paste->setShortcut(QKeySequence::Paste);
}

void MainWindow::buildAuthoringMenus() {
    QMenu* pose = menuBar()->addMenu(tr("&Pose"));
    for (QAction* a : m_configDock->poseActions()) {
        if (a)
            pose->addAction(a);
        else
            pose->addSeparator();
    }
    pose->addSeparator();
    pose->addAction(tr("Hand &proportions\u2026"), this, [this] {
        ProportionsDialog dialog(m_proportions, this);
        if (dialog.exec() == QDialog::Accepted)
            setProportions(dialog.proportions());
    });
    pose->addSeparator();
    pose->addAction(m_configDock->toggleViewAction());
    pose->addAction(m_dofPanel->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard reference"), this, [this] {
        KeyboardReference reference(m_view->handModel().bendOrder(), this);
        reference.exec();
    });
}

void MainWindow::setProportions(const HandProportions& proportions, bool save) {
    m_proportions = proportions;
    m_view->setHandModel(proportions.toModel());
    if (save)
        proportions.save();
}

void MainWindow::copyCode() {
    const QString code = m_authoring->compactCode();
    QGuiApplication::clipboard()->setText(code);
    statusBar()->showMessage(code.isEmpty() ? tr("Copied the neutral pose (an empty code)")
                                            : tr("Copied %1").arg(code),
                             4000);
}

bool MainWindow::pasteCode() {
    const QString text = QGuiApplication::clipboard()->text().trimmed();
    if (!m_authoring->executeCode(text))
        return false;
    m_authoring->clearRaw();
    return true;
}

QString MainWindow::poseStatusText() const {
    return m_poseStatus->text();
}

// Always on screen: the code, the profile, and every joint past its range, by how much.
void MainWindow::showPoseStatus() {
    const PoseVector shown = m_session->shownPose();
    const std::string code = compact(shown);
    QString text = tr("Code: %1   Profile: %2")
                       .arg(code.empty() ? tr("(neutral)") : QString::fromStdString(code),
                            QString::fromStdString(m_session->profile().name));
    const auto violations = checkLimits(m_session->angles(), m_view->handModel().bendOrder());
    if (violations.empty()) {
        text += tr("   Within range");
    } else {
        QStringList parts;
        for (const LimitViolation& v : violations) {
            const double excess =
                v.value > v.range.max ? v.value - v.range.max : v.value - v.range.min;
            parts << tr("%1 %2%3\u00b0 past %4")
                         .arg(QLatin1Char(dofInfo(v.dof).letter))
                         .arg(excess > 0 ? QStringLiteral("+") : QString())
                         .arg(QString::number(excess, 'g', 4))
                         .arg(qstr(v.range.joint));
        }
        text += tr("   Past range: %1").arg(parts.join(QStringLiteral(", ")));
    }
    m_poseStatus->setText(text);
    // Setting a style sheet re-polishes the label even when it is the same one: only on change.
    const QString style = violations.empty() ? QString() : QStringLiteral("color: #c0392b;");
    if (m_poseStatus->styleSheet() != style)
        m_poseStatus->setStyleSheet(style);
}

void MainWindow::showAuthoringMessage() {
    const QString message =
        m_authoring->error().isEmpty() ? m_authoring->notice() : m_authoring->error();
    if (!message.isEmpty())
        statusBar()->showMessage(message, 8000);
}

void MainWindow::writePoseFile() {
    QFile file(m_poseFile);
    if (file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        file.write(m_authoring->compactCode().toUtf8() + '\n');
}

} // namespace hc

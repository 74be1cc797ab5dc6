// Keyboard authoring in the real window, driven with synthetic key events (QTest) under Xvfb:
// letters typed on the 3D view or the authoring docks pose the hand, letters typed into any
// text field do not, the dock's actions execute / add / reset, the Edit menu names the step
// it undoes, codes copy and paste as text, and a rescaled hand keeps the pose.
#include "gui_fixture.h"

#include "dofpanel.h"
#include "handconfigdock.h"
#include "librarypanel.h"
#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QStatusBar>
#include <QTest>
#include <QTreeWidget>

namespace hc {
namespace {

constexpr const char* kVictoryRaw =
    "SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahL";
constexpr const char* kVictory = "a4b3c3DhLm4n9o6pq5r9s6T";

using test::poseOf;

class AuthoringWindow : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        ASSERT_TRUE(m_dir.isValid());
        m_window = std::make_unique<MainWindow>();
        const Status s =
            m_window->openLibrary(m_dir.filePath(QStringLiteral("lib.sqlite")).toStdString());
        ASSERT_TRUE(s) << s.error().describe();
        m_window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
    }
    MainWindow& w() { return *m_window; }
    HandConfigDock& dock() { return *m_window->configDock(); }
    // The Edit menu's action whose text starts with `prefix`.
    QAction* editAction(const QString& prefix) {
        for (QAction* menu : w().menuBar()->actions())
            if (menu->menu() && menu->text() == QStringLiteral("&Edit"))
                for (QAction* a : menu->menu()->actions())
                    if (a->text().startsWith(prefix))
                        return a;
        return nullptr;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(AuthoringWindow, VictoryKeystrokesOnTheViewGiveTheCompactCodeAndThePose) {
    QTest::keyClicks(w().viewContainer(), QString::fromLatin1(kVictoryRaw));
    EXPECT_EQ(dock().compactField()->text(), QString::fromLatin1(kVictory));
    EXPECT_EQ(dock().rawField()->text(), QString::fromLatin1(kVictoryRaw));
    EXPECT_EQ(w().view()->pose(), poseOf(kVictory));
    EXPECT_TRUE(w().poseStatusText().contains(QString::fromLatin1(kVictory)));
}

TEST_F(AuthoringWindow, KeyRepeatEventsEachTakeAStep) {
    for (int i = 0; i < 5; ++i) {
        QKeyEvent press(QEvent::KeyPress, Qt::Key_E, Qt::NoModifier, QStringLiteral("e"),
                        /*autorep=*/i > 0);
        QApplication::sendEvent(w().viewContainer(), &press);
    }
    EXPECT_EQ(w().view()->pose(), poseOf("e5"));
}

TEST_F(AuthoringWindow, LettersOnTheNativeViewWindowAndTheDocksPoseTheHand) {
    QTest::keyClick(w().view()->window(), Qt::Key_A);
    QTest::keyClick(dock().widget(), Qt::Key_B);
    QTest::keyClick(w().dofPanel()->tree(), Qt::Key_C);
    EXPECT_EQ(w().view()->pose(), poseOf("abc"));
}

TEST_F(AuthoringWindow, TypingIntoAnyTextFieldLeavesTheHandAlone) {
    QTest::keyClicks(w().viewContainer(), QStringLiteral("ab"));
    const PoseVector before = w().view()->pose();
    const auto fields = w().findChildren<QLineEdit*>();
    ASSERT_GE(fields.size(), 6); // code, spell, search, keys, code and ASL of the dock
    for (QLineEdit* field : fields) {
        if (!field->isVisible() || !field->isEnabled())
            continue;
        QTest::keyClicks(field, QStringLiteral("hello"));
        EXPECT_EQ(w().view()->pose(), before) << field->placeholderText().toStdString();
    }
    EXPECT_TRUE(w().libraryPanel()->searchField()->text().contains(QStringLiteral("hello")));
}

TEST_F(AuthoringWindow, NoActionIsBoundToAPlainLetterOrDigit) {
    for (QAction* a : w().findChildren<QAction*>())
        for (const QKeySequence& k : a->shortcuts()) {
            if (k.isEmpty())
                continue;
            const QKeyCombination c = k[0];
            const bool plain = c.keyboardModifiers() == Qt::NoModifier ||
                               c.keyboardModifiers() == Qt::ShiftModifier;
            const bool letterOrDigit = (c.key() >= Qt::Key_A && c.key() <= Qt::Key_Z) ||
                                       (c.key() >= Qt::Key_0 && c.key() <= Qt::Key_9);
            EXPECT_FALSE(plain && letterOrDigit) << a->text().toStdString();
        }
}

TEST_F(AuthoringWindow, DockActionsExecuteAddAndReset) {
    dock().compactField()->setText(QStringLiteral("a3b2"));
    dock().executeAction()->trigger();
    EXPECT_EQ(w().view()->pose(), poseOf("a3b2"));

    dock().compactField()->setText(QStringLiteral("c"));
    dock().addAction()->trigger();
    EXPECT_EQ(w().view()->pose(), poseOf("a3b2c"));
    EXPECT_EQ(dock().compactField()->text(), QStringLiteral("a3b2c"));

    dock().aslField()->setText(QStringLiteral("B"));
    dock().executeAslAction()->trigger();
    EXPECT_EQ(w().view()->pose(), *builtinAslResolver()("B"));

    dock().compactField()->setText(QStringLiteral("a3!"));
    dock().executeAction()->trigger();
    EXPECT_EQ(w().view()->pose(), *builtinAslResolver()("B"));
    EXPECT_TRUE(dock().errorText().startsWith(QStringLiteral("column 3")));

    dock().resetAction()->trigger();
    EXPECT_EQ(w().view()->pose(), neutralPose());
    EXPECT_TRUE(dock().compactField()->text().isEmpty());
}

TEST_F(AuthoringWindow, CompactActionFoldsTheKeystrokesIntoTheCode) {
    for (const char* c = kVictoryRaw; *c; ++c)
        ASSERT_TRUE(w().authoring()->keystroke(*c)) << *c;
    EXPECT_EQ(dock().rawField()->text(), QString::fromLatin1(kVictoryRaw));
    EXPECT_EQ(dock().compactField()->text(), QString::fromLatin1(kVictory)); // as they are typed
    // Compact has a visible effect: the keys fold into the code, and it says so
    dock().compactAction()->trigger();
    EXPECT_TRUE(dock().rawField()->text().isEmpty());
    EXPECT_EQ(dock().compactField()->text(), QString::fromLatin1(kVictory));
    EXPECT_TRUE(w().authoring()->notice().startsWith(
        QStringLiteral("Compacted %1 keystrokes into %2").arg(qstrlen(kVictoryRaw)).arg(kVictory)))
        << w().authoring()->notice().toStdString();
    EXPECT_EQ(w().statusBar()->currentMessage(), w().authoring()->notice());
    dock().rawField()->setText(QString::fromLatin1(kVictoryRaw));
    dock().clearRawAction()->trigger();
    EXPECT_TRUE(dock().rawField()->text().isEmpty());
    dock().clearCompactAction()->trigger();
    EXPECT_TRUE(dock().compactField()->text().isEmpty());
}

TEST_F(AuthoringWindow, EditMenuNamesTheStepItUndoesAndRedoes) {
    QAction* undo = editAction(QStringLiteral("&Undo"));
    QAction* redo = editAction(QStringLiteral("&Redo"));
    ASSERT_TRUE(undo && redo);
    EXPECT_FALSE(undo->isEnabled());
    QTest::keyClicks(w().viewContainer(), QStringLiteral("e"));
    EXPECT_EQ(undo->text(), QStringLiteral("&Undo 'e'"));
    dock().compactField()->setText(QString::fromLatin1(kVictory));
    dock().executeAction()->trigger();
    EXPECT_EQ(undo->text(), QStringLiteral("&Undo execute a4b3c3DhLm4n9o6\u2026"));

    undo->trigger();
    EXPECT_EQ(w().view()->pose(), poseOf("e"));
    EXPECT_EQ(redo->text(), QStringLiteral("&Redo execute a4b3c3DhLm4n9o6\u2026"));
    redo->trigger();
    EXPECT_EQ(w().view()->pose(), poseOf(kVictory));
    EXPECT_EQ(undo->shortcut(), QKeySequence(QKeySequence::Undo));
}

TEST_F(AuthoringWindow, CopyGivesTheCodeAndPasteExecutesIt) {
    QTest::keyClicks(w().viewContainer(), QStringLiteral("aab"));
    w().copyCode();
    EXPECT_EQ(QGuiApplication::clipboard()->text(), QStringLiteral("a2b"));
    QGuiApplication::clipboard()->setText(QStringLiteral(" c3 d "));
    EXPECT_TRUE(w().pasteCode());
    EXPECT_EQ(w().view()->pose(), poseOf("c3d"));
    QGuiApplication::clipboard()->setText(QStringLiteral("not a code!"));
    EXPECT_FALSE(w().pasteCode());
    EXPECT_EQ(w().view()->pose(), poseOf("c3d"));
}

TEST_F(AuthoringWindow, StatusBarNamesJointsPastTheirRange) {
    dock().compactField()->setText(QStringLiteral("u6")); // wrist roll 120, range -90..90
    dock().executeAction()->trigger();
    EXPECT_TRUE(w().poseStatusText().contains(QStringLiteral("u +30\u00b0 past")))
        << w().poseStatusText().toStdString();
    EXPECT_TRUE(w().dofPanel()->isMarkedOutOfRange(kWristRollDof));
    EXPECT_FALSE(w().dofPanel()->isMarkedOutOfRange(0));
    EXPECT_TRUE(w().dofPanel()->valueText(kWristRollDof).startsWith(QStringLiteral("+6")));
}

// The panel touches only the rows whose values changed: every row must still end up right, the
// out-of-range mark must go again, and the value column must stay wide enough for any value.
TEST_F(AuthoringWindow, DofPanelFollowsEveryKeyAndClearsItsMarks) {
    const DofPanel& panel = *w().dofPanel();
    QTest::keyClicks(w().viewContainer(), QStringLiteral("uuuuuue"));
    EXPECT_TRUE(panel.isMarkedOutOfRange(kWristRollDof));
    EXPECT_TRUE(panel.valueText(kWristRollDof).startsWith(QStringLiteral("+6")));
    EXPECT_TRUE(w().poseStatusText().contains(QStringLiteral("Past range")));
    QTest::keyClicks(w().viewContainer(), QStringLiteral("UUUUUU"));
    EXPECT_FALSE(panel.isMarkedOutOfRange(kWristRollDof));
    EXPECT_EQ(panel.valueText(kWristRollDof), QStringLiteral("0"));
    EXPECT_TRUE(w().poseStatusText().contains(QStringLiteral("Within range")));
    const int e = dofIndex('e');
    const QString paper = panel.valueText(e);
    EXPECT_TRUE(paper.startsWith(QStringLiteral("+1  ("))) << paper.toStdString();
    dock().refineAction()->trigger(); // e1 becomes e5: same angle, other steps
    EXPECT_TRUE(panel.valueText(e).startsWith(QStringLiteral("+5  ("))) << paper.toStdString();
    // The angle is the same.
    EXPECT_EQ(panel.valueText(e).mid(panel.valueText(e).indexOf('(')),
              paper.mid(paper.indexOf('(')));
    // A value wider than any the column was sized for still fits: the column widens.
    QTreeWidget* tree = w().dofPanel()->tree();
    const int before = tree->columnWidth(2);
    dock().compactField()->setText(QStringLiteral("u999"));
    dock().executeAction()->trigger();
    const QString wide = panel.valueText(kWristRollDof);
    EXPECT_TRUE(wide.startsWith(QStringLiteral("+999"))) << wide.toStdString();
    EXPECT_GE(tree->columnWidth(2), tree->fontMetrics().horizontalAdvance(wide));
    EXPECT_GE(tree->columnWidth(2), before);
}

TEST_F(AuthoringWindow, RefineSwitchesProfileAndTheStatusBarSaysSo) {
    QTest::keyClicks(w().viewContainer(), QStringLiteral("e"));
    dock().refineAction()->trigger();
    EXPECT_TRUE(w().poseStatusText().contains(QStringLiteral("Profile: fine")));
    EXPECT_EQ(dock().compactField()->text(), QStringLiteral("e5"));
    EXPECT_EQ(dock().refineAction()->shortcut(), QKeySequence(Qt::Key_F6));
}

TEST_F(AuthoringWindow, RescaledHandKeepsThePoseAndIsSaved) {
    QTest::keyClicks(w().viewContainer(), QStringLiteral("eeefff"));
    const JointAngles before = w().view()->jointAngles();
    HandProportions p;
    p.overall = 1.2;
    p.digit[1] = 1.1;
    w().setProportions(p);
    EXPECT_NEAR(w().view()->handModel().overallScale(), 1.2, 1e-6);
    const int tip = idx(digitJoints(Digit::Index).tip);
    EXPECT_NEAR(w().view()->handModel().boneLength(tip),
                HandModel::standard().boneLength(tip) * 1.2 * 1.1, 1e-3);
    EXPECT_EQ(w().view()->jointAngles(), before);
    EXPECT_EQ(HandProportions::load(), p);
    w().setProportions({});
    EXPECT_TRUE(HandProportions::load().isStandard());
}

} // namespace
} // namespace hc

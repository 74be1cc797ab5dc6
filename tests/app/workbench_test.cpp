// The instructor's workbench as a desktop user expects it (under Xvfb, the real window): one
// current code in every code field, Tab through the Save dialog, every panel back from the
// View menu, Quit last and Ctrl+S saving the work, labels that say what happens, and messages
// in the user's terms (the ASL field, a cut Spell paste).
#include "gui_fixture.h"

#include "authoring.h"
#include "authoringui.h"
#include "entrydialog.h"
#include "handconfigdock.h"
#include "librarypanel.h"
#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUndoStack>

namespace hc {
namespace {

using test::settle;
using test::waitUntil;

class Workbench : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        ASSERT_TRUE(m_dir.isValid());
        m_window = std::make_unique<MainWindow>();
        ASSERT_TRUE(m_window->openLibrary(m_dir.filePath("lib.sqlite").toStdString()).ok());
        m_window->authoringUi()->setPromptOnClose(false);
        m_window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
    }
    void TearDown() override {
        if (m_window)
            m_window->close();
    }
    MainWindow& w() { return *m_window; }
    QMenu* menu(const QString& title) {
        for (QAction* a : w().menuBar()->actions())
            if (a->menu() && a->text() == title)
                return a->menu();
        return nullptr;
    }
    // Both code fields show the code of what the hand shows.
    void expectOneCode(const char* after) {
        const QString shown = QString::fromStdString(compact(w().session()->shownPose()));
        EXPECT_EQ(w().codeText(), shown) << after;
        EXPECT_EQ(w().configDock()->compactField()->text(), shown) << after;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(Workbench, TheCodeFieldsAgreeAfterKeysEntriesSpellingAndUndo) {
    QTest::keyClicks(w().viewContainer(), QStringLiteral("eeeff"));
    expectOneCode("keys");
    EXPECT_EQ(w().codeText(), "e3f2");
    ASSERT_TRUE(w().libraryPanel()->selectEntry(QStringLiteral("B")));
    settle(50);
    expectOneCode("an entry");
    ASSERT_TRUE(w().spell(QStringLiteral("DR")));
    for (double t : {0.3, 0.8, 1.2}) {
        w().session()->pause();
        w().session()->seek(t);
        settle(20);
        expectOneCode("spelling");
    }
    w().session()->player()->clear();
    w().authoring()->undoStack()->undo();
    settle(20);
    expectOneCode("undo");
    // A code being typed is left alone until Enter.
    QLineEdit* code = w().findChild<QLineEdit*>();
    for (QLineEdit* e : w().findChildren<QLineEdit*>())
        if (e->placeholderText().startsWith("type a hand code"))
            code = e;
    w().activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w()));
    code->setFocus();
    code->selectAll();
    QTest::keyClicks(code, QStringLiteral("a4"));
    ASSERT_TRUE(w().authoring()->keystroke('q')); // the hand moves meanwhile
    EXPECT_EQ(code->text(), "a4");
    QTest::keyClick(code, Qt::Key_Return);
    expectOneCode("Enter");
    EXPECT_EQ(w().codeText(), "a4");
}

TEST_F(Workbench, TabMovesOnFromTheSaveDialogsDescription) {
    EntryDialog dialog(&w());
    dialog.show();
    dialog.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&dialog));
    dialog.notesField()->setFocus();
    QTest::keyClicks(dialog.notesField(), QStringLiteral("Two fingers up"));
    QTest::keyClick(dialog.notesField(), Qt::Key_Tab);
    EXPECT_TRUE(dialog.tagsField()->hasFocus());
    EXPECT_EQ(dialog.notesField()->toPlainText(), "Two fingers up");
    QTest::keyClicks(dialog.tagsField(), QStringLiteral("lesson1"));
    EXPECT_EQ(dialog.tagsField()->text(), "lesson1");
    dialog.reject();
}

TEST_F(Workbench, TheViewMenuBringsBackEveryClosedPanel) {
    QMenu* view = menu("&View");
    ASSERT_TRUE(view);
    int panels = 0;
    for (QDockWidget* dock : w().findChildren<QDockWidget*>()) {
        QAction* entry = nullptr;
        for (QAction* a : view->actions())
            if (a == dock->toggleViewAction())
                entry = a;
        ASSERT_TRUE(entry) << dock->windowTitle().toStdString() << " is not in the View menu";
        ++panels;
        EXPECT_TRUE(entry->isCheckable());
        EXPECT_TRUE(entry->isChecked());
        dock->close();
        EXPECT_FALSE(entry->isChecked());
        entry->trigger();
        EXPECT_TRUE(dock->isVisible()) << dock->windowTitle().toStdString();
    }
    EXPECT_GE(panels, 4);
    // Reset layout: a floating, closed panel is docked and shown again
    QDockWidget* dof = w().findChildren<QDockWidget*>().at(1);
    dof->setFloating(true);
    dof->close();
    QAction* reset = nullptr;
    for (QAction* a : view->actions())
        if (a->text() == "&Reset layout")
            reset = a;
    ASSERT_TRUE(reset);
    reset->trigger();
    EXPECT_TRUE(dof->isVisible());
    EXPECT_FALSE(dof->isFloating());
}

TEST_F(Workbench, FileMenuEndsWithQuitAndCtrlSSavesTheWork) {
    QMenu* file = menu("&File");
    ASSERT_TRUE(file);
    EXPECT_EQ(file->actions().back()->text(), "&Quit");
    std::map<QString, QString> byKey;
    for (QAction* a : w().findChildren<QAction*>())
        if (!a->shortcut().isEmpty())
            byKey[a->shortcut().toString()] = a->text();
    EXPECT_EQ(byKey["Ctrl+S"], "Save to &library...");
    EXPECT_EQ(byKey["Ctrl+Shift+S"], "&Save bookmarks...");
}

TEST_F(Workbench, LabelsSayWhatHappens) {
    QDockWidget* timeline = nullptr;
    for (QDockWidget* d : w().findChildren<QDockWidget*>())
        if (d->windowTitle().startsWith("Timeline"))
            timeline = d;
    ASSERT_TRUE(timeline);
    settle(20);
    EXPECT_TRUE(timeline->windowTitle().contains("new animation")) << timeline->windowTitle().toStdString();
    EXPECT_TRUE(timeline->windowTitle().endsWith("0 keys")) << timeline->windowTitle().toStdString();
    QComboBox* modes = nullptr;
    for (QComboBox* c : timeline->findChildren<QComboBox*>())
        if (c->count() == 4)
            modes = c;
    ASSERT_TRUE(modes);
    EXPECT_EQ(modes->currentText(), "Ease in and out"); // the default: not "Flat"
    for (int i = 0; i < modes->count(); ++i)
        EXPECT_FALSE(modes->itemData(i, Qt::ToolTipRole).toString().isEmpty()) << i;
}

TEST_F(Workbench, MessagesQuoteWhatTheUserTyped) {
    HandConfigDock* dock = w().configDock();
    dock->aslField()->setText(QStringLiteral("Flibbertigibbet"));
    dock->executeAslAction()->trigger();
    const QString error = dock->errorText();
    EXPECT_TRUE(error.contains("\u201cFlibbertigibbet\u201d")) << error.toStdString();
    EXPECT_FALSE(error.contains("0Flibbertigibbet0")) << error.toStdString();
    EXPECT_FALSE(error.contains("reference")) << error.toStdString();

    const QString paste = QString(10000, QChar('a'));
    ASSERT_TRUE(w().spell(paste));
    EXPECT_EQ(w().session()->spelling()->letters.size(), std::size_t(kMaxTypedSpellCharacters));
    const QString notice = w().spellError();
    EXPECT_TRUE(notice.contains("first 200 characters (of 10000)")) << notice.toStdString();
    EXPECT_TRUE(w().statusBar()->currentMessage().contains("Cut to its first 200"));
}

} // namespace
} // namespace hc

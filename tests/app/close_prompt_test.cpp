// The unsaved-changes prompt when the main window closes, answered like a user would (the real
// QMessageBox, file dialog and save-to-library dialog, under Xvfb): Cancel keeps the window
// and the work, Discard closes, Save saves the bookmarks and the keys and then closes.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "entrydialog.h"
#include "mainwindow.h"

#include "motion.h"

#include <QFile>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTest>

namespace hc {
namespace {

using test::ModalDriver;

using test::poseOf;

// Names the entry in the save-to-library dialog and saves it.
ModalDriver::Answer saveEntryAs(const QString& name) {
    return [name](QWidget* w) {
        auto* d = qobject_cast<EntryDialog*>(w);
        if (!d) {
            w->close();
            return;
        }
        d->nameField()->setText(name);
        d->accept();
    };
}

class ClosePrompt : public test::WindowTest {
protected:
    ClosePrompt() : WindowTest(true) {}
    void SetUp() override {
        WindowTest::SetUp();
        if (!windowOpen())
            return;
        // given a bookmark and two keys at 12 fps, smooth, none of them saved
        authoring()->bookmarks()->insert(-1, {QStringLiteral("a4b3"), true});
        ASSERT_TRUE(authoring()->setKey(0, poseOf("a4b3")));
        ASSERT_TRUE(authoring()->setKey(24, poseOf("Ah2PT3")));
        ASSERT_TRUE(authoring()->setFps(12));
        authoring()->setInterpolation(Interpolation::Smooth);
        ASSERT_TRUE(ui()->hasUnsavedChanges());
    }
    void TearDown() override {
        if (m_window)
            ui()->setPromptOnClose(false);
    }
    AnimationAuthoring* authoring() const { return ui()->authoring(); }
};

TEST_F(ClosePrompt, CancelKeepsTheWindowAndTheWork) {
    const Animation before = authoring()->animation();
    ModalDriver driver({ModalDriver::press(QMessageBox::Cancel)});
    EXPECT_FALSE(m_window->close());
    ASSERT_EQ(driver.seen().size(), 1u);
    EXPECT_EQ(driver.seen()[0].title, QStringLiteral("Unsaved changes"));
    EXPECT_TRUE(m_window->isVisible());
    EXPECT_EQ(authoring()->bookmarks()->count(), 1);
    EXPECT_EQ(authoring()->animation(), before);
    EXPECT_TRUE(ui()->hasUnsavedChanges());
}

TEST_F(ClosePrompt, DiscardCloses) {
    ModalDriver driver({ModalDriver::press(QMessageBox::Discard)});
    EXPECT_TRUE(m_window->close());
    EXPECT_EQ(driver.seen().size(), 1u);
    EXPECT_EQ(driver.unexpected(), 0);
    EXPECT_FALSE(m_window->isVisible());
}

TEST_F(ClosePrompt, SaveSavesTheBookmarksAndTheKeysThenCloses) {
    const QString marks = file("on-close.txt");
    const Animation authored = authoring()->animation();
    ModalDriver driver({ModalDriver::press(QMessageBox::Save), ModalDriver::chooseFile(marks),
                        saveEntryAs(QStringLiteral("Saved on close"))});
    EXPECT_TRUE(m_window->close());
    EXPECT_EQ(driver.pending(), 0u);
    EXPECT_EQ(driver.unexpected(), 0);
    EXPECT_FALSE(m_window->isVisible());
    // the bookmarks are in the file
    QFile f(marks);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("a4b3\n"));
    // and the keys, with their fps and interpolation, are in the library
    auto entry = m_window->session()->library()->find("Saved on close");
    ASSERT_TRUE(entry && entry->has_value());
    auto motion = parseMotion((*entry)->code);
    ASSERT_TRUE(motion && motion->isAnimation()) << (*entry)->code;
    EXPECT_EQ(motion->animation(), authored);
    EXPECT_EQ(motion->animation().fps(), 12);
    EXPECT_EQ(motion->animation().interpolation(), Interpolation::Smooth);
    EXPECT_FALSE(ui()->hasUnsavedChanges());
}

TEST_F(ClosePrompt, SaveThenCancellingTheFileDialogKeepsTheWindow) {
    ModalDriver driver({ModalDriver::press(QMessageBox::Save),
                        [](QWidget* w) { w->close(); }}); // the file dialog: cancelled
    EXPECT_FALSE(m_window->close());
    EXPECT_EQ(driver.seen().size(), 2u);
    EXPECT_TRUE(m_window->isVisible());
    EXPECT_TRUE(ui()->hasUnsavedChanges());
}

TEST_F(ClosePrompt, NothingUnsavedClosesWithoutAsking) {
    ModalDriver driver({});
    authoring()->bookmarks()->markSaved();
    authoring()->markSaved();
    EXPECT_TRUE(m_window->close());
    EXPECT_TRUE(driver.seen().empty());
}

} // namespace
} // namespace hc

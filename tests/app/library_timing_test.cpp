// An animation's fps and interpolation survive the library, through the desktop's own
// controls (the timeline dock, File > Save to library, Edit selected entry, choosing the entry
// to play it) and through an export read back by another library.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "entrydialog.h"
#include "libraryimport.h"
#include "librarypanel.h"
#include "mainwindow.h"
#include "timelinedock.h"

#include "animation_text.h"
#include "library_format.h"
#include "motion.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QRadioButton>
#include <QTemporaryDir>
#include <QTest>

namespace hc {
namespace {

using test::ModalDriver;

using test::poseOf;

class LibraryTiming : public test::WindowTest {
protected:
    // Saves `authored` to the library as the gesture "Timed wave".
    void saveTimedWave(const Animation& authored) {
        db::Entry e;
        e.name = "Timed wave";
        e.category = db::Category::Gesture;
        e.code = AnimationAuthoring::libraryCode(authored);
        ASSERT_TRUE(ui()->saveEntry(e));
    }
    AnimationAuthoring* authoring() const { return ui()->authoring(); }
    TimelineDock* dock() const { return ui()->timelineDock(); }
    QAction* action(const QString& text) const {
        for (QAction* a : m_window->findChildren<QAction*>())
            if (a->text() == text)
                return a;
        return nullptr;
    }
    // Keys two poses and sets 24 fps, smooth, with the dock's own controls.
    void authorTwoPoses() {
        ASSERT_TRUE(authoring()->setKey(0, poseOf("a4b3c3DhLm4n9o6pq5r9s6T")));
        ASSERT_TRUE(authoring()->setKey(24, poseOf("Ah2PT3")));
        QDoubleSpinBox* fps = dock()->fpsBox();
        fps->setFocus();
        fps->selectAll();
        QTest::keyClicks(fps, QStringLiteral("24"));
        QTest::keyClick(fps, Qt::Key_Return);
        QComboBox* mode = dock()->interpolationBox();
        mode->setCurrentIndex(mode->findData(int(Interpolation::Smooth)));
        ASSERT_EQ(authoring()->animation().fps(), 24);
        ASSERT_EQ(authoring()->animation().interpolation(), Interpolation::Smooth);
    }
};

TEST_F(LibraryTiming, SavedThroughTheMenuAndEditedAgainTheAnimationKeepsItsTiming) {
    authorTwoPoses();
    const Animation authored = authoring()->animation();
    // when saved with File > Save to library (the dialog says what it saves)
    QString label;
    ModalDriver driver({[&label](QWidget* w) {
        auto* d = qobject_cast<EntryDialog*>(w);
        ASSERT_TRUE(d);
        for (QRadioButton* b : d->findChildren<QRadioButton*>())
            if (b->isChecked())
                label = b->text();
        d->nameField()->setText(QStringLiteral("Timed wave"));
        d->accept();
    }});
    QAction* save = action(QStringLiteral("Save to &library..."));
    ASSERT_TRUE(save);
    save->trigger();
    EXPECT_EQ(driver.unexpected(), 0);
    EXPECT_TRUE(label.contains(QStringLiteral("fps=24 interpolation=smooth")))
        << label.toStdString();
    EXPECT_FALSE(authoring()->isModified());
    // and opened for editing after a new animation
    authoring()->newAnimation();
    ASSERT_EQ(authoring()->animation().fps(), kDefaultFps);
    ASSERT_TRUE(m_window->libraryPanel()->selectEntry(QStringLiteral("Timed wave")));
    QAction* edit = action(QStringLiteral("&Edit selected entry"));
    ASSERT_TRUE(edit);
    edit->trigger();
    // then the keys, the fps and the interpolation are back, in the model and in the dock
    EXPECT_EQ(authoring()->animation(), authored);
    EXPECT_EQ(formatAnimation(authoring()->animation()), formatAnimation(authored));
    EXPECT_EQ(dock()->fpsBox()->value(), 24);
    EXPECT_EQ(dock()->interpolationBox()->currentData().toInt(), int(Interpolation::Smooth));
    EXPECT_FALSE(authoring()->isModified());
}

TEST_F(LibraryTiming, ChoosingTheEntryPlaysItAtItsFps) {
    authorTwoPoses();
    const Animation authored = authoring()->animation();
    ASSERT_NO_FATAL_FAILURE(saveTimedWave(authored));
    authoring()->newAnimation();
    // when the entry is chosen in the library panel
    ASSERT_TRUE(m_window->libraryPanel()->selectEntry(QStringLiteral("Timed wave")));
    // then the player has it with its timing: 24 frames at 24 fps last one second
    EXPECT_EQ(m_window->player()->animation(), authored);
    EXPECT_DOUBLE_EQ(m_window->player()->animation().duration(), 1.0);
    // and the code field shows the code of what the hand shows, frame by frame
    EXPECT_EQ(m_window->codeText(), QString::fromStdString(compact(m_window->session()->shownPose())));
}

TEST_F(LibraryTiming, ExportedAndImportedElsewhereItKeepsItsTiming) {
    authorTwoPoses();
    const Animation authored = authoring()->animation();
    ASSERT_NO_FATAL_FAILURE(saveTimedWave(authored));
    auto text = m_window->session()->library()->exportText();
    ASSERT_TRUE(text);
    EXPECT_EQ(text->rfind("# handcode-library 2 ", 0), 0u);
    auto other = db::Library::open(m_dir.filePath(QStringLiteral("other.sqlite")).toStdString());
    ASSERT_TRUE(other);
    db::ImportOptions replace;
    replace.replace = true; // the seeded entries are in both
    auto report = (*other)->importText(*text, "export.tsv", replace);
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    auto found = (*other)->find("Timed wave");
    ASSERT_TRUE(found && found->has_value());
    auto motion = parseMotion((*found)->code);
    ASSERT_TRUE(motion && motion->isAnimation());
    EXPECT_EQ(motion->animation(), authored);
}

TEST_F(LibraryTiming, AnImportWithDuplicatesPointsAtTheBadKeyAfterTheTiming) {
    // given a file with a duplicate name (so the import is rewritten) and a bad key after timing
    const std::string text = "# handcode-library 2 profile=paper\n"
                             "Five\tcustom\ta2\treplaced\n"
                             "Wavy\tgesture\tfps=24 interpolation=smooth 0:e2 12:E2!\tx\n";
    db::Library& lib = *m_window->session()->library();
    ImportPlan plan = ImportPlan::prepare(lib, text, "dups.tsv");
    ASSERT_EQ(plan.duplicates().size(), 1u);
    const db::ImportReport report = plan.run(lib, {{DuplicateChoice::Replace, {}}});
    // then the problem names the '!' where the file has it: line 3, column 52
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 3);
    EXPECT_EQ(report.problems[0].column, 52) << report.problems[0].describe();
}

} // namespace
} // namespace hc

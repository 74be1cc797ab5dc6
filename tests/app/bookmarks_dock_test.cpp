// The bookmarks and timeline docks in the real main window: files round-trip, checked codes
// add up, keyed animations survive the library, refused imports change nothing, and the
// duplicate-name choices do what they say.
#include "gui_fixture.h"

#include "authoringui.h"
#include "bookmarks_text.h"
#include "bookmarksdock.h"
#include "duplicatesdialog.h"
#include "libraryimport.h"
#include "librarypanel.h"
#include "mainwindow.h"
#include "timelinedock.h"
#include "timelinewidget.h"

#include "animation_text.h"
#include "motion.h"

#include <QComboBox>
#include <QFile>
#include <QListWidget>
#include <QStyleOptionViewItem>
#include <QAbstractItemDelegate>
#include <QTemporaryDir>

namespace hc {
namespace {

using test::poseOf;

class BookmarksDockTest : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("lib.sqlite")).toStdString();
        m_window = std::make_unique<MainWindow>();
        const Status s = m_window->openLibrary(m_path);
        ASSERT_TRUE(s) << s.error().describe();
        ui()->setPromptOnClose(false);
    }
    AuthoringUi* ui() const { return m_window->authoringUi(); }
    AnimationAuthoring* authoring() const { return ui()->authoring(); }
    QString file(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }
    static void write(const QString& path, const QByteArray& text) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
    }
    std::string exportText() const {
        auto text = m_window->session()->library()->exportText();
        EXPECT_TRUE(text);
        return text ? *text : std::string();
    }

    QTemporaryDir m_dir;
    std::string m_path;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(BookmarksDockTest, SavedBookmarksLoadBackIntoTheDockInOrder) {
    // given three bookmarks typed into the dock's model
    Bookmarks* b = authoring()->bookmarks();
    b->insert(-1, {QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"), true});
    b->insert(-1, {QStringLiteral("0B0"), false});
    b->insert(-1, {QStringLiteral("Ah2PT3"), false});
    ASSERT_EQ(ui()->bookmarksDock()->list()->count(), 3);
    // when saved and opened again into an emptied list
    const QString path = file("marks.txt");
    ASSERT_TRUE(ui()->saveBookmarks(path));
    b->clear();
    ASSERT_TRUE(ui()->openBookmarks(path));
    // then the same codes are listed in the same order, one code per line in the file
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("a4b3c3DhLm4n9o6pq5r9s6T\n0B0\nAh2PT3\n"));
    QListWidget* list = ui()->bookmarksDock()->list();
    ASSERT_EQ(list->count(), 3);
    EXPECT_EQ(list->item(0)->text(), QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"));
    EXPECT_EQ(list->item(1)->text(), QStringLiteral("0B0"));
    EXPECT_EQ(list->item(2)->text(), QStringLiteral("Ah2PT3"));
    EXPECT_FALSE(b->isModified());
    EXPECT_EQ(ui()->recentFiles().value(0), QFileInfo(path).absoluteFilePath());
}

TEST_F(BookmarksDockTest, NamedBookmarksRoundTripByteForByte) {
    Bookmarks* b = authoring()->bookmarks();
    b->insert(-1, {QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"), false});
    b->insert(-1, {QStringLiteral("Ah2PT3"), false});
    // named from the dock: the list shows the name beside the code, which stays editable
    QListWidget* list = ui()->bookmarksDock()->list();
    list->setCurrentRow(0);
    ASSERT_TRUE(ui()->bookmarksDock()->nameSelected(QStringLiteral("Victory")));
    EXPECT_EQ(b->at(0).name, "Victory");
    EXPECT_EQ(list->item(0)->text(), QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"));
    QStyleOptionViewItem option;
    option.initFrom(list);
    const QSize named = list->itemDelegate()->sizeHint(option, list->model()->index(0, 0));
    const QSize plain = list->itemDelegate()->sizeHint(option, list->model()->index(1, 0));
    EXPECT_GT(named.width(), plain.width()) << "the name is drawn";
    // saved as a comment line a paper reader ignores, and read back
    const QString path = file("named.txt");
    ASSERT_TRUE(ui()->saveBookmarks(path));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray saved = f.readAll();
    f.close();
    EXPECT_EQ(saved, QByteArray("#: Victory\na4b3c3DhLm4n9o6pq5r9s6T\nAh2PT3\n"));
    b->clear();
    ASSERT_TRUE(ui()->openBookmarks(path));
    ASSERT_EQ(b->count(), 2);
    EXPECT_EQ(b->at(0).name, "Victory");
    EXPECT_EQ(b->at(1).name, "");
    const QString again = file("again.txt");
    ASSERT_TRUE(ui()->saveBookmarks(again));
    QFile g(again);
    ASSERT_TRUE(g.open(QIODevice::ReadOnly));
    EXPECT_EQ(g.readAll(), saved);
    // and the name survives an autosave
    const AuthoringState state = ui()->autosave()->capture();
    auto text = formatAuthoringState(state);
    auto back = parseAuthoringState(text);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->bookmarks.front().name, "Victory");
}

TEST_F(BookmarksDockTest, PaperFormatFilesWithCommentsAndSeveralCodesALineOpen) {
    const QString path = file("paper.txt");
    write(path, "# the paper's victory and five\n  a4b3c3DhLm4n9o6pq5r9s6T\tAh2PT3\n\n#end\n");
    ASSERT_TRUE(ui()->openBookmarks(path));
    ASSERT_EQ(authoring()->bookmarks()->count(), 2);
    EXPECT_EQ(authoring()->bookmarks()->at(1).code, QStringLiteral("Ah2PT3"));
}

TEST_F(BookmarksDockTest, ABadBookmarkFileNamesLineAndColumnAndKeepsTheList) {
    authoring()->bookmarks()->insert(-1, {QStringLiteral("a2"), false});
    const QString path = file("bad.txt");
    write(path, "a4b3\n  Ah2 b9!\n");
    const Status s = ui()->openBookmarks(path);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().describe().find("line 2, column 9"), std::string::npos)
        << s.error().describe();
    ASSERT_EQ(authoring()->bookmarks()->count(), 1);
    EXPECT_EQ(authoring()->bookmarks()->at(0).code, QStringLiteral("a2"));
}

TEST_F(BookmarksDockTest, ExecutingTwoCheckedBookmarksPosesTheirSum) {
    Bookmarks* b = authoring()->bookmarks();
    b->insert(-1, {QStringLiteral("a4b3c3"), true});
    b->insert(-1, {QStringLiteral("e9"), false}); // unchecked: left out
    b->insert(-1, {QStringLiteral("A2hu"), true});
    // the user ticks the boxes in the dock's list, as a click would
    QListWidget* list = ui()->bookmarksDock()->list();
    ASSERT_EQ(list->item(0)->checkState(), Qt::Checked);
    ASSERT_TRUE(ui()->bookmarksDock()->executeChecked())
        << ui()->bookmarksDock()->message().toStdString();
    const auto sum = add(poseOf("a4b3c3"), poseOf("A2hu"));
    ASSERT_TRUE(sum);
    EXPECT_EQ(m_window->session()->pose(), *sum);
    EXPECT_EQ(m_window->view()->pose(), *sum);
}

TEST_F(BookmarksDockTest, TickingABoxInTheListChecksTheBookmark) {
    Bookmarks* b = authoring()->bookmarks();
    b->insert(-1, {QStringLiteral("a4"), false});
    ui()->bookmarksDock()->list()->item(0)->setCheckState(Qt::Checked);
    EXPECT_TRUE(b->at(0).checked);
}

TEST_F(BookmarksDockTest, AnExecuteThatLeavesTheRangeIsAnErrorNamingTheBookmark) {
    Bookmarks* b = authoring()->bookmarks();
    b->insert(-1, {QStringLiteral("a999"), true});
    b->insert(-1, {QStringLiteral("a5"), true});
    const PoseVector before = m_window->session()->pose();
    EXPECT_FALSE(ui()->bookmarksDock()->executeChecked());
    EXPECT_TRUE(ui()->bookmarksDock()->message().contains(QStringLiteral("line 2")))
        << ui()->bookmarksDock()->message().toStdString();
    EXPECT_EQ(m_window->session()->pose(), before);
}

TEST_F(BookmarksDockTest, KeyedTwoPoseAnimationSavedToTheLibraryReloadsIdentically) {
    // given two poses keyed from checked bookmarks at frames 0 and 24
    Bookmarks* b = authoring()->bookmarks();
    b->insert(-1, {QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"), true});
    authoring()->setCurrentFrame(0);
    ASSERT_TRUE(ui()->bookmarksDock()->setKeyframe());
    b->setChecked(0, false);
    b->insert(-1, {QStringLiteral("Ah2PT3"), true});
    authoring()->setCurrentFrame(24);
    ASSERT_TRUE(ui()->bookmarksDock()->setKeyframe());
    // at a frame rate and interpolation of its own
    ASSERT_TRUE(authoring()->setFps(12.5));
    authoring()->setInterpolation(Interpolation::Stepped);
    const Animation authored = authoring()->animation();
    ASSERT_EQ(authored.size(), 2u);
    // when saved as a library entry and opened for editing after a new animation
    db::Entry e;
    e.name = "Victory to five";
    e.category = db::Category::Gesture;
    e.code = AnimationAuthoring::libraryCode(authored);
    e.notes = "Two keys.";
    ASSERT_TRUE(ui()->saveEntry(e));
    authoring()->newAnimation();
    auto stored = m_window->session()->library()->find("victory to five");
    ASSERT_TRUE(stored);
    ASSERT_TRUE(stored->has_value());
    ASSERT_TRUE(ui()->openEntryForEditing(**stored));
    // then the animation (keys, fps and interpolation) and its text are the same
    EXPECT_EQ(authoring()->animation(), authored);
    EXPECT_EQ(authoring()->animation().fps(), 12.5);
    EXPECT_EQ(authoring()->animation().interpolation(), Interpolation::Stepped);
    EXPECT_EQ(formatAnimation(authoring()->animation()), formatAnimation(authored));
    EXPECT_EQ(authoring()->entryName(), QStringLiteral("Victory to five"));
    EXPECT_FALSE(authoring()->isModified());
    EXPECT_TRUE(
        m_window->libraryPanel()->listedNames().contains(QStringLiteral("Victory to five")));
}

TEST_F(BookmarksDockTest, AnEditedBuiltInEntryBecomesTheUsersOwn) {
    auto five = m_window->session()->library()->find("Five");
    ASSERT_TRUE(five && five->has_value());
    ASSERT_TRUE((*five)->builtin);
    db::Entry edited = **five;
    edited.notes = "My own notes.";
    ASSERT_TRUE(ui()->saveEntry(edited));
    auto again = m_window->session()->library()->find("Five");
    ASSERT_TRUE(again && again->has_value());
    EXPECT_FALSE((*again)->builtin);
    EXPECT_EQ((*again)->notes, "My own notes.");
}

TEST_F(BookmarksDockTest, RenamingAndDeletingEntriesShowInThePanel) {
    db::Entry e;
    e.name = "Mine";
    e.code = "a4";
    ASSERT_TRUE(ui()->saveEntry(e));
    ASSERT_TRUE(ui()->renameEntry(QStringLiteral("Mine"), QStringLiteral("Ours")));
    EXPECT_TRUE(m_window->libraryPanel()->selectEntry(QStringLiteral("Ours")));
    EXPECT_FALSE(m_window->libraryPanel()->selectEntry(QStringLiteral("Mine")));
    ASSERT_TRUE(ui()->removeEntry(QStringLiteral("Ours")));
    EXPECT_FALSE(m_window->libraryPanel()->selectEntry(QStringLiteral("Ours")));
    EXPECT_FALSE(ui()->removeEntry(QStringLiteral("Ours")));
}

TEST_F(BookmarksDockTest, ARefusedImportLeavesTheLibraryByteIdentical) {
    const std::string before = exportText();
    const std::string text = "# handcode-library 1 profile=paper\n"
                             "Good one\tcustom\ta4b3\tfine\n"
                             "Bad one\tcustom\ta4b3!\tnot a code\n"
                             "Five\tcustom\ta2\tduplicate of a built-in\n";
    ImportPlan plan = ImportPlan::prepare(*m_window->session()->library(), text, "bad.tsv");
    ASSERT_TRUE(plan.problems().empty());
    ASSERT_EQ(plan.duplicates().size(), 1u);
    const db::ImportReport report =
        plan.run(*m_window->session()->library(), {{DuplicateChoice::Replace, {}}});
    ASSERT_FALSE(report.ok());
    // the problem keeps the line and column of the original file
    EXPECT_EQ(report.problems.front().line, 3);
    EXPECT_EQ(report.problems.front().column, 20) << report.problems.front().describe();
    EXPECT_EQ(exportText(), before);
}

TEST_F(BookmarksDockTest, DuplicateDialogChoicesSkipReplaceAndRename) {
    const std::string text = "# handcode-library 1 profile=paper\n"
                             "Five\tcustom\ta2\treplaced\n"
                             "Four\tcustom\ta3\tskipped\n"
                             "Three\tcustom\ta4\trenamed\n"
                             "Brand new\tcustom\ta5\tadded\n";
    db::Library& lib = *m_window->session()->library();
    ImportPlan plan = ImportPlan::prepare(lib, text, "dups.tsv");
    ASSERT_EQ(plan.duplicates().size(), 3u);
    DuplicatesDialog dialog;
    dialog.setPlan(plan);
    ASSERT_EQ(dialog.count(), 3);
    EXPECT_EQ(dialog.choice(0), DuplicateChoice::Skip); // the safe default
    dialog.setAllChoices(DuplicateChoice::Replace);
    dialog.setChoice(1, DuplicateChoice::Skip);
    dialog.setChoice(2, DuplicateChoice::Rename);
    EXPECT_EQ(dialog.decisions()[2].newName, "Three (2)"); // the suggested name
    dialog.setNewName(2, QStringLiteral("Three (mine)"));
    int skipped = 0;
    const db::ImportReport report = plan.run(lib, dialog.decisions(), &skipped);
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    EXPECT_EQ(skipped, 1);
    EXPECT_EQ((*lib.find("Five"))->code, "a2");
    EXPECT_NE((*lib.find("Four"))->code, "a3");
    EXPECT_TRUE((*lib.find("Three"))->builtin);
    EXPECT_EQ((*lib.find("Three (mine)"))->code, "a4");
    EXPECT_EQ((*lib.find("Brand new"))->code, "a5");
}

TEST_F(BookmarksDockTest, ARenameOntoATakenNameIsRefusedAndChangesNothing) {
    const std::string before = exportText();
    const std::string text = "# handcode-library 1 profile=paper\nFive\tcustom\ta2\tx\n";
    db::Library& lib = *m_window->session()->library();
    ImportPlan plan = ImportPlan::prepare(lib, text, "dups.tsv");
    const db::ImportReport report = plan.run(lib, {{DuplicateChoice::Rename, "Four"}});
    ASSERT_FALSE(report.ok());
    EXPECT_EQ(report.problems.front().line, 2);
    EXPECT_EQ(exportText(), before);
}

TEST_F(BookmarksDockTest, TimelineKeysMoveDuplicateAndDelete) {
    ASSERT_TRUE(authoring()->setKey(0, poseOf("a4")));
    ASSERT_TRUE(authoring()->setKey(10, poseOf("b4")));
    TimelineWidget* t = ui()->timelineDock()->timeline();
    EXPECT_EQ(t->frameAtX(t->xOfFrame(10)), 10);
    ASSERT_TRUE(authoring()->moveKey(1, 20));
    EXPECT_EQ(authoring()->animation().keys()[1].frame, 20);
    EXPECT_FALSE(authoring()->moveKey(1, 0)); // frame 0 has a key
    t->selectKey(0);
    ASSERT_TRUE(t->duplicateSelected());
    ASSERT_EQ(authoring()->animation().size(), 3u);
    EXPECT_EQ(authoring()->animation().keys()[2].frame, 21);
    EXPECT_EQ(authoring()->animation().keys()[2].pose, poseOf("a4"));
    EXPECT_EQ(t->selectedKey(), 2);
    ASSERT_TRUE(t->deleteSelected());
    EXPECT_EQ(authoring()->animation().size(), 2u);
    EXPECT_TRUE(authoring()->isModified());
}

TEST_F(BookmarksDockTest, InterpolationAndFrameRateComeFromTheDock) {
    ASSERT_TRUE(authoring()->setKey(0, poseOf("a4")));
    ASSERT_TRUE(authoring()->setKey(30, poseOf("a8")));
    QComboBox* box = ui()->timelineDock()->interpolationBox();
    box->setCurrentIndex(box->findData(int(Interpolation::Linear)));
    EXPECT_EQ(authoring()->animation().interpolation(), Interpolation::Linear);
    EXPECT_DOUBLE_EQ(authoring()->animation().sampleSteps(15)[0], 6.0);
    ASSERT_TRUE(authoring()->setFps(15));
    EXPECT_DOUBLE_EQ(m_window->session()->duration(), 2.0); // the player shows the edit
}

TEST_F(BookmarksDockTest, PlayingTheTimelineMovesItsCursor) {
    ASSERT_TRUE(authoring()->setKey(0, poseOf("a4")));
    ASSERT_TRUE(authoring()->setKey(30, poseOf("a8")));
    m_window->session()->setLooping(false);
    authoring()->setCurrentFrame(0);
    ui()->timelineDock()->togglePlaying();
    ASSERT_TRUE(m_window->session()->isPlaying());
    m_window->player()->advance(0.5);
    EXPECT_EQ(authoring()->currentFrame(), 15);
    ui()->timelineDock()->togglePlaying();
    EXPECT_FALSE(m_window->session()->isPlaying());
}

TEST_F(BookmarksDockTest, AutosaveRestoresBookmarksKeysAndPose) {
    authoring()->bookmarks()->insert(-1, {QStringLiteral("0B0"), true});
    ASSERT_TRUE(authoring()->setKey(0, poseOf("a4")));
    ASSERT_TRUE(authoring()->setKey(12, poseOf("e9")));
    m_window->session()->setPose(poseOf("b2"));
    EXPECT_TRUE(ui()->autosave()->isPending());
    ASSERT_TRUE(ui()->autosave()->writeNow());
    const AuthoringState saved = ui()->autosave()->capture();
    // a second window (the next start) finds the file and restores it
    authoring()->bookmarks()->clear();
    authoring()->newAnimation();
    m_window->session()->reset();
    ASSERT_TRUE(ui()->autosave()->hasLeftover());
    auto state = ui()->autosave()->readLeftover();
    ASSERT_TRUE(state) << state.error().describe();
    ui()->autosave()->restore(*state);
    EXPECT_EQ(authoring()->animation(), saved.animation);
    EXPECT_EQ(authoring()->bookmarks()->items(), saved.bookmarks);
    EXPECT_EQ(m_window->session()->pose(), poseOf("b2"));
    ui()->autosave()->discard();
    EXPECT_FALSE(ui()->autosave()->hasLeftover());
}

TEST(BookmarksText, WritesOneCodePerLineAndReadsItBack) {
    const std::string text = formatBookmarks({"a4", "", "0B0"});
    EXPECT_EQ(text, "a4\n0B0\n");
    auto tokens = parseBookmarks(text);
    ASSERT_TRUE(tokens);
    ASSERT_EQ(tokens->size(), 2u);
    EXPECT_EQ((*tokens)[1].line, 2);
    EXPECT_EQ((*tokens)[1].pose, *parseCode("0B0"));
}

TEST(BookmarksText, InvalidUtf8IsAnErrorWithItsPosition) {
    auto tokens = parseBookmarks("a4\nb2 \xff\n");
    ASSERT_FALSE(tokens);
    EXPECT_EQ(tokens.error().line, 2);
    EXPECT_EQ(tokens.error().column, 4);
}

} // namespace
} // namespace hc

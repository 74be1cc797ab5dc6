// The desktop main window with a temporary library: entries pose the hand or play, codes
// resolve references through the library, errors keep the pose, broken files stay untouched.
#include "gui_fixture.h"

#include "handview.h"
#include "librarypanel.h"
#include "mainwindow.h"

#include "animation_text.h"

#include <QFile>
#include <QPointer>
#include <QTest>
#include <QWindow>
#include <QTemporaryDir>

namespace hc {
namespace {

class DesktopMainWindow : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("lib.sqlite")).toStdString();
    }
    // A window over the library file (seeded first when `custom` adds an entry of its own).
    std::unique_ptr<MainWindow> makeWindow(const db::Entry* custom = nullptr) {
        if (custom) {
            auto lib = db::Library::open(m_path);
            EXPECT_TRUE(lib);
            if (lib) {
                EXPECT_TRUE((*lib)->save(*custom));
            }
        }
        auto w = std::make_unique<MainWindow>();
        const Status s = w->openLibrary(m_path);
        EXPECT_TRUE(s) << s.error().describe();
        return w;
    }
    PoseVector poseOf(const char* code) {
        auto p = parseCode(code);
        EXPECT_TRUE(p) << code;
        return p ? *p : PoseVector{};
    }

    QTemporaryDir m_dir;
    std::string m_path;
};

// The container of the 3D view would delete its Qt 3D window with the main window; the
// view takes it back out first and parks it (app/view/handview.h), and the next main window
// draws with it.
TEST_F(DesktopMainWindow, ANewWindowDrawsWithTheViewOfTheOneClosedBefore) {
    auto w = makeWindow();
    w->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(w.get()));
    ASSERT_FALSE(w->view()->grabFrame().isNull());
    QPointer<QWindow> window = w->view()->window();
    w->close();
    w.reset();
    ASSERT_FALSE(window.isNull()) << "the Qt 3D window was deleted with the main window";
    EXPECT_FALSE(window->isVisible());

    auto next = makeWindow();
    EXPECT_EQ(next->view()->window(), window.data());
    next->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(next.get()));
    ASSERT_TRUE(next->libraryPanel()->selectEntry(QStringLiteral("B")));
    const QImage frame = next->view()->grabFrame();
    ASSERT_FALSE(frame.isNull());
    EXPECT_FALSE(isUniformImage(frame));
    EXPECT_EQ(frame.size(), window->size() * window->devicePixelRatio());
}

TEST_F(DesktopMainWindow, SelectingAStaticEntryPosesTheHandAndShowsItsCode) {
    auto w = makeWindow();
    ASSERT_TRUE(w->libraryPanel()->selectEntry(QStringLiteral("B")));
    const auto entry = w->libraryPanel()->currentEntry();
    ASSERT_TRUE(entry);
    EXPECT_EQ(w->view()->pose(), poseOf(entry->code.c_str()));
    EXPECT_EQ(w->codeText(), QString::fromStdString(entry->code));
    EXPECT_FALSE(w->player()->hasAnimation());
}

TEST_F(DesktopMainWindow, SelectingAnAnimatedEntryPlaysIt) {
    auto w = makeWindow();
    ASSERT_TRUE(w->libraryPanel()->selectEntry(QStringLiteral("Ten")));
    const auto entry = w->libraryPanel()->currentEntry();
    ASSERT_TRUE(entry && entry->isAnimation());
    EXPECT_TRUE(w->player()->isPlaying());
    auto animation = parseAnimation(entry->code);
    ASSERT_TRUE(animation);
    EXPECT_DOUBLE_EQ(w->player()->duration(), animation->duration());

    // when: paused and moved to a time between two keys
    w->player()->pause();
    w->player()->seek(0.25);
    // then: the view shows the animation's joint values there, unrounded
    const JointAngles expected = animation->sampleAtTime(0.25, paperProfile());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_NEAR(w->view()->jointAngles()[i], expected[i], 1e-9) << "DOF " << i;
}

TEST_F(DesktopMainWindow, CodeFieldResolvesReferencesThroughTheLibrary) {
    db::Entry mine;
    mine.name = "Mine";
    mine.code = "a7b2";
    auto w = makeWindow(&mine);
    ASSERT_TRUE(w->applyCode(QStringLiteral("0Mine0")));
    EXPECT_EQ(w->view()->pose(), poseOf("a7b2"));
    ASSERT_TRUE(w->applyCode(QStringLiteral("0Mine0 c")));
    EXPECT_EQ(w->view()->pose(), poseOf("a7b2c"));
}

TEST_F(DesktopMainWindow, BadCodeKeepsThePoseAndShowsTheColumn) {
    auto w = makeWindow();
    ASSERT_TRUE(w->applyCode(QStringLiteral("a3")));
    const PoseVector before = w->view()->pose();
    EXPECT_TRUE(w->codeError().isEmpty());

    EXPECT_FALSE(w->applyCode(QStringLiteral("a3!b")));
    EXPECT_EQ(w->view()->pose(), before);
    EXPECT_TRUE(w->codeError().startsWith(QStringLiteral("column 3: ")))
        << w->codeError().toStdString();

    EXPECT_FALSE(w->applyCode(QStringLiteral("0NoSuchShape0")));
    EXPECT_EQ(w->view()->pose(), before);
    EXPECT_TRUE(w->codeError().contains(QStringLiteral("column"))) << w->codeError().toStdString();

    // A bad key in typed animation text: the column within the field, no line number.
    EXPECT_FALSE(w->applyCode(QStringLiteral("0:a3 10:a!")));
    EXPECT_EQ(w->view()->pose(), before);
    EXPECT_TRUE(w->codeError().startsWith(QStringLiteral("column 10: ")))
        << w->codeError().toStdString();
}

TEST_F(DesktopMainWindow, SpellsAWordAndReportsABadCharacterByColumn) {
    auto w = makeWindow();
    EXPECT_FALSE(w->spell(QStringLiteral("ab!")));
    EXPECT_TRUE(w->spellError().startsWith(QStringLiteral("column 3: ")))
        << w->spellError().toStdString();
    EXPECT_FALSE(w->player()->hasAnimation());

    ASSERT_TRUE(w->spell(QStringLiteral("Hello")));
    EXPECT_TRUE(w->spellError().isEmpty());
    EXPECT_TRUE(w->player()->isPlaying());
    auto expected = fingerspell("Hello", builtinLetterProvider());
    ASSERT_TRUE(expected);
    EXPECT_DOUBLE_EQ(w->player()->duration(), expected->animation.duration());
}

TEST_F(DesktopMainWindow, CorruptLibraryFileIsLeftByteIdenticalAndBuiltinsAreShown) {
    QByteArray garbage("SQLite format 3\0 but not really: a foreign file", 48);
    for (int i = 0; i < 4000; ++i)
        garbage.append(char((i * 37 + 11) & 0xff));
    {
        QFile f(QString::fromStdString(m_path));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(garbage);
    }
    MainWindow w;
    const Status s = w.openLibrary(m_path);
    EXPECT_FALSE(s);
    EXPECT_TRUE(w.libraryPath().isEmpty());
    // The shipped shapes are still there to browse and use.
    EXPECT_TRUE(w.libraryPanel()->listedNames().contains(QStringLiteral("Flattened O")));
    EXPECT_TRUE(w.applyCode(QStringLiteral("0B0")));

    QFile f(QString::fromStdString(m_path));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), garbage);
    EXPECT_FALSE(QFile::exists(QString::fromStdString(m_path + "-wal")));
    EXPECT_FALSE(QFile::exists(QString::fromStdString(m_path + "-journal")));
}

} // namespace
} // namespace hc

// The one lesson host over db::Library (app/session/libraryhost.h) that the desktop's lessons
// and `handcode-cli lesson run` share, without a window: entries, categories in library order,
// the library's own ASL shapes for 0X0 and for spelling, and the deferred opening of the
// command line (nothing is opened before a lesson asks, a failure is reported once).
#include "libraryhost.h"

#include "lesson_run.h"
#include "library.h"

#include "code.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace hc {
namespace {

db::Entry entry(std::string name, db::Category category, std::string code) {
    db::Entry e;
    e.name = std::move(name);
    e.category = category;
    e.code = std::move(code);
    return e;
}

class LibraryHostTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("lib.sqlite")).toStdString();
        db::OpenOptions empty;
        empty.seed = false;
        auto lib = db::Library::open(m_path, empty);
        ASSERT_TRUE(lib) << lib.error().describe();
        m_library = std::move(lib).value();
        // A "B" unlike the built-in one, so that the library's shape is seen to win.
        for (const db::Entry& e : {entry("Peace", db::Category::Gesture, "hLm6n9o6pq6r8s6T"),
                                   entry("Wave", db::Category::Gesture, "0:u2 10:U2"),
                                   entry("B", db::Category::Fingerspelling, "e9")})
            ASSERT_TRUE(m_library->save(e)) << e.name;
    }

    QTemporaryDir m_dir;
    std::string m_path;
    std::unique_ptr<db::Library> m_library;
};

TEST_F(LibraryHostTest, AnswersEntriesAndCategoriesOfTheLibrary) {
    LibraryHost host(m_library.get());
    EXPECT_EQ(host.codeOf("peace"), "hLm6n9o6pq6r8s6T"); // names are case-insensitive
    EXPECT_EQ(host.codeOf("Wave"), "0:u2 10:U2");
    EXPECT_FALSE(host.codeOf("Nothing"));
    EXPECT_EQ(host.namesIn("gesture"), (std::vector<std::string>{"Peace", "Wave"}));
    EXPECT_EQ(host.namesIn("number"), std::vector<std::string>{});
    EXPECT_FALSE(host.namesIn("no such category"));
}

TEST_F(LibraryHostTest, ResolvesAndSpellsWithTheLibrarysOwnShapes) {
    LibraryHost host(m_library.get());
    const PoseVector b = *parseCode("e9");
    ASSERT_NE(host.resolver(), nullptr);
    EXPECT_EQ((*host.resolver())("B"), b);
    const std::optional<LetterShape> shape = host.letters()("B");
    ASSERT_TRUE(shape);
    EXPECT_EQ(shape->motion, LetterShape::fromPose(b).motion);
}

TEST_F(LibraryHostTest, WithoutALibraryHasNoEntriesAndTheBuiltinShapes) {
    LibraryHost host(nullptr);
    EXPECT_FALSE(host.codeOf("Peace"));
    EXPECT_FALSE(host.namesIn("gesture"));
    EXPECT_EQ(host.resolver(), nullptr);
    EXPECT_EQ(&host.letters(), &builtinLetterProvider());
    EXPECT_TRUE(host.open()); // nothing to open
}

TEST_F(LibraryHostTest, ALessonPicksAndShowsEntriesThroughIt) {
    // given: a lesson that shows every gesture of the library
    LibraryHost host(m_library.get());
    auto run =
        scripting::LessonRun::load("lesson { title = 'Gestures', level = 1 }\n"
                                   "for _, name in ipairs(entries('gesture')) do show(name) end\n",
                                   "gestures.lua", host);
    ASSERT_TRUE(run) << run.error().message;
    // then: both, in library order, with their codes
    const scripting::Step peace = (*run)->next();
    ASSERT_EQ(peace.kind, scripting::StepKind::Show) << peace.error.message;
    EXPECT_EQ(peace.subject, "Peace");
    EXPECT_EQ(peace.code, "hLm6n9o6pq6r8s6T");
    const scripting::Step wave = (*run)->next();
    ASSERT_EQ(wave.kind, scripting::StepKind::Show);
    EXPECT_EQ(wave.subject, "Wave");
    EXPECT_TRUE(wave.motion.isAnimation());
    EXPECT_EQ((*run)->next().kind, scripting::StepKind::Finished);
}

TEST_F(LibraryHostTest, OpensItsOwnLibraryOnlyWhenALessonFirstAsks) {
    // given: a library file that does not exist yet
    const std::string path = m_dir.filePath(QStringLiteral("later/lib.sqlite")).toStdString();
    LibraryHost host;
    int failures = 0;
    host.openOnFirstUse(path, [&](const Error&) { ++failures; });
    EXPECT_FALSE(std::filesystem::exists(path));
    // when: a lesson asks for an entry, the file is made and seeded
    EXPECT_TRUE(host.codeOf("B"));
    EXPECT_TRUE(std::filesystem::exists(path));
    EXPECT_NE(host.library(), nullptr);
    EXPECT_NE(host.resolver(), nullptr);
    EXPECT_TRUE(host.open());
    EXPECT_EQ(failures, 0);
}

TEST_F(LibraryHostTest, ALibraryThatCannotBeOpenedIsReportedOnceAndLeavesNoEntries) {
    // given: a folder where the library file should be
    LibraryHost host;
    std::vector<std::string> reports;
    host.openOnFirstUse(m_dir.path().toStdString(),
                        [&](const Error& e) { reports.push_back(e.describe()); });
    // when: asked again and again
    EXPECT_FALSE(host.codeOf("B"));
    EXPECT_FALSE(host.namesIn("fingerspelling"));
    EXPECT_EQ(host.resolver(), nullptr);
    EXPECT_EQ(&host.letters(), &builtinLetterProvider());
    // then: one report, and open() gives the same error
    ASSERT_EQ(reports.size(), 1u);
    const Status again = host.open();
    ASSERT_FALSE(again);
    EXPECT_EQ(again.error().describe(), reports.front());
}

} // namespace
} // namespace hc

// Screenshots of the lesson editor and the drill builder for docs/screenshots/, on a 1366x768
// laptop screen: the editor after Check with an error marked at its line and the transcript,
// and the drill builder writing a multiple-choice drill. Runs only when
// HANDCODE_SCREENSHOT_DIR names the folder to write to:
//   HANDCODE_SCREENSHOT_DIR=docs/screenshots xvfb-run -a -s "-screen 0 1366x768x24"
//       build/tests/app_tests --gtest_filter='LessonEditorScreenshots.*'
#include "gui_fixture.h"

#include "authoringui.h"
#include "drillbuilderdialog.h"
#include "lessoneditor.h"
#include "lessontools.h"
#include "luaeditor.h"
#include "mainwindow.h"

#include <QDir>
#include <QLineEdit>
#include <QListWidget>
#include <QRadioButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

namespace hc {
namespace {

using test::settle;

const char kLesson[] = R"lua(-- Letters with one finger up: D, G and the index of L.
lesson {
  title = "One finger up",
  level = 1,
  description = "D, G and L: where the index points, then a quiz.",
}

view("front")
for _, letter in ipairs({"D", "G", "L"}) do
  show(letter, "this is " .. letter)
  wait(1.5)
end

for _, letter in ipairs(pick({"D", "G", "L"}, 2)) do
  show(letter)
  local ok, typed = ask("Which letter is this?", letter)
  record(letter, ok)
  if not ok then say("It was " .. letter .. ".") end
end
spell("DOG", 9)
)lua";

class LessonEditorScreenshots : public ::testing::Test {
protected:
    void SetUp() override {
        m_out = qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR");
        if (m_out.isEmpty())
            GTEST_SKIP() << "set HANDCODE_SCREENSHOT_DIR to write the screenshots";
        HC_REQUIRE_RENDERING();
        ASSERT_TRUE(m_dir.isValid());
        m_window = std::make_unique<MainWindow>();
        m_window->authoringUi()->setPromptOnClose(false);
        ASSERT_TRUE(m_window->openLibrary(m_dir.filePath("lib.sqlite").toStdString()).ok());
    }
    QString m_out;
    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(LessonEditorScreenshots, EditorWithAnErrorMarked) {
    LessonEditor* editor = m_window->findChild<LessonTools*>()->editor();
    editor->setPromptOnDiscard(false);
    editor->setSource(kLesson);
    editor->resize(1366, 768);
    editor->move(0, 0);
    editor->answersBox()->setText("D,L");
    editor->setSeed(3);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(editor));
    EXPECT_FALSE(editor->check());
    // spell(...) selected: its help under the list
    editor->apiList()->setCurrentItem(
        editor->apiList()->findItems("spell(", Qt::MatchStartsWith).value(0));
    settle(300);
    EXPECT_TRUE(editor->grab().save(QDir(m_out).filePath("lesson-editor.png")));
}

TEST_F(LessonEditorScreenshots, DrillBuilder) {
    DrillBuilderDialog dialog(m_window->session()->library());
    dialog.titleBox()->setText("Look-alike letters");
    dialog.itemsBox()->setText("A S T N");
    dialog.questionButton(DrillQuestion::Choose)->setChecked(true);
    dialog.roundsBox()->setValue(2);
    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    settle(300);
    EXPECT_TRUE(dialog.grab().save(QDir(m_out).filePath("drill-builder.png")));
}

} // namespace
} // namespace hc

// The lesson editor in the real window under Xvfb: Check marks an error at its line and shows
// the transcript of the same run as `handcode-cli lesson run`; Try it plays the lesson in
// student mode and records nothing; Insert into lesson writes a pose typed with the letter
// keys and a timeline's animation; Save puts the lesson into every student's list; find,
// undo and the API list; the drill builder opens its lesson in the editor.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "drillbuilderdialog.h"
#include "lessoneditor.h"
#include "lessonpicker.h"
#include "lessonplayer.h"
#include "lessonsession.h"
#include "lessontools.h"
#include "libraryhost.h"
#include "luaeditor.h"
#include "mainwindow.h"
#include "qtext.h"
#include "studentmode.h"

#include "lesson_transcript.h"
#include "progress.h"

#include <QAction>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>
#include <QTest>

namespace hc {
namespace {

using test::poseOf;
using test::waitUntil;

const char kQuiz[] = R"lua(lesson { title = "Editor quiz", level = 1 }
say("hi")
show("A", "this is A")
local ok = ask("Which letter is this?", "A")
record("A", ok)
choose("Which letter?", {"A", "S", "T"}, "S")
)lua";

class LessonEditorTest : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_RENDERING();
        ASSERT_TRUE(m_dir.isValid());
        // The user's lessons folder is the test's own.
        m_xdg = qgetenv("XDG_DATA_HOME");
        qputenv("XDG_DATA_HOME", m_dir.filePath("data").toUtf8());
        QSettings().remove(QStringLiteral("window"));
        m_window = std::make_unique<MainWindow>();
        m_window->authoringUi()->setPromptOnClose(false);
        ASSERT_TRUE(m_window->openLibrary(m_dir.filePath("lib.sqlite").toStdString()).ok());
        m_window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
        m_tools = m_window->findChild<LessonTools*>();
        ASSERT_TRUE(m_tools);
        m_tools->editor()->setPromptOnDiscard(false);
    }
    void TearDown() override {
        m_window.reset();
        qputenv("XDG_DATA_HOME", m_xdg);
    }
    MainWindow& w() { return *m_window; }
    LessonEditor& editor() { return *m_tools->existingEditor(); }
    QStringList transcript() { return editor().transcript()->toPlainText().split('\n'); }
    QString lastLine() { return editor().source().trimmed().section('\n', -1); }

    QTemporaryDir m_dir;
    QByteArray m_xdg;
    std::unique_ptr<MainWindow> m_window;
    LessonTools* m_tools = nullptr;
};

// The actions of a top-level menu, by the menu's title without its mnemonic.
QStringList menuTexts(MainWindow& w, const QString& title) {
    QStringList out;
    for (QAction* m : w.menuBar()->actions())
        if (m->menu() && m->text().remove('&') == title)
            for (QAction* a : m->menu()->actions())
                out << a->text().remove('&');
    return out;
}

TEST_F(LessonEditorTest, TheMenusOfferTheEditorTheDrillAndInsert) {
    const QStringList file = menuTexts(w(), "File");
    EXPECT_TRUE(file.contains("New lesson...")) << file.join('|').toStdString();
    EXPECT_TRUE(file.contains("Open lesson..."));
    EXPECT_TRUE(file.contains("New drill..."));
    EXPECT_EQ(file.back(), "Quit"); // still last
    const QStringList pose = menuTexts(w(), "Pose");
    EXPECT_TRUE(pose.contains("Insert pose into lesson")) << pose.join('|').toStdString();
    EXPECT_TRUE(pose.contains("Insert animation into lesson"));
    // In student mode they are out of reach, like the rest of the workbench, and the editor
    // is off the student's screen until the workbench is back.
    ASSERT_TRUE(editor().isVisible());
    w().enterStudentMode();
    EXPECT_FALSE(m_tools->insertPoseAction()->isEnabled());
    EXPECT_FALSE(editor().isVisible());
    w().leaveStudentMode();
    EXPECT_TRUE(m_tools->insertPoseAction()->isEnabled());
    EXPECT_TRUE(editor().isVisible());
}

TEST_F(LessonEditorTest, CheckMarksAnErrorAtItsLineAndClearsItWhenFixed) {
    editor().setSource("lesson { title = \"Broken\" }\nsay(\"hi\")\n\nspell(\"CAT\", 99)\n");
    EXPECT_FALSE(editor().check());
    const auto& errors = editor().editor()->errors();
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors.begin()->first, 4);
    EXPECT_TRUE(errors.begin()->second.startsWith("untitled.lua:4: bad argument #2 to 'spell'"))
        << errors.begin()->second.toStdString();
    EXPECT_EQ(editor().statusText(), errors.begin()->second);
    EXPECT_EQ(editor().editor()->cursorLine(), 4);
    EXPECT_TRUE(transcript().contains("say: hi")); // what ran before the error
    // a syntax error, found before anything runs
    editor().setSource("lesson { title = \"Broken\" }\n\nif then\n");
    EXPECT_FALSE(editor().check());
    ASSERT_EQ(editor().editor()->errors().size(), 1u);
    EXPECT_EQ(editor().editor()->errors().begin()->first, 3);
    // a lesson that never ends is stopped by the sandbox, at its line
    editor().setSource("lesson { title = \"Loop\" }\nlocal n = 0\nwhile true do n = n + 1 end\n");
    EXPECT_FALSE(editor().check());
    ASSERT_EQ(editor().editor()->errors().size(), 1u);
    EXPECT_EQ(editor().editor()->errors().begin()->first, 3) << editor().statusText().toStdString();
    // fixed: no mark, a score
    editor().setSource(kQuiz);
    EXPECT_TRUE(editor().check());
    EXPECT_TRUE(editor().editor()->errors().empty());
}

TEST_F(LessonEditorTest, CheckTranscriptIsTheHeadlessRunOfLessonRun) {
    editor().setSource(kQuiz);
    editor().answersBox()->setText("A");
    ASSERT_TRUE(editor().check());
    const QStringList lines = transcript();
    ASSERT_GE(lines.size(), 4);
    EXPECT_EQ(lines[0], "lesson: Editor quiz (level 1)");
    EXPECT_TRUE(lines.contains("ask: Which letter is this?"));
    EXPECT_TRUE(lines.contains("answer: \"A\" right"));
    EXPECT_TRUE(lines.contains("choose: Which letter? [1] A [2] S [3] T"));
    EXPECT_TRUE(lines.contains("answer: (skipped) wrong, expected \"S\""));
    EXPECT_EQ(lines.back(), "score: 1/2");
    // The same lines as the run `handcode-cli lesson run --seed N --answers A` makes.
    ASSERT_TRUE(lines[1].startsWith("seed: "));
    scripting::RunOptions options;
    options.seed = lines[1].mid(6).toULongLong();
    LibraryHost host(w().session()->library());
    QStringList direct;
    ASSERT_TRUE(scripting::runTranscript(kQuiz, "untitled.lua", host, options, {"A"},
                                         [&](const std::string& l) { direct << qstr(l); })
                    .ok());
    EXPECT_EQ(direct, lines);
}

TEST_F(LessonEditorTest, CheckRequiresModulesFromTheUsersLessonsFolder) {
    // an unsaved lesson finds the modules of the folder it will be saved in
    ASSERT_TRUE(QDir().mkpath(m_dir.filePath("data/handcode/lessons")));
    QFile module(m_dir.filePath("data/handcode/lessons/greetings.lua"));
    ASSERT_TRUE(module.open(QIODevice::WriteOnly));
    module.write("return { hello = function() say(\"hello from a module\") end }\n");
    module.close();
    editor().setSource("lesson { title = \"Modules\" }\nrequire(\"greetings\").hello()\n");
    ASSERT_TRUE(editor().check()) << editor().statusText().toStdString();
    EXPECT_TRUE(transcript().contains("say: hello from a module"));
}

TEST_F(LessonEditorTest, TryItPlaysForAPreviewStudentAndRecordsNothing) {
    StudentMode* mode = w().studentMode();
    ASSERT_TRUE(mode->addStudent("Ann").ok());
    const std::int64_t ann = mode->currentStudent();
    editor().setSource(kQuiz);
    editor().tryIt();
    EXPECT_TRUE(w().inStudentMode());
    EXPECT_TRUE(mode->isPreviewing());
    EXPECT_FALSE(editor().isVisible());
    LessonSession* lesson = mode->lessonSession();
    lesson->setReadingScale(0.01);
    auto answer = [&](const QString& text) {
        ASSERT_TRUE(waitUntil([&] {
            lesson->next();
            return lesson->awaitingAnswer();
        }));
        mode->player()->answerBox()->setText(text);
        mode->player()->checkButton()->click();
    };
    answer("A");
    answer("T");
    ASSERT_TRUE(waitUntil([&] {
        lesson->next();
        return !lesson->isRunning();
    }));
    EXPECT_EQ(lesson->ok(), 1);
    mode->player()->stopButton()->click(); // "Back to lessons": the preview ends
    ASSERT_TRUE(waitUntil([&] { return !w().inStudentMode() && editor().isVisible(); }));
    EXPECT_FALSE(mode->isPreviewing());
    // Nothing of the preview in Ann's progress.
    auto attempts = mode->store()->attempts(ann);
    ASSERT_TRUE(attempts.ok());
    EXPECT_TRUE(attempts->empty());
    auto summaries = mode->store()->lessonSummaries(ann);
    ASSERT_TRUE(summaries.ok());
    EXPECT_TRUE(summaries->empty());
    // Ann's own lessons are recorded again afterwards.
    EXPECT_EQ(lesson->student(), ann);
}

TEST_F(LessonEditorTest, InsertsAPoseTypedWithTheLetterKeys) {
    editor().setSource("lesson { title = \"Poses\" }\n");
    // B with the hotkeys (a6b6c5d3H2p2t4): a library entry, inserted by name
    QTest::keyClicks(w().viewContainer(), QStringLiteral("aaaaaabbbbbbcccccdddHHpptttt"));
    m_tools->insertPoseAction()->trigger();
    EXPECT_EQ(lastLine(), "show(\"B\")") << editor().source().toStdString();
    // a shape of no entry: its compact code
    w().authoring()->reset();
    QTest::keyClicks(w().viewContainer(), QStringLiteral("aab"));
    m_tools->insertPoseAction()->trigger();
    EXPECT_EQ(lastLine(), "show(\"a2b\")");
    EXPECT_TRUE(w().statusBar()->currentMessage().contains("show(\"a2b\")"));
    ASSERT_TRUE(editor().check());
    EXPECT_TRUE(transcript().contains("show: [a2b]")) << transcript().join('\n').toStdString();
}

TEST_F(LessonEditorTest, InsertsTheTimelinesAnimation) {
    editor().setSource("lesson { title = \"Moves\" }\n");
    AnimationAuthoring* a = w().authoringUi()->authoring();
    a->newAnimation();
    m_tools->insertAnimationAction()->trigger();
    EXPECT_TRUE(w().statusBar()->currentMessage().contains("fewer than two keys"));
    ASSERT_TRUE(a->setKey(0, poseOf("a2")).ok());
    ASSERT_TRUE(a->setKey(12, poseOf("a4b2")).ok());
    m_tools->insertAnimationAction()->trigger();
    EXPECT_EQ(lastLine(), "play(\"0:a2 12:a4b2\")");
    ASSERT_TRUE(editor().check());
    EXPECT_TRUE(transcript().join('\n').contains("play: 0:a2 12:a4b2 at 1x"))
        << transcript().join('\n').toStdString();
    // an entry opened unchanged goes by its name
    a->setAnimation(a->animation(), "Wave");
    a->markSaved();
    m_tools->insertAnimationAction()->trigger();
    EXPECT_EQ(lastLine(), "play(\"Wave\")");
}

TEST_F(LessonEditorTest, SaveGoesToTheUsersFolderAndIntoTheLessonList) {
    editor().setSource(kQuiz);
    ASSERT_TRUE(editor().save().ok());
    const QString expected = m_dir.filePath("data/handcode/lessons/editor_quiz.lua");
    EXPECT_EQ(editor().path(), QFileInfo(expected).absoluteFilePath());
    EXPECT_TRUE(QFileInfo::exists(expected));
    EXPECT_FALSE(editor().isModified());
    LessonPicker* picker = w().studentMode()->picker();
    ASSERT_TRUE(picker->lessonPaths().contains(editor().path()));
    EXPECT_TRUE(picker->isUserLesson(editor().path()));
    EXPECT_GT(picker->lessonPaths().size(), 5); // the shipped ones are still there
    EXPECT_FALSE(picker->isUserLesson(picker->lessonPaths().front()));
    // saved again: the same file
    editor().editor()->insertLine("say(\"more\")");
    ASSERT_TRUE(editor().save().ok());
    EXPECT_EQ(QDir(m_dir.filePath("data/handcode/lessons")).entryList({"*.lua"}).size(), 1);
}

TEST_F(LessonEditorTest, FindUndoAndTheApiList) {
    editor().setSource(kQuiz);
    editor().activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&editor()));
    QTest::keyClick(editor().editor(), Qt::Key_F, Qt::ControlModifier);
    ASSERT_TRUE(editor().findBox()->isVisible());
    QTest::keyClicks(editor().findBox(), "record");
    EXPECT_EQ(editor().editor()->textCursor().selectedText(), "record");
    EXPECT_EQ(editor().editor()->cursorLine(), 5);
    QTest::keyClick(editor().findBox(), Qt::Key_Return); // wraps around to the only one
    EXPECT_EQ(editor().editor()->cursorLine(), 5);
    editor().findBox()->setText("show");
    QTest::keyClick(editor().findBox(), Qt::Key_Return);
    EXPECT_EQ(editor().editor()->cursorLine(), 3);

    // the API list inserts a call with its first argument selected
    QListWidget* api = editor().apiList();
    QList<QListWidgetItem*> spell = api->findItems("spell(", Qt::MatchStartsWith);
    ASSERT_EQ(spell.size(), 1);
    emit api->itemActivated(spell[0]);
    EXPECT_EQ(editor().editor()->textCursor().block().text(), "spell(word)");
    EXPECT_EQ(editor().editor()->textCursor().selectedText(), "word");
    editor().editor()->undo();
    EXPECT_EQ(editor().source(), kQuiz);
    editor().editor()->redo();
    EXPECT_TRUE(editor().source().contains("spell(word)"));
}

TEST_F(LessonEditorTest, ClosingTheWorkbenchAsksAboutAnUnsavedLesson) {
    editor().setPromptOnDiscard(true);
    editor().setSource("lesson { title = \"Unsaved\" }\n");
    ASSERT_TRUE(editor().isModified());
    test::ModalDriver driver({test::ModalDriver::press(QMessageBox::Cancel)});
    EXPECT_FALSE(w().close());
    ASSERT_EQ(driver.seen().size(), 1u);
    EXPECT_TRUE(driver.seen()[0].text.contains("untitled.lua has unsaved changes"));
    EXPECT_TRUE(w().isVisible());
    editor().setPromptOnDiscard(false);
}

TEST_F(LessonEditorTest, DrillBuilderOpensItsLessonInTheEditor) {
    test::ModalDriver driver({[](QWidget* w) {
        auto* d = qobject_cast<DrillBuilderDialog*>(w);
        ASSERT_TRUE(d);
        d->itemsBox()->setText("CAT");
        d->questionButton(DrillQuestion::Reproduce)->setChecked(true);
        EXPECT_TRUE(d->errorText().contains("'CAT' is not one shape"));
        d->itemsBox()->setText("U V");
        d->questionButton(DrillQuestion::Choose)->setChecked(true);
        EXPECT_TRUE(d->errorText().isEmpty());
        EXPECT_TRUE(d->preview()->toPlainText().contains("choose("));
        d->accept();
    }});
    m_tools->newDrill();
    EXPECT_EQ(driver.unexpected(), 0);
    EXPECT_TRUE(editor().source().contains("lookalikes[item]")) << editor().source().toStdString();
    EXPECT_TRUE(editor().isModified());
    ASSERT_TRUE(editor().check()) << editor().statusText().toStdString();
    EXPECT_EQ(transcript().back(), "score: 0/4"); // 2 items at 2 speeds
}

// Long strings and comments run on over lines to their "]]", and what follows is code again.
TEST(LuaHighlighting, LongStringsAndCommentsSpanLines) {
    QTextDocument doc;
    LuaHighlighter highlighter(&doc);
    doc.setPlainText(QStringLiteral("s = [[one\ntwo]] x = 1 --[[three\nfour]] y\n-- end"));
    highlighter.rehighlight();
    const auto colourAt = [&doc](int block, int at) {
        const QTextBlock b = doc.findBlockByNumber(block);
        for (const QTextLayout::FormatRange& r : b.layout()->formats())
            if (at >= r.start && at < r.start + r.length)
                return r.format.foreground().color();
        return QColor();
    };
    const QColor string = colourAt(0, 4), comment = colourAt(3, 0);
    ASSERT_TRUE(string.isValid() && comment.isValid());
    EXPECT_NE(string, comment);
    EXPECT_EQ(colourAt(1, 0), string);   // "two]]" closes the string
    EXPECT_NE(colourAt(1, 6), string);   // x
    EXPECT_NE(colourAt(1, 6), comment);
    EXPECT_EQ(colourAt(1, 12), comment); // --[[ opens a long comment
    EXPECT_EQ(colourAt(2, 0), comment);  // "four]]" closes it
    EXPECT_NE(colourAt(2, 7), comment);  // y
}

} // namespace
} // namespace hc

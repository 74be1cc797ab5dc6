// Student mode under Xvfb: a lesson runs to the end with typed answers and the results are in
// the library file; a broken lesson shows FILE:LINE and keeps the saved progress; the review
// drill; the CSV export; reproduce graded from the session's pose; a seeded lesson repeats.
#include "gui_fixture.h"

#include "lessonpicker.h"
#include "lessonplayer.h"
#include "lessonsession.h"
#include "progressview.h"
#include "session.h"
#include "studentmode.h"

#include "progress.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QThread>

#include <functional>
#include <optional>

namespace hc {
namespace {

using test::settle;
using test::waitUntil;

const char kQuiz[] = R"lua(lesson { title = "Test quiz", level = 1 }
say("Welcome")
show("A", "this is A")
wait(0.05)
local ok = ask("Which letter is this?", "A")
record("A", ok)
spell("CAT", 6)
record("CAT", (ask("Which word?", "CAT")), 6)
choose("Which letter?", {"A", "S", "T"}, "S")
)lua";

const char kBroken[] = R"lua(lesson { title = "Broken", level = 1 }
ask("Which letter is this?", "A")
local t = nil
say(t.missing)
)lua";

class StudentModeTest : public ::testing::Test {
protected:
    void SetUp() override {
        test::guiApp();
        ASSERT_TRUE(m_dir.isValid());
        m_libraryPath = m_dir.filePath("library.sqlite").toStdString();
        ASSERT_TRUE(m_session.openLibrary(m_libraryPath).ok());
        writeLesson("quiz.lua", kQuiz);
        writeLesson("broken.lua", kBroken);
        m_mode = std::make_unique<StudentMode>(&m_session);
        m_mode->setLessonFolder(m_dir.filePath("lessons"));
        m_mode->resize(420, 700);
    }
    void TearDown() override { m_mode.reset(); }

    void writeLesson(const QString& name, const char* text) {
        QDir(m_dir.path()).mkpath("lessons");
        QFile f(m_dir.filePath("lessons/" + name));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
    }
    QString lesson(const QString& name) { return m_dir.filePath("lessons/" + name); }
    LessonSession* lessonSession() { return m_mode->lessonSession(); }

    // Waits for the next question, skipping what the hand shows.
    bool nextQuestion() {
        return waitUntil([this] {
                   lessonSession()->skipPresentation();
                   return lessonSession()->awaitingAnswer() || !lessonSession()->isRunning();
               }) &&
               lessonSession()->awaitingAnswer();
    }
    void type(const QString& text) {
        ASSERT_TRUE(nextQuestion());
        m_mode->player()->answerBox()->setText(text);
        m_mode->player()->checkButton()->click();
    }
    bool finish() {
        return waitUntil([this] {
            lessonSession()->skipPresentation();
            return !lessonSession()->isRunning();
        });
    }

    QTemporaryDir m_dir;
    std::string m_libraryPath;
    Session m_session;
    std::unique_ptr<StudentMode> m_mode;
};

TEST_F(StudentModeTest, LessonRunsToTheEndWithTypedAnswersAndSavesTheResults) {
    ASSERT_TRUE(m_mode->addStudent("Ann").ok());
    m_mode->startLesson(lesson("quiz.lua"));
    type("a");
    EXPECT_TRUE(m_mode->player()->feedbackText().contains("Right"));
    type("dog");
    EXPECT_TRUE(m_mode->player()->feedbackText().contains("CAT"))
        << m_mode->player()->feedbackText().toStdString();
    ASSERT_TRUE(nextQuestion());
    ASSERT_EQ(m_mode->player()->choiceButtons().size(), 3);
    m_mode->player()->choiceButtons()[1]->click(); // "S"
    ASSERT_TRUE(finish());
    EXPECT_EQ(m_mode->player()->scoreText(), "Score 2/3");
    EXPECT_TRUE(m_mode->player()->captionText().contains("2 of 3"));

    // the results are in the library file, read by a new connection
    auto store = db::ProgressStore::open(m_libraryPath);
    ASSERT_TRUE(store.ok());
    const std::int64_t ann = m_mode->currentStudent();
    auto attempts = (*store)->attempts(ann);
    ASSERT_TRUE(attempts.ok());
    ASSERT_EQ(attempts->size(), 3u); // record() completed its answer: no double count
    EXPECT_EQ((*attempts)[0].item, "A");
    EXPECT_TRUE((*attempts)[0].ok);
    EXPECT_EQ((*attempts)[1].item, "CAT");
    EXPECT_FALSE((*attempts)[1].ok);
    EXPECT_DOUBLE_EQ((*attempts)[1].lettersPerSecond, 6);
    EXPECT_EQ((*attempts)[2].item, "S");
    auto lessons = (*store)->lessonSummaries(ann);
    ASSERT_TRUE(lessons.ok());
    ASSERT_EQ(lessons->size(), 1u);
    EXPECT_EQ(lessons->front().lesson, "Test quiz");
    EXPECT_EQ(lessons->front().bestOk, 2);
    EXPECT_EQ(lessons->front().bestAsked, 3);
    // and the lesson list shows it completed, the Review button what is due
    m_mode->showLessons();
    EXPECT_TRUE(m_mode->picker()->reviewButton()->text().contains("1 due"));
}

TEST_F(StudentModeTest, LessonErrorShowsFileAndLineAndKeepsTheSavedProgress) {
    m_mode->startLesson(lesson("broken.lua"));
    type("A");
    ASSERT_TRUE(finish());
    const QString error = m_mode->player()->errorText();
    EXPECT_TRUE(error.contains("broken.lua:4:")) << error.toStdString();
    // the app goes on: the answer is saved and another lesson runs
    auto store = db::ProgressStore::open(m_libraryPath);
    ASSERT_TRUE(store.ok());
    auto attempts = (*store)->attempts(m_mode->currentStudent());
    ASSERT_TRUE(attempts.ok());
    ASSERT_EQ(attempts->size(), 1u);
    EXPECT_TRUE(attempts->front().ok);
    m_mode->startLesson(lesson("quiz.lua"));
    EXPECT_TRUE(nextQuestion());
}

TEST_F(StudentModeTest, MissingLessonFileIsReportedInThePlayer) {
    m_mode->startLesson(lesson("gone.lua"));
    EXPECT_TRUE(m_mode->player()->errorText().contains("gone.lua:1:"));
}

TEST_F(StudentModeTest, ReviewDrillAsksWhatWasWrongAndMovesItUp) {
    const std::int64_t student = m_mode->currentStudent();
    ASSERT_NE(student, 0);
    db::Attempt wrong{QDateTime::currentSecsSinceEpoch() - 10, "Test", "S", "A", false, 0};
    ASSERT_TRUE(m_mode->store()->recordAttempt(student, wrong).ok());
    ASSERT_TRUE(m_mode->startReview().ok());
    type("S");
    ASSERT_TRUE(finish());
    EXPECT_EQ(m_mode->player()->scoreText(), "Score 1/1");
    auto due = m_mode->store()->dueItems(student, QDateTime::currentSecsSinceEpoch());
    ASSERT_TRUE(due.ok());
    EXPECT_TRUE(due->empty());
    EXPECT_FALSE(m_mode->startReview().ok()); // nothing left to review
}

TEST_F(StudentModeTest, ReproduceIsGradedFromTheSessionPose) {
    writeLesson("make.lua", "lesson { title = \"Make B\" }\nreproduce(\"B\", \"make B\")\n");
    m_mode->startLesson(lesson("make.lua"));
    ASSERT_TRUE(nextQuestion());
    ASSERT_TRUE(m_session.applyText("0B0")); // as the letter hotkeys would pose it
    m_mode->player()->checkButton()->click();
    ASSERT_TRUE(finish());
    EXPECT_EQ(m_mode->player()->scoreText(), "Score 1/1");
}

TEST_F(StudentModeTest, ASeededLessonRepeatsItsRandomChoices) {
    writeLesson("random.lua", "lesson { title = \"Random\" }\n"
                              "local w = shuffle({\"CAT\", \"DOG\", \"SUN\", \"HAT\", \"BOOK\"})[1]"
                              " .. math.random(1000000)\n"
                              "ask(\"Type \" .. w, w)\n");
    const auto firstQuestion = [this](std::optional<std::uint64_t> seed) {
        lessonSession()->setSeed(seed);
        m_mode->startLesson(lesson("random.lua"));
        EXPECT_TRUE(nextQuestion());
        const std::string text = lessonSession()->step().text;
        lessonSession()->stop();
        return text;
    };
    const std::string three = firstQuestion(3);
    EXPECT_EQ(three.rfind("Type ", 0), 0u) << three;
    EXPECT_EQ(firstQuestion(3), three);
    EXPECT_NE(firstQuestion(4), three);
}

TEST_F(StudentModeTest, StudentsKeepTheirOwnProgressAndExportIt) {
    ASSERT_TRUE(m_mode->addStudent("Ann").ok());
    EXPECT_FALSE(m_mode->addStudent("ann").ok());
    m_mode->startLesson(lesson("quiz.lua"));
    type("b");
    m_mode->showLessons();
    const QString csvPath = m_dir.filePath("ann.csv");
    ASSERT_TRUE(m_mode->exportCsv(csvPath).ok());
    QFile csv(csvPath);
    ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(csv.readAll());
    EXPECT_TRUE(text.startsWith("date,student,lesson,item,answer,ok,speed"));
    EXPECT_TRUE(text.contains(",Ann,Test quiz,A,b,no,")) << text.toStdString();
    ASSERT_TRUE(m_mode->selectStudent("Student"));
    auto other = m_mode->store()->attempts(m_mode->currentStudent());
    ASSERT_TRUE(other.ok());
    EXPECT_TRUE(other->empty());
}

TEST(ProgressFigures, AccuracyPerLetterAndSpeedOfWordsReadRight) {
    std::vector<db::Attempt> attempts = {{1, "L", "a", "a", true, 0},
                                         {2, "L", "A", "s", false, 0},
                                         {3, "L", "CAT", "cat", true, 2},
                                         {4, "L", "DOG", "dig", false, 3},
                                         {5, "L", "SUN", "sun", true, 4}};
    std::vector<db::ReviewItem> queue = {{"A", 1, 0}, {"CAT", 3, 100}};
    const ProgressFigures f = progressFigures(attempts, queue, 50);
    ASSERT_EQ(f.letterAccuracy.size(), 1u);
    EXPECT_EQ(f.letterAccuracy[0].label, "A");
    EXPECT_DOUBLE_EQ(f.letterAccuracy[0].value, 0.5);
    EXPECT_EQ(f.lettersPerSecond, (std::vector<double>{2, 4}));
    EXPECT_EQ(f.due, 1);
    EXPECT_DOUBLE_EQ(f.boxes[0].value, 1);
    EXPECT_DOUBLE_EQ(f.boxes[2].value, 1);
}

} // namespace
} // namespace hc

// Screenshots of student mode for docs/screenshots/, on a 1366x768 laptop screen: a word being
// spelled, its question, the feedback after a wrong and a right answer, the progress charts
// and the lesson list. Runs only when HANDCODE_SCREENSHOT_DIR names the folder to write to:
//   HANDCODE_SCREENSHOT_DIR=docs/screenshots xvfb-run -a -s "-screen 0 1366x768x24"
//       build/tests/app_tests --gtest_filter='StudentScreenshots.*'
#include "gui_fixture.h"
#include "window_shot.h"

#include "lessonplayer.h"
#include "lessonsession.h"
#include "mainwindow.h"
#include "studentmode.h"

#include "lesson_files.h"
#include "progress.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDeadlineTimer>
#include <QDir>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QThread>

namespace hc {
namespace {

using test::settle;
using test::waitUntil;

using test::windowShot;

// A few weeks of a student's answers, so that the charts have something to show.
void seedHistory(db::ProgressStore& store, std::int64_t student) {
    const std::int64_t day = 24 * 60 * 60;
    const std::int64_t start = QDateTime::currentSecsSinceEpoch() - 20 * day;
    const char* letters = "ABCDEFGHIKLMNOPRSTUVWY";
    int n = 0;
    for (int round = 0; round < 4; ++round)
        for (const char* c = letters; *c; ++c, ++n) {
            const bool right = (n * 7 + round * 3) % 10 < 5 + round + (*c < 'J' ? 2 : 0);
            (void)store.recordAttempt(student,
                                      db::Attempt{start + round * 5 * day + n * 60, "The alphabet",
                                                  std::string(1, *c),
                                                  right ? std::string(1, *c) : "S", right, 0});
        }
    const char* words[] = {"CAT", "DOG", "SUN", "HAT", "MILK", "BOOK", "FISH", "TREE"};
    const double speeds[] = {1.5, 1.5, 2.0, 2.5, 2.5, 3.0, 3.5, 4.0};
    for (int i = 0; i < 8; ++i)
        (void)store.recordAttempt(student, db::Attempt{start + i * 2 * day, "Words: read them",
                                                       words[i], words[i], true, speeds[i]});
}

// Lets the lesson run until `kind` is the step shown (what the hand shows is skipped).
bool runUntil(LessonSession* lesson, scripting::StepKind kind) {
    return waitUntil([&] {
        if (lesson->step().kind == kind && lesson->isRunning() &&
            (kind != scripting::StepKind::Ask || lesson->awaitingAnswer()))
            return true;
        lesson->next();
        return false;
    });
}

// Pauses a spelled word with its `letter`-th letter (0-based) on the hand.
void pauseAtLetter(MainWindow& w, int letter) {
    w.session()->pause();
    const Spelling& spelling = *w.session()->spelling();
    double at = 0;
    while (at < w.session()->duration() && spelling.letterAt(at) < letter)
        at += 0.02;
    w.session()->seek(at + 0.12);
}

TEST(StudentScreenshots, LessonQuizAndProgress) {
    const QString out = qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR");
    if (out.isEmpty())
        GTEST_SKIP() << "set HANDCODE_SCREENSHOT_DIR to write the screenshots";
    HC_REQUIRE_RENDERING();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QSettings().remove(QStringLiteral("window")); // the default layout, not a saved one
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(dir.filePath("library.sqlite").toStdString()).ok());
    test::showOnALaptopScreen(w);
    ASSERT_TRUE(w.startStudent("Maya").ok());
    StudentMode* mode = w.studentMode();
    seedHistory(*mode->store(), mode->currentStudent());
    LessonSession* lesson = mode->lessonSession();
    using scripting::StepKind;

    // seed 3 spells BLUE first, then ZERO (`handcode-cli lesson run ... --seed 3` lists them)
    lesson->setSeed(3);
    mode->startLesson(QDir(QString::fromStdString(scripting::shippedLessonsDir()))
                          .filePath("08_receptive_words.lua"));
    ASSERT_TRUE(runUntil(lesson, StepKind::Spell));
    pauseAtLetter(w, 2);
    settle(400);
    EXPECT_TRUE(windowShot(w).save(QDir(out).filePath("student-lesson.png")));

    ASSERT_TRUE(runUntil(lesson, StepKind::Ask));
    w.session()->seek(w.session()->duration()); // where the word ends: the relaxed hand
    settle(300);
    EXPECT_TRUE(windowShot(w).save(QDir(out).filePath("student-question.png")));

    // a wrong answer: the word named as it was asked, replayed with its letters highlighted
    mode->player()->answerBox()->setText("BLUR");
    mode->player()->checkButton()->click();
    settle(200);
    pauseAtLetter(w, 3);
    settle(400);
    EXPECT_TRUE(windowShot(w).save(QDir(out).filePath("student-wrong.png")));

    ASSERT_TRUE(runUntil(lesson, StepKind::Spell));
    const QString word = QString::fromStdString(lesson->step().subject);
    ASSERT_TRUE(runUntil(lesson, StepKind::Ask));
    mode->player()->answerBox()->setText(word.toLower());
    mode->player()->checkButton()->click();
    settle(200);
    pauseAtLetter(w, 1);
    settle(400);
    EXPECT_TRUE(windowShot(w).save(QDir(out).filePath("student-right.png")));

    mode->showLessons();
    mode->showProgress();
    settle(300);
    EXPECT_TRUE(windowShot(w).save(QDir(out).filePath("student-progress.png")));
    mode->showLessons();
    settle(200);
    EXPECT_TRUE(windowShot(w).save(QDir(out).filePath("student-lessons.png")));
    w.leaveStudentMode();
}

} // namespace
} // namespace hc

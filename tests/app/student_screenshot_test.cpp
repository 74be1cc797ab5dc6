// Screenshots of student mode for docs/screenshots/ (a lesson playing, a quiz answered, the
// progress charts). Runs only when HANDCODE_SCREENSHOT_DIR names the folder to write to:
//   HANDCODE_SCREENSHOT_DIR=docs/screenshots xvfb-run -a -s "-screen 0 1400x1024x24"
//       build/tests/app_tests --gtest_filter='StudentScreenshots.*'
#include "gui_fixture.h"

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
#include <QDockWidget>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QThread>

namespace hc {
namespace {

void settle(int ms) {
    QDeadlineTimer deadline(ms);
    while (!deadline.hasExpired()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(5);
    }
}

bool waitUntil(const std::function<bool()>& done) {
    QDeadlineTimer deadline(30000);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
    return true;
}

// The window as the user sees it: the widgets, with the 3D view's frame drawn into its
// container (a widget grab leaves the OpenGL window blank).
QImage shot(MainWindow& w) {
    QImage frame = w.view()->grabFrame();
    QImage image = w.grab().toImage().convertToFormat(QImage::Format_ARGB32);
    image.setDevicePixelRatio(1);
    for (QWidget* child : w.findChildren<QWidget*>()) {
        if (qstrcmp(child->metaObject()->className(), "QWindowContainer") != 0)
            continue;
        QPainter p(&image);
        p.drawImage(QRect(child->mapTo(&w, QPoint(0, 0)), child->size()), frame);
    }
    return image;
}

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

TEST(StudentScreenshots, LessonQuizAndProgress) {
    const QString out = qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR");
    if (out.isEmpty())
        GTEST_SKIP() << "set HANDCODE_SCREENSHOT_DIR to write the screenshots";
    HC_REQUIRE_RENDERING();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    // the default layout (student dock open), not one an earlier test saved
    QSettings().remove(QStringLiteral("window"));
    MainWindow w;
    ASSERT_TRUE(w.openLibrary(dir.filePath("library.sqlite").toStdString()).ok());
    auto* dock = w.findChild<QDockWidget*>(QStringLiteral("studentDock"));
    ASSERT_TRUE(dock);
    dock->show();
    w.resize(1380, 860);
    w.show();
    StudentMode* mode = w.studentMode();
    ASSERT_TRUE(mode->addStudent("Maya").ok());
    seedHistory(*mode->store(), mode->currentStudent());
    LessonSession* lesson = mode->lessonSession();

    // a lesson playing: a word spelled, its third letter highlighted (seed 3 spells BLUE
    // first, so the picture shows the U; `handcode-cli lesson run ... --seed 3` lists it)
    lesson->setSeed(3);
    mode->startLesson(QDir(QString::fromStdString(scripting::shippedLessonsDir()))
                          .filePath("08_receptive_words.lua"));
    ASSERT_TRUE(waitUntil([&] {
        if (lesson->step().kind != scripting::StepKind::Spell)
            lesson->skipPresentation();
        return lesson->step().kind == scripting::StepKind::Spell;
    }));
    w.session()->pause();
    const Spelling& spelling = *w.session()->spelling();
    double at = 0;
    while (at < w.session()->duration() && spelling.letterAt(at) < 2)
        at += 0.02;
    w.session()->seek(at + 0.1);
    settle(300);
    EXPECT_TRUE(shot(w).save(QDir(out).filePath("student-lesson.png")));

    // a quiz answered (wrong, so the expected answer shows)
    ASSERT_TRUE(waitUntil([&] {
        lesson->skipPresentation();
        return lesson->awaitingAnswer();
    }));
    mode->player()->answerBox()->setText("RUN");
    mode->player()->checkButton()->click();
    settle(100);
    w.session()->pause();
    settle(300);
    EXPECT_TRUE(shot(w).save(QDir(out).filePath("student-quiz.png")));

    // the progress charts
    mode->showLessons();
    mode->showProgress();
    settle(300);
    EXPECT_TRUE(shot(w).save(QDir(out).filePath("student-progress.png")));
    mode->showLessons();
    settle(200);
    EXPECT_TRUE(shot(w).save(QDir(out).filePath("student-lessons.png")));
}

} // namespace
} // namespace hc

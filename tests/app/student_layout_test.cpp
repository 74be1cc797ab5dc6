// Student mode on a laptop's screen: the window stays inside it and every student control is
// on screen, whole, without floating anything. Runs when HANDCODE_LAYOUT_SCREEN (WxH) is the
// size of the display's screen: tests/CMakeLists.txt runs it on Xvfb screens of 1366x768 and
// 1280x800; on any other display it skips.
#include "gui_fixture.h"

#include "lessonpicker.h"
#include "lessonplayer.h"
#include "lessonsession.h"
#include "mainwindow.h"
#include "progressview.h"
#include "studentmode.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QComboBox>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QTemporaryDir>
#include <QThread>

namespace hc {
namespace {

void settle(int ms) {
    QDeadlineTimer deadline(ms);
    while (!deadline.hasExpired()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
}

bool waitUntil(const std::function<bool()>& done) {
    QDeadlineTimer deadline(20000);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(1);
    }
    return true;
}

// Where `w` lies on the screen, and whether an ancestor cuts any of it off.
struct Placement {
    QRect onScreen;
    bool clipped = false;
};

Placement placementOf(QWidget* w) {
    Placement p;
    p.onScreen = QRect(w->mapToGlobal(QPoint(0, 0)), w->size());
    for (QWidget* a = w->parentWidget(); a; a = a->parentWidget()) {
        const QRect ancestor(a->mapToGlobal(QPoint(0, 0)), a->size());
        if (!ancestor.contains(p.onScreen))
            p.clipped = true;
    }
    return p;
}

class StudentLayout : public ::testing::Test {
protected:
    void SetUp() override {
        const QString want = qEnvironmentVariable("HANDCODE_LAYOUT_SCREEN");
        if (want.isEmpty())
            GTEST_SKIP() << "run by tests/CMakeLists.txt on a screen of HANDCODE_LAYOUT_SCREEN";
        HC_REQUIRE_RENDERING();
        const QScreen* screen = QGuiApplication::primaryScreen();
        ASSERT_TRUE(screen);
        m_screen = screen->availableGeometry();
        ASSERT_EQ(QStringLiteral("%1x%2").arg(m_screen.width()).arg(m_screen.height()), want)
            << "the display is not the screen this test is for";
        ASSERT_TRUE(m_dir.isValid());
        QSettings().remove(QStringLiteral("window"));
        m_window = std::make_unique<MainWindow>();
        ASSERT_TRUE(m_window->openLibrary(m_dir.filePath("library.sqlite").toStdString()).ok());
        m_window->show();
        m_window->view()->waitUntilExposed();
        settle(100);
    }
    void TearDown() override {
        if (m_window)
            m_window->close();
        m_window.reset();
    }

    // Every control of student mode that is shown now: on screen, whole, inside the window.
    void expectControlsOnScreen(const char* page) {
        EXPECT_TRUE(m_screen.contains(m_window->frameGeometry()))
            << page << ": the window " << m_window->frameGeometry().width() << "x"
            << m_window->frameGeometry().height() << " is larger than the screen";
        int controls = 0;
        QList<QWidget*> widgets = m_window->studentMode()->findChildren<QWidget*>();
        widgets << m_window->viewContainer();
        for (QWidget* w : widgets) {
            const bool control = qobject_cast<QAbstractButton*>(w) ||
                                 qobject_cast<QLineEdit*>(w) || qobject_cast<QComboBox*>(w) ||
                                 qobject_cast<QAbstractSlider*>(w) ||
                                 qobject_cast<QAbstractItemView*>(w) ||
                                 qobject_cast<ProgressView*>(w) || w == m_window->viewContainer();
            if (!control || !w->isVisible() || qobject_cast<QAbstractSlider*>(w->parentWidget()) ||
                qobject_cast<QLineEdit*>(w->parentWidget()))
                continue; // parts of a control (a line edit's clear button)
            if (qobject_cast<QAbstractSlider*>(w) &&
                qobject_cast<QAbstractItemView*>(w->parentWidget()->parentWidget()))
                continue; // a list's own scroll bar
            ++controls;
            const Placement p = placementOf(w);
            const QString name = QString::fromLatin1(w->metaObject()->className()) + " '" +
                                 (qobject_cast<QAbstractButton*>(w)
                                      ? qobject_cast<QAbstractButton*>(w)->text()
                                      : w->accessibleName()) +
                                 "'";
            EXPECT_TRUE(m_screen.contains(p.onScreen))
                << page << ": " << name.toStdString() << " at " << p.onScreen.x() << ","
                << p.onScreen.y() << " " << p.onScreen.width() << "x" << p.onScreen.height()
                << " is not inside the screen";
            EXPECT_FALSE(p.clipped) << page << ": " << name.toStdString() << " is cut off";
            EXPECT_GE(w->width(), std::min(24, w->minimumSizeHint().width()))
                << page << ": " << name.toStdString() << " is squeezed";
        }
        EXPECT_GT(controls, 3) << page;
    }

    QRect m_screen;
    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(StudentLayout, EveryStudentControlIsOnTheScreen) {
    EXPECT_TRUE(m_screen.contains(m_window->frameGeometry())) << "the workbench opens too large";
    m_window->enterStudentMode();
    settle(200);
    expectControlsOnScreen("lesson list");
    StudentMode* mode = m_window->studentMode();
    EXPECT_TRUE(mode->picker()->reviewButton()->isVisible());

    QFile lesson(m_dir.filePath("layout.lua"));
    ASSERT_TRUE(lesson.open(QIODevice::WriteOnly));
    lesson.write(R"lua(lesson { title = "A lesson with a long title that has to wrap somewhere", level = 1 }
say("A long instruction, as lessons give them: watch the hand closely, look at the thumb as "
    .. "much as at the fingers, and type what you read.")
show("A")
choose("Which letter is this? Pick the one the hand shows.", {"A", "S", "T", "M", "N", "E"}, "A")
ask("And which letter comes after it in the alphabet?", "B")
)lua");
    lesson.close();
    LessonSession* session = mode->lessonSession();
    session->setReadingScale(0);
    mode->startLesson(lesson.fileName());
    ASSERT_TRUE(waitUntil([&] {
        session->next();
        return session->awaitingAnswer();
    }));
    settle(200);
    expectControlsOnScreen("a multiple-choice question");
    EXPECT_EQ(mode->player()->choiceButtons().size(), 6);
    mode->player()->choiceButtons().front()->click();
    ASSERT_TRUE(waitUntil([&] {
        session->next();
        return session->awaitingAnswer();
    }));
    settle(200);
    expectControlsOnScreen("a typed question");
    for (QWidget* w : {static_cast<QWidget*>(mode->player()->answerBox()),
                       static_cast<QWidget*>(mode->player()->checkButton()),
                       static_cast<QWidget*>(mode->player()->replayButton()),
                       static_cast<QWidget*>(mode->player()->slowReplayButton()),
                       static_cast<QWidget*>(mode->player()->nextButton()),
                       static_cast<QWidget*>(mode->player()->speedSlider()),
                       static_cast<QWidget*>(mode->player()->stopButton())})
        EXPECT_TRUE(w->isVisible()) << w->metaObject()->className();

    mode->showProgress();
    settle(200);
    expectControlsOnScreen("progress");
    m_window->leaveStudentMode();
    settle(100);
    EXPECT_TRUE(m_screen.contains(m_window->frameGeometry()));
}

} // namespace
} // namespace hc

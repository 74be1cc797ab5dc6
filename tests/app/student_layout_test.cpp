// Student mode on a laptop's screen: the window stays inside it and every student control is
// on screen, whole, without floating anything. Runs when HANDCODE_LAYOUT_SCREEN (WxH) is the
// size of the display's screen: tests/CMakeLists.txt runs it on Xvfb screens of 1366x768 and
// 1280x800; on any other display it skips.
#include "gui_fixture.h"
#include "layout_check.h"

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

using test::settle;
using test::waitUntil;

class StudentLayout : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_LAYOUT_SCREEN(m_screen);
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
        QList<QWidget*> widgets = m_window->studentMode()->findChildren<QWidget*>();
        widgets << m_window->viewContainer();
        const int controls = test::expectControlsOnScreen(
            widgets, m_screen, QString::fromLatin1(page), [this](const QWidget* w) {
                return qobject_cast<const ProgressView*>(w) || w == m_window->viewContainer();
            });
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
                       static_cast<QWidget*>(mode->player()->lettersPerSecondSlider()),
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

// The instructor's workbench on a laptop's screen: the default layout shows every panel and
// control inside the screen, the window never opens larger than the screen, and a layout saved
// on a bigger screen is fitted to this one. Runs when HANDCODE_LAYOUT_SCREEN (WxH) is the size
// of the display's screen: tests/CMakeLists.txt runs it on Xvfb screens of 1366x768 and
// 1280x800. With HANDCODE_SCREENSHOT_DIR it also saves docs/screenshots/workbench.png.
#include "gui_fixture.h"
#include "layout_check.h"
#include "window_shot.h"

#include "animationauthoring.h"
#include "authoringui.h"
#include "bookmarks.h"
#include "mainwindow.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QPainter>
#include <QScreen>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

namespace hc {
namespace {

using test::settle;
using test::waitUntil;


using test::windowShot;

class WorkbenchLayout : public ::testing::Test {
protected:
    void SetUp() override {
        HC_REQUIRE_LAYOUT_SCREEN(m_screen);
        ASSERT_TRUE(m_dir.isValid());
    }
    std::unique_ptr<MainWindow> open() {
        auto w = std::make_unique<MainWindow>();
        EXPECT_TRUE(w->openLibrary(m_dir.filePath("library.sqlite").toStdString()).ok());
        w->authoringUi()->setPromptOnClose(false);
        w->show();
        w->view()->waitUntilExposed();
        settle(200);
        return w;
    }
    // Every panel and control of the workbench: visible, whole, inside the screen.
    void expectEverythingOnScreen(MainWindow& w) {
        EXPECT_TRUE(m_screen.contains(w.frameGeometry()))
            << "the window is " << w.frameGeometry().width() << "x" << w.frameGeometry().height();
        int docks = 0;
        for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
            if (!d->toggleViewAction()->isEnabled() || d->objectName() == "studentDock")
                continue;
            ++docks;
            EXPECT_TRUE(d->isVisible()) << d->windowTitle().toStdString() << " is not shown";
            EXPECT_FALSE(d->isFloating()) << d->windowTitle().toStdString();
            EXPECT_TRUE(m_screen.contains(test::onScreen(d))) << d->windowTitle().toStdString();
            EXPECT_GE(d->height(), 60) << d->windowTitle().toStdString() << " is squeezed";
        }
        EXPECT_GE(docks, 4);
        const int controls = test::expectControlsOnScreen(
            w.findChildren<QWidget*>(), m_screen, QStringLiteral("the workbench"),
            [&w](const QWidget* c) { return c == w.viewContainer(); });
        EXPECT_GT(controls, 30);
    }

    QRect m_screen;
    QTemporaryDir m_dir;
};

TEST_F(WorkbenchLayout, TheDefaultLayoutShowsEveryPanelInsideTheScreen) {
    QSettings().remove(QStringLiteral("window"));
    auto w = open();
    expectEverythingOnScreen(*w);
    const QString out = qEnvironmentVariable("HANDCODE_SCREENSHOT_DIR");
    if (!out.isEmpty() && m_screen.width() == 1366) {
        QTest::keyClicks(w->viewContainer(), QStringLiteral("eeeffffffffggiijjjjjjjjkk"));
        settle(400);
        EXPECT_TRUE(windowShot(*w).save(QDir(out).filePath("workbench.png")));
        // named bookmarks, and two of them keyed on the timeline
        Bookmarks* marks = w->authoringUi()->authoring()->bookmarks();
        marks->insert(-1, {QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"), true, "Victory"});
        marks->insert(-1, {QStringLiteral("0B0"), false, "Flat B"});
        marks->insert(-1, {QStringLiteral("Ah2PT3"), false});
        (void)w->authoringUi()->authoring()->setKey(0, *parseCode("a4b3c3DhLm4n9o6pq5r9s6T"));
        (void)w->authoringUi()->authoring()->setKey(20, *parseCode("0B0"));
        settle(400);
        EXPECT_TRUE(windowShot(*w).save(QDir(out).filePath("workbench-bookmarks.png")));
    }
    w->close();
}

TEST_F(WorkbenchLayout, ALayoutSavedOnABiggerScreenIsFittedToThisOne) {
    QSettings().remove(QStringLiteral("window"));
    {
        auto big = open();
        big->resize(1900, 1180); // as on a desktop monitor
        big->move(40, 30);
        settle(100);
        big->close(); // saves the layout
    }
    auto w = open();
    expectEverythingOnScreen(*w);
    w->close();
}

} // namespace
} // namespace hc

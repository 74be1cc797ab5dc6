// The instructor's workbench on a laptop's screen: the default layout shows every panel and
// control inside the screen, the window never opens larger than the screen, and a layout saved
// on a bigger screen is fitted to this one. Runs when HANDCODE_LAYOUT_SCREEN (WxH) is the size
// of the display's screen: tests/CMakeLists.txt runs it on Xvfb screens of 1366x768 and
// 1280x800. With HANDCODE_SCREENSHOT_DIR it also saves docs/screenshots/workbench.png.
#include "gui_fixture.h"

#include "authoringui.h"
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

void settle(int ms) {
    QDeadlineTimer deadline(ms);
    while (!deadline.hasExpired()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
}

QRect onScreen(const QWidget* w) {
    return QRect(w->mapToGlobal(QPoint(0, 0)), w->size());
}

// The window as the user sees it, the 3D view's frame drawn into its container.
QImage shot(MainWindow& w) {
    QImage frame = w.view()->grabFrame();
    QImage image = w.grab().toImage().convertToFormat(QImage::Format_ARGB32);
    image.setDevicePixelRatio(1);
    QPainter p(&image);
    QWidget* container = w.viewContainer();
    p.drawImage(QRect(container->mapTo(&w, QPoint(0, 0)), container->size()), frame);
    return image;
}

class WorkbenchLayout : public ::testing::Test {
protected:
    void SetUp() override {
        const QString want = qEnvironmentVariable("HANDCODE_LAYOUT_SCREEN");
        if (want.isEmpty())
            GTEST_SKIP() << "run by tests/CMakeLists.txt on a screen of HANDCODE_LAYOUT_SCREEN";
        HC_REQUIRE_RENDERING();
        const QScreen* screen = QGuiApplication::primaryScreen();
        ASSERT_TRUE(screen);
        m_screen = screen->availableGeometry();
        ASSERT_EQ(QStringLiteral("%1x%2").arg(m_screen.width()).arg(m_screen.height()), want);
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
            EXPECT_TRUE(m_screen.contains(onScreen(d))) << d->windowTitle().toStdString();
            EXPECT_GE(d->height(), 60) << d->windowTitle().toStdString() << " is squeezed";
        }
        EXPECT_GE(docks, 4);
        int controls = 0;
        for (QWidget* c : w.findChildren<QWidget*>()) {
            const bool control = qobject_cast<QAbstractButton*>(c) || qobject_cast<QLineEdit*>(c) ||
                                 qobject_cast<QComboBox*>(c) || qobject_cast<QAbstractSpinBox*>(c) ||
                                 qobject_cast<QAbstractSlider*>(c) ||
                                 qobject_cast<QAbstractItemView*>(c) || c == w.viewContainer();
            if (!control || !c->isVisible() || qobject_cast<QLineEdit*>(c->parentWidget()) ||
                qobject_cast<QAbstractSpinBox*>(c->parentWidget()) ||
                qobject_cast<QDockWidget*>(c->parentWidget()) || // a dock's title buttons
                (c->parentWidget() && qobject_cast<QAbstractItemView*>(c->parentWidget()->parentWidget())))
                continue;
            ++controls;
            const QRect r = onScreen(c);
            const QString name = QString::fromLatin1(c->metaObject()->className()) + " '" +
                                 (qobject_cast<QAbstractButton*>(c)
                                      ? qobject_cast<QAbstractButton*>(c)->text()
                                      : c->toolTip().left(40)) +
                                 "'";
            EXPECT_TRUE(m_screen.contains(r))
                << name.toStdString() << " at " << r.x() << "," << r.y() << " " << r.width()
                << "x" << r.height() << " is not inside the screen";
            for (QWidget* a = c->parentWidget(); a; a = a->parentWidget())
                if (!onScreen(a).contains(r)) {
                    ADD_FAILURE() << name.toStdString() << " is cut off by "
                                  << a->metaObject()->className();
                    break;
                }
            EXPECT_GE(c->width(), std::min(40, c->minimumSizeHint().width()))
                << name.toStdString() << " is squeezed to " << c->width() << " px";
        }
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
        EXPECT_TRUE(shot(*w).save(QDir(out).filePath("workbench.png")));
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

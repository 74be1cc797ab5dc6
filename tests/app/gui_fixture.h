#pragma once
// Shared by the app tests: one QGuiApplication per test process, and image comparison.

#include "code.h"
#include "offscreenrender.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QGuiApplication>
#include <QImage>
#include <QStandardPaths>
#include <QThread>
#ifdef HANDCODE_WIDGETS
#include <QApplication>
#endif

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace hc::test {

/// Lets the event loop run for `ms` milliseconds (frames, timers, queued calls).
inline void settle(int ms) {
    QDeadlineTimer deadline(ms);
    while (!deadline.hasExpired()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
}

/// Lets the event loop run until `done` (false after `ms`: a guard against a hang, not a
/// timing assertion).
inline bool waitUntil(const std::function<bool()>& done, int ms = 30000) {
    QDeadlineTimer deadline(ms);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(1);
    }
    return true;
}

/// The pose of a code the test knows to be valid (a failure, and neutral, if it is not).
inline PoseVector poseOf(const char* code) {
    auto p = parseCode(code);
    EXPECT_TRUE(p) << code;
    return p ? *p : PoseVector{};
}

inline std::vector<std::function<void()>>& tearDowns() {
    static std::vector<std::function<void()>> list;
    return list;
}
/// Runs `f` after the last test, before main() returns: Qt 3D must not be torn down by
/// static destructors, when its threads and Qt's own statics may already be gone.
inline void atTearDown(std::function<void()> f) {
    tearDowns().push_back(std::move(f));
}

class GuiEnvironment : public ::testing::Environment {
public:
    void TearDown() override {
        auto& list = tearDowns();
        while (!list.empty()) {
            auto f = std::move(list.back());
            list.pop_back();
            f();
        }
    }
};
inline ::testing::Environment* const kGuiEnvironment =
    ::testing::AddGlobalTestEnvironment(new GuiEnvironment);

/// The process's QGuiApplication (created on first use, with the offscreen fallback).
inline QGuiApplication* guiApp() {
    static QGuiApplication* app = [] {
        useOffscreenFallback();
        static int argc = 1;
        static char name[] = "app_tests";
        static char* argv[] = {name, nullptr};
#ifdef HANDCODE_WIDGETS
        auto* a = new QApplication(argc, argv); // the desktop tests need widgets
#else
        auto* a = new QGuiApplication(argc, argv);
#endif
        // The settings (window layout, recent files) go to Qt's test folders, never to the
        // user's: a test run must not change how the app opens, nor read what it saved.
        QStandardPaths::setTestModeEnabled(true);
        // Never deleted: the process ends without Qt's teardown (tests/app/test_main.cpp).
        return a;
    }();
    return app;
}

/// Empty when OpenGL rendering works here, else the reason to skip.
inline std::string renderingUnavailable() {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        return "no display (run the tests under xvfb-run -a)";
    guiApp();
    Status s = checkRenderingAvailable();
    return s ? std::string() : s.error().describe();
}

#define HC_REQUIRE_RENDERING()                                                                     \
    do {                                                                                           \
        const std::string why = ::hc::test::renderingUnavailable();                                \
        if (!why.empty())                                                                          \
            GTEST_SKIP() << "no OpenGL rendering: " << why;                                        \
    } while (0)

struct ImageDifference {
    double meanAbsolute = 255; ///< per channel, 0..255
    double fractionLarge = 1;  ///< of pixels with a channel differing by more than `large`
};

/// Compares two images of the same size channel by channel (RGBA).
inline ImageDifference compareImages(const QImage& a, const QImage& b, int large = 48) {
    ImageDifference d;
    if (a.size() != b.size() || a.isNull())
        return d;
    const QImage x = a.convertToFormat(QImage::Format_ARGB32);
    const QImage y = b.convertToFormat(QImage::Format_ARGB32);
    double sum = 0;
    long long bigPixels = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* lx = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        const auto* ly = reinterpret_cast<const QRgb*>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            const int dr = std::abs(qRed(lx[col]) - qRed(ly[col]));
            const int dg = std::abs(qGreen(lx[col]) - qGreen(ly[col]));
            const int db = std::abs(qBlue(lx[col]) - qBlue(ly[col]));
            const int da = std::abs(qAlpha(lx[col]) - qAlpha(ly[col]));
            sum += dr + dg + db + da;
            if (std::max({dr, dg, db, da}) > large)
                ++bigPixels;
        }
    }
    const double pixels = double(x.width()) * x.height();
    d.meanAbsolute = sum / (pixels * 4);
    d.fractionLarge = double(bigPixels) / pixels;
    return d;
}

} // namespace hc::test

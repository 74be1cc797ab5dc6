// keystroke_bench: latency of one authoring hotkey in the real main window.
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/bench/app/keystroke_bench [N]
// For N key presses (default 1000) sent to the 3D view's container:
//   cpu:    from the key event to HandView::poseApplied (pose, FK, skinning, vertex buffer
//           handed to Qt 3D), measured around the synchronous event delivery;
//   screen: from the key event to the completion of a QRenderCapture requested right after
//           it, i.e. the first frame rendered with the new vertices (includes the capture's
//           read-back of the frame, so it slightly overstates the time to the frame);
//   frame alone: the same capture after a camera change without a key, i.e. what the
//           renderer (e.g. Mesa's software rasteriser under Xvfb) costs by itself.
// Prints the median and the 95th percentile of each, in milliseconds.
#include "handview.h"
#include "mainwindow.h"

#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QRenderCapture>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QKeyEvent>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

struct Stats {
    double median, p95;
};

Stats stats(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    auto at = [&v](double q) {
        return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
    };
    return {at(0.5), at(0.95)};
}

// Waits for one rendered frame through the view's capture node; false on timeout.
bool waitForFrame(Qt3DRender::QRenderCapture* capture, int timeoutMs) {
    Qt3DRender::QRenderCaptureReply* reply = capture->requestCapture();
    QEventLoop loop;
    bool done = false;
    QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, &loop, [&] {
        done = true;
        loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    if (!reply->isComplete())
        loop.exec();
    else
        done = true;
    delete reply;
    return done;
}

} // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::max(10, std::atoi(argv[1])) : 1000;
    hc::prefetchHandMesh();
    QApplication app(argc, argv);
    hc::MainWindow window;
    window.show();
    bool ready = false;
    window.view()->notifyFirstFrame([&ready] { ready = true; });
    QElapsedTimer wait;
    wait.start();
    while (!ready && wait.elapsed() < 60000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    if (!ready) {
        std::fputs("keystroke_bench: the view never showed the hand\n", stderr);
        return 1;
    }
    auto* window3d = qobject_cast<Qt3DExtras::Qt3DWindow*>(window.view()->window());
    auto* capture = window3d
                        ? qobject_cast<Qt3DRender::QRenderCapture*>(window3d->activeFrameGraph())
                        : nullptr;
    if (!capture) {
        std::fputs("keystroke_bench: the view has no capture node\n", stderr);
        return 1;
    }
    QWidget* target = window.viewContainer();
    waitForFrame(capture, 5000);

    std::vector<double> cpu, screen;
    int timeouts = 0;
    // Walks every letter up and back down: each press moves a different DOF or direction.
    const char* keys = "efgijkmnoqrsabcEFGIJKMNOQRSABC";
    QElapsedTimer clock;
    for (int i = 0; i < n; ++i) {
        const char c = keys[i % 30];
        const Qt::Key key = Qt::Key(Qt::Key_A + (c >= 'a' ? c - 'a' : c - 'A'));
        const Qt::KeyboardModifiers mods = c >= 'a' ? Qt::NoModifier : Qt::ShiftModifier;
        QKeyEvent press(QEvent::KeyPress, key, mods, QString(QChar(c)));
        clock.start();
        QApplication::sendEvent(target, &press);
        cpu.push_back(double(clock.nsecsElapsed()) / 1e6);
        if (!waitForFrame(capture, 2000))
            ++timeouts;
        screen.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    // The same frame without a key press: what the renderer alone costs here.
    std::vector<double> idle;
    for (int i = 0; i < std::min(n, 200); ++i) {
        clock.start();
        window.view()->setCamera(window.view()->camera()); // marks the frame dirty
        waitForFrame(capture, 2000);
        idle.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    const Stats c = stats(cpu), s = stats(screen), r = stats(idle);
    std::printf("keystrokes: %d (%d frame timeouts)\n", n, timeouts);
    std::printf("cpu    (key event -> vertex buffer uploaded): median %.3f ms, p95 %.3f ms\n",
                c.median, c.p95);
    std::printf("screen (key event -> frame rendered):         median %.3f ms, p95 %.3f ms\n",
                s.median, s.p95);
    std::printf("frame alone (no key, %zu frames):               median %.3f ms, p95 %.3f ms\n",
                idle.size(), r.median, r.p95);
    return 0;
}

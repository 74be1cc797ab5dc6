// keystroke_bench: latency of one authoring hotkey in the real main window.
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/bench/app/keystroke_bench [N]
// For N key presses (default 1000) sent to the 3D view's container:
//   cpu:    from the key event to HandView::poseApplied (pose, FK, skinning, vertex buffer
//           handed to Qt 3D), within the synchronous event delivery;
//   key:    the whole synchronous delivery: every slot of the change (undo step, docks, DOF
//           panel, status bar) done;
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
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QKeyEvent>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <unistd.h>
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

// CPU time (user + system, ms) of each thread of this process, summed by thread name with its
// digits dropped ("llvmpipe-0", "llvmpipe-1" -> "llvmpipe-"): where a frame's work is done,
// whatever else the machine runs. Linux only; empty elsewhere.
std::map<std::string, double> threadCpu() {
    std::map<std::string, double> out;
    const double msPerTick = 1000.0 / double(sysconf(_SC_CLK_TCK));
    const QDir tasks(QStringLiteral("/proc/self/task"));
    for (const QString& tid : tasks.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile file(tasks.filePath(tid + QStringLiteral("/stat")));
        if (!file.open(QIODevice::ReadOnly))
            continue;
        const QByteArray stat = file.readAll();
        const qsizetype open = stat.indexOf('('), close = stat.lastIndexOf(')');
        if (open < 0 || close < open)
            continue;
        std::string name = stat.mid(open + 1, close - open - 1).toStdString();
        std::erase_if(name, [](char c) { return c >= '0' && c <= '9'; });
        // After the name: state, then fields 4.. ; utime and stime are fields 14 and 15.
        const QList<QByteArray> fields = stat.mid(close + 2).split(' ');
        if (fields.size() > 12)
            out[name] += (fields[11].toDouble() + fields[12].toDouble()) * msPerTick;
    }
    return out;
}

// Prints the CPU time per frame of each thread group between two threadCpu() snapshots.
void printThreadCpu(const char* what, const std::map<std::string, double>& before,
                    const std::map<std::string, double>& after, int frames) {
    double total = 0;
    std::string parts;
    for (const auto& [name, ms] : after) {
        const auto it = before.find(name);
        const double d = (ms - (it == before.end() ? 0.0 : it->second)) / frames;
        total += d;
        if (d >= 0.05)
            parts += "  " + name + " " + QString::number(d, 'f', 2).toStdString();
    }
    std::printf("%s: CPU %.2f ms a frame, all threads:%s\n", what, total, parts.c_str());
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
    // The view's frame graph has one capture node (above its last leaf).
    auto* capture = window3d && window3d->activeFrameGraph()
                        ? window3d->activeFrameGraph()->findChild<Qt3DRender::QRenderCapture*>()
                        : nullptr;
    if (!capture) {
        std::fputs("keystroke_bench: the view has no capture node\n", stderr);
        return 1;
    }
    QWidget* target = window.viewContainer();
    waitForFrame(capture, 5000);

    // When the view hands the new vertices to Qt 3D, within the key's synchronous handling.
    QElapsedTimer clock;
    qint64 appliedAt = -1;
    QObject::connect(window.view(), &hc::HandView::poseApplied, &app, [&] {
        if (appliedAt < 0)
            appliedAt = clock.nsecsElapsed();
    });

    std::vector<double> cpu, handler, screen;
    int timeouts = 0, unapplied = 0;
    // Walks every letter up and back down: each press moves a different DOF or direction.
    const char* keys = "efgijkmnoqrsabcEFGIJKMNOQRSABC";
    const auto keysBefore = threadCpu();
    for (int i = 0; i < n; ++i) {
        const char c = keys[i % 30];
        const Qt::Key key = Qt::Key(Qt::Key_A + (c >= 'a' ? c - 'a' : c - 'A'));
        const Qt::KeyboardModifiers mods = c >= 'a' ? Qt::NoModifier : Qt::ShiftModifier;
        QKeyEvent press(QEvent::KeyPress, key, mods, QString(QChar(c)));
        appliedAt = -1;
        clock.start();
        QApplication::sendEvent(target, &press);
        handler.push_back(double(clock.nsecsElapsed()) / 1e6);
        if (appliedAt < 0)
            ++unapplied;
        cpu.push_back(double(appliedAt < 0 ? clock.nsecsElapsed() : appliedAt) / 1e6);
        if (!waitForFrame(capture, 2000))
            ++timeouts;
        screen.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    const auto keysAfter = threadCpu();
    // The same frame without a key press: what the renderer alone costs here.
    std::vector<double> idle;
    for (int i = 0; i < std::min(n, 200); ++i) {
        clock.start();
        window.view()->setCamera(window.view()->camera()); // marks the frame dirty
        waitForFrame(capture, 2000);
        idle.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    const auto idleAfter = threadCpu();
    const Stats c = stats(cpu), h = stats(handler), s = stats(screen), r = stats(idle);
    const QSize size = window.view()->window()->size();
    std::printf("keystrokes: %d (%d frame timeouts, %d without a new pose), view %dx%d\n", n,
                timeouts, unapplied, size.width(), size.height());
    std::printf(
        "cpu    (key event -> vertex buffer handed to Qt 3D): median %.3f ms, p95 %.3f ms\n",
        c.median, c.p95);
    std::printf(
        "key    (key event -> all its slots done, widgets):   median %.3f ms, p95 %.3f ms\n",
        h.median, h.p95);
    std::printf(
        "screen (key event -> frame rendered):                median %.3f ms, p95 %.3f ms\n",
        s.median, s.p95);
    std::printf(
        "frame alone (no key, %3zu frames):                    median %.3f ms, p95 %.3f ms\n",
        idle.size(), r.median, r.p95);
    printThreadCpu("with a key ", keysBefore, keysAfter, n);
    printThreadCpu("frame alone", keysAfter, idleAfter, int(idle.size()));
    return 0;
}

#include "capture.h"

#include "handview.h"

#include <Qt3DRender/QFrameGraphNode>
#include <Qt3DRender/QRenderCapture>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLoggingCategory>
#include <QThread>
#include <QTimer>
#include <QWindow>

#include <memory>

namespace hc {
namespace {

Q_LOGGING_CATEGORY(lcCapture, "handcode.render.capture", QtWarningMsg)

struct Probe {
    std::function<void()> done;
    bool fired = false;
    int asked = 0;
};

void probeFrame(Qt3DRender::QRenderCapture& capture, QObject* context,
                std::shared_ptr<Probe> probe) {
    ++probe->asked;
    Qt3DRender::QRenderCaptureReply* reply = capture.requestCapture();
    QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, context,
                     [&capture, context, reply, probe] {
                         const bool shown = !isUniformImage(reply->image());
                         reply->deleteLater();
                         if (probe->fired)
                             return;
                         if (shown || probe->asked > 200) {
                             probe->fired = true;
                             probe->done();
                         } else {
                             probeFrame(capture, context, probe);
                         }
                     });
    // A request Qt 3D leaves unanswered is asked again (capture.h).
    QTimer::singleShot(kCaptureStallMs, reply, [&capture, context, reply, probe] {
        if (reply->isComplete() || probe->fired)
            return;
        // An answer now comes too late; the reply is left to the capture node (capture.h).
        QObject::disconnect(reply, nullptr, context, nullptr);
        probeFrame(capture, context, probe);
    });
}

} // namespace

bool isUniformImage(const QImage& image) {
    const QImage img = image.convertToFormat(QImage::Format_ARGB32);
    const QRgb first = img.pixel(0, 0);
    for (int y = 0; y < img.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x)
            if (line[x] != first)
                return false;
    }
    return true;
}

// Qt 3D 6.4 lost about one request in five sheets of 21 pictures while a capture node had
// several leaves below it (the capture race, handview.cpp); since it has one, none was lost
// here. A request taken into a frame that is then not drawn is lost too, so one unanswered
// for kCaptureStallMs is still asked again.
QImage captureFrame(Qt3DRender::QRenderCapture& capture, const QTimer& deadline) {
    while (deadline.isActive()) {
        std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(capture.requestCapture());
        if (!reply->isComplete()) {
            QTimer stall;
            stall.setSingleShot(true);
            stall.start(kCaptureStallMs);
            QEventLoop loop;
            QObject::connect(reply.get(), &Qt3DRender::QRenderCaptureReply::completed, &loop,
                             &QEventLoop::quit);
            QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
            QObject::connect(&stall, &QTimer::timeout, &loop, &QEventLoop::quit);
            loop.exec(QEventLoop::ExcludeUserInputEvents);
        }
        if (reply->isComplete())
            return reply->image();
        // Not deleted: the reply stays a child of the capture node (freed with it), so an
        // answer Qt 3D still gives it lands in a live object.
        reply.release();
        qCDebug(lcCapture) << "a capture request went unanswered for" << kCaptureStallMs
                           << "ms; asked again";
    }
    return {};
}

bool captureIsBottomUp() {
    return qgetenv("QT3D_RENDERER") == "rhi" && qgetenv("QSG_RHI_BACKEND") == "opengl";
}

bool waitUntilOnScreen(QWindow& window, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    // Exposed, and two more rounds of events so that the size Qt 3D reads is the window's.
    int settled = 0;
    while (settled < 2 && clock.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents, 10);
        settled = window.isExposed() && window.size().isValid() ? settled + 1 : 0;
        if (settled < 2)
            QThread::msleep(2);
    }
    return settled >= 2;
}

QImage captureSettledFrame(Qt3DRender::QRenderCapture& capture, bool bottomUp, int timeoutMs) {
    QImage previous;
    QTimer deadline;
    deadline.setSingleShot(true);
    deadline.start(timeoutMs);
    // The first frames after a change may still show older buffers (or only the clear
    // colour): keep capturing until two consecutive frames agree.
    for (int attempt = 0; attempt < 20 && deadline.isActive(); ++attempt) {
        QImage image = captureFrame(capture, deadline);
        if (image.isNull())
            break;
        if (bottomUp)
            image = image.mirrored(false, true);

        if (!image.isNull() && image == previous && (attempt >= 6 || !isUniformImage(image)))
            return image;
        previous = std::move(image);
    }
    // Out of time or attempts (a slow software rasteriser on a busy machine): a frame that
    // shows the scene is still better than none.
    if (!previous.isNull() && !isUniformImage(previous))
        return previous;
    return {};
}

int leavesBelow(const Qt3DRender::QRenderCapture& capture) {
    const auto nodes = capture.findChildren<Qt3DRender::QFrameGraphNode*>();
    int leaves = 0;
    for (const Qt3DRender::QFrameGraphNode* n : nodes)
        leaves += n->findChildren<Qt3DRender::QFrameGraphNode*>().isEmpty();
    return leaves;
}

// Qt 3D takes one capture request into each frame it prepares and answers it while it prepares
// the next, so a probe that asked again only on an answer left every other frame without one:
// the first frame showing the hand was seen one frame late. Two requests in flight put one
// into every frame, as the baseline's polling does (bench/startup/qt3d_capture_baseline.cpp).
void notifyFirstShown(Qt3DRender::QRenderCapture& capture, QObject* context,
                      std::function<void()> done) {
    auto probe = std::make_shared<Probe>();
    probe->done = std::move(done);
    probeFrame(capture, context, probe);
    probeFrame(capture, context, probe);
}

} // namespace hc

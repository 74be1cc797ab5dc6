#include "capture.h"

#include <Qt3DRender/QRenderCapture>

#include <QEventLoop>
#include <QLoggingCategory>
#include <QTimer>

#include <memory>

namespace hc {
namespace {

Q_LOGGING_CATEGORY(lcCapture, "handcode.render.capture", QtWarningMsg)

} // namespace

// Now and then Qt 3D 6.4 never answers a capture request although it goes on drawing frames
// (a sheet of 21 pictures lost one in about 1 of 5 runs here; a new request is answered by
// the next frame).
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

} // namespace hc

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

} // namespace hc

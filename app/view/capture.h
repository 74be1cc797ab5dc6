#pragma once
// One frame from a QRenderCapture, with a safety net for a request that Qt 3D 6.4 never
// answers (docs/rendering.md, "Lost capture requests" and "The capture race").

#include <QImage>

class QTimer;
namespace Qt3DRender {
class QRenderCapture;
}

namespace hc {

/// A capture request that Qt 3D has not answered after this long is asked again.
constexpr int kCaptureStallMs = 1500;

/// The image of the next frame drawn after the call (as Qt 3D returns it, not flipped); null
/// if none came before `deadline` fired. An unanswered request is left to the capture node
/// (its reply is freed with it) and asked again every kCaptureStallMs.
QImage captureFrame(Qt3DRender::QRenderCapture& capture, const QTimer& deadline);

} // namespace hc

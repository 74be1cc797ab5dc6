#pragma once
// One frame from a QRenderCapture, with a safety net for a request that Qt 3D 6.4 never
// answers (docs/rendering.md, "Lost capture requests" and "The capture race").

#include <QImage>

#include <functional>

class QObject;
class QTimer;
class QWindow;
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

/// Whether captures come bottom row first (Qt 6.4's RHI renderer on OpenGL).
bool captureIsBottomUp();
/// Waits (processing events, at most `timeoutMs`) until `window` is on screen at its size.
bool waitUntilOnScreen(QWindow& window, int timeoutMs);
/// Captures until two consecutive frames agree and returns the frame (upright when
/// `bottomUp`); on timeout the last frame that shows the scene, or a null image.
QImage captureSettledFrame(Qt3DRender::QRenderCapture& capture, bool bottomUp, int timeoutMs);
/// How many frame-graph leaves lie below `capture`.
int leavesBelow(const Qt3DRender::QRenderCapture& capture);
/// Calls `done` once, when a frame that is not of one colour has been captured; the replies'
/// connections have `context` as their receiver.
void notifyFirstShown(Qt3DRender::QRenderCapture& capture, QObject* context,
                      std::function<void()> done);

} // namespace hc

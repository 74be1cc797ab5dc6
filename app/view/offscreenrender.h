#pragma once
// Rendering poses to images (PNG files, contact sheets, golden-image tests).
// Needs a QGuiApplication on a platform with OpenGL: a desktop session or Xvfb
// (`xvfb-run -a -s "-screen 0 1280x1024x24" handcode-cli render ...`); docs/rendering.md,
// "Offscreen pictures".

#include "dof.h"
#include "handview.h"
#include "result.h"
#include "viewtypes.h"

#include <QElapsedTimer>
#include <QImage>

#include <memory>

class QTimer;
namespace Qt3DRender {
class QRenderCapture;
} // namespace Qt3DRender

namespace hc {

/// Call before constructing the QGuiApplication of a rendering tool: without a usable display
/// Qt would abort, so the offscreen platform is kept as a fallback and reported cleanly by
/// checkRenderingAvailable(). Does nothing when QT_QPA_PLATFORM is set.
void useOffscreenFallback();
/// Ok when a QGuiApplication exists and can create an OpenGL context; else why not.
Status checkRenderingAvailable();

/// A motion as two pictures taken with one camera, so that they line up.
struct MotionPictures {
    QImage first; ///< the pose the motion starts from
    QImage last;  ///< the pose it goes to
};

/// Renders many poses at one size through one view window (cheaper than one view per pose).
class PoseRenderer {
public:
    /// `size`: output size in pixels; `supersample`: rendering scale before downsizing (1..4;
    /// RenderOptions::supersample says why 1.5).
    explicit PoseRenderer(QSize size, double supersample = 1.5);
    ~PoseRenderer();
    PoseRenderer(const PoseRenderer&) = delete;
    PoseRenderer& operator=(const PoseRenderer&) = delete;

    /// One image of the pose; an error when nothing could be rendered.
    Result<QImage> render(const PoseVector& pose, const Appearance& appearance);
    /// Both ends of a motion on a transparent background, framed together.
    Result<MotionPictures> renderMotion(const PoseVector& from, const PoseVector& to,
                                        const Appearance& appearance);
    QSize size() const { return m_size; }
    /// The view it draws with (to give it another hand: HandView::setRiggedHand).
    HandView& view() { return *m_view; }
    /// Frames captured so far (the warm-up frame included): what a render costs.
    int framesCaptured() const { return m_frames; }

private:
    /// `framing`: the ball the camera frames; the pose's own when null.
    Result<QImage> render(const PoseVector& pose, const Appearance& appearance,
                          const HandView::Sphere* framing);
    /// The next frame that shows the scene, downsized. `keyed`: drawn over studio::kKey, whose
    /// pixels get the studio backdrop.
    Result<QImage> grab(bool keyed = false);
    /// The next frame Qt 3D draws (upright); null when none came before `deadline`.
    QImage captureNextFrame(const QTimer& deadline);

    std::unique_ptr<HandView> m_view;
    Qt3DRender::QRenderCapture* m_capture = nullptr;
    QSize m_size;
    double m_supersample;
    bool m_bottomUp = false;
    bool m_exposed = false;      ///< the window is on screen (waited for in the first grab)
    bool m_warm = false;         ///< the frame that loads the scene's resources has been drawn
    bool m_backdropWarm = false; ///< the same for the GPU studio backdrop
    int m_frames = 0;
    QElapsedTimer m_clock; ///< since the window was shown
};

/// Renders one pose to an image of options.size.
Result<QImage> renderPoseToImage(const PoseVector& pose, const RenderOptions& options);

} // namespace hc

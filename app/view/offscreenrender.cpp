#include "offscreenrender.h"

#include "capture.h"
#include "handview.h"
#include "studiobackdrop.h"

#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QRenderCapture>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QLoggingCategory>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QTimer>
#include <QWindow>

#include <cmath>

namespace hc {
namespace {

// QT_LOGGING_RULES="handcode.render.debug=true" (and --verbose for handcode-cli) shows when
// each captured frame arrived.
Q_LOGGING_CATEGORY(lcRender, "handcode.render", QtWarningMsg)

constexpr int kMaxSide = 4096;
constexpr int kTimeoutMs = 30000;
// Frames asked for after the warm-up frame before giving up on one that shows the scene.
constexpr int kMaxAttempts = 8;

// Straight-alpha image from the same frame over black and over white: where the two differ,
// the background shows through (alpha = 1 - (white - black)).
QImage matte(const QImage& overBlack, const QImage& overWhite) {
    const QImage b = overBlack.convertToFormat(QImage::Format_RGB32);
    const QImage w = overWhite.convertToFormat(QImage::Format_RGB32);
    QImage out(b.size(), QImage::Format_ARGB32);
    for (int y = 0; y < b.height(); ++y) {
        const auto* lb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        const auto* lw = reinterpret_cast<const QRgb*>(w.constScanLine(y));
        auto* lo = reinterpret_cast<QRgb*>(out.scanLine(y));
        for (int x = 0; x < b.width(); ++x) {
            const int d = ((qRed(lw[x]) - qRed(lb[x])) + (qGreen(lw[x]) - qGreen(lb[x])) +
                           (qBlue(lw[x]) - qBlue(lb[x]))) /
                          3;
            const int a = std::clamp(255 - d, 0, 255);
            if (a == 0) {
                lo[x] = qRgba(0, 0, 0, 0);
                continue;
            }
            auto un = [a](int c) { return std::clamp(c * 255 / a, 0, 255); };
            lo[x] = qRgba(un(qRed(lb[x])), un(qGreen(lb[x])), un(qBlue(lb[x])), a);
        }
    }
    return out;
}

} // namespace

void useOffscreenFallback() {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")
                                       ? "xcb;offscreen"
                                       : "wayland;xcb;offscreen");
}

Status checkRenderingAvailable() {
    if (!QGuiApplication::instance())
        return Error{"rendering needs a QGuiApplication"};
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
        return Error{"the '" + platform.toStdString() +
                     "' platform has no OpenGL; run under a display, e.g. xvfb-run -a"};
    QOffscreenSurface surface;
    surface.create();
    QOpenGLContext context;
    if (!context.create() || !context.makeCurrent(&surface))
        return Error{"no OpenGL context could be created on this display"};
    context.doneCurrent();
    return Ok{};
}

PoseRenderer::PoseRenderer(QSize size, double supersample)
    : m_view(std::make_unique<HandView>()), m_size(size),
      m_supersample(
          std::clamp(supersample, 1.0,
                     std::max(1.0, double(kMaxSide) / std::max(size.width(), size.height())))),
      // Qt 6.4's RHI renderer returns OpenGL captures bottom row first.
      m_bottomUp(captureIsBottomUp()) {
    auto* w = static_cast<Qt3DExtras::Qt3DWindow*>(m_view->window());
    // HandView's frame graph has one QRenderCapture (above its last leaf).
    m_capture = w->activeFrameGraph()->findChild<Qt3DRender::QRenderCapture*>();
    w->setFlags(Qt::Tool | Qt::FramelessWindowHint | Qt::WindowDoesNotAcceptFocus);
    w->resize(QSize(int(std::lround(size.width() * m_supersample)),
                    int(std::lround(size.height() * m_supersample))));
    w->setPosition(0, 0);
    w->show();
    m_clock.start();
    // The view builds the hand in a call it queues to itself; run it now, so that the
    // first frame already loads the hand's buffers.
    QCoreApplication::sendPostedEvents(m_view.get(), QEvent::MetaCall);
    // The window comes on screen in the first grab(), after the first picture has set the
    // scene up: Qt 3D draws its first frames while the events are processed there, and they
    // should not load (and llvmpipe compile) a backdrop that the picture does without.
}

PoseRenderer::~PoseRenderer() = default;

QImage PoseRenderer::captureNextFrame(const QTimer& deadline) {
    if (!m_capture || !deadline.isActive())
        return {};
    QImage image = captureFrame(*m_capture, deadline);
    if (image.isNull())
        return {};
    ++m_frames;
    qCDebug(lcRender) << "frame" << m_frames << "captured" << m_clock.elapsed()
                      << "ms after the window was shown";
    return m_bottomUp ? image.mirrored(false, true) : image;
}

// Qt 3D loads what a frame needs (shader programs, buffers, textures) while it draws that
// frame and draws with them from the next one: the first frame after the scene was built
// shows only the clear colour. A change made later (pose, colours, camera) is synced into
// the frame that answers the next capture request. So one warm-up frame is drawn and
// dropped, and after it every picture is exactly the next frame. A frame of one colour is
// never returned (a safety net for a renderer that needs longer: ask again).
Result<QImage> PoseRenderer::grab(bool keyed) {
    QTimer deadline;
    deadline.setSingleShot(true);
    deadline.start(kTimeoutMs);
    QImage frame;
    // No capture before the window is on screen at its size: it would be lost
    // (HandView::waitUntilExposed).
    if (!m_exposed) {
        m_view->waitUntilExposed();
        m_exposed = true;
    }
    // Over the key colour a frame without the hand is of one colour, so the loop below
    // already skips it: no warm-up frame is needed. The GPU backdrop (joints overlay) is not
    // of one colour, so the first frame that draws it is a warm-up again.
    const bool backdrop = m_view->appearance().background.kind == Background::Kind::Studio;
    if (!keyed && (!m_warm || (backdrop && !m_backdropWarm))) {
        if (captureNextFrame(deadline).isNull())
            return Error{"the renderer produced no frame (is an OpenGL display available?)"};
        m_warm = true;
        m_backdropWarm = m_backdropWarm || backdrop;
    }
    for (int attempt = 0; attempt < kMaxAttempts && frame.isNull(); ++attempt) {
        QImage image = captureNextFrame(deadline);
        if (image.isNull())
            break;
        if (!isUniformImage(image))
            frame = std::move(image);
    }
    if (frame.isNull())
        return Error{"the renderer produced no frame (is an OpenGL display available?)"};
    m_warm = true;
    frame = frame.convertToFormat(QImage::Format_ARGB32);
    if (keyed)
        studio::paintBehind(frame, studio::kKey.rgb());
    if (frame.size() != m_size)
        frame = frame.scaled(m_size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    return frame;
}

Result<QImage> PoseRenderer::render(const PoseVector& pose, const Appearance& appearance) {
    return render(pose, appearance, nullptr);
}

Result<MotionPictures> PoseRenderer::renderMotion(const PoseVector& from, const PoseVector& to,
                                                  const Appearance& appearance) {
    // One camera for both, framing the ball around the two balls of the hand's poses.
    m_view->setPose(from);
    const HandView::Sphere a = m_view->poseBounds();
    m_view->setPose(to);
    const HandView::Sphere b = m_view->poseBounds();
    const float d = glm::length(b.centre - a.centre);
    HandView::Sphere both = a.radius >= d + b.radius ? a : b;
    if (a.radius < d + b.radius && b.radius < d + a.radius) {
        both.radius = (d + a.radius + b.radius) / 2;
        both.centre = a.centre + (b.centre - a.centre) * ((both.radius - a.radius) / d);
    }
    Appearance transparent = appearance;
    transparent.background = {Background::Kind::Transparent, Qt::transparent};
    Result<QImage> first = render(from, transparent, &both);
    if (!first)
        return first.error();
    Result<QImage> last = render(to, transparent, &both);
    if (!last)
        return last.error();
    return MotionPictures{std::move(*first), std::move(*last)};
}

Result<QImage> PoseRenderer::render(const PoseVector& pose, const Appearance& appearance,
                                    const HandView::Sphere* framing) {
    m_view->setPose(pose);
    const auto show = [&](const Appearance& a) {
        m_view->setAppearance(a); // frames the pose
        if (framing)
            m_view->setViewPreset(a.view, *framing);
    };
    // The studio backdrop is painted behind the hand after the capture (one shader program
    // less to compile), unless something see-through is blended over it (the joints overlay).
    const bool keyed = appearance.background.kind == Background::Kind::Studio && !appearance.joints;
    m_view->setBackdropDrawn(!keyed);
    if (keyed) {
        Appearance a = appearance;
        a.background = {Background::Kind::Solid, studio::kKey};
        show(a);
        return grab(true);
    }
    if (appearance.background.kind != Background::Kind::Transparent) {
        show(appearance);
        return grab();
    }
    // Window surfaces carry no reliable alpha channel, so transparency is recovered by
    // rendering the same frame over black and over white.
    Appearance a = appearance;
    a.background = {Background::Kind::Solid, Qt::black};
    show(a);
    Result<QImage> black = grab();
    if (!black)
        return black;
    a.background.color = Qt::white;
    m_view->setBackground(a.background);
    Result<QImage> white = grab();
    if (!white)
        return white;
    m_view->setBackground(appearance.background);
    return matte(*black, *white);
}

Result<QImage> renderPoseToImage(const PoseVector& pose, const RenderOptions& options) {
    if (options.size.width() < 16 || options.size.height() < 16 ||
        options.size.width() > kMaxSide || options.size.height() > kMaxSide)
        return Error{"image size must be between 16 and 4096 pixels a side"};
    if (Status s = checkRenderingAvailable(); !s)
        return s.error();
    PoseRenderer renderer(options.size, options.supersample);
    return renderer.render(pose, options.appearance);
}

} // namespace hc

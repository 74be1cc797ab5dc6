#include "handview.h"

#include "capture.h"
#include "forearm.h"

#include "handmesh.h"
#include "kinematics.h"
#include "labelatlas.h"
#include "qt3dlifetime.h"
#include "riggedscene.h"
#include "scenegeometry.h"
#include "scenematerials.h"
#include "scenemesh.h"
#include "skinning.h"
#include "studiobackdrop.h"

#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QFrameGraphNode>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QViewport>

#include <QMouseEvent>
#include <QPointer>
#include <QTimer>
#include <QVector3D>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace hc {
namespace {

QVector3D qvec(glm::vec3 v) {
    return QVector3D(v.x, v.y, v.z);
}
glm::vec3 rgb(const QColor& c) {
    return {float(c.redF()), float(c.greenF()), float(c.blueF())};
}
QVector3D qrgb(const QColor& c) {
    return qvec(rgb(c));
}

} // namespace

struct HandView::Scene {
    QPointer<Qt3DExtras::Qt3DWindow> window;
    Qt3DCore::QEntity* root = nullptr;
    Qt3DRender::QCamera* camera = nullptr;
    Qt3DRender::QRenderCapture* capture = nullptr;
    Qt3DRender::QClearBuffers* clear = nullptr;
    Qt3DRender::QLayer* backgroundLayer = nullptr;
    Qt3DRender::QLayer* opaqueLayer = nullptr;
    Qt3DRender::QLayer* ghostLayer = nullptr;
    Qt3DRender::QLayer* labelLayer = nullptr;
    scene::DynamicMesh* background = nullptr;
    scene::DynamicMesh* hand = nullptr;
    scene::DynamicMesh* skeleton = nullptr;
    scene::DynamicMesh* labels = nullptr;
    scene::DynamicMesh* thumb = nullptr;  ///< the thumb drawn through the fingers
    scene::DynamicMesh* target = nullptr; ///< setTargetPose's see-through hand
    std::vector<glm::vec3> targetPositions, targetNormals;
    std::vector<ShadedVertex> targetVertices;
    std::vector<std::uint32_t> thumbIndices;
    Qt3DRender::QMaterial* backgroundMaterial = nullptr;
    Qt3DRender::QMaterial* skinMaterial = nullptr;
    Qt3DRender::QMaterial* ghostMaterial = nullptr;
    Qt3DRender::QMaterial* skeletonMaterial = nullptr;
    Qt3DRender::QMaterial* labelMaterial = nullptr;
    Qt3DRender::QMaterial* xrayMaterial = nullptr;
    scene::LabelAtlas* atlas = nullptr;
    bool ghostAttached = false;
    bool backdropDrawn = true; ///< setBackdropDrawn
    bool bottomUp = false;
    bool cameraMoved = false; ///< by the user: keep their view when the mesh arrives

    HandModel model = HandModel::standard();
    bool customModel = false; ///< bone lengths not the standard's: a mesh of its own
    std::shared_ptr<const HandMesh> customMesh;
    Handedness customMeshHand = Handedness::Right;
    std::shared_ptr<const HandMesh> mesh;
    std::unique_ptr<Skinner> skinner;
    std::shared_ptr<rig::RiggedHand> rig; ///< setRiggedHand's hand, drawn instead of the mesh
    /// The triangles of the hand drawn, and its skin in a pose (`t`: the pose's FK).
    const std::vector<std::uint32_t>& indices() const {
        return rig ? rig->indices() : mesh->indices;
    }
    void skin(const JointTransforms& t, const JointAngles& angles, SkinCorrection upTo,
              const SkinColors& colors, std::vector<glm::vec3>& p, std::vector<glm::vec3>& n,
              std::vector<ShadedVertex>& out, std::size_t* untangled = nullptr) const {
        if (rig)
            return scene::fillRiggedVertices(*rig, angles, colors, p, n, out, untangled);
        skinner->skin(t, p, n, upTo, untangled);
        fillHandVertices(*mesh, p, n, colors, out);
    }
    std::vector<JointLabel> jointLabels;
    bool indicesUploaded = false;
    std::vector<glm::vec3> positions, normals;
    std::vector<ShadedVertex> vertices;
    glm::vec3 centre{0, 80, 0};
    float radius = 140;        ///< bounding sphere of the posed hand
    float neutralRadius = 140; ///< of the neutral hand: keeps the scale of renders comparable
    glm::vec3 neutralCentre{0, 80, 0}; ///< of the neutral hand

    QPoint lastMouse;
    Qt::MouseButtons dragButtons;
};

HandView::HandView(QObject* parent) : QObject(parent), m_scene(std::make_unique<Scene>()) {
    using namespace Qt3DRender;
    Scene& s = *m_scene;
    s.window = qt3d::takeWindow(); // docs/rendering.md, "Teardown"
    s.window->installEventFilter(this);

    s.root = new Qt3DCore::QEntity;
    s.camera = new QCamera(s.root); // part of this view's scene, so it goes with it
    s.backgroundLayer = new QLayer(s.root);
    s.opaqueLayer = new QLayer(s.root);
    s.ghostLayer = new QLayer(s.root);
    s.labelLayer = new QLayer(s.root);

    // Frame graph. The capture node sits above the last leaf only: Qt 3D 6.4 builds each
    // leaf's render view in a job of its own, on its thread pool, and every leaf below a
    // capture node checks for a request (locked) and then takes it (not locked). Two leaves
    // below one node can both take the one request; the second takeFirst() on the empty list
    // corrupts it and the heap ("Requested capture rectangle is outside framebuffer" from the
    // garbage request, requests never answered, glibc aborts; docs/rendering.md, "The capture
    // race"). The RHI renderer reads the capture back when the frame's render pass ends, so
    // the picture is still of the whole frame.
    auto* surface = new QRenderSurfaceSelector;
    surface->setSurface(s.window);
    auto* viewport = new QViewport(surface);
    viewport->setNormalizedRect(QRectF(0, 0, 1, 1));
    auto* cameraSelector = new QCameraSelector(viewport);
    cameraSelector->setCamera(s.camera);
    s.clear = new QClearBuffers(cameraSelector);
    s.clear->setBuffers(QClearBuffers::ColorDepthBuffer);
    new QNoDraw(s.clear);
    // Draw order: background, opaque hand or skeleton, see-through hand, labels on top.
    for (QLayer* layer : {s.backgroundLayer, s.opaqueLayer, s.ghostLayer, s.labelLayer}) {
        QFrameGraphNode* parent = cameraSelector;
        if (layer == s.labelLayer)
            parent = s.capture = new QRenderCapture(cameraSelector);
        auto* filter = new QLayerFilter(parent);
        filter->addLayer(layer);
    }
    qt3d::replaceFrameGraph(s.window, surface);

    s.backgroundMaterial = scene::makeBackgroundMaterial(s.root);
    s.skinMaterial = scene::makeShadedMaterial(s.root, false);
    s.ghostMaterial = scene::makeShadedMaterial(s.root, true);
    s.skeletonMaterial = scene::makeShadedMaterial(s.root, false);
    s.xrayMaterial = scene::makeXrayMaterial(s.root);
    for (auto* m : {s.skinMaterial, s.ghostMaterial, s.skeletonMaterial, s.xrayMaterial})
        scene::setStudioLights(m);

    s.background = new scene::DynamicMesh(s.root, {{"vertexPosition", 3}});
    const float triangle[] = {-1, -1, 0, 3, -1, 0, -1, 3, 0};
    s.background->setGeometry(triangle, sizeof(triangle), {0, 1, 2});
    s.background->addComponent(s.backgroundMaterial);
    s.background->addComponent(s.backgroundLayer);

    const std::vector<scene::AttributeSpec> shaded = {
        {"vertexPosition", 3}, {"vertexNormal", 3}, {"vertexColor", 4}};
    s.hand = new scene::DynamicMesh(s.root, shaded);
    s.hand->addComponent(s.skinMaterial);
    s.hand->addComponent(s.opaqueLayer);
    s.skeleton = new scene::DynamicMesh(s.root, shaded);
    s.skeleton->addComponent(s.skeletonMaterial);
    s.skeleton->addComponent(s.opaqueLayer);
    s.thumb = new scene::DynamicMesh(s.root, shaded);
    s.thumb->addComponent(s.xrayMaterial);
    s.thumb->addComponent(s.ghostLayer); // after the opaque hand
    s.thumb->setEnabled(false);
    s.target = new scene::DynamicMesh(s.root, shaded);
    s.target->addComponent(s.ghostMaterial);
    s.target->addComponent(s.ghostLayer); // over the opaque hand
    s.target->setEnabled(false);

    // The labels' texture and material come with the first use of the overlay
    // (ensureLabelTexture).
    s.atlas = new scene::LabelAtlas(s.root);
    s.labels = new scene::DynamicMesh(
        s.root, {{"vertexPosition", 3}, {"vertexTexCoord", 2}, {"vertexOffset", 2}});
    s.labels->addComponent(s.labelLayer);

    s.window->setRootEntity(s.root);
    s.bottomUp = captureIsBottomUp();

    prefetchHandMesh();
    applyBackground();
    applyOverlay();
    setViewPreset(m_appearance.view);
    // Let the window come up while the mesh is still being built.
    QTimer::singleShot(0, this, [this] { ensureModel(); });
}

// The window outlives the view (qt3dlifetime.h): nothing of the view may be left in it.
HandView::~HandView() {
    Scene& s = *m_scene;
    if (!s.window)
        return; // deleted by someone else (it should not be): nothing left to park
    s.window->removeEventFilter(this);
    for (auto* reply : s.capture->findChildren<Qt3DRender::QRenderCaptureReply*>())
        disconnect(reply, nullptr, this, nullptr);
    qt3d::parkWindow(s.window, s.root);
}

QWindow* HandView::window() const {
    return m_scene->window;
}

void HandView::ensureModel() {
    if (m_scene->skinner)
        return;
    rebuildModel();
    if (!m_scene->cameraMoved)
        setViewPreset(m_appearance.view, neutralBounds());
}

void HandView::rebuildModel() {
    Scene& s = *m_scene;
    s.model.setHandedness(m_appearance.handedness);
    s.skinner.reset();
    if (s.customModel) {
        if (!s.customMesh || s.customMeshHand != m_appearance.handedness) {
            s.customMesh = std::make_shared<HandMesh>(buildHandMesh(s.model));
            s.customMeshHand = m_appearance.handedness;
        }
        s.mesh = s.customMesh;
    } else {
        s.mesh = defaultHandMesh(m_appearance.handedness);
    }
    s.skinner = std::make_unique<Skinner>(s.model, *s.mesh);
    s.indicesUploaded = false;
    s.thumbIndices = thumbTriangles(*s.mesh);
    if (s.rig) {
        s.rig->setMirrored(s.rig->rigSide() != m_appearance.handedness);
        s.thumbIndices.clear();
    }
    s.jointLabels = jointLabels(s.model);
    std::vector<scene::LabelAtlas::Entry> entries;
    for (const JointLabel& l : s.jointLabels) {
        const glm::vec3 c = digitColor(l.digit);
        entries.push_back({QString::fromStdString(l.text), QColor::fromRgbF(c.r, c.g, c.b)});
    }
    s.atlas->setEntries(std::move(entries));

    // The neutral hand's size fixes the framing, so every pose is shown at the same scale.
    const PoseVector pose = m_pose;
    const JointAngles angles = m_angles;
    m_pose = PoseVector{};
    m_angles = JointAngles{};
    applyPose();
    s.neutralRadius = s.radius;
    s.neutralCentre = s.centre;
    m_pose = pose;
    m_angles = angles;
    applyPose();
}

void HandView::setHandModel(const HandModel& model) {
    Scene& s = *m_scene;
    const HandModel standard = HandModel::standard();
    bool custom = false;
    for (int j = 0; j < kJointCount; ++j)
        custom = custom || model.boneLength(j) != standard.boneLength(j);
    const Handedness hand = s.model.handedness();
    const BendOrder order = s.model.bendOrder();
    s.model = model;
    s.model.setHandedness(hand);
    s.model.setBendOrder(order);
    s.customModel = custom;
    s.customMesh.reset();
    if (s.skinner)
        rebuildModel(); // else ensureModel() builds it
}

const HandModel& HandView::handModel() const {
    return m_scene->model;
}

void HandView::setRiggedHand(std::shared_ptr<const rig::RiggedHand> hand) {
    m_scene->rig = hand ? std::make_shared<rig::RiggedHand>(*hand) : nullptr;
    if (m_scene->skinner)
        rebuildModel(); // else ensureModel() builds it
}

bool HandView::hasRiggedHand() const {
    return m_scene->rig != nullptr;
}

void HandView::setPose(const PoseVector& pose) {
    m_pose = pose;
    m_angles = toAngles(pose, paperProfile());
    applyPose();
}

void HandView::setJointAngles(const JointAngles& angles) {
    const Profile& paper = paperProfile();
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const double steps = std::round(angles[i] / paper.step[i]);
        m_pose[i] = std::isfinite(steps)
                        ? int(std::clamp(steps, double(-kMaxSteps), double(kMaxSteps)))
                        : 0;
    }
    // An animation holding a shape sends the same angles frame after frame: the hand is still
    // then, so it is untangled once and not skinned again while the hold lasts.
    // (Within a micro-degree: a spline's flat segment sums its basis to 1 only to rounding.)
    bool held = m_moving;
    for (std::size_t i = 0; i < angles.size() && held; ++i)
        held = std::abs(angles[i] - m_angles[i]) < 1e-6;
    if (held && m_heldUntangled)
        return;
    m_angles = angles;
    m_holding = held;
    applyPose();
    m_holding = false;
    m_heldUntangled = held;
}

void HandView::setMoving(bool moving) {
    if (moving == m_moving)
        return;
    m_moving = moving;
    m_heldUntangled = false;
    if (!moving)
        applyPose(); // the still hand with its folds untangled
}

void HandView::applyPose() {
    m_heldUntangled = false; // (setJointAngles sets it again for a held shape)
    Scene& s = *m_scene;
    if (!s.skinner)
        return; // applied by ensureModel() once the mesh is ready
    const JointTransforms t =
        s.rig ? s.rig->joints(m_angles) : forwardKinematics(s.model, m_angles);
    const SkinColors colors{rgb(skinToneColor(m_appearance.tone)),
                            rgb(palmColor(m_appearance.tone)), rgb(nailColor(m_appearance.tone))};
    s.skin(t, m_angles,
           m_moving && !m_holding ? SkinCorrection::Corrected : SkinCorrection::Untangle, colors,
           s.positions, s.normals, s.vertices, &m_untangled);
    const std::size_t bytes = s.vertices.size() * sizeof(ShadedVertex);
    if (s.indicesUploaded) {
        s.hand->setVertices(s.vertices.data(), bytes);
    } else {
        s.hand->setGeometry(s.vertices.data(), bytes, s.indices());
        s.indicesUploaded = true;
    }

    if (!s.positions.empty())
        framingBall(s.positions, t, s.centre, s.radius);

    if (m_appearance.thumbThrough && !m_appearance.joints) {
        // Tinted toward the thumb's colour of the overlay, so that it reads as the thumb
        // wherever it shows through.
        std::vector<ShadedVertex> tinted = s.vertices;
        const glm::vec3 thumb = digitColor(Digit::Thumb);
        for (ShadedVertex& v : tinted)
            v.color = glm::vec4(glm::mix(glm::vec3(v.color), thumb, 0.45f), v.color.a);
        s.thumb->setGeometry(tinted.data(), bytes, s.thumbIndices);
    }

    if (m_appearance.joints) {
        const ShadedMesh overlay = buildSkeletonOverlay(s.model, t);
        s.skeleton->setGeometry(overlay.vertices.data(),
                                overlay.vertices.size() * sizeof(ShadedVertex), overlay.indices);
        std::vector<glm::vec3> anchors;
        // The forearm's label (the translations) on its framed part, not at its far end.
        for (const JointLabel& l : s.jointLabels)
            anchors.push_back(l.joint == JointId::Forearm ? forearmPoint(t, 0.5f * kFramedForearm)
                                                          : jointPosition(t, l.joint));
        std::vector<float> v;
        std::vector<std::uint32_t> idx;
        s.atlas->billboards(anchors, 10.5f * s.model.overallScale(), 5.0f * s.model.overallScale(),
                            v, idx);
        s.labels->setGeometry(v.data(), v.size() * sizeof(float), idx);
    }
    applyTarget();
    emit poseApplied();
}

void HandView::setTargetPose(const std::optional<PoseVector>& target) {
    m_target = target;
    applyTarget();
}

// The target in a cool tint, half see-through, so that both hands read where they differ.
void HandView::applyTarget() {
    Scene& s = *m_scene;
    if (!m_target || !s.skinner) {
        s.target->setEnabled(false);
        return;
    }
    const JointAngles angles = toAngles(*m_target, paperProfile());
    const glm::vec3 tint(0.35f, 0.55f, 0.95f);
    const SkinColors colors{tint, tint * 0.9f, tint};
    s.skin(forwardKinematics(s.model, angles), angles, SkinCorrection::Untangle, colors,
           s.targetPositions, s.targetNormals, s.targetVertices);
    for (ShadedVertex& v : s.targetVertices)
        v.color.a = 0.38f;
    s.target->setGeometry(s.targetVertices.data(), s.targetVertices.size() * sizeof(ShadedVertex),
                          s.indices());
    s.target->setEnabled(true);
}

void HandView::setAppearance(const Appearance& appearance) {
    const bool newHand = appearance.handedness != m_appearance.handedness;
    m_appearance = appearance;
    if (newHand && m_scene->skinner)
        rebuildModel();
    applyBackground();
    applyOverlay(); // also re-applies the pose (tone, overlay geometry)
    setViewPreset(appearance.view);
}

void HandView::setViewPreset(ViewPreset view) {
    setViewPreset(view, poseBounds());
}

void HandView::setViewPreset(ViewPreset view, const Sphere& bounds) {
    Scene& s = *m_scene;
    m_appearance.view = view;
    const QSize size = s.window->size();
    const float aspect = float(size.width()) / float(std::max(1, size.height()));
    OrbitCamera c = OrbitCamera::preset(view, m_appearance.handedness, bounds.centre, 1);
    // Poses share the neutral hand's scale, but a closed hand is allowed to fill a little more.
    c.distance = c.fitDistance(std::max(bounds.radius, 0.85f * s.neutralRadius) * 1.04f, aspect);
    setCamera(c);
}

HandView::Sphere HandView::poseBounds() const {
    return {m_scene->centre, m_scene->radius};
}

HandView::Sphere HandView::neutralBounds() const {
    constexpr float kSpelledWristReach = 20; // mm: Z's strokes translate the wrist 20 mm
    return {m_scene->neutralCentre, m_scene->neutralRadius + kSpelledWristReach};
}

void HandView::setSkinTone(SkinTone tone) {
    m_appearance.tone = tone;
    applyPose();
}

void HandView::setHandedness(Handedness hand) {
    if (hand == m_appearance.handedness)
        return;
    m_appearance.handedness = hand;
    if (m_scene->skinner)
        rebuildModel();
    // Mirror the camera too, so the picture is the mirror image of the right hand's.
    m_camera.azimuth = -m_camera.azimuth;
    m_camera.target.x = -m_camera.target.x;
    applyCamera();
}

void HandView::setJointsOverlay(bool on) {
    m_appearance.joints = on;
    applyOverlay();
}

// Qt 3D uploads every texture of the scene, drawn or not, and generating the label texture's
// mipmaps made llvmpipe compile its blitter (~65 ms of CPU before the first frame, LLVM; found
// with perf, docs/rendering.md "Start-up"), so the texture exists only once the overlay is on.
void HandView::ensureLabelTexture() {
    using namespace Qt3DRender;
    Scene& s = *m_scene;
    if (s.labelMaterial)
        return;
    auto* texture = new QTexture2D(s.root);
    texture->setMinificationFilter(QAbstractTexture::LinearMipMapLinear);
    texture->setMagnificationFilter(QAbstractTexture::Linear);
    texture->setGenerateMipMaps(true);
    texture->addTextureImage(s.atlas);
    s.labelMaterial = scene::makeLabelMaterial(s.root, texture);
    s.labels->addComponent(s.labelMaterial);
}

void HandView::applyOverlay() {
    Scene& s = *m_scene;
    const bool ghost = m_appearance.joints;
    if (ghost)
        ensureLabelTexture();
    if (ghost != s.ghostAttached) {
        s.hand->removeComponent(ghost ? s.skinMaterial : s.ghostMaterial);
        s.hand->removeComponent(ghost ? s.opaqueLayer : s.ghostLayer);
        s.hand->addComponent(ghost ? s.ghostMaterial : s.skinMaterial);
        s.hand->addComponent(ghost ? s.ghostLayer : s.opaqueLayer);
        s.ghostAttached = ghost;
    }
    s.skeleton->setEnabled(ghost);
    s.labels->setEnabled(ghost);
    s.thumb->setEnabled(m_appearance.thumbThrough && !ghost);
    applyPose();
}

void HandView::setBackground(const Background& background) {
    m_appearance.background = background;
    applyBackground();
}

void HandView::setBackdropDrawn(bool drawn) {
    m_scene->backdropDrawn = drawn;
    applyBackground();
}

void HandView::applyBackground() {
    Scene& s = *m_scene;
    const Background& b = m_appearance.background;
    // Offscreen pictures on the studio background paint it on the CPU (setBackdropDrawn).
    s.background->setEnabled(b.kind != Background::Kind::Transparent && s.backdropDrawn);
    switch (b.kind) {
    case Background::Kind::Studio:
        scene::setParameter(s.backgroundMaterial, "topColor", qrgb(studio::kTop));
        scene::setParameter(s.backgroundMaterial, "bottomColor", qrgb(studio::kBottom));
        scene::setParameter(s.backgroundMaterial, "vignette", studio::kVignette);
        s.clear->setClearColor(studio::kBottom);
        break;
    case Background::Kind::Solid:
        scene::setParameter(s.backgroundMaterial, "topColor", qrgb(b.color));
        scene::setParameter(s.backgroundMaterial, "bottomColor", qrgb(b.color));
        scene::setParameter(s.backgroundMaterial, "vignette", 0.0f);
        s.clear->setClearColor(b.color);
        break;
    case Background::Kind::Transparent:
        s.clear->setClearColor(QColor(0, 0, 0, 0));
        break;
    }
}

void HandView::setCamera(const OrbitCamera& camera) {
    m_camera = camera;
    m_scene->cameraMoved = false;
    applyCamera();
}

void HandView::applyCamera() {
    Scene& s = *m_scene;
    const QSize size = s.window->size();
    const float aspect = float(size.width()) / float(std::max(1, size.height()));
    s.camera->lens()->setPerspectiveProjection(m_camera.fieldOfView, aspect,
                                               std::max(5.0f, m_camera.distance - 600),
                                               m_camera.distance + 900);
    s.camera->setPosition(qvec(m_camera.eye()));
    s.camera->setViewCenter(qvec(m_camera.target));
    s.camera->setUpVector(qvec(m_camera.up()));
}

bool HandView::eventFilter(QObject* watched, QEvent* event) {
    Scene& s = *m_scene;
    if (watched != s.window)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto* e = static_cast<QMouseEvent*>(event);
        s.lastMouse = e->position().toPoint();
        s.dragButtons = e->buttons();
        return true;
    }
    case QEvent::MouseMove: {
        auto* e = static_cast<QMouseEvent*>(event);
        const QPoint p = e->position().toPoint();
        const QPoint d = p - s.lastMouse;
        s.lastMouse = p;
        if (e->buttons() & Qt::LeftButton) {
            m_camera.orbit(-0.4f * float(d.x()), 0.4f * float(d.y()));
        } else if (e->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
            // Millimetres per pixel at the target's depth, so the hand follows the pointer.
            const float mmPerPixel = 2 * m_camera.distance *
                                     std::tan(glm::radians(m_camera.fieldOfView) / 2) /
                                     float(std::max(1, s.window->height()));
            m_camera.pan(-mmPerPixel * float(d.x()), mmPerPixel * float(d.y()));
        } else {
            return false;
        }
        s.cameraMoved = true;
        applyCamera();
        return true;
    }
    case QEvent::MouseButtonDblClick:
        setViewPreset(m_appearance.view);
        return true;
    case QEvent::Wheel: {
        auto* e = static_cast<QWheelEvent*>(event);
        m_camera.zoom(std::pow(0.9985f, float(e->angleDelta().y())));
        s.cameraMoved = true;
        applyCamera();
        return true;
    }
    case QEvent::Resize:
        applyCamera();
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

bool HandView::waitUntilExposed(int timeoutMs) {
    return waitUntilOnScreen(*m_scene->window, timeoutMs);
}

QImage HandView::grabFrame(int timeoutMs) {
    ensureModel();
    if (!waitUntilExposed(timeoutMs))
        return {};
    return captureSettledFrame(*m_scene->capture, m_scene->bottomUp, timeoutMs);
}

int HandView::leavesBelowCapture() const {
    return leavesBelow(*m_scene->capture);
}

void HandView::notifyFirstFrame(std::function<void()> done) {
    ensureModel();
    notifyFirstShown(*m_scene->capture, this, std::move(done));
}

} // namespace hc

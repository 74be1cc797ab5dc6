#pragma once
// The 3D view of the hand. All Qt 3D code of the application lives behind this class, so the
// renderer can be replaced without touching the rest: the view reads a pose computed by core/
// and applies it ("controller computes, scene applies").

#include "dof.h"
#include "orbitcamera.h"
#include "skeleton.h"
#include "viewtypes.h"

#include <QImage>
#include <QObject>

#include <functional>
#include <memory>
#include <optional>

class QWindow;

namespace hc::rig {
class RiggedHand;
}

namespace hc {

/// True when every pixel of `image` has one colour: a frame that shows only the clear colour.
bool isUniformImage(const QImage& image);

/// Starts building the default hand mesh on a worker thread (call early; it takes a while).
void prefetchHandMesh();

/// Ends the process with `status`, after flushing stdio, without running any destructor:
/// Qt 3D 6.4 cannot be shut down safely, so its windows are never deleted (HandView's
/// destructor parks them; docs/rendering.md, "Teardown"). Call it once everything the user
/// made is saved and closed, in place of returning from main().
[[noreturn]] void endProcess(int status);
/// How many Qt 3D windows of views that went are waiting for the next view (for the tests).
int parkedWindowCount();

/// The 3D view. Its destructor does not delete the Qt 3D window: it takes it out of any
/// container, hides it and parks it for the next view, so a process holds at most as many
/// Qt 3D windows as it ever had views at once.
class HandView : public QObject {
    Q_OBJECT
public:
    explicit HandView(QObject* parent = nullptr);
    ~HandView() override;

    /// The native window the view draws into: show it, or embed it with
    /// QWidget::createWindowContainer. The view keeps it: destroying the view takes the window
    /// out of its container again, before the container could delete it.
    QWindow* window() const;

    /// Poses the hand: forward kinematics, CPU skinning and one vertex-buffer upload.
    void setPose(const PoseVector& pose);
    const PoseVector& pose() const { return m_pose; }
    /// Poses the hand from joint values (degrees / mm), e.g. an animation between its keys;
    /// pose() becomes the nearest step vector under the paper profile.
    void setJointAngles(const JointAngles& angles);
    /// The joint values shown (those of pose() after setPose).
    const JointAngles& jointAngles() const { return m_angles; }
    /// While moving (an animation playing), poses get the skin's correctives but skip what is
    /// left of its untangling, the costly part (docs/skinning.md, "The stages"): the frames
    /// keep their rate. A shape the animation holds (the same angles twice in a row) and
    /// the still hand, drawn again when the motion stops, are untangled.
    void setMoving(bool moving);
    bool isMoving() const { return m_moving; }
    /// Vertices the untangling moved in the pose drawn (0 in motion or without folds).
    std::size_t untangledVertices() const { return m_untangled; }

    /// Applies every appearance setting at once; resets the camera to the preset view.
    void setAppearance(const Appearance& appearance);
    const Appearance& appearance() const { return m_appearance; }
    /// Moves the camera to a preset, framing the current pose.
    void setViewPreset(ViewPreset view);
    /// A ball around the posed hand, in mm (world space).
    struct Sphere {
        glm::vec3 centre{0, 0, 0};
        float radius = 0;
    };
    /// The ball around the hand as posed now (once its mesh is built).
    Sphere poseBounds() const;
    /// The ball around the neutral, open hand and the start of its forearm, grown by the
    /// furthest a spelled letter moves the wrist (Z's strokes, 20 mm): framing it keeps every
    /// letter of a spelled word in view, fingers included, whatever the pose when the camera
    /// moves.
    Sphere neutralBounds() const;
    /// Moves the camera to a preset, framing `bounds` (e.g. the hand in two poses).
    void setViewPreset(ViewPreset view, const Sphere& bounds);
    void setSkinTone(SkinTone tone);
    /// Right hand, or its mirror image (a left hand).
    void setHandedness(Handedness hand);
    /// Poses a hand of other proportions (bone lengths; its handedness and bend order are
    /// the view's): the same joint values, a mesh built around the new skeleton.
    void setHandModel(const HandModel& model);
    /// The hand drawn (HandModel::standard() unless setHandModel was called).
    const HandModel& handModel() const;
    /// Draws a third-party rigged hand (core/rig, docs/rigs.md) in place of the default one,
    /// mirrored to the view's side; null for the default hand again.
    void setRiggedHand(std::shared_ptr<const rig::RiggedHand> hand);
    bool hasRiggedHand() const;
    /// A second, see-through hand in `target`'s pose drawn over the hand (a shape the student
    /// made, compared with the one asked for); nullopt takes it away.
    void setTargetPose(const std::optional<PoseVector>& target);
    const std::optional<PoseVector>& targetPose() const { return m_target; }
    /// Teaching overlay: skeleton and DOF letters over a see-through hand.
    void setJointsOverlay(bool on);
    void setBackground(const Background& background);
    /// Whether a studio or solid background is drawn by the backdrop's triangle (the
    /// default). Off: the clear colour alone, for offscreen pictures that paint the studio
    /// backdrop on the CPU over a key colour (PoseRenderer).
    void setBackdropDrawn(bool drawn);

    const OrbitCamera& camera() const { return m_camera; }
    void setCamera(const OrbitCamera& camera);

    /// Renders until a complete, settled frame is available and returns it (blocks in a
    /// local event loop; the window must be shown). On timeout the last frame that shows the
    /// scene, or a null image when there is none.
    QImage grabFrame(int timeoutMs = 30000);
    /// Waits (processing events, at most `timeoutMs`) until the window is on screen at its
    /// size. Qt 3D 6.4 takes a capture request into the next frame it prepares, and a frame
    /// prepared while the window cannot be drawn to is dropped with it: the request is never
    /// answered (docs/rendering.md, "The capture race").
    bool waitUntilExposed(int timeoutMs = 10000);
    /// How many frame-graph leaves lie below the capture node (for the tests: it must be one,
    /// docs/rendering.md "The capture race").
    int leavesBelowCapture() const;
    /// Calls `done` once, when the first frame showing the hand has been rendered.
    void notifyFirstFrame(std::function<void()> done);

signals:
    /// Emitted after a new pose has been uploaded.
    void poseApplied();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Scene;
    void ensureModel();
    void rebuildModel();
    void applyPose();
    void applyCamera();
    void applyBackground();
    void applyTone();
    void applyOverlay();
    void applyTarget();
    void ensureLabelTexture();

    std::unique_ptr<Scene> m_scene;
    PoseVector m_pose{};
    JointAngles m_angles{}; ///< what is drawn; m_pose is its nearest step vector
    bool m_moving = false;
    bool m_holding = false;       ///< applyPose() for a held shape: untangle though moving
    bool m_heldUntangled = false; ///< the held shape is drawn untangled: nothing to redo
    std::size_t m_untangled = 0;
    Appearance m_appearance;
    OrbitCamera m_camera;
    std::optional<PoseVector> m_target;
};

} // namespace hc

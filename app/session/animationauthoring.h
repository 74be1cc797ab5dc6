#pragma once
// What the user authors besides the pose: the bookmarks and the keyframe animation on the
// timeline, with its current frame, and which library entry it was opened from. The
// animation is shown through the session's player (Session::showAnimation), so playing,
// looping, speed and scrubbing are the session's; the keys live here. Qt Core only.

#include "animation.h"
#include "bookmarks.h"
#include "result.h"

#include <QObject>
#include <QString>

#include <cstddef>
#include <optional>

namespace hc {

class Session;

class AnimationAuthoring : public QObject {
    Q_OBJECT
public:
    /// Works on `session` (not owned; must outlive this object).
    explicit AnimationAuthoring(Session* session, QObject* parent = nullptr);

    Session* session() const { return m_session; }
    Bookmarks* bookmarks() const { return m_bookmarks; }

    // --- bookmarks into the pose and the keys ----------------------------------------------
    /// Poses the hand with the checked bookmarks added top to bottom (Session::changePose).
    Status executeChecked();
    /// Keys the checked bookmarks (their sum) at the current frame.
    Status keyChecked();

    // --- the animation ---------------------------------------------------------------------
    const Animation& animation() const { return m_animation; }
    /// Replaces the animation (e.g. an entry opened for editing, named `entryName`).
    void setAnimation(Animation animation, const QString& entryName = {});
    /// An empty animation at frame 0 (30 fps, flat), editing no entry.
    void newAnimation();
    /// Sets (or replaces) the key at a whole frame >= 0.
    Status setKey(double frame, const PoseVector& pose);
    /// Keys the pose the user set (Session::pose()) at the current frame.
    Status keyCurrentPose();
    /// Moves key `index` to another frame; an error when a key is already there.
    Status moveKey(std::size_t index, double frame);
    /// Copies key `index` to `frame` (nullopt: the first free frame after the last key).
    Result<std::size_t> duplicateKey(std::size_t index, std::optional<double> frame = {});
    /// Deletes key `index`; false when out of range.
    bool deleteKey(std::size_t index);
    /// Index of the key at exactly `frame`, or -1.
    int keyAt(double frame) const;
    Status setFps(double fps);
    void setInterpolation(Interpolation mode);

    /// The frame keys are set at and the timeline's cursor shows (may lie after the last key).
    double currentFrame() const { return m_frame; }
    /// Moves the cursor (a whole frame, >= 0) and shows the animation there, paused.
    void setCurrentFrame(double frame);
    /// Shows the animation in the session's player at the current frame, playing or not.
    void preview(bool play);
    /// True while the session's player holds this animation.
    bool isPreviewing() const { return m_previewing; }

    /// The library entry the animation was opened from ("" for a new one).
    const QString& entryName() const { return m_entryName; }
    void setEntryName(const QString& name) { m_entryName = name; }

    /// Keys or settings changed since the last markSaved().
    bool isModified() const { return m_modified; }
    void markSaved();

    /// The animation as a library entry stores it: space-separated FRAME:CODE keys, after a
    /// header line with its fps and interpolation unless they are 30 fps, flat.
    static std::string libraryCode(const Animation& animation);

signals:
    /// Keys, fps or interpolation changed.
    void animationChanged();
    void currentFrameChanged(double frame);
    void modifiedChanged(bool modified);

private:
    void edited();
    void onSessionTime(double seconds);

    Session* m_session;
    Bookmarks* m_bookmarks;
    Animation m_animation;
    QString m_entryName;
    double m_frame = 0;
    bool m_previewing = false;
    bool m_loading = false; ///< set while this object loads the session's player
    bool m_modified = false;
};

} // namespace hc

#pragma once
// Plays a keyframe animation in real time: samples joint values (between the keys, not
// rounded to steps) at the wall-clock time scaled by a speed factor, and hands them on.

#include "animation.h"
#include "dof.h"
#include "profile.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace hc {

class AnimationPlayer : public QObject {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.25;
    static constexpr double kMaxSpeed = 4.0;
    /// The speeds a front end offers, slowest first; 1 (the animation's own rate) among them.
    static constexpr double kSpeedChoices[] = {0.25, 0.5, 0.75, 1.0, 1.5, 2.0};
    /// Wall-clock seconds the last pose is held before a looping animation starts again.
    static constexpr double kLoopPause = 0.6;

    explicit AnimationPlayer(QObject* parent = nullptr);

    /// Loads an animation (stopped, at time 0) and emits its first frame.
    void setAnimation(Animation animation, const Profile& profile = paperProfile());
    /// Stops and forgets the animation (nothing is emitted).
    void clear();
    const Animation& animation() const { return m_animation; }
    bool hasAnimation() const { return !m_animation.empty(); }

    /// Starts or resumes playing (from the start when at the end).
    void play();
    void pause();
    void togglePlaying();
    bool isPlaying() const { return m_timer.isActive(); }

    /// Playback speed factor, clamped to kMinSpeed..kMaxSpeed.
    void setSpeed(double factor);
    double speed() const { return m_speed; }
    void setLooping(bool on);
    bool isLooping() const { return m_loop; }

    /// The current position in animation seconds (0..duration()).
    double time() const { return m_time; }
    /// Seconds from the start to the last key.
    double duration() const { return m_animation.duration(); }
    /// Moves to an animation time (clamped) and emits that frame.
    void seek(double seconds);
    /// The joint values at an animation time (clamped to the animation).
    JointAngles sampleAt(double seconds) const;

    /// Moves on by `wallSeconds` of real time at the current speed, as the timer does:
    /// wraps (after kLoopPause) when looping, else stops at the end.
    void advance(double wallSeconds);

signals:
    /// A new frame to show: joint values and the animation time they belong to.
    void frame(const JointAngles& angles, double seconds);
    void playingChanged(bool playing);
    /// Reached the end of a non-looping animation.
    void finished();

private:
    void tick();
    void emitFrame();

    Animation m_animation;
    Profile m_profile;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_time = 0;
    double m_held = 0; ///< wall seconds spent on the last pose while looping
    double m_speed = 1;
    bool m_loop = true;
};

} // namespace hc

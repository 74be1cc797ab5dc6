#include "animationplayer.h"

#include <algorithm>
#include <cmath>

namespace hc {

namespace {
// 30 ticks a second: the animations are authored at 30 fps, and a slow (software) renderer
// only ever draws the latest pose, so ticks never queue up.
constexpr int kTickMs = 33;
} // namespace

AnimationPlayer::AnimationPlayer(QObject* parent) : QObject(parent), m_profile(paperProfile()) {
    m_timer.setInterval(kTickMs);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &AnimationPlayer::tick);
}

void AnimationPlayer::setAnimation(Animation animation, const Profile& profile) {
    pause();
    m_animation = std::move(animation);
    m_profile = profile;
    m_time = 0;
    m_held = 0;
    emitFrame();
}

void AnimationPlayer::clear() {
    pause();
    m_animation = Animation{};
    m_time = 0;
    m_held = 0;
}

void AnimationPlayer::play() {
    if (m_animation.empty() || isPlaying())
        return;
    if (m_time >= duration()) {
        m_time = 0;
        m_held = 0;
        emitFrame();
    }
    m_clock.start();
    m_timer.start();
    emit playingChanged(true);
}

void AnimationPlayer::pause() {
    if (!isPlaying())
        return;
    m_timer.stop();
    emit playingChanged(false);
}

void AnimationPlayer::togglePlaying() {
    if (isPlaying())
        pause();
    else
        play();
}

void AnimationPlayer::setSpeed(double factor) {
    if (!std::isfinite(factor))
        return;
    m_speed = std::clamp(factor, kMinSpeed, kMaxSpeed);
}

void AnimationPlayer::setLooping(bool on) {
    m_loop = on;
}

void AnimationPlayer::seek(double seconds) {
    if (m_animation.empty() || !std::isfinite(seconds))
        return;
    m_time = std::clamp(seconds, 0.0, duration());
    m_held = 0;
    emitFrame();
}

JointAngles AnimationPlayer::sampleAt(double seconds) const {
    if (!std::isfinite(seconds))
        seconds = 0;
    return m_animation.sampleAtTime(std::clamp(seconds, 0.0, duration()), m_profile);
}

void AnimationPlayer::advance(double wallSeconds) {
    if (m_animation.empty() || !(wallSeconds > 0))
        return;
    const double end = duration();
    if (m_time < end) {
        m_time += wallSeconds * m_speed;
        if (m_time < end) {
            emitFrame();
            return;
        }
        // The part of this step past the end counts toward the pause on the last pose.
        m_held = (m_time - end) / m_speed;
        m_time = end;
        emitFrame();
    } else {
        m_held += wallSeconds;
    }
    if (!m_loop) {
        pause();
        emit finished();
        return;
    }
    if (m_held >= kLoopPause) {
        m_time = std::min((m_held - kLoopPause) * m_speed, end);
        m_held = 0;
        emitFrame();
    }
}

void AnimationPlayer::tick() {
    // Real elapsed time, so playback keeps its speed however long a frame takes to draw.
    const double seconds = double(m_clock.nsecsElapsed()) * 1e-9;
    m_clock.start();
    advance(seconds);
}

void AnimationPlayer::emitFrame() {
    emit frame(sampleAt(m_time), m_time);
}

} // namespace hc

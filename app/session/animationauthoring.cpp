#include "animationauthoring.h"

#include "library_format.h"
#include "session.h"

#include <cmath>

namespace hc {

namespace {

Status checkFrame(double frame) {
    if (!std::isfinite(frame) || frame < 0 || frame > kMaxFrame || frame != std::floor(frame))
        return Error{"a key frame must be a whole number from 0 to " +
                     std::to_string(long(kMaxFrame))};
    return Ok{};
}

} // namespace

AnimationAuthoring::AnimationAuthoring(Session* session, QObject* parent)
    : QObject(parent), m_session(session), m_bookmarks(new Bookmarks(this)) {
    connect(m_session, &Session::timeChanged, this, &AnimationAuthoring::onSessionTime);
    // Whatever else the player is given (an entry, a typed animation, a spelled word, a
    // pose) ends the preview of the authored animation.
    connect(m_session, &Session::animationChanged, this, [this] {
        if (!m_loading)
            m_previewing = false;
    });
}

Status AnimationAuthoring::executeChecked() {
    auto sum = m_bookmarks->checkedSum(&m_session->resolver());
    if (!sum)
        return sum.error();
    m_session->changePose(*sum, tr("Execute bookmarks"));
    return Ok{};
}

Status AnimationAuthoring::keyChecked() {
    if (!m_bookmarks->anyChecked())
        return Error{"no bookmark is checked"};
    auto sum = m_bookmarks->checkedSum(&m_session->resolver());
    if (!sum)
        return sum.error();
    return setKey(m_frame, *sum);
}

void AnimationAuthoring::setAnimation(Animation animation, const QString& entryName) {
    m_animation = std::move(animation);
    m_entryName = entryName;
    m_frame = m_animation.firstFrame();
    emit animationChanged();
    emit currentFrameChanged(m_frame);
    markSaved();
    preview(false);
}

void AnimationAuthoring::newAnimation() {
    setAnimation(Animation{}, {});
}

Status AnimationAuthoring::setKey(double frame, const PoseVector& pose) {
    if (Status s = checkFrame(frame); !s)
        return s;
    if (Status s = m_animation.setKey(frame, pose); !s)
        return s;
    edited();
    return Ok{};
}

Status AnimationAuthoring::keyCurrentPose() {
    return setKey(m_frame, m_session->pose());
}

Status AnimationAuthoring::moveKey(std::size_t index, double frame) {
    if (index >= m_animation.size())
        return Error{"no such key"};
    if (Status s = checkFrame(frame); !s)
        return s;
    const Keyframe key = m_animation.keys()[index];
    if (key.frame == frame)
        return Ok{};
    if (keyAt(frame) >= 0)
        return Error{"frame " + std::to_string(long(frame)) + " already has a key"};
    m_animation.removeKeyAt(index);
    if (Status s = m_animation.setKey(frame, key.pose); !s) {
        (void)m_animation.setKey(key.frame, key.pose); // put it back
        return s;
    }
    edited();
    return Ok{};
}

Result<std::size_t> AnimationAuthoring::duplicateKey(std::size_t index,
                                                     std::optional<double> frame) {
    if (index >= m_animation.size())
        return Error{"no such key"};
    const Keyframe key = m_animation.keys()[index];
    const double to = frame ? *frame : std::floor(m_animation.lastFrame()) + 1;
    if (Status s = checkFrame(to); !s)
        return s.error();
    if (keyAt(to) >= 0)
        return Error{"frame " + std::to_string(long(to)) + " already has a key"};
    if (Status s = m_animation.setKey(to, key.pose); !s)
        return s.error();
    edited();
    return std::size_t(keyAt(to));
}

bool AnimationAuthoring::deleteKey(std::size_t index) {
    if (!m_animation.removeKeyAt(index))
        return false;
    edited();
    return true;
}

int AnimationAuthoring::keyAt(double frame) const {
    const auto& keys = m_animation.keys();
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (keys[i].frame == frame)
            return int(i);
    return -1;
}

Status AnimationAuthoring::setFps(double fps) {
    if (fps == m_animation.fps())
        return Ok{};
    if (Status s = m_animation.setFps(fps); !s)
        return s;
    edited();
    return Ok{};
}

void AnimationAuthoring::setInterpolation(Interpolation mode) {
    if (mode == m_animation.interpolation())
        return;
    m_animation.setInterpolation(mode);
    edited();
}

void AnimationAuthoring::setCurrentFrame(double frame) {
    if (!std::isfinite(frame))
        return;
    frame = std::clamp(std::round(frame), 0.0, kMaxFrame);
    if (frame != m_frame) {
        m_frame = frame;
        emit currentFrameChanged(m_frame);
    }
    if (m_animation.empty())
        return;
    if (!m_previewing)
        preview(false);
    else {
        m_session->pause();
        m_session->seek(m_frame / m_animation.fps());
    }
}

void AnimationAuthoring::preview(bool play) {
    if (m_animation.empty())
        return;
    m_loading = true;
    m_session->showAnimation(m_animation, m_session->profile(), m_frame / m_animation.fps(), play);
    m_loading = false;
    m_previewing = true;
}

void AnimationAuthoring::onSessionTime(double seconds) {
    // Only playing moves the cursor: a paused seek was asked for by setCurrentFrame, and the
    // player clamps to the last key while the cursor may lie after it.
    if (!m_previewing || !m_session->isPlaying())
        return;
    const double frame = std::round(seconds * m_animation.fps());
    if (frame != m_frame) {
        m_frame = frame;
        emit currentFrameChanged(m_frame);
    }
}

void AnimationAuthoring::markSaved() {
    if (!m_modified)
        return;
    m_modified = false;
    emit modifiedChanged(false);
}

void AnimationAuthoring::edited() {
    emit animationChanged();
    if (!m_modified) {
        m_modified = true;
        emit modifiedChanged(true);
    }
    const bool playing = m_previewing && m_session->isPlaying();
    preview(playing);
}

std::string AnimationAuthoring::libraryCode(const Animation& animation) {
    return db::animationCode(animation);
}

} // namespace hc

#include "animation.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hc {

namespace {

std::string number(double v) {
    // Frames are usually whole numbers; print them without a trailing ".000000".
    if (v == std::floor(v) && std::fabs(v) < 1e15)
        return std::to_string(static_cast<long long>(v));
    return std::to_string(v);
}

Status checkFrame(double frame) {
    if (!std::isfinite(frame))
        return Error{"frame must be a finite number"};
    if (frame < 0)
        return Error{"frames must be non-negative (" + number(frame) + ")"};
    if (frame > kMaxFrame)
        return Error{"frame " + number(frame) + " is beyond the last allowed frame " +
                     number(kMaxFrame)};
    return Ok{};
}

Status checkPose(const PoseVector& pose) {
    for (int i = 0; i < kDofCount; ++i) {
        if (pose[i] > kMaxSteps || pose[i] < -kMaxSteps)
            return Error{std::string("DOF '") + dofInfo(i).letter + "' is beyond ±" +
                         std::to_string(kMaxSteps) + " steps"};
    }
    return Ok{};
}

Status checkRate(double fps, const char* what) {
    if (!std::isfinite(fps) || fps <= 0 || fps > kMaxFps)
        return Error{std::string(what) + " must be above 0 and at most " + number(kMaxFps) +
                     " frames per second"};
    return Ok{};
}

// Fritsch–Carlson style tangent at an interior key from the secants on either side
// (Brodlie's weighted harmonic mean, which handles unequal key spacing). Zero at a local
// extremum or plateau; otherwise bounded by 3x either secant, which keeps both adjacent
// cubic segments monotone, so the curve never overshoots the keys.
double monotoneTangent(double hPrev, double dPrev, double hNext, double dNext) {
    if (dPrev * dNext <= 0)
        return 0.0;
    const double w1 = 2 * hNext + hPrev;
    const double w2 = hNext + 2 * hPrev;
    return (w1 + w2) / (w1 / dPrev + w2 / dNext);
}

double clampBetween(double v, double a, double b) {
    return a < b ? std::clamp(v, a, b) : std::clamp(v, b, a);
}

} // namespace

std::string_view interpolationName(Interpolation mode) {
    switch (mode) {
    case Interpolation::Flat:
        return "flat";
    case Interpolation::Linear:
        return "linear";
    case Interpolation::Stepped:
        return "stepped";
    case Interpolation::Smooth:
        return "smooth";
    }
    return "flat";
}

std::optional<Interpolation> interpolationFromName(std::string_view name) {
    for (Interpolation mode : {Interpolation::Flat, Interpolation::Linear, Interpolation::Stepped,
                               Interpolation::Smooth}) {
        if (name == interpolationName(mode))
            return mode;
    }
    return std::nullopt;
}

double stepDistance(const PoseVector& a, const PoseVector& b) {
    double sum = 0;
    for (int d = 0; d < kDofCount; ++d) {
        const double step = double(a[d]) - double(b[d]);
        sum += step * step;
    }
    return std::sqrt(sum);
}

Result<Animation> Animation::fromKeys(std::vector<Keyframe> keys, double fps, Interpolation mode) {
    Animation a;
    if (Status s = a.setFps(fps); !s)
        return s.error();
    a.m_mode = mode;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string where = "key " + std::to_string(i + 1) + ": ";
        if (Status s = checkFrame(keys[i].frame); !s)
            return Error{where + s.error().message};
        if (Status s = checkPose(keys[i].pose); !s)
            return Error{where + s.error().message};
        if (i > 0 && keys[i].frame == keys[i - 1].frame)
            return Error{where + "frame " + number(keys[i].frame) + " appears twice"};
        if (i > 0 && keys[i].frame < keys[i - 1].frame)
            return Error{where + "frames must ascend (" + number(keys[i].frame) + " after " +
                         number(keys[i - 1].frame) + ")"};
    }
    a.m_keys = std::move(keys);
    a.updateTangents();
    return a;
}

Status Animation::setKey(double frame, const PoseVector& pose) {
    if (Status s = checkFrame(frame); !s)
        return s;
    if (Status s = checkPose(pose); !s)
        return s;
    auto it = std::lower_bound(m_keys.begin(), m_keys.end(), frame,
                               [](const Keyframe& k, double f) { return k.frame < f; });
    if (it != m_keys.end() && it->frame == frame)
        it->pose = pose;
    else
        m_keys.insert(it, Keyframe{frame, pose});
    updateTangents();
    return Ok{};
}

bool Animation::removeKey(double frame) {
    auto it = std::find_if(m_keys.begin(), m_keys.end(),
                           [frame](const Keyframe& k) { return k.frame == frame; });
    if (it == m_keys.end())
        return false;
    m_keys.erase(it);
    updateTangents();
    return true;
}

bool Animation::removeKeyAt(std::size_t index) {
    if (index >= m_keys.size())
        return false;
    m_keys.erase(m_keys.begin() + static_cast<std::ptrdiff_t>(index));
    updateTangents();
    return true;
}

void Animation::clear() {
    m_keys.clear();
    m_tangents.clear();
    m_passage.clear();
}

Status Animation::setFps(double fps) {
    if (Status s = checkRate(fps, "fps"); !s)
        return s;
    m_fps = fps;
    return Ok{};
}

void Animation::setInterpolation(Interpolation mode) {
    m_mode = mode;
    updateTangents();
}

void Animation::updateTangents() {
    updatePassage();
    if (m_mode != Interpolation::Smooth) {
        m_tangents.clear();
        return;
    }
    const std::size_t n = m_keys.size();
    // End tangents are zero: the pose rests before the first key and after the last, so
    // a zero slope there keeps the whole timeline C1, not only the span between the keys.
    m_tangents.assign(n, StepValues{});
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const double hPrev = m_keys[k].frame - m_keys[k - 1].frame;
        const double hNext = m_keys[k + 1].frame - m_keys[k].frame;
        for (int d = 0; d < kDofCount; ++d) {
            const double dPrev = (m_keys[k].pose[d] - m_keys[k - 1].pose[d]) / hPrev;
            const double dNext = (m_keys[k + 1].pose[d] - m_keys[k].pose[d]) / hNext;
            m_tangents[k][d] = monotoneTangent(hPrev, dPrev, hNext, dNext);
        }
    }
}

void Animation::updatePassage() {
    m_passage.clear();
    const std::size_t n = m_keys.size();
    const auto passed = [&](std::size_t k) { return k > 0 && k + 1 < n && m_keys[k].through; };
    bool any = false;
    for (std::size_t k = 0; k < n && !any; ++k)
        any = passed(k);
    if (m_mode != Interpolation::Flat || !any)
        return;
    m_passage.assign(n, Passage{});
    for (std::size_t k = 1; k < n; ++k)
        m_passage[k].along =
            m_passage[k - 1].along + stepDistance(m_keys[k - 1].pose, m_keys[k].pose);
    // Each run from a resting key a over through keys to the next resting key b is one path.
    // Its progress along the polyline is a C1 cubic through (frame, along) at the keys, zero
    // speed at a and b. At a through key the speed is that of one ease over the whole run,
    // L * 6 tau (1 - tau) / T (tau the key's share of the run's frames), so keys that lie where
    // that ease would put them give exactly the one ease. Two limits, in units of a segment's
    // secant speed (its length over its frames): each end at most 3, which keeps the progress
    // monotone (Fritsch-Carlson), so the hand never runs back along its path; and between two
    // through keys both ends together at most 2, so the speed inside never dips below the
    // slower end (a short piece between long ones is crossed at its own pace instead of
    // stopping halfway). The one ease is within both: its speed is concave, so over any piece
    // the mean of the end speeds is at most the piece's mean. A key next to a segment of no
    // length rests.
    for (std::size_t a = 0; a + 1 < n;) {
        std::size_t b = a + 1;
        while (passed(b))
            ++b;
        const double length = m_passage[b].along - m_passage[a].along;
        const double span = m_keys[b].frame - m_keys[a].frame;
        for (std::size_t k = a + 1; k < b; ++k) {
            const double tau = (m_keys[k].frame - m_keys[a].frame) / span;
            const double ease = length / span * 6 * tau * (1 - tau);
            const double before = (m_passage[k].along - m_passage[k - 1].along) /
                                  (m_keys[k].frame - m_keys[k - 1].frame);
            const double after = (m_passage[k + 1].along - m_passage[k].along) /
                                 (m_keys[k + 1].frame - m_keys[k].frame);
            m_passage[k].speed = std::max(0.0, std::min({ease, 3 * before, 3 * after}));
        }
        for (std::size_t k = a + 1; k + 2 <= b; ++k) {
            Passage& p0 = m_passage[k];
            Passage& p1 = m_passage[k + 1];
            const double secant = (p1.along - p0.along) / (m_keys[k + 1].frame - m_keys[k].frame);
            // Lowering a speed only loosens the limits of the segments on its other side.
            if (p0.speed + p1.speed > 2 * secant) {
                const double scale = 2 * secant / (p0.speed + p1.speed);
                p0.speed *= scale;
                p1.speed *= scale;
            }
        }
        a = b;
    }
}

StepValues Animation::sampleSteps(double frame) const {
    StepValues out{};
    if (m_keys.empty())
        return out;
    const auto toSteps = [&out](const PoseVector& p) {
        for (int d = 0; d < kDofCount; ++d)
            out[d] = p[d];
        return out;
    };
    // Written as !(a > b) so that NaN lands on the first key rather than anywhere odd.
    if (!(frame > m_keys.front().frame))
        return toSteps(m_keys.front().pose);
    if (frame >= m_keys.back().frame)
        return toSteps(m_keys.back().pose);

    // First key strictly after `frame`; the segment is [next - 1, next).
    const auto next = std::upper_bound(m_keys.begin(), m_keys.end(), frame,
                                       [](double f, const Keyframe& k) { return f < k.frame; });
    const std::size_t i1 = static_cast<std::size_t>(next - m_keys.begin());
    const std::size_t i0 = i1 - 1;
    const Keyframe& k0 = m_keys[i0];
    const Keyframe& k1 = m_keys[i1];
    const double h = k1.frame - k0.frame;
    const double t = (frame - k0.frame) / h;

    switch (m_mode) {
    case Interpolation::Stepped:
        return toSteps(k0.pose);
    case Interpolation::Linear:
        for (int d = 0; d < kDofCount; ++d)
            out[d] = k0.pose[d] + t * (k1.pose[d] - k0.pose[d]);
        return out;
    case Interpolation::Flat: {
        // Cubic Hermite with both tangents zero (the smoothstep 3t² - 2t³), or, next to a
        // through key, the progress along the segment from the passage's speeds (in units of
        // the segment's length per segment, so 0..1 between the keys).
        double s = t * t * (3 - 2 * t);
        if (!m_passage.empty() && (m_passage[i0].speed > 0 || m_passage[i1].speed > 0)) {
            const double length = m_passage[i1].along - m_passage[i0].along;
            const double m0 = m_passage[i0].speed * h / length;
            const double m1 = m_passage[i1].speed * h / length;
            s = std::clamp(s + m0 * t * (1 - t) * (1 - t) - m1 * t * t * (1 - t), 0.0, 1.0);
        }
        for (int d = 0; d < kDofCount; ++d)
            out[d] =
                clampBetween(k0.pose[d] + s * (k1.pose[d] - k0.pose[d]), k0.pose[d], k1.pose[d]);
        return out;
    }
    case Interpolation::Smooth: {
        const double t2 = t * t;
        const double t3 = t2 * t;
        const double h00 = 2 * t3 - 3 * t2 + 1;
        const double h10 = t3 - 2 * t2 + t;
        const double h01 = -2 * t3 + 3 * t2;
        const double h11 = t3 - t2;
        const StepValues& m0 = m_tangents[i0];
        const StepValues& m1 = m_tangents[i1];
        for (int d = 0; d < kDofCount; ++d) {
            const double y0 = k0.pose[d];
            const double y1 = k1.pose[d];
            const double v = h00 * y0 + h10 * h * m0[d] + h01 * y1 + h11 * h * m1[d];
            // The tangents already keep v in range; the clamp only absorbs rounding.
            out[d] = clampBetween(v, y0, y1);
        }
        return out;
    }
    }
    return out;
}

JointAngles Animation::sample(double frame, const Profile& profile) const {
    StepValues steps = sampleSteps(frame);
    JointAngles out{};
    for (int d = 0; d < kDofCount; ++d)
        out[d] = steps[d] * profile.step[d];
    return out;
}

JointAngles Animation::sampleAtTime(double seconds, const Profile& profile) const {
    return sample(seconds * m_fps, profile);
}

Result<std::vector<JointAngles>> Animation::sampleAll(double outputFps,
                                                      const Profile& profile) const {
    if (Status s = checkRate(outputFps, "output rate"); !s)
        return s.error();
    // The last sample is the first one at or after the last key, so the final pose is
    // always reached exactly (the pose holds after the last key). The epsilon keeps
    // an exactly representable end from adding a spare sample through rounding.
    const double last = std::ceil(duration() * outputFps - 1e-9);
    const double count = std::max(0.0, last) + 1;
    if (count > static_cast<double>(kMaxSamples))
        return Error{"sampling would produce " + number(count) + " frames (at most " +
                     std::to_string(kMaxSamples) + ")"};
    std::vector<JointAngles> out;
    out.reserve(static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i)
        // i * fps / outputFps rather than i / outputFps * fps: exact frames when rates match.
        out.push_back(sample(static_cast<double>(i) * m_fps / outputFps, profile));
    return out;
}

} // namespace hc

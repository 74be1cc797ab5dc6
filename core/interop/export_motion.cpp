#include "export_motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hc::interop {

namespace {

// Two sample times closer than this are one (a key on a frame of the sampling grid).
constexpr double kSameTime = 1e-9;

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

} // namespace

LocalPose localPose(const JointTransforms& world) {
    LocalPose out;
    for (int j = 0; j < kJointCount; ++j) {
        const int parent = jointDef(j).parent;
        const glm::dmat4 w(world[static_cast<std::size_t>(j)]);
        const glm::dmat4 local =
            parent < 0 ? w : glm::inverse(glm::dmat4(world[static_cast<std::size_t>(parent)])) * w;
        LocalTransform& t = out[static_cast<std::size_t>(j)];
        t.translation = glm::dvec3(local[3]);
        t.rotation = glm::normalize(glm::quat_cast(glm::dmat3(local)));
    }
    return out;
}

JointTransforms poseWorld(const HandModel& model, const PoseVector& pose, const Profile& profile) {
    return forwardKinematics(model, toAngles(pose, profile));
}

double exportRate(const Clip& clip, double fps) {
    if (fps > 0)
        return fps;
    return clip.motion.isAnimation() ? clip.motion.animation().fps() : kDefaultFps;
}

Status checkSampleCount(const Clip& clip, double rate) {
    const double seconds = clip.motion.isAnimation() ? clip.motion.animation().duration() : 0;
    // The frames of the grid and the keys, which may fall between them.
    const double count = std::ceil(seconds * rate) + 1 +
                         (clip.motion.isAnimation() ? double(clip.motion.animation().size()) : 0);
    if (count > static_cast<double>(kMaxExportSamples))
        return Error{"'" + clip.name + "' is " + number(seconds) + " s long: at " + number(rate) +
                     " frames per second that is more than " + number(kMaxExportSamples) +
                     " frames to export"};
    return Ok{};
}

Result<SampledClip> sampleClip(const Clip& clip, const HandModel& model, double fps) {
    SampledClip out;
    out.rate = exportRate(clip, fps);
    if (!(out.rate > 0) || out.rate > kMaxFps)
        return Error{"the sampling rate must be above 0 and at most 1000 frames per second"};
    if (!clip.motion.isAnimation() || clip.motion.animation().empty()) {
        out.mode = Interpolation::Stepped;
        out.seconds = {0.0};
        out.keys = {0};
        out.local = {localPose(poseWorld(model, clip.motion.still(), clip.profile))};
        return out;
    }
    if (Status s = checkSampleCount(clip, out.rate); !s)
        return s.error();
    const Animation& a = clip.motion.animation();
    out.mode = a.interpolation();
    std::vector<double> keyTimes;
    for (const Keyframe& k : a.keys())
        keyTimes.push_back(k.frame / a.fps());
    // The keys, and the frames of the sampling grid between them that are not on a key.
    std::vector<std::pair<double, bool>> stamps; // (seconds, is a key)
    for (double t : keyTimes)
        stamps.emplace_back(t, true);
    if (out.mode != Interpolation::Stepped && a.size() > 1) {
        const double first = std::ceil(keyTimes.front() * out.rate);
        const double last = std::floor(keyTimes.back() * out.rate);
        for (double n = first; n <= last; ++n) {
            const double t = n / out.rate;
            const auto key = std::lower_bound(keyTimes.begin(), keyTimes.end(), t);
            const bool onKey = (key != keyTimes.end() && *key - t < kSameTime) ||
                               (key != keyTimes.begin() && t - *(key - 1) < kSameTime);
            if (!onKey)
                stamps.emplace_back(t, false);
        }
        std::sort(stamps.begin(), stamps.end());
    }
    for (const auto& [t, key] : stamps) {
        if (key)
            out.keys.push_back(out.seconds.size());
        out.seconds.push_back(t);
    }
    out.local.reserve(out.seconds.size());
    for (std::size_t i = 0; i < out.seconds.size(); ++i) {
        // A key's own pose exactly (sampleSteps at its frame returns it).
        const double frame = out.seconds[i] * a.fps();
        out.local.push_back(localPose(forwardKinematics(model, a.sample(frame, clip.profile))));
    }
    return out;
}

double rotationAngle(const glm::dquat& a, const glm::dquat& b) {
    // 2 atan2(|a^-1 b| vector part, |scalar|): accurate for small angles too.
    const glm::dquat d = glm::inverse(a) * b;
    return 2 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::fabs(d.w));
}

void makeSignContinuous(std::vector<glm::dquat>& rotations) {
    for (std::size_t i = 1; i < rotations.size(); ++i)
        if (glm::dot(rotations[i - 1], rotations[i]) < 0)
            rotations[i] = -rotations[i];
}

} // namespace hc::interop

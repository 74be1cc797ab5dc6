#pragma once
// Keyframe animation (docs/spec.md §1, §4.3): poses at frames, interpolated per DOF in between.

#include "dof.h"
#include "profile.h"
#include "result.h"

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace hc {

/// One key: a pose at a frame (frames are counted from 0 at the animation's fps).
struct Keyframe {
    double frame = 0;
    PoseVector pose{};
    /// Passed through, not stopped at: under flat interpolation the hand reaches this pose at
    /// this frame still moving (a planned transition's via pose). See Interpolation::Flat; the
    /// first and the last key rest whatever their flag, and the other modes ignore it.
    bool through = false;

    bool operator==(const Keyframe&) const = default;
};

/// How in-between frames are computed, per DOF.
enum class Interpolation {
    /// The paper's choice: cubic ease in/out, zero tangent at every key. Except at a through
    /// key between two others: a run of through keys between two resting keys is one path,
    /// the straight segments between the keys' poses, along which the hand eases out of the
    /// first resting key and into the last, reaching each through key at its frame while
    /// moving (Animation::sampleSteps). Every frame stays on those segments, and between its
    /// two keys' values.
    Flat,
    Linear,  ///< straight lines between keys
    Stepped, ///< hold each key until the next one
    Smooth,  ///< C1 monotone cubic through the keys (never overshoots)
};

/// Lower-case name used in text formats: "flat", "linear", "stepped", "smooth".
std::string_view interpolationName(Interpolation mode);
/// The mode of a lower-case name, or nullopt.
std::optional<Interpolation> interpolationFromName(std::string_view name);

/// Euclidean distance between two poses in steps over all DOFs: how flat interpolation
/// measures the path through a run of through keys.
double stepDistance(const PoseVector& a, const PoseVector& b);

/// Fractional step counts per DOF: an interpolated pose before a profile is applied.
using StepValues = std::array<double, kDofCount>;

/// Default playback rate of a new animation (frames per second).
constexpr double kDefaultFps = 30.0;
/// Highest accepted playback or sampling rate.
constexpr double kMaxFps = 1000.0;
/// Highest accepted key frame (about 9 hours at 30 fps), so timelines stay allocatable.
constexpr double kMaxFrame = 1'000'000.0;
/// Most samples sampleAll() produces in one call.
constexpr std::size_t kMaxSamples = 1'000'000;

/// A sequence of keys sorted by ascending, unique, non-negative frame, plus playback settings.
/// Before the first key the first pose holds, after the last the last; no keys means neutral.
class Animation {
public:
    Animation() = default;

    /// Builds an animation from keys that must already be ascending, unique and in range.
    static Result<Animation> fromKeys(std::vector<Keyframe> keys, double fps = kDefaultFps,
                                      Interpolation mode = Interpolation::Flat);

    /// The keys, sorted by frame.
    const std::vector<Keyframe>& keys() const { return m_keys; }
    bool empty() const { return m_keys.empty(); }
    std::size_t size() const { return m_keys.size(); }

    /// Inserts a resting key, or replaces the pose of the key already at that frame (which
    /// keeps its `through`).
    Status setKey(double frame, const PoseVector& pose);
    /// Removes the key at exactly that frame; false when there is none.
    bool removeKey(double frame);
    /// Removes the key at a position in keys(); false when out of range.
    bool removeKeyAt(std::size_t index);
    /// Removes every key.
    void clear();

    double fps() const { return m_fps; }
    /// Sets the playback rate; errors unless 0 < fps <= kMaxFps.
    Status setFps(double fps);
    Interpolation interpolation() const { return m_mode; }
    void setInterpolation(Interpolation mode);

    /// Frame of the first key (0 when empty).
    double firstFrame() const { return m_keys.empty() ? 0.0 : m_keys.front().frame; }
    /// Frame of the last key (0 when empty).
    double lastFrame() const { return m_keys.empty() ? 0.0 : m_keys.back().frame; }
    /// Seconds from frame 0 to the last key.
    double duration() const { return lastFrame() / m_fps; }

    /// Interpolated step counts at a (possibly fractional) frame.
    StepValues sampleSteps(double frame) const;
    /// Joint values (degrees / mm) at a frame under a profile.
    JointAngles sample(double frame, const Profile& profile) const;
    /// Joint values at a time in seconds (frame = seconds * fps).
    JointAngles sampleAtTime(double seconds, const Profile& profile) const;
    /// Samples at t = i / outputFps from 0 until the last key is reached (inclusive).
    Result<std::vector<JointAngles>> sampleAll(double outputFps, const Profile& profile) const;

    bool operator==(const Animation& other) const {
        return m_keys == other.m_keys && m_fps == other.m_fps && m_mode == other.m_mode;
    }

private:
    void updateTangents();
    void updatePassage();

    std::vector<Keyframe> m_keys;
    // Smooth-mode tangents (steps per frame) at each key, kept in step with m_keys while the
    // mode is Smooth and empty otherwise, so parsing a flat animation does not pay for them.
    std::vector<StepValues> m_tangents;
    // Flat mode with a through key between two others: per key, the distance along the keys'
    // polyline from the first key (steps, Euclidean over the DOFs) and the speed along it at
    // the key (steps per frame, 0 at a resting key). Empty otherwise: plain flat keys.
    struct Passage {
        double along = 0;
        double speed = 0;
    };
    std::vector<Passage> m_passage;
    double m_fps = kDefaultFps;
    Interpolation m_mode = Interpolation::Flat;
};

} // namespace hc

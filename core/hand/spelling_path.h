#pragma once
// Collision-aware transitions between fingerspelled letters (docs/fingerspelling.md): the
// TransitionPlanner of core/notation/fingerspelling.h, implemented over the bone-capsule
// measure of core/hand/collision.h.
//
// The sequencer's flat interpolation moves every DOF with one common ease, so a transition is a
// straight segment in pose space whatever the speed; only where the frames fall on it changes.
// The planner therefore checks the segment densely (every maxStepDegrees of the largest joint
// change), which covers the frames of every speed at once. A path is acceptable when no sample
// goes deeper than max(depth(from), depth(to)) + tolerance. When the straight segment is not,
// it tries, in a fixed order, via poses that open the digits that collide (their bends toward
// the lesser of the two letters' bends, or further; the thumb also pulled out), first as one
// via pose halfway, then as "lift, move, lower" with two. The first acceptable candidate wins.
// When none is (a thumb that has to get round a finger crossing its way, as into R), the best
// candidates are refined one whole step of one DOF at a time (greedy, bounded) toward a path
// with nothing beyond the allowed depth; failing that, the path that goes least deep (if better
// than the straight segment).
// Deterministic: no randomness, no state between calls. The searches take only shortcuts that
// cannot change what they find: a candidate's measure stops at the first sample that rules it
// out (its samples visited where the last candidate was deepest first, then coarse to fine), a
// candidate met before is not measured again, refinement steps keep the samples of the segments
// they do not move, and along each segment the digits that stay put are solved once
// (CollisionMeasure::Run).

#include "collision.h"
#include "fingerspelling.h"
#include "profile.h"
#include "transition_cache.h"

#include <vector>

namespace hc {

struct SpellingPathOptions {
    /// mm a transition may go deeper than the worse of its two ends.
    float tolerance = 1.0f;
    /// Sampling density along a segment: degrees of the DOF that changes most.
    double maxStepDegrees = 2.0;
};

/// The deepest point of a path and where along it (segment index, fraction 0..1).
struct PathDepth {
    Interpenetration worst;
    int segment = 0;
    double along = 0;
};

/// The deepest interpenetration over the whole frames of an animation.
struct FrameDepth {
    Interpenetration worst;
    int frame = 0;
};

/// Plans via poses for transitions so that fingers do not pass through each other or the palm.
class SpellingPathPlanner {
public:
    explicit SpellingPathPlanner(const HandModel& model = HandModel::standard(),
                                 const Profile& profile = paperProfile(),
                                 SpellingPathOptions options = {});

    /// The deepest interpenetration of one pose.
    Interpenetration depth(const PoseVector& pose) const;
    /// The deepest interpenetration along the polyline through `path` (straight segments in
    /// pose space, sampled densely); the pose itself for one pose, nothing for none.
    PathDepth pathDepth(const std::vector<PoseVector>& path) const;
    /// The deepest frame of an animation, sampled at every whole frame as a player shows it.
    FrameDepth deepestFrame(const Animation& animation) const;
    /// The deepest `from` -> `to` may go: max(depth(from), depth(to)) + tolerance.
    float allowedDepth(const PoseVector& from, const PoseVector& to) const;
    /// The most via poses viaPoses() plans: it answers the same for any maxVias from this on.
    static constexpr int kMostVias = 2;

    /// Via poses (at most maxVias) for the transition from -> to; empty when the straight
    /// segment is acceptable, when nothing fits (maxVias < 1) or when nothing tried is better.
    /// `share` is the sequencer's anticipation (core/notation/fingerspelling.h): the path
    /// checked is from, anticipated(from, first via or to, share), the vias, to.
    std::vector<PoseVector> viaPoses(const PoseVector& from, const PoseVector& to, int maxVias,
                                     double share = 0) const;
    /// This planner as SpellOptions::planner (a copy; safe to keep beyond this object).
    TransitionPlanner callback() const;

    const SpellingPathOptions& options() const { return m_options; }

private:
    // Calls f(depth, segment, along) for every sample pathDepth() measures until f returns
    // false. A sample's depth is exact when deeper than floor() (asked before each sample),
    // else only known to be no deeper (CollisionMeasure::worst with a floor).
    template <class Floor, class F>
    void forEachSample(const std::vector<PoseVector>& path, Floor&& floor, F&& f) const;
    // A sample of a path: segment index and fraction along it.
    struct SampleAt {
        int segment;
        double along;
    };
    // pathDepth(path) where it goes deeper than `floor`; else some depth no deeper.
    PathDepth pathDepthAbove(const std::vector<PoseVector>& path, float floor) const;
    // pathDepthAbove(path, floor).worst.depth, except that it may stop at the first sample
    // found at least `enough` deep (then its depth). Visits `hint` first; leaves there the
    // deepest it found.
    float depthUnless(const std::vector<PoseVector>& path, float floor, float enough,
                      SampleAt& hint) const;
    // `vias` improved step by step toward an acceptable path (see viaPoses()); `digits` (bit per
    // Digit) are the digits whose DOFs it starts moving, more join as they collide.
    template <class Path>
    std::vector<PoseVector> refined(std::vector<PoseVector> vias, const Path& pathThrough,
                                    float allowed, unsigned digits) const;

    CollisionMeasure m_measure;
    Profile m_profile;
    SpellingPathOptions m_options;
};

/// SpellingPathPlanner for the default hand behind builtinTransitionCache(), as a callback
/// shared by every caller (and every thread).
const TransitionPlanner& builtinTransitionPlanner();
/// The cache of builtinTransitionPlanner()'s answers (core/hand/transition_cache.h; the
/// default capacity): clear() it to time or test cold planning.
TransitionCache& builtinTransitionCache();

} // namespace hc

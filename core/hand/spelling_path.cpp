#include "spelling_path.h"

#include "joint_limits.h"
#include "kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace hc {
namespace {

// A set of digits (bit per Digit, thumb = bit 0).
using DigitSet = unsigned;
constexpr DigitSet bit(Digit d) {
    return 1u << static_cast<unsigned>(d);
}
constexpr DigitSet kThumb = bit(Digit::Thumb);
constexpr DigitSet kAllFingers =
    bit(Digit::Index) | bit(Digit::Middle) | bit(Digit::Ring) | bit(Digit::Pinky);

// Thumb abduction ('d' steps) added to pull a fully opened thumb out of the palm's way.
constexpr int kThumbOutSteps = 4;
constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Paths measured by one refinement (SpellingPathPlanner::refined): bounds a hopeless search.
constexpr int kRefineEvaluations = 300;

DigitSet collidingDigits(const Interpenetration& worst) {
    if (worst.depth <= 0)
        return 0;
    DigitSet out = 0;
    for (JointId j : {worst.first, worst.second}) {
        const Digit d = jointDef(idx(j)).digit;
        if (d != Digit::Wrist)
            out |= bit(d);
    }
    return out;
}

// The bend of an opened digit: `openness` (1, 0.5, 0) of the lesser of the two letters' bends,
// where "lesser" is the one nearer straight (0 when they bend opposite ways).
int openedBend(int a, int b, double openness) {
    const int lesser = (a >= 0) == (b >= 0) ? (std::abs(a) < std::abs(b) ? a : b) : 0;
    return static_cast<int>(std::lround(openness * lesser));
}

int between(int a, int b, double t) {
    return a + static_cast<int>(std::lround(t * (b - a)));
}

// One via pose: DOFs of the digits in `open` opened, DOFs of the digits in `still` at `from`'s
// value, everything else (the wrist included) `t` of the way from `from` to `to`.
PoseVector viaPose(const PoseVector& from, const PoseVector& to, DigitSet open, double openness,
                   DigitSet still, double t, const Profile& profile, BendOrder order) {
    PoseVector v{};
    for (int d = 0; d < kDofCount; ++d) {
        const DofInfo& info = dofInfo(d);
        const DigitSet digit = info.digit == Digit::Wrist ? 0 : bit(info.digit);
        if (digit & open) {
            if (info.kind == DofKind::Bend)
                v[d] = openedBend(from[d], to[d], openness);
            else if (info.digit == Digit::Thumb) // away from the index, out of the palm's way
                v[d] = std::max(from[d], to[d]) +
                       static_cast<int>(std::lround((1 - openness) * kThumbOutSteps));
            else
                v[d] = between(from[d], to[d], 0.5);
        } else if (digit & still) {
            v[d] = from[d];
        } else {
            v[d] = between(from[d], to[d], t);
        }
    }
    return clampToLimits(v, profile, order);
}

// One straight segment of a path in pose space, sampled every `maxStep` degrees of the DOF
// that changes most (translations move the whole hand rigidly and do not count). When the wrist
// stays put, the digits that do too keep their transforms and capsules from sample to sample:
// the same floats as solving every sample whole, for a fraction of the work.
class Segment {
public:
    Segment(const CollisionMeasure& measure, const Profile& profile, const PoseVector& from,
            const PoseVector& to, double maxStep, bool first)
        : m_model(&measure.model()), m_a(toAngles(from, profile)), m_b(toAngles(to, profile)),
          m_first(first ? 0 : 1), m_moving(movingDigits(m_a, m_b)), m_run(measure, m_moving) {
        double largest = 0;
        for (int d = 0; d < kDofCount; ++d)
            if (!isTranslation(d))
                largest = std::max(largest, std::abs(m_b[d] - m_a[d]));
        m_n = std::max(1, static_cast<int>(std::ceil(largest / maxStep)));
    }

    /// Samples k = firstStep()..steps() lie at k / steps() of the way (the first segment of a
    /// path starts at its start; the others at their first step, the end of the one before).
    int steps() const { return m_n; }
    int firstStep() const { return m_first; }
    int count() const { return m_n + 1 - m_first; }
    /// CollisionMeasure::worst(sample k, floor).
    Interpenetration at(int k, float floor) {
        const double t = static_cast<double>(k) / m_n;
        JointAngles at{};
        for (int d = 0; d < kDofCount; ++d)
            at[d] = m_a[d] + t * (m_b[d] - m_a[d]);
        if (!m_solved || m_moving == kEveryDigit) {
            m_world = forwardKinematics(*m_model, at);
            m_solved = true;
        } else {
            updateForwardKinematics(*m_model, at, m_moving, m_world);
        }
        return m_run.worst(m_world, floor);
    }

private:
    static constexpr DigitSet kEveryDigit = kAllFingers | kThumb;
    // The digits whose DOFs differ between a and b; every digit when the wrist moves.
    static DigitSet movingDigits(const JointAngles& a, const JointAngles& b) {
        DigitSet out = 0;
        for (int d = 0; d < kDofCount; ++d)
            if (a[d] != b[d]) {
                const Digit digit = dofInfo(d).digit;
                if (digit == Digit::Wrist)
                    return kEveryDigit;
                out |= bit(digit);
            }
        return out;
    }

    const HandModel* m_model;
    JointAngles m_a, m_b;
    int m_n = 1, m_first;
    DigitSet m_moving;
    CollisionMeasure::Run m_run;
    bool m_solved = false;
    JointTransforms m_world;
};

} // namespace

SpellingPathPlanner::SpellingPathPlanner(const HandModel& model, const Profile& profile,
                                         SpellingPathOptions options)
    : m_measure(model), m_profile(profile), m_options(options) {
    if (!(m_options.maxStepDegrees > 0.1))
        m_options.maxStepDegrees = 0.1;
}

Interpenetration SpellingPathPlanner::depth(const PoseVector& pose) const {
    return m_measure.worst(forwardKinematics(m_measure.model(), pose, m_profile));
}

template <class Floor, class F>
void SpellingPathPlanner::forEachSample(const std::vector<PoseVector>& path, Floor&& floor,
                                        F&& f) const {
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
        Segment segment(m_measure, m_profile, path[s], path[s + 1], m_options.maxStepDegrees,
                        s == 0);
        for (int k = segment.firstStep(); k <= segment.steps(); ++k)
            if (!f(segment.at(k, floor()), static_cast<int>(s),
                   static_cast<double>(k) / segment.steps()))
                return;
    }
}

PathDepth SpellingPathPlanner::pathDepth(const std::vector<PoseVector>& path) const {
    return pathDepthAbove(path, 0);
}

PathDepth SpellingPathPlanner::pathDepthAbove(const std::vector<PoseVector>& path,
                                              float floor) const {
    PathDepth out;
    if (path.size() == 1)
        out.worst = depth(path.front());
    // Only a sample deeper than the deepest so far (and than `floor`) changes the answer.
    forEachSample(
        path, [&] { return std::max(out.worst.depth, floor); },
        [&](const Interpenetration& here, int segment, double t) {
            if (here.depth > out.worst.depth) {
                out.worst = here;
                out.segment = segment;
                out.along = t;
            }
            return true;
        });
    return out;
}

float SpellingPathPlanner::depthUnless(const std::vector<PoseVector>& path, float floor,
                                       float enough, SampleAt& hint) const {
    // The samples of forEachSample(), numbered along the path.
    std::vector<Segment> segments;
    segments.reserve(path.size());
    int total = 0;
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
        segments.emplace_back(m_measure, m_profile, path[s], path[s + 1], m_options.maxStepDegrees,
                              s == 0);
        total += segments.back().count();
    }
    if (total == 0)
        return 0;
    const auto locate = [&](int i) {
        std::size_t s = 0;
        while (i >= segments[s].count())
            i -= segments[s++].count();
        return std::pair{s, i + segments[s].firstStep()};
    };
    float deepest = 0;
    int deepestAt = -1;
    // True when the search may stop.
    const auto measure = [&](int i) {
        const auto [s, k] = locate(i);
        const float here = segments[s].at(k, std::max(deepest, floor)).depth;
        if (here > deepest) {
            deepest = here;
            deepestAt = i;
        }
        return deepest >= enough;
    };
    // First where the last path was deepest (candidates often share the stretch that decides
    // them), then coarse to fine (every 16th sample, then the ones halfway between, ...): a
    // deep stretch is met early, and the deepest so far lets the measure skip more pairs.
    int first = -1;
    if (hint.segment >= 0 && hint.segment < static_cast<int>(segments.size())) {
        const Segment& g = segments[static_cast<std::size_t>(hint.segment)];
        const int k = std::clamp(static_cast<int>(std::lround(hint.along * g.steps())),
                                 g.firstStep(), g.steps());
        first = k - g.firstStep();
        for (int s = 0; s < hint.segment; ++s)
            first += segments[static_cast<std::size_t>(s)].count();
    }
    bool done = first >= 0 && measure(first);
    constexpr int kCoarsest = 16;
    for (int stride = kCoarsest; stride >= 1 && !done; stride /= 2)
        for (int i = 0; i < total && !done; i += stride)
            if ((stride == kCoarsest || i % (2 * stride) != 0) && i != first)
                done = measure(i);
    if (deepestAt >= 0) {
        const auto [s, k] = locate(deepestAt);
        hint = {static_cast<int>(s), static_cast<double>(k) / segments[s].steps()};
    }
    return deepest;
}

FrameDepth SpellingPathPlanner::deepestFrame(const Animation& animation) const {
    FrameDepth out;
    const int last = static_cast<int>(std::ceil(animation.lastFrame()));
    for (int f = 0; f <= last; ++f) {
        const Interpenetration here = m_measure.worst(animation.sample(f, m_profile));
        if (here.depth > out.worst.depth)
            out = {here, f};
    }
    return out;
}

float SpellingPathPlanner::allowedDepth(const PoseVector& from, const PoseVector& to) const {
    return std::max(depth(from).depth, depth(to).depth) + m_options.tolerance;
}

std::vector<PoseVector> SpellingPathPlanner::viaPoses(const PoseVector& from, const PoseVector& to,
                                                      int maxVias, double share) const {
    if (maxVias < 1 || from == to)
        return {};
    // The path the sequencer will key: the hold's anticipated second key first.
    const auto pathThrough = [&](const std::vector<PoseVector>& vias) {
        std::vector<PoseVector> path{from};
        const PoseVector ahead = anticipated(from, vias.empty() ? to : vias.front(), share);
        if (ahead != from)
            path.push_back(ahead);
        path.insert(path.end(), vias.begin(), vias.end());
        path.push_back(to);
        return path;
    };
    const float allowed = allowedDepth(from, to);
    // Only what goes deeper than allowed needs to be known exactly, here and below: a path no
    // deeper is taken whatever its depth.
    const PathDepth straight = pathDepthAbove(pathThrough({}), allowed);
    if (straight.worst.depth <= allowed)
        return {};

    // Digit sets to open, most specific first: the colliding digits, without the thumb (lift
    // the fingers, let the thumb pass), with it, then every finger, with and without the thumb.
    const DigitSet hit = collidingDigits(straight.worst);
    std::vector<DigitSet> sets;
    for (DigitSet s : {hit, hit & ~kThumb, hit | kThumb, kAllFingers, kAllFingers | kThumb, kThumb})
        if (s != 0 && std::find(sets.begin(), sets.end(), s) == sets.end())
            sets.push_back(s);

    const BendOrder order = m_measure.model().bendOrder();
    std::vector<PoseVector> best, bestPair;
    float bestDepth = straight.worst.depth, bestPairDepth = straight.worst.depth;
    SampleAt lastDeepest{-1, 0};
    std::vector<std::vector<PoseVector>> considered;
    const auto consider = [&](std::vector<PoseVector> vias) {
        // A path measured before changes nothing (it was too deep, and the bests have only got
        // better since), nor does one at least as deep as the best of its kind and too deep:
        // its measure may stop there.
        if (std::find(considered.begin(), considered.end(), vias) != considered.end())
            return false;
        considered.push_back(vias);
        const float enough = std::max(vias.size() == 2 ? bestPairDepth : bestDepth,
                                      std::nextafter(allowed, kInfinity));
        const float d = depthUnless(pathThrough(vias), allowed, enough, lastDeepest);
        if (vias.size() == 2 && d < bestPairDepth) {
            bestPairDepth = d;
            bestPair = vias;
        }
        if (d < bestDepth) {
            bestDepth = d;
            best = std::move(vias);
        }
        return d <= allowed;
    };
    for (DigitSet open : sets)
        for (double openness : {1.0, 0.5, 0.0}) {
            // One via halfway: the opened digits at their opened shape, the rest on their way.
            if (consider({viaPose(from, to, open, openness, 0, 0.5, m_profile, order)}))
                return best;
            if (maxVias < 2)
                continue;
            // Lift, move, lower: open first, the others move while the opened ones wait.
            const DigitSet others = ~open & (kAllFingers | kThumb);
            const PoseVector lifted = viaPose(from, to, open, openness, others, 1.0 / 3, m_profile,
                                              order);
            const PoseVector moved = viaPose(from, to, open, openness, 0, 2.0 / 3, m_profile,
                                             order);
            PoseVector movedOthers = moved;
            for (int d = 0; d < kDofCount; ++d) {
                const Digit digit = dofInfo(d).digit;
                if (digit != Digit::Wrist && (bit(digit) & others))
                    movedOthers[d] = to[d];
            }
            if (consider({lifted, clampToLimits(movedOthers, m_profile, order)}))
                return best;
        }
    // Fingers that must cross (R's index in front of the middle finger): one passes on the
    // palm side, its knuckle flexed beyond both letters' while the other moves.
    for (Digit d : kFingers) {
        if (!(hit & bit(d)))
            continue;
        const int knuckle = bendDofAtJoint(d, 0, order);
        for (int extra : {2, 4, 6}) {
            PoseVector via = viaPose(from, to, 0, 1.0, 0, 0.5, m_profile, order);
            via[knuckle] = std::max(from[knuckle], to[knuckle]) + extra;
            if (consider({clampToLimits(via, m_profile, order)}))
                return best;
            if (maxVias < 2)
                continue;
            // ... and stays there until the other has arrived.
            PoseVector settle = to;
            settle[knuckle] = via[knuckle];
            if (consider({clampToLimits(via, m_profile, order),
                          clampToLimits(settle, m_profile, order)}))
                return best;
        }
    }
    // None of the fixed shapes fits (a thumb that must get round a finger that moves across
    // it, as into R): refine the best of them step by step. Seeds: the best path, the best with
    // two vias (more room to go round), or the plain halfway pose when nothing helped.
    std::vector<std::vector<PoseVector>> seeds;
    if (!best.empty())
        seeds.push_back(best);
    if (!bestPair.empty() && bestPair != best)
        seeds.push_back(bestPair);
    if (seeds.empty())
        seeds.push_back({viaPose(from, to, 0, 1.0, 0, 0.5, m_profile, order)});
    for (std::vector<PoseVector>& seed : seeds)
        if (consider(refined(std::move(seed), pathThrough, allowed, hit)))
            return best;
    return best;
}

template <class Path>
std::vector<PoseVector> SpellingPathPlanner::refined(std::vector<PoseVector> vias,
                                                     const Path& pathThrough, float allowed,
                                                     unsigned digits) const {
    // Greedy descent over whole steps of the vias' digit DOFs. The measure is the summed square
    // of every sample's depth beyond `allowed`: zero exactly when the path is acceptable, and
    // unlike the worst depth alone it also rewards moves that shrink a deep stretch elsewhere.
    // Only samples deeper than `allowed` add to it, and once the sum has reached `bound` (the
    // measure to beat) the rest cannot make it smaller: the sum so far is returned (the
    // digits at the worst are then left unset, as nobody uses them). A step moves one via, so
    // the segments that do not touch it are the current path's: their samples are kept.
    struct Measured {
        PoseVector a, b;
        std::vector<Interpenetration> samples;
    };
    std::vector<Measured> kept, trial;
    const auto excess = [&](const std::vector<PoseVector>& v, DigitSet* hitAtWorst,
                            double bound, std::vector<Measured>& measured) {
        const std::vector<PoseVector> path = pathThrough(v);
        measured.clear();
        double sum = 0;
        Interpenetration worst;
        const auto add = [&](const Interpenetration& here) {
            const double over = here.depth - allowed;
            if (over > 0)
                sum += over * over;
            if (here.depth > worst.depth)
                worst = here;
            return sum < bound;
        };
        for (std::size_t s = 0; s + 1 < path.size(); ++s) {
            Measured m{path[s], path[s + 1], {}};
            if (s < kept.size() && kept[s].a == m.a && kept[s].b == m.b) {
                m.samples = kept[s].samples;
                for (const Interpenetration& here : m.samples)
                    if (!add(here))
                        return sum;
            } else {
                Segment segment(m_measure, m_profile, m.a, m.b, m_options.maxStepDegrees, s == 0);
                for (int k = segment.firstStep(); k <= segment.steps(); ++k) {
                    m.samples.push_back(segment.at(k, allowed));
                    if (!add(m.samples.back()))
                        return sum;
                }
            }
            measured.push_back(std::move(m));
        }
        if (hitAtWorst)
            *hitAtWorst = collidingDigits(worst);
        return sum;
    };
    const BendOrder order = m_measure.model().bendOrder();
    DigitSet active = digits;
    DigitSet hitNow = 0;
    double current = excess(vias, &hitNow, std::numeric_limits<double>::infinity(), trial);
    std::swap(kept, trial);
    int evaluations = 0;
    for (bool improved = true; improved && current > 0 && evaluations < kRefineEvaluations;) {
        improved = false;
        active |= hitNow;
        for (std::size_t v = 0; v < vias.size(); ++v)
            for (int d = 0; d < kDofCount; ++d) {
                const Digit digit = dofInfo(d).digit;
                if (digit == Digit::Wrist || !(bit(digit) & active))
                    continue;
                for (int delta : {1, -1}) {
                    std::vector<PoseVector> next = vias;
                    next[v][d] += delta;
                    next[v] = clampToLimits(next[v], m_profile, order);
                    if (next[v] == vias[v] || evaluations >= kRefineEvaluations)
                        continue;
                    ++evaluations;
                    DigitSet hitNext = 0;
                    const double e = excess(next, &hitNext, current, trial);
                    if (e < current) {
                        current = e;
                        vias = std::move(next);
                        std::swap(kept, trial);
                        hitNow = hitNext;
                        improved = true;
                    }
                }
            }
    }
    return vias;
}

TransitionPlanner SpellingPathPlanner::callback() const {
    auto self = std::make_shared<const SpellingPathPlanner>(*this);
    return [self](const PoseVector& from, const PoseVector& to, int maxVias, double share) {
        return self->viaPoses(from, to, maxVias, share);
    };
}

TransitionCache& builtinTransitionCache() {
    static TransitionCache cache(SpellingPathPlanner().callback(),
                                 TransitionCache::kDefaultCapacity, SpellingPathPlanner::kMostVias);
    return cache;
}

const TransitionPlanner& builtinTransitionPlanner() {
    static const TransitionPlanner planner = builtinTransitionCache().callback();
    return planner;
}

} // namespace hc

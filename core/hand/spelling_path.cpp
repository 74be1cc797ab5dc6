#include "spelling_path.h"

#include "joint_limits.h"
#include "kinematics.h"

#include <algorithm>
#include <cmath>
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

template <class F>
void SpellingPathPlanner::forEachSample(const std::vector<PoseVector>& path, F&& f) const {
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
        const JointAngles a = toAngles(path[s], m_profile);
        const JointAngles b = toAngles(path[s + 1], m_profile);
        double largest = 0;
        for (int d = 0; d < kDofCount; ++d)
            if (!isTranslation(d)) // translations move the whole hand rigidly
                largest = std::max(largest, std::abs(b[d] - a[d]));
        const int n = std::max(1, static_cast<int>(std::ceil(largest / m_options.maxStepDegrees)));
        for (int k = s == 0 ? 0 : 1; k <= n; ++k) {
            const double t = static_cast<double>(k) / n;
            JointAngles at{};
            for (int d = 0; d < kDofCount; ++d)
                at[d] = a[d] + t * (b[d] - a[d]);
            f(m_measure.worst(at), static_cast<int>(s), t);
        }
    }
}

PathDepth SpellingPathPlanner::pathDepth(const std::vector<PoseVector>& path) const {
    PathDepth out;
    if (path.size() == 1)
        out.worst = depth(path.front());
    forEachSample(path, [&](const Interpenetration& here, int segment, double t) {
        if (here.depth > out.worst.depth) {
            out.worst = here;
            out.segment = segment;
            out.along = t;
        }
    });
    return out;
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
    const PathDepth straight = pathDepth(pathThrough({}));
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
    const auto consider = [&](std::vector<PoseVector> vias) {
        const float d = pathDepth(pathThrough(vias)).worst.depth;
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
    const auto excess = [&](const std::vector<PoseVector>& v, DigitSet* hitAtWorst) {
        double sum = 0;
        Interpenetration worst;
        forEachSample(pathThrough(v), [&](const Interpenetration& here, int, double) {
            const double over = here.depth - allowed;
            if (over > 0)
                sum += over * over;
            if (here.depth > worst.depth)
                worst = here;
        });
        if (hitAtWorst)
            *hitAtWorst = collidingDigits(worst);
        return sum;
    };
    const BendOrder order = m_measure.model().bendOrder();
    DigitSet active = digits;
    DigitSet hitNow = 0;
    double current = excess(vias, &hitNow);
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
                    const double e = excess(next, &hitNext);
                    if (e < current) {
                        current = e;
                        vias = std::move(next);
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

const TransitionPlanner& builtinTransitionPlanner() {
    static const TransitionPlanner planner = SpellingPathPlanner().callback();
    return planner;
}

} // namespace hc

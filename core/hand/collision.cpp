#include "collision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace hc {
namespace {

glm::vec3 position(const JointTransforms& t, JointId j) {
    return glm::vec3(t[static_cast<std::size_t>(idx(j))][3]);
}

// The bones measured: the phalanges of each digit, the thumb metacarpal, and the palm as the
// four finger metacarpals (finger CMC to MCP).
std::vector<JointId> measuredBones() {
    std::vector<JointId> out;
    for (Digit d : kDigits) {
        const DigitJoints j = digitJoints(d);
        // A bone is named by the joint it ends at. Thumb: base = CMC, so its metacarpal ends
        // at the MCP (j.mid). Fingers: base = MCP, so the metacarpal ends at j.base.
        out.push_back(d == Digit::Thumb ? j.mid : j.base);
        if (d != Digit::Thumb)
            out.push_back(j.mid);
        out.push_back(j.end);
        out.push_back(j.tip);
    }
    return out;
}

bool isPalm(JointId j) {
    for (Digit d : kDigits)
        if (d != Digit::Thumb && digitJoints(d).base == j)
            return true;
    return false;
}

bool isThumbMetacarpal(JointId j) {
    return j == digitJoints(Digit::Thumb).mid;
}

// Bones that share a joint (a bone and its parent bone, or two bones from one parent) always
// touch; the palm's metacarpals are one rigid block; the thenar pad lies on the palm.
bool skipPair(JointId a, JointId b) {
    const int pa = jointDef(idx(a)).parent;
    const int pb = jointDef(idx(b)).parent;
    if (pa == idx(b) || pb == idx(a) || pa == pb)
        return true;
    if (isPalm(a) && isPalm(b))
        return true;
    if ((isPalm(a) && isThumbMetacarpal(b)) || (isPalm(b) && isThumbMetacarpal(a)))
        return true;
    return false;
}

std::string boneName(JointId j) {
    if (j == JointId::Forearm)
        return "forearm";
    const JointDef& d = jointDef(idx(j));
    const JointDef& parent = jointDef(d.parent);
    std::string from(parent.name), to(d.name);
    if (isPalm(j))
        return std::string(digitName(d.digit)) + " metacarpal (palm)";
    // "index_pip" -> "PIP"
    const auto upper = [](std::string s) {
        const auto us = s.find('_');
        s = us == std::string::npos ? s : s.substr(us + 1);
        for (char& c : s)
            c = char(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
        return s;
    };
    return std::string(digitName(d.digit)) + " " + upper(from) + "-" + upper(to);
}

// The tip joint is the end of the skin, so a tip's capsule must end there with its cap.
bool endsAtSkin(JointId j) {
    return !jointDef(idx(j)).movable && jointDef(idx(j)).digit != Digit::Wrist && !isPalm(j);
}

BoneCapsule capsule(JointId j, int parent, float radius, bool atSkin, const JointTransforms& pose) {
    BoneCapsule c;
    c.joint = j;
    c.a = glm::vec3(pose[static_cast<std::size_t>(parent)][3]);
    c.b = position(pose, j);
    c.radius = radius;
    if (atSkin) {
        const glm::vec3 along = c.b - c.a;
        const float length = glm::length(along);
        if (length > c.radius)
            c.b -= along * (c.radius / length);
    }
    return c;
}

// mm by which the bound that lets a pair go unmeasured (worst() with a floor) is made looser
// than exact: far more than the rounding of distances between points a few cm apart.
constexpr float kBoundSlack = 0.01f;

} // namespace

float segmentDistance(glm::vec3 p0, glm::vec3 p1, glm::vec3 q0, glm::vec3 q1) {
    // Closest points of two segments (clamped parameters), as in Ericson's derivation.
    const glm::vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const float a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
    float s = 0, t = 0;
    constexpr float eps = 1e-9f;
    if (a <= eps && e <= eps)
        return glm::length(r);
    if (a <= eps) {
        t = std::clamp(f / e, 0.0f, 1.0f);
    } else {
        const float c = glm::dot(d1, r);
        if (e <= eps) {
            s = std::clamp(-c / a, 0.0f, 1.0f);
        } else {
            const float b = glm::dot(d1, d2);
            const float denom = a * e - b * b;
            s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0f, 1.0f) : 0.0f;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0f, 1.0f);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0f, 1.0f);
            }
        }
    }
    return glm::length((p0 + d1 * s) - (q0 + d2 * t));
}

std::vector<BoneCapsule> boneCapsules(const HandModel& model, const JointTransforms& pose) {
    std::vector<BoneCapsule> out;
    for (JointId j : measuredBones())
        out.push_back(capsule(j, jointDef(idx(j)).parent, model.boneRadius(idx(j)), endsAtSkin(j),
                              pose));
    return out;
}

BoneCapsule forearmCapsule(const HandModel& model, const JointTransforms& pose) {
    constexpr float kBelowWrist = 30;
    BoneCapsule c;
    c.joint = JointId::Forearm;
    c.b = position(pose, JointId::Forearm);
    const glm::vec3 wrist = position(pose, JointId::Wrist);
    c.a = wrist + glm::normalize(c.b - wrist) * kBelowWrist;
    c.radius = 0.68f * model.boneRadius(idx(JointId::Wrist));
    return c;
}

std::string Interpenetration::describe() const {
    if (depth <= 0)
        return {};
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", double(depth));
    return boneName(first) + " into " + boneName(second) + " by " + buf + " mm";
}

CollisionMeasure::CollisionMeasure(const HandModel& model) : m_model(model) {
    for (JointId j : measuredBones()) {
        const int digit = static_cast<int>(jointDef(idx(j)).digit);
        m_digitBones[std::size_t(digit)].push_back(int(m_bones.size()));
        m_bones.push_back({j, jointDef(idx(j)).parent, model.boneRadius(idx(j)), endsAtSkin(j),
                           digit});
    }
    const auto rest = boneCapsules(model, forwardKinematics(model, JointAngles{}));
    std::vector<Pair> pairs;
    for (int i = 0; i < int(rest.size()); ++i)
        for (int j = i + 1; j < int(rest.size()); ++j) {
            const BoneCapsule& a = rest[std::size_t(i)];
            const BoneCapsule& b = rest[std::size_t(j)];
            if (skipPair(a.joint, b.joint))
                continue;
            const float overlap =
                a.radius + b.radius - segmentDistance(a.a, a.b, b.a, b.b);
            const float restDepth = std::max(0.0f, overlap);
            pairs.push_back({i, j, restDepth, a.radius + b.radius - restDepth + kBoundSlack,
                             int(pairs.size())});
        }
    // Grouped by the two digits, so that digits far apart are passed over at once.
    for (int first = 0; first < kDigitCount; ++first)
        for (int second = first; second < kDigitCount; ++second) {
            Block block{first, second, m_pairs.size(), m_pairs.size(), 0};
            for (const Pair& p : pairs) {
                const int u = m_bones[std::size_t(p.i)].digit, v = m_bones[std::size_t(p.j)].digit;
                if (std::min(u, v) == first && std::max(u, v) == second) {
                    m_pairs.push_back(p);
                    block.reach = std::max(block.reach, p.reach);
                }
            }
            block.end = m_pairs.size();
            if (block.end > block.begin) {
                m_allBlocks.push_back(int(m_blocks.size()));
                m_blocks.push_back(block);
            }
        }
    const BoneCapsule restForearm =
        forearmCapsule(model, forwardKinematics(model, JointAngles{}));
    for (const BoneCapsule& c : rest) {
        const bool neighbour = isPalm(c.joint) || isThumbMetacarpal(c.joint);
        const float overlap = c.radius + restForearm.radius -
                              segmentDistance(c.a, c.b, restForearm.a, restForearm.b);
        m_forearmRest.push_back(neighbour ? -1.0f : std::max(0.0f, overlap));
    }
    for (unsigned set = 0; set < m_moving.size(); ++set) {
        Moving& moving = m_moving[set];
        const auto moves = [set](int digit) { return ((set >> unsigned(digit)) & 1u) != 0; };
        for (int d = 0; d < kDigitCount; ++d)
            if (moves(d)) {
                moving.digits.push_back(d);
                const std::vector<int>& bones = m_digitBones[std::size_t(d)];
                moving.bones.insert(moving.bones.end(), bones.begin(), bones.end());
            }
        for (int index : m_allBlocks) {
            const Block& block = m_blocks[std::size_t(index)];
            (moves(block.first) || moves(block.second) ? moving.blocks : moving.stillBlocks)
                .push_back(index);
        }
    }
}

CollisionMeasure::Bounded CollisionMeasure::bounded(std::size_t i, const JointTransforms& pose) const {
    const Bone& bone = m_bones[i];
    Bounded out;
    out.capsule = capsule(bone.joint, bone.parent, bone.radius, bone.endsAtSkin, pose);
    const BoneCapsule& c = out.capsule;
    out.lo = glm::min(c.a, c.b);
    out.hi = glm::max(c.a, c.b);
    out.centre = (c.a + c.b) * 0.5f;
    out.half = 0.5f * glm::length(c.b - c.a);
    return out;
}

void CollisionMeasure::box(int digit, const Bounded* bones, Boxes& boxes) const {
    const std::vector<int>& of = m_digitBones[std::size_t(digit)];
    glm::vec3 lo = bones[of.front()].lo, hi = bones[of.front()].hi;
    for (int i : of) {
        lo = glm::min(lo, bones[i].lo);
        hi = glm::max(hi, bones[i].hi);
    }
    boxes.lo[std::size_t(digit)] = lo;
    boxes.hi[std::size_t(digit)] = hi;
}

namespace {

// The squared gap between two boxes (0 where they overlap): no two points of them are closer.
inline float boxGap2(const glm::vec3& loA, const glm::vec3& hiA, const glm::vec3& loB,
                     const glm::vec3& hiB) {
    const float x = std::max(std::max(loA.x - hiB.x, loB.x - hiA.x), 0.0f);
    const float y = std::max(std::max(loA.y - hiB.y, loB.y - hiA.y), 0.0f);
    const float z = std::max(std::max(loA.z - hiB.z, loB.z - hiA.z), 0.0f);
    return x * x + y * y + z * z;
}

} // namespace

CollisionMeasure::Deepest CollisionMeasure::deepest(const std::vector<int>& blocks,
                                                    const Bounded* bones, const Boxes& boxes,
                                                    float floor) const {
    // A pair whose segments are further apart than it would need to be to go deeper than
    // max(deepest so far, floor) cannot matter, and most pairs of a hand are that far apart.
    // Cheap lower bounds of the segments' distance tell: the gap between the bounding boxes of
    // the two digits (for all their pairs at once), of the two segments, and between spheres
    // round the segments (centre, half length). The slack in `reach` makes every pair passed
    // over strictly less deep than the bound, so none of them could even tie with the deepest.
    Deepest out;
    for (int index : blocks) {
        const Block& block = m_blocks[std::size_t(index)];
        if (block.first != block.second) {
            const float room = block.reach - std::max(out.depth, floor);
            const std::size_t f = std::size_t(block.first), s = std::size_t(block.second);
            if (room <= 0 || boxGap2(boxes.lo[f], boxes.hi[f], boxes.lo[s], boxes.hi[s]) >=
                                 room * room)
                continue;
        }
        for (std::size_t k = block.begin; k < block.end; ++k) {
            const Pair& p = m_pairs[k];
            const float room = p.reach - std::max(out.depth, floor);
            if (room <= 0)
                continue;
            const Bounded& u = bones[p.i];
            const Bounded& v = bones[p.j];
            if (boxGap2(u.lo, u.hi, v.lo, v.hi) >= room * room)
                continue;
            const glm::vec3 gap = u.centre - v.centre;
            const float spheres = room + u.half + v.half;
            if (glm::dot(gap, gap) >= spheres * spheres)
                continue;
            const BoneCapsule& a = u.capsule;
            const BoneCapsule& b = v.capsule;
            const float depth =
                a.radius + b.radius - segmentDistance(a.a, a.b, b.a, b.b) - p.restDepth;
            const Deepest here{depth, depth > 0 ? p.order : -1, k};
            if (here.deeperThan(out))
                out = here;
        }
    }
    return out;
}

Interpenetration CollisionMeasure::result(const Deepest& d) const {
    Interpenetration out;
    if (d.order >= 0) {
        const Pair& p = m_pairs[d.pair];
        out = {d.depth, m_bones[std::size_t(p.i)].joint, m_bones[std::size_t(p.j)].joint};
    }
    return out;
}

Interpenetration CollisionMeasure::worst(const JointTransforms& pose) const {
    return worst(pose, 0.0f);
}

Interpenetration CollisionMeasure::worst(const JointTransforms& pose, float floor) const {
    std::array<Bounded, kJointCount> bones;
    for (std::size_t i = 0; i < m_bones.size(); ++i)
        bones[i] = bounded(i, pose);
    Boxes boxes;
    for (int d = 0; d < kDigitCount; ++d)
        box(d, bones.data(), boxes);
    return result(deepest(m_allBlocks, bones.data(), boxes, floor));
}

Interpenetration CollisionMeasure::forearm(const JointTransforms& pose) const {
    const BoneCapsule f = forearmCapsule(m_model, pose);
    Interpenetration out;
    for (std::size_t i = 0; i < m_bones.size(); ++i) {
        if (m_forearmRest[i] < 0)
            continue;
        const BoneCapsule c = bounded(i, pose).capsule;
        const float depth =
            c.radius + f.radius - segmentDistance(c.a, c.b, f.a, f.b) - m_forearmRest[i];
        if (depth > out.depth)
            out = {depth, JointId::Forearm, c.joint};
    }
    return out;
}

CollisionMeasure::Run::Run(const CollisionMeasure& measure, unsigned moving)
    : m_measure(&measure), m_moving(&measure.m_moving[moving & ((1u << kDigitCount) - 1)]) {}

Interpenetration CollisionMeasure::Run::worst(const JointTransforms& pose, float floor) {
    const CollisionMeasure& m = *m_measure;
    if (!m_started) {
        for (std::size_t i = 0; i < m.m_bones.size(); ++i)
            m_bones[i] = m.bounded(i, pose);
        for (int d = 0; d < kDigitCount; ++d)
            m.box(d, m_bones.data(), m_boxes);
    } else {
        for (int i : m_moving->bones)
            m_bones[std::size_t(i)] = m.bounded(std::size_t(i), pose);
        for (int d : m_moving->digits)
            m.box(d, m_bones.data(), m_boxes);
    }
    if (!m_started || (floor < m_stillFloor && !(m_still.depth > m_stillFloor))) {
        m_still = m.deepest(m_moving->stillBlocks, m_bones.data(), m_boxes, floor);
        m_stillFloor = floor;
        m_started = true;
    }
    // The still pairs' deepest, when known, is a floor for the moving ones: a pair passed over
    // is strictly less deep than the floor, so one as deep (which wins if earlier) is measured.
    float movingFloor = floor;
    if (m_still.order >= 0 && m_still.depth > m_stillFloor)
        movingFloor = std::max(floor, m_still.depth);
    Deepest out = m.deepest(m_moving->blocks, m_bones.data(), m_boxes, movingFloor);
    if (m_still.deeperThan(out))
        out = m_still;
    return m.result(out);
}

Interpenetration CollisionMeasure::worst(const JointAngles& angles) const {
    return worst(forwardKinematics(m_model, angles));
}

Interpenetration CollisionMeasure::worst(const JointAngles& angles, float floor) const {
    return worst(forwardKinematics(m_model, angles), floor);
}

} // namespace hc

#include "collision.h"

#include <algorithm>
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
    for (JointId j : measuredBones()) {
        const int parent = jointDef(idx(j)).parent;
        BoneCapsule c;
        c.joint = j;
        c.a = glm::vec3(pose[static_cast<std::size_t>(parent)][3]);
        c.b = position(pose, j);
        c.radius = model.boneRadius(idx(j));
        // The tip joint is the end of the skin, so the capsule's cap must end there.
        if (!jointDef(idx(j)).movable && jointDef(idx(j)).digit != Digit::Wrist &&
            !isPalm(j)) {
            const glm::vec3 along = c.b - c.a;
            const float length = glm::length(along);
            if (length > c.radius)
                c.b -= along * (c.radius / length);
        }
        out.push_back(c);
    }
    return out;
}

std::string Interpenetration::describe() const {
    if (depth <= 0)
        return {};
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", double(depth));
    return boneName(first) + " into " + boneName(second) + " by " + buf + " mm";
}

CollisionMeasure::CollisionMeasure(const HandModel& model) : m_model(model) {
    const auto rest = boneCapsules(model, forwardKinematics(model, JointAngles{}));
    for (int i = 0; i < int(rest.size()); ++i)
        for (int j = i + 1; j < int(rest.size()); ++j) {
            const BoneCapsule& a = rest[std::size_t(i)];
            const BoneCapsule& b = rest[std::size_t(j)];
            if (skipPair(a.joint, b.joint))
                continue;
            const float overlap =
                a.radius + b.radius - segmentDistance(a.a, a.b, b.a, b.b);
            m_pairs.push_back({i, j, std::max(0.0f, overlap)});
        }
}

Interpenetration CollisionMeasure::worst(const JointTransforms& pose) const {
    const auto caps = boneCapsules(m_model, pose);
    Interpenetration out;
    for (const Pair& p : m_pairs) {
        const BoneCapsule& a = caps[std::size_t(p.i)];
        const BoneCapsule& b = caps[std::size_t(p.j)];
        const float depth = a.radius + b.radius - segmentDistance(a.a, a.b, b.a, b.b) - p.restDepth;
        if (depth > out.depth) {
            out.depth = depth;
            out.first = a.joint;
            out.second = b.joint;
        }
    }
    return out;
}

Interpenetration CollisionMeasure::worst(const JointAngles& angles) const {
    return worst(forwardKinematics(m_model, angles));
}

} // namespace hc

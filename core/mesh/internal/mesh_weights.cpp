#include "mesh_weights.h"

#include <algorithm>
#include <cmath>

namespace hc::mesh {
namespace {

glm::vec3 pos(const glm::mat4& m) {
    return glm::vec3(m[3]);
}
glm::vec3 axis(const glm::mat4& m, int i) {
    return glm::normalize(glm::vec3(m[i]));
}

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, float& t) {
    const glm::vec3 e = b - a;
    t = std::clamp(glm::dot(p - a, e) / std::max(glm::dot(e, e), 1e-9f), 0.0f, 1.0f);
    return glm::length(p - a - e * t);
}

// Per digit: the geometry the weights are blended over.
struct DigitRig {
    std::array<int, 5> chain{};         // palm joint, three movable joints, tip
    std::array<glm::vec3, 5> at{};      // joint positions
    std::array<glm::vec3, 3> normal{};  // normal of the blend plane at chain[1..3]
    std::array<float, 3> halfWidth{};   // half-width of the blend across chain[1..3]
    std::array<float, 3> radius{};      // radius of the segments chain[1..3] -> next
    float baseInner = 0, baseOuter = 0; // radial reach of the first transition
};

DigitRig makeRig(const HandModel& model, const JointTransforms& f, int d) {
    DigitRig r;
    r.chain = digitChain(d);
    for (int k = 0; k < 5; ++k)
        r.at[k] = pos(f[static_cast<std::size_t>(r.chain[k])]);
    for (int k = 0; k < 3; ++k) {
        const int j = r.chain[k + 1];
        r.radius[k] = model.boneRadius(r.chain[k + 2]);
        const glm::vec3 out = axis(f[static_cast<std::size_t>(j)], 1);
        // The thumb's palm joint is the wrist, whose axis says nothing about the thumb.
        const glm::vec3 in =
            (d == 0 && k == 0) ? out : axis(f[static_cast<std::size_t>(r.chain[k])], 1);
        r.normal[k] = glm::normalize(in + out);
    }
    const float rBase = r.radius[0];
    if (d == 0) {
        r.halfWidth = {1.1f * rBase, 0.8f * r.radius[1], 0.7f * r.radius[2]};
        r.baseInner = 1.15f * rBase;
        r.baseOuter = 2.1f * rBase;
    } else {
        r.halfWidth = {0.9f * rBase, 0.75f * r.radius[1], 0.65f * r.radius[2]};
        // Tight: the webs to the side of the knuckle stay with the palm.
        r.baseInner = 1.15f * rBase;
        r.baseOuter = 1.7f * rBase;
    }
    return r;
}

// Surface distance from p to the free part of the digit (its three segments).
float digitDistance(const DigitRig& r, const glm::vec3& p) {
    float best = 1e30f;
    for (int k = 0; k < 3; ++k) {
        float t;
        best = std::min(best, segmentDistance(p, r.at[k + 1], r.at[k + 2], t) - r.radius[k]);
    }
    return best;
}

// Weights of the digit's five chain joints at p (the tip joint gets none).
std::array<float, 4> chainWeights(const DigitRig& r, const glm::vec3& p) {
    float u[3];
    for (int k = 0; k < 3; ++k)
        u[k] = smoothstep(-r.halfWidth[k], r.halfWidth[k], glm::dot(p - r.at[k + 1], r.normal[k]));
    // Only the flesh around the digit's first segment follows it, not the whole palm.
    float t;
    float radial = 1e30f;
    for (int k = 1; k < 4; ++k)
        radial = std::min(radial, segmentDistance(p, r.at[k], r.at[k + 1], t));
    u[0] *= smoothstep(r.baseOuter, r.baseInner, radial);
    return {1 - u[0], u[0] * (1 - u[1]), u[0] * u[1] * (1 - u[2]), u[0] * u[1] * u[2]};
}

} // namespace

std::array<int, 5> digitChain(int digit) {
    const DigitJoints j = digitJoints(kDigits[digit]);
    // The thumb hangs from the wrist, a finger from its (fixed) CMC joint: the parent either way.
    return {jointDef(idx(j.base)).parent, idx(j.base), idx(j.mid), idx(j.end), idx(j.tip)};
}

void computeSkinWeights(const HandModel& model, const JointTransforms& f,
                        const std::vector<glm::vec3>& positions, std::vector<glm::u16vec4>& joints,
                        std::vector<glm::vec4>& weights) {
    std::array<DigitRig, kDigitCount> rigs;
    for (int d = 0; d < kDigitCount; ++d)
        rigs[static_cast<std::size_t>(d)] = makeRig(model, f, d);
    const glm::vec3 wristAt = pos(f[static_cast<std::size_t>(idx(JointId::Wrist))]);
    const glm::vec3 forearmAxis = axis(f[static_cast<std::size_t>(idx(JointId::Forearm))], 1);
    const float wristWidth = 0.45f * model.boneRadius(idx(JointId::Wrist));
    constexpr float kDigitBand = 6.0f; // mm over which two digits share a web vertex

    joints.resize(positions.size());
    weights.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        std::array<float, kJointCount> w{};
        float q[kDigitCount], qMin = 1e30f;
        for (int d = 0; d < kDigitCount; ++d) {
            q[d] = digitDistance(rigs[static_cast<std::size_t>(d)], p);
            qMin = std::min(qMin, q[d]);
        }
        float share[kDigitCount], shareSum = 0;
        for (int d = 0; d < kDigitCount; ++d) {
            share[d] = smoothstep(kDigitBand, 0, q[d] - qMin);
            shareSum += share[d];
        }
        std::array<std::array<float, 4>, kDigitCount> chain;
        int nearest = 0;
        for (int d = 0; d < kDigitCount; ++d) {
            chain[static_cast<std::size_t>(d)] = chainWeights(rigs[static_cast<std::size_t>(d)], p);
            if (q[d] == qMin)
                nearest = d;
        }
        // Past the base segment a vertex belongs to its digit alone: digits share only webs.
        const std::array<float, 4>& own = chain[static_cast<std::size_t>(nearest)];
        if (own[2] + own[3] > 0) {
            for (int d = 0; d < kDigitCount; ++d)
                share[d] = d == nearest ? 1.0f : 0.0f;
            shareSum = 1;
        }
        const float hand = smoothstep(-wristWidth, wristWidth, glm::dot(p - wristAt, forearmAxis));
        w[static_cast<std::size_t>(idx(JointId::Forearm))] += 1 - hand;
        for (int d = 0; d < kDigitCount; ++d) {
            if (share[d] <= 0)
                continue;
            const DigitRig& r = rigs[static_cast<std::size_t>(d)];
            for (int k = 0; k < 4; ++k)
                w[static_cast<std::size_t>(r.chain[k])] +=
                    hand * share[d] / shareSum * chain[static_cast<std::size_t>(d)][k];
        }
        // Keep the four largest influences.
        std::array<int, kJointCount> order;
        for (int j = 0; j < kJointCount; ++j)
            order[j] = j;
        std::partial_sort(order.begin(), order.begin() + kMaxInfluences, order.end(),
                          [&w](int a, int b) { return w[a] > w[b]; });
        float sum = 0;
        for (int k = 0; k < kMaxInfluences; ++k)
            if (w[order[k]] > 1e-3f)
                sum += w[order[k]];
        glm::u16vec4 jv(0);
        glm::vec4 wv(0);
        for (int k = 0; k < kMaxInfluences; ++k) {
            const float x = w[order[k]];
            jv[k] = static_cast<std::uint16_t>(x > 1e-3f ? order[k] : 0);
            wv[k] = x > 1e-3f ? x / sum : 0.0f;
        }
        joints[i] = jv;
        weights[i] = wv;
    }
}

std::vector<float> computeNail(const HandModel& model, const JointTransforms& f,
                               const std::vector<glm::vec3>& positions,
                               const std::vector<glm::vec3>& normals) {
    std::vector<float> nail(positions.size(), 0.0f);
    for (int d = 0; d < kDigitCount; ++d) {
        const std::array<int, 5> chain = digitChain(d);
        const glm::mat4& m = f[static_cast<std::size_t>(chain[3])];
        const glm::mat4 toLocal = glm::inverse(m);
        const float len = model.boneLength(chain[4]);
        const float r = model.boneRadius(chain[4]) * (d == 0 ? 0.9f : 1.0f);
        const glm::vec3 back = -axis(m, 2);
        for (std::size_t i = 0; i < positions.size(); ++i) {
            const glm::vec3 q = glm::vec3(toLocal * glm::vec4(positions[i], 1));
            if (q.z > 0 || q.y < 0.2f * len || q.y > len + 1 || std::abs(q.x) > 1.5f * r)
                continue;
            const float facing = glm::dot(normals[i], back);
            // Half-width of the nail and its curved proximal edge (the cuticle).
            const float half = 0.68f * r;
            const float x = std::abs(q.x) / half;
            const float start = (0.4f + 0.12f * x * x) * len;
            const float edge = std::min(half - std::abs(q.x), q.y - start);
            const float v =
                std::clamp(edge / 0.7f + 0.5f, 0.0f, 1.0f) * smoothstep(0.2f, 0.45f, facing);
            nail[i] = std::max(nail[i], v);
        }
    }
    return nail;
}

} // namespace hc::mesh

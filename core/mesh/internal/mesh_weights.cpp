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

// Palm-side widening of the finger blends: over the shipped poses the flipped triangles inside
// the curled fingers' PIP and DIP zones go from 40-50 per bone and pose to almost none (20 in
// all), those at the knuckles (MCP) from 50-120 to about 20. 1.6 left PIP folds; 2.2 thinned
// the bent segments past the 6 % radius bound (docs/skinning.md, "Skin weights").
constexpr float kPalmWiden = 1.9f;
// The same for the wrist, except within 5-15 mm of the thumb (the thenar keeps the narrow blend:
// wider there, the thumb's metacarpal lost 14 % of its radius instead of 11 %). With it the
// flipped triangles at a flexed wrist (v4) go from 136 forearm- and 260 wrist-dominated to 0
// and 164 (H); the worst pose from 717 flips to 519.
constexpr float kWristPalmWiden = 2.0f;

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
    std::array<glm::vec3, 3> palm{};    // palm-side (flexor) axis at chain[1..3]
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
        r.palm[k] = axis(f[static_cast<std::size_t>(j)], 2);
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
    // A finger's blends are kPalmWiden times wider on the palm side than on the back: the
    // flexor skin of a bent knuckle is compressed over a longer stretch instead of folding.
    // (The thumb, hanging from the wrist, keeps its blends: its web has its own smoothing.)
    const bool finger = r.chain[0] != idx(JointId::Wrist);
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 d = p - r.at[k + 1];
        const float palmSide =
            finger ? smoothstep(-0.2f, 0.7f, glm::dot(d, r.palm[k]) / r.radius[k]) : 0.0f;
        const float hw = r.halfWidth[k] * (1 + (kPalmWiden - 1) * palmSide);
        u[k] = smoothstep(-hw, hw, glm::dot(d, r.normal[k]));
    }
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
    const float wristRadius = model.boneRadius(idx(JointId::Wrist));
    const float wristWidth = 0.45f * wristRadius;
    const glm::vec3 wristPalm = axis(f[static_cast<std::size_t>(idx(JointId::Forearm))], 2);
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
        const float palmSide =
            smoothstep(-0.2f, 0.7f, glm::dot(p - wristAt, wristPalm) / wristRadius) *
            smoothstep(5.0f, 15.0f, q[0]);
        const float width = wristWidth * (1 + (kWristPalmWiden - 1) * palmSide);
        const float hand = smoothstep(-width, width, glm::dot(p - wristAt, forearmAxis));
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

namespace hc::mesh {

void smoothThumbWeb(const std::vector<glm::uvec3>& triangles, int rings, int iterations,
                    std::vector<glm::u16vec4>& joints, std::vector<glm::vec4>& weights) {
    const std::size_t n = joints.size();
    std::vector<std::vector<std::uint32_t>> around(n);
    for (const glm::uvec3& t : triangles)
        for (int k = 0; k < 3; ++k) {
            around[t[k]].push_back(t[(k + 1) % 3]);
            around[t[k]].push_back(t[(k + 2) % 3]);
        }
    const DigitJoints thumb = digitJoints(Digit::Thumb);
    auto dense = [&](std::size_t v) {
        std::array<float, kJointCount> w{};
        for (int k = 0; k < kMaxInfluences; ++k)
            w[joints[v][k]] += weights[v][k];
        return w;
    };
    // Free: the thumb's base transition and `rings` rings of palm beyond it; every vertex that
    // a finger's joints or the thumb's tip joints move stays as it is.
    std::vector<std::array<float, kJointCount>> w(n);
    std::vector<char> free(n, 0), palm(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
        w[v] = dense(v);
        const float t = w[v][idx(thumb.base)] + w[v][idx(thumb.mid)] + w[v][idx(thumb.end)];
        bool finger = w[v][idx(thumb.end)] > 1e-3f;
        for (Digit d : kDigits)
            if (d != Digit::Thumb)
                finger |= w[v][idx(digitJoints(d).base)] > 1e-3f;
        palm[v] = !finger && t < 1e-3f;
        free[v] = !finger && t > 1e-3f && t < 0.999f;
    }
    for (int r = 0; r < rings; ++r) {
        std::vector<char> next = free;
        for (std::size_t v = 0; v < n; ++v)
            if (free[v])
                for (std::uint32_t u : around[v])
                    next[u] |= palm[u];
        free.swap(next);
    }
    // Only the thumb's share is smoothed, its base (CMC) and middle (MCP) weights each on its
    // own so that neither jumps between neighbours; what is left of each vertex keeps its own
    // mix of the other joints.
    const std::size_t base = static_cast<std::size_t>(idx(thumb.base)),
                      mid = static_cast<std::size_t>(idx(thumb.mid));
    std::vector<glm::vec2> share(n), next(n);
    for (std::size_t v = 0; v < n; ++v)
        share[v] = {w[v][base], w[v][mid]};
    for (int it = 0; it < iterations; ++it) {
        for (std::size_t v = 0; v < n; ++v) {
            next[v] = share[v];
            if (!free[v] || around[v].empty())
                continue;
            glm::vec2 sum(0);
            for (std::uint32_t u : around[v])
                sum += share[u];
            next[v] = sum / float(around[v].size());
        }
        share.swap(next);
    }
    for (std::size_t v = 0; v < n; ++v) {
        if (!free[v])
            continue;
        const float before = w[v][base] + w[v][mid];
        const float after = std::min(share[v].x + share[v].y, 1.0f);
        const float rest = 1 - before;
        for (int j = 0; j < kJointCount; ++j)
            w[v][static_cast<std::size_t>(j)] *= rest > 1e-6f ? (1 - after) / rest : 0.0f;
        // The smoothed split between the thumb's two joints: keeping each vertex's own split
        // (the palm gaining the CMC alone) left MCP shares 0.18 and 0 on neighbours 1.5 mm
        // apart, and the edge between them stretched 5.5 times when the thumb's MCP bent (S).
        const float total = share[v].x + share[v].y;
        w[v][base] = total > 1e-6f ? share[v].x / total * after : 0.0f;
        w[v][mid] = total > 1e-6f ? share[v].y / total * after : 0.0f;
        if (rest <= 1e-6f && after < 1)
            w[v][static_cast<std::size_t>(idx(JointId::Wrist))] += 1 - after;
        // A vertex the thumb's MCP moves belongs to the thumb and the palm alone: a finger's
        // fixed CMC moves exactly as its parent (the wrist), so its share goes there.
        if (w[v][mid] > 1e-3f)
            for (Digit d : kDigits) {
                const int cmc = jointDef(idx(digitJoints(d).base)).parent;
                if (d == Digit::Thumb || jointDef(cmc).movable)
                    continue;
                const std::size_t c = static_cast<std::size_t>(cmc);
                w[v][static_cast<std::size_t>(jointDef(cmc).parent)] += w[v][c];
                w[v][c] = 0;
            }
    }
    for (std::size_t v = 0; v < n; ++v) {
        if (!free[v])
            continue;
        std::array<int, kJointCount> order;
        for (int j = 0; j < kJointCount; ++j)
            order[j] = j;
        std::partial_sort(order.begin(), order.begin() + kMaxInfluences, order.end(),
                          [&](int a, int b) { return w[v][a] > w[v][b]; });
        float sum = 0;
        for (int k = 0; k < kMaxInfluences; ++k)
            sum += w[v][order[k]] > 1e-3f ? w[v][order[k]] : 0.0f;
        for (int k = 0; k < kMaxInfluences; ++k) {
            const float x = w[v][order[k]];
            joints[v][k] = static_cast<std::uint16_t>(x > 1e-3f ? order[k] : 0);
            weights[v][k] = x > 1e-3f ? x / sum : 0.0f;
        }
    }
}

} // namespace hc::mesh

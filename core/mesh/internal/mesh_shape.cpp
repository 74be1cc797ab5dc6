#include "mesh_shape.h"

#include <algorithm>
#include <cmath>

namespace hc::mesh {
namespace {

using Primitive = HandShape::Primitive;
using Kind = HandShape::Kind;

// Cubic smooth minimum: C2 blend of two fields over a band of width k.
inline float smoothMin(float a, float b, float k) {
    if (k <= 0)
        return std::min(a, b);
    const float h = std::max(k - std::abs(a - b), 0.0f) / k;
    return std::min(a, b) - h * h * h * k * (1.0f / 6.0f);
}
inline float smoothMax(float a, float b, float k) {
    return -smoothMin(-a, -b, k);
}

glm::vec3 pos(const glm::mat4& m) {
    return glm::vec3(m[3]);
}

// Moves every edge of a counter-clockwise convex polygon inward by d.
std::vector<glm::vec2> inset(const std::vector<glm::vec2>& poly, float d) {
    const std::size_t n = poly.size();
    std::vector<glm::vec2> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec2 a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
        const glm::vec2 e0 = glm::normalize(b - a), e1 = glm::normalize(c - b);
        const glm::vec2 n0(-e0.y, e0.x), n1(-e1.y, e1.x);
        // Intersection of the two shifted edge lines through b.
        const glm::vec2 m = n0 + n1;
        const float k = glm::dot(m, n0);
        out[i] = b + m * (d / std::max(k, 0.2f));
    }
    return out;
}
glm::vec3 axis(const glm::mat4& m, int i) {
    return glm::normalize(glm::vec3(m[i]));
}

// Tapered capsule along local +y (0..length); the cross-section is an ellipse, z squashed.
float coneDistance(const Primitive& p, const glm::vec3& q) {
    const float zz = q.z / p.depth;
    const float rho = std::sqrt(q.x * q.x + zz * zz);
    const float sinP = (p.r0 - p.r1) / p.length;
    if (std::abs(sinP) >= 1.0f) // one end sphere swallows the other
        return p.r0 > p.r1 ? std::hypot(rho, q.y) - p.r0 : std::hypot(rho, q.y - p.length) - p.r1;
    const float cosP = std::sqrt(1.0f - sinP * sinP);
    // Coordinate along the tangent line shared by both end circles in the (rho, y) plane.
    const float s = q.y * cosP - rho * sinP;
    if (s < 0)
        return std::hypot(rho, q.y) - p.r0;
    if (s > p.length * cosP)
        return std::hypot(rho, q.y - p.length) - p.r1;
    return rho * cosP + q.y * sinP - p.r0;
}

// First-order distance estimate of an ellipsoid: (|q/a| - 1) divided by its gradient length.
float ellipsoidDistance(const Primitive& p, const glm::vec3& q) {
    const float k0 = glm::length(q / p.axes);
    const float k1 = glm::length(q / (p.axes * p.axes));
    if (k1 < 1e-9f)
        return -std::min({p.axes.x, p.axes.y, p.axes.z});
    return k0 * (k0 - 1.0f) / k1;
}

// Signed distance to a closed polygon in the plane (negative inside, any winding).
float polygonDistance(const std::vector<glm::vec2>& poly, glm::vec2 q) {
    float best = 1e30f;
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const glm::vec2 a = poly[j], b = poly[i];
        const glm::vec2 e = b - a;
        const float t = std::clamp(glm::dot(q - a, e) / glm::dot(e, e), 0.0f, 1.0f);
        best = std::min(best, glm::length(q - a - e * t));
        if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * e.x)
            inside = !inside;
    }
    return inside ? -best : best;
}

// A palm slab: the polygon grown by r1 (round corners), extruded to +-r0, rims fully round.
float slabDistance(const Primitive& p, const glm::vec3& q) {
    const float d2 = polygonDistance(p.polygon, {q.x, q.y}) - p.r1;
    const glm::vec2 w(d2 + p.r0, std::abs(q.z));
    return std::min(std::max(w.x, w.y), 0.0f) + glm::length(glm::max(w, glm::vec2(0))) - p.r0;
}

glm::vec3 closestOnSegment(const glm::vec3& q, const glm::vec3& a, const glm::vec3& b, float& t) {
    const glm::vec3 e = b - a;
    t = std::clamp(glm::dot(q - a, e) / glm::dot(e, e), 0.0f, 1.0f);
    return a + e * t;
}

// A thin plate over the triangle abc, thick at a and thinner toward the edge bc.
float triangleDistance(const Primitive& p, const glm::vec3& q) {
    const glm::vec3 ab = p.b - p.a, ac = p.c - p.a;
    const glm::vec3 n = glm::normalize(glm::cross(ab, ac));
    const glm::vec3 onPlane = q - n * glm::dot(q - p.a, n);
    // Barycentric coordinates of the projection.
    const float d00 = glm::dot(ab, ab), d01 = glm::dot(ab, ac), d11 = glm::dot(ac, ac);
    const glm::vec3 ap = onPlane - p.a;
    const float d20 = glm::dot(ap, ab), d21 = glm::dot(ap, ac);
    const float den = d00 * d11 - d01 * d01;
    const float v = (d11 * d20 - d01 * d21) / den;
    const float w = (d00 * d21 - d01 * d20) / den;
    glm::vec3 closest = onPlane;
    float weightA = 1.0f - v - w;
    if (v < 0 || w < 0 || v + w > 1) {
        float t0, t1, t2;
        const glm::vec3 c0 = closestOnSegment(q, p.a, p.b, t0);
        const glm::vec3 c1 = closestOnSegment(q, p.a, p.c, t1);
        const glm::vec3 c2 = closestOnSegment(q, p.b, p.c, t2);
        const float l0 = glm::length(q - c0), l1 = glm::length(q - c1), l2 = glm::length(q - c2);
        if (l0 <= l1 && l0 <= l2) {
            closest = c0;
            weightA = 1.0f - t0;
        } else if (l1 <= l2) {
            closest = c1;
            weightA = 1.0f - t1;
        } else {
            closest = c2;
            weightA = 0.0f;
        }
    }
    const float thickness = p.r1 + (p.r0 - p.r1) * weightA;
    return glm::length(q - closest) - thickness;
}

float primitiveDistance(const Primitive& p, const glm::vec3& world) {
    switch (p.kind) {
    case Kind::Cone:
        return coneDistance(p, p.toLocal * (world - p.origin));
    case Kind::Ellipsoid:
        return ellipsoidDistance(p, p.toLocal * (world - p.origin));
    case Kind::Slab:
        return slabDistance(p, p.toLocal * (world - p.origin));
    case Kind::Triangle:
        return triangleDistance(p, world);
    case Kind::HalfSpace:
        return glm::dot(world - p.origin, p.axes);
    }
    return 1e30f;
}

// A rotation taking world vectors into the frame whose y is `along` and z is close to `up`.
glm::mat3 localFrame(glm::vec3 along, glm::vec3 up) {
    const glm::vec3 y = glm::normalize(along);
    const glm::vec3 x = glm::normalize(glm::cross(y, up));
    const glm::vec3 z = glm::cross(x, y);
    return glm::transpose(glm::mat3(x, y, z));
}

Primitive cone(const glm::mat3& toLocal, glm::vec3 origin, float length, float r0, float r1,
               float depth, float blend) {
    Primitive p;
    p.kind = Kind::Cone;
    p.toLocal = toLocal;
    p.origin = origin;
    p.length = std::max(length, 1e-3f);
    p.r0 = r0;
    p.r1 = r1;
    p.depth = depth;
    p.blend = blend;
    const glm::vec3 y = glm::transpose(toLocal)[1];
    p.boundCenter = origin + y * (0.5f * p.length);
    p.boundRadius = 0.5f * p.length + std::max(r0, r1);
    return p;
}

Primitive ellipsoid(const glm::mat3& toLocal, glm::vec3 center, glm::vec3 axes, float blend) {
    Primitive p;
    p.kind = Kind::Ellipsoid;
    p.toLocal = toLocal;
    p.origin = center;
    p.axes = axes;
    p.blend = blend;
    p.boundCenter = center;
    p.boundRadius = std::max({axes.x, axes.y, axes.z});
    return p;
}

glm::mat3 frameRotation(const glm::mat4& m) {
    return glm::transpose(glm::mat3(axis(m, 0), axis(m, 1), axis(m, 2)));
}

} // namespace

void HandShape::add(Primitive p) {
    m_primitives.push_back(std::move(p));
}

HandShape::HandShape(const HandModel& model, const JointTransforms& f) {
    auto P = [&f](JointId j) { return pos(f[static_cast<std::size_t>(idx(j))]); };
    auto F = [&f](JointId j) -> const glm::mat4& { return f[static_cast<std::size_t>(idx(j))]; };
    auto radius = [&model](JointId j) { return model.boneRadius(idx(j)); };
    auto length = [&model](JointId j) { return model.boneLength(idx(j)); };

    const glm::mat4& wrist = F(JointId::Wrist);
    const glm::mat3 wristLocal = frameRotation(wrist);
    const glm::vec3 wx = axis(wrist, 0), wy = axis(wrist, 1), wz = axis(wrist, 2);
    auto toWrist = [&](glm::vec3 p) { return wristLocal * (p - pos(wrist)); };

    // Forearm: a flattened cylinder tapering from its far end to the wrist, in two parts. The
    // stub, the 60 mm at the wrist (kStub), is the field round the hand the rest of the shape
    // was tuned against; the rest of the forearm joins it inside, its end sphere within the
    // stub, blended over kJoinBlend so that no seam shows, and round the hand the field is
    // the stub's alone.
    const float rForearm = radius(JointId::Forearm), rWrist = radius(JointId::Wrist);
    {
        constexpr float kStub = 60, kStubRadius = 30, kJoinRadius = 29, kJoinBlend = 6;
        const glm::mat4& fa = F(JointId::Forearm);
        const glm::vec3 y = axis(fa, 1);
        const glm::mat3 local = frameRotation(fa);
        const glm::vec3 stubEnd = pos(wrist) - y * kStub;
        add(cone(local, stubEnd - y * kStubRadius, kStub + kStubRadius, kStubRadius,
                 0.95f * rWrist, 0.68f, 0));
        const float len = glm::length(stubEnd - pos(fa));
        if (len > 1) {
            m_forearmBeyondStub = m_primitives.size();
            add(cone(local, pos(fa) - y * rForearm, len + rForearm, rForearm, kJoinRadius, 0.68f,
                     kJoinBlend));
        }
        m_forearmEnd = pos(fa);
        m_forearmEndRadius = rForearm;
    }

    // Palm: a rounded slab over the polygon wrist - knuckles, in the wrist frame.
    constexpr JointId kMcp[4] = {JointId::IndexMcp, JointId::MiddleMcp, JointId::RingMcp,
                                 JointId::PinkyMcp};
    constexpr JointId kPip[4] = {JointId::IndexPip, JointId::MiddlePip, JointId::RingPip,
                                 JointId::PinkyPip};
    float meanRadius = 0;
    for (JointId j : kPip)
        meanRadius += 0.25f * radius(j);
    const float palmHalf = 1.25f * meanRadius;
    const float palmLift = 0.3f * palmHalf; // the palmar side carries more tissue
    glm::vec2 wristUlnar, pinkyUlnar;
    {
        Primitive p;
        p.kind = Kind::Slab;
        p.toLocal = wristLocal;
        p.origin = pos(wrist) + wz * palmLift;
        p.r0 = palmHalf;
        p.blend = 14;
        const float baseHalf = 0.85f * rWrist;
        auto flat = [&](glm::vec3 w) { return glm::vec2(toWrist(w)); };
        const glm::vec2 idxMcp = flat(P(JointId::IndexMcp));
        const glm::vec2 pkyMcp = flat(P(JointId::PinkyMcp));
        const float rIdx = radius(JointId::IndexPip), rPky = radius(JointId::PinkyPip);
        wristUlnar = {-baseHalf, 0};
        pinkyUlnar = pkyMcp + glm::vec2(-0.85f * rPky, -0.4f * rPky);
        p.polygon.push_back(wristUlnar);
        p.polygon.push_back({baseHalf, 0});
        p.polygon.push_back(idxMcp + glm::vec2(0.85f * rIdx, -0.4f * rIdx));
        for (int i = 0; i < 4; ++i) {
            const glm::vec3 dir = wristLocal * axis(F(kMcp[i]), 1);
            p.polygon.push_back(flat(P(kMcp[i])) +
                                glm::normalize(glm::vec2(dir)) * (0.3f * radius(kPip[i])));
        }
        p.polygon.push_back(pinkyUlnar);
        // Round the corners generously: the polygon becomes the core of a rounded outline.
        p.r1 = 1.2f * palmHalf;
        p.polygon = inset(p.polygon, p.r1);
        glm::vec3 c(0);
        for (glm::vec2 v : p.polygon)
            c += glm::transpose(wristLocal) * glm::vec3(v, 0) + pos(wrist);
        c /= float(p.polygon.size());
        float r = 0;
        for (glm::vec2 v : p.polygon)
            r = std::max(
                r, glm::length(glm::transpose(wristLocal) * glm::vec3(v, 0) + pos(wrist) - c));
        p.boundCenter = c;
        p.boundRadius = r + palmHalf + palmLift + p.r1;
        add(std::move(p));
    }

    // Hypothenar pad along the ulnar border of the palm.
    {
        const glm::vec2 dir2 = glm::normalize(pinkyUlnar - wristUlnar);
        const glm::vec3 along = glm::transpose(wristLocal) * glm::vec3(dir2, 0);
        const glm::vec2 mid2 =
            glm::mix(wristUlnar, pinkyUlnar, 0.42f) + glm::vec2(0.35f * palmHalf, 0);
        const glm::vec3 center = pos(wrist) + glm::transpose(wristLocal) * glm::vec3(mid2, 0) +
                                 wz * (palmLift + 0.35f * palmHalf);
        const float len = glm::length(pinkyUlnar - wristUlnar);
        add(ellipsoid(localFrame(along, wz), center,
                      {1.25f * radius(JointId::PinkyPip), 0.42f * len, 0.72f * palmHalf}, 10));
    }

    // Thenar pad around the thumb metacarpal, leaning toward the palm centre.
    const glm::mat4& tcmc = F(JointId::ThumbCmc);
    const float rThumbMeta = radius(JointId::ThumbMcp);
    const float lThumbMeta = length(JointId::ThumbMcp);
    {
        const glm::vec3 y = axis(tcmc, 1);
        const glm::vec3 toPalm = glm::normalize(glm::cross(wz, y)); // radial -> ulnar-ish
        const glm::vec3 center = pos(tcmc) + y * (0.35f * lThumbMeta) +
                                 toPalm * (0.3f * rThumbMeta) + wz * (0.2f * rThumbMeta);
        add(ellipsoid(localFrame(y, wz), center,
                      {1.0f * rThumbMeta, 0.62f * lThumbMeta, 0.8f * rThumbMeta}, 13));
    }

    // Web of the thumb: a plate from the thumb base to the thumb MCP and the index knuckle.
    {
        Primitive p;
        p.kind = Kind::Triangle;
        const glm::vec3 y = axis(tcmc, 1);
        const float rIdx = radius(JointId::IndexPip);
        p.a = pos(tcmc) + y * (0.1f * lThumbMeta) + wz * 2.0f;
        p.b = P(JointId::ThumbMcp) - y * (0.15f * lThumbMeta);
        p.c = P(JointId::IndexMcp) + wx * (0.5f * rIdx) - wy * (0.8f * rIdx);
        p.r0 = 0.7f * rThumbMeta;
        p.r1 = 0.35f * rIdx;
        p.blend = 12; // wide: the plate must read as skin stretched between two bones
        p.boundCenter = (p.a + p.b + p.c) / 3.0f;
        p.boundRadius =
            std::max({glm::length(p.a - p.boundCenter), glm::length(p.b - p.boundCenter),
                      glm::length(p.c - p.boundCenter)}) +
            p.r0;
        add(std::move(p));
    }

    // Knuckles: the heads of the metacarpals, a little to the back of the hand.
    for (int i = 0; i < 4; ++i) {
        const float r = radius(kPip[i]);
        const glm::mat4& m = F(kMcp[i]);
        add(ellipsoid(frameRotation(m), P(kMcp[i]) - axis(m, 2) * (0.12f * r),
                      {0.88f * r, 0.85f * r, 0.78f * r}, 5));
    }

    // Digits: phalanx cones with joint bulges, a fingertip pulp and a nail bulge.
    struct Digit {
        JointId base;   // joint whose frame carries the first segment
        float scale;    // radius factor
        float depth;    // cross-section depth / width
        float webBlend; // blend of the first segment into the palm
    };
    const Digit digits[5] = {
        {JointId::ThumbCmc, 0.9f, 0.8f, 8},   {JointId::IndexMcp, 1.0f, 0.86f, 8},
        {JointId::MiddleMcp, 1.0f, 0.86f, 8}, {JointId::RingMcp, 1.0f, 0.86f, 8},
        {JointId::PinkyMcp, 1.0f, 0.86f, 8},
    };
    for (const Digit& d : digits) {
        const int b = idx(d.base);
        float r[3];
        for (int k = 0; k < 3; ++k)
            r[k] = d.scale * model.boneRadius(b + 1 + k);
        for (int k = 0; k < 3; ++k) {
            const glm::mat4& m = f[static_cast<std::size_t>(b + k)];
            const glm::mat3 local = frameRotation(m);
            const float len = model.boneLength(b + 1 + k);
            const float depth = d.depth - 0.03f * float(k);
            const glm::vec3 y = axis(m, 1), z = axis(m, 2);
            // The flesh sits a little to the palmar side of the bones.
            const glm::vec3 start = pos(m) + z * (0.06f * r[k]);
            const float rStart = k == 0 ? r[0] : 0.97f * 0.5f * (r[k - 1] + r[k]);
            if (k < 2) {
                const float rEnd = 0.96f * 0.5f * (r[k] + r[k + 1]);
                // Between phalanges the blend is narrow: a wide smooth union of two round
                // cones meeting end to end swells the joint into a ring.
                add(cone(local, start, len, rStart, rEnd, depth, k == 0 ? d.webBlend : 1));
            } else {
                // Distal phalanx: the axis dips toward the pulp so that the back (the nail)
                // stays flat almost to the tip while the round end reaches the tip joint.
                const float rEnd = 0.8f * r[2];
                const glm::vec3 end = pos(m) + y * (len - rEnd) + z * (0.3f * rEnd);
                add(cone(localFrame(end - start, z), start, glm::length(end - start), rStart, rEnd,
                         depth, 1));
                add(ellipsoid(local, start + y * (0.58f * len) + z * (0.28f * r[2]),
                              {0.86f * r[2], 0.36f * len, 0.58f * r[2]}, 3));
                // Nail: a thin lens on the back of the phalanx, proud by about a millimetre.
                const float t = 0.52f;
                const float rAt = glm::mix(rStart, rEnd, t);
                const float back = glm::mix(0.06f * r[2], 0.3f * rEnd, t) - depth * rAt;
                // A flat lens, mostly sunk into the finger, so that its rim stays smooth at the
                // mesh resolution.
                add(ellipsoid(local, pos(m) + y * (t * len) + z * (back + 2.6f),
                              {0.7f * rAt, 0.3f * len, 3.2f}, 2.5f));
            }
            if (k > 0) {
                // The joint a few percent wider than the shafts, swelling over most of the
                // phalanges' length rather than in a band (docs/skinning.md, "Rings at the
                // finger joints").
                const float rj = 0.5f * (r[k - 1] + r[k]);
                add(ellipsoid(local, start, {1.0f * rj, 1.15f * rj, 0.94f * depth * rj}, 1.5f));
            }
        }
    }

    // Flat, slightly rounded cap that closes the forearm at its far end.
    {
        const glm::mat4& fa = F(JointId::Forearm);
        Primitive p;
        p.kind = Kind::HalfSpace;
        p.origin = pos(fa);
        p.axes = -axis(fa, 1);
        p.blend = 5;
        p.subtract = true;
        add(std::move(p));
    }

    m_lo = glm::vec3(1e30f);
    m_hi = glm::vec3(-1e30f);
    for (std::size_t i = 0; i < m_primitives.size(); ++i) {
        const Primitive& p = m_primitives[i];
        if (p.kind == Kind::HalfSpace || (m_forearmBeyondStub && i == m_forearmBeyondStub))
            continue;
        m_lo = glm::min(m_lo, p.boundCenter - glm::vec3(p.boundRadius));
        m_hi = glm::max(m_hi, p.boundCenter + glm::vec3(p.boundRadius));
    }
    m_lo -= glm::vec3(3);
    m_hi += glm::vec3(3);
}

float HandShape::distance(const glm::vec3& q) const {
    float acc = 1e30f;
    for (const Primitive& p : m_primitives) {
        if (p.subtract) {
            acc = smoothMax(acc, primitiveDistance(p, q), p.blend);
            continue;
        }
        // A primitive whose lower bound is beyond the blend band cannot change the result.
        const float lower = 0.7f * (glm::length(q - p.boundCenter) - p.boundRadius) - 0.5f;
        if (lower > acc + p.blend)
            continue;
        acc = smoothMin(acc, primitiveDistance(p, q), p.blend);
    }
    return acc;
}

glm::vec3 HandShape::gradient(const glm::vec3& q) const {
    constexpr float e = 0.2f;
    return glm::vec3(distance(q + glm::vec3(e, 0, 0)) - distance(q - glm::vec3(e, 0, 0)),
                     distance(q + glm::vec3(0, e, 0)) - distance(q - glm::vec3(0, e, 0)),
                     distance(q + glm::vec3(0, 0, e)) - distance(q - glm::vec3(0, 0, e))) /
           (2 * e);
}

} // namespace hc::mesh

#include "mesh_dq_blend.h"

#include "mesh_sse.h"

#include "skeleton.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace hc::mesh {
namespace {

template <int count>
void blendReference(const Influenced* from, const Influenced* to, const BlendTargets& t) {
    for (const Influenced* e = from; e != to; ++e) {
        // q and -q are the same motion: each is blended in the hemisphere of the first, or a
        // vertex between two joints turned past 180 degrees apart would take the long way.
        const float* side = &t.hemisphere[std::size_t(e->joints.x) * kJointCount];
        const DualQuat& first = t.motion[e->joints.x];
        glm::vec4 real = first.real * e->weights.x, dual = first.dual * e->weights.x;
        for (int k = 1; k < count; ++k) {
            const DualQuat& q = t.motion[e->joints[k]];
            const float s = side[e->joints[k]] * e->weights[k];
            real += q.real * s;
            dual += q.dual * s;
        }
        const float len = glm::length(real);
        if (len < 1e-12f) {
            t.positions[e->vertex] = t.src[e->vertex];
            t.normals[e->vertex] = t.srcNormal[e->vertex];
            if (e->slot >= 0)
                t.detail[std::size_t(e->slot)] = t.restDetail[std::size_t(e->slot)];
            continue;
        }
        real /= len;
        dual /= len;
        // Rotation of the blended motion as a matrix, then its translation
        // 2 * dual * conj(real).
        const float x = real.x, y = real.y, z = real.z, r = real.w;
        const glm::mat3 rot(1 - 2 * (y * y + z * z), 2 * (x * y + r * z), 2 * (x * z - r * y),
                            2 * (x * y - r * z), 1 - 2 * (x * x + z * z), 2 * (y * z + r * x),
                            2 * (x * z + r * y), 2 * (y * z - r * x), 1 - 2 * (x * x + y * y));
        const glm::vec3 rv(x, y, z), dv(dual.x, dual.y, dual.z);
        t.positions[e->vertex] =
            rot * t.src[e->vertex] + 2.0f * (r * dv - dual.w * rv + glm::cross(rv, dv));
        t.normals[e->vertex] = rot * t.srcNormal[e->vertex]; // a rotation keeps unit normals unit
        if (e->slot >= 0)
            t.detail[std::size_t(e->slot)] = rot * t.restDetail[std::size_t(e->slot)];
    }
}

#if defined(__SSE2__)

using sse::gather;
using sse::load3;
using sse::store3;
using sse::Vec3x4;

// Plain per-lane IEEE operations (correctly rounded, nothing fused: x86-64 has no FMA without
// -mfma), so each lane's float is the scalar code's when the operations and their order are.
inline __m128 add(__m128 a, __m128 b) {
    return _mm_add_ps(a, b);
}
inline __m128 sub(__m128 a, __m128 b) {
    return _mm_sub_ps(a, b);
}
inline __m128 mul(__m128 a, __m128 b) {
    return _mm_mul_ps(a, b);
}

template <int lane> inline __m128 splat(__m128 a) {
    return _mm_shuffle_ps(a, a, _MM_SHUFFLE(lane, lane, lane, lane));
}

// The inverse of gather(), lane `lane` to one vec3.
template <int lane> inline void scatter(glm::vec3& out, const Vec3x4& v) {
    const __m128 xy = lane < 2 ? _mm_unpacklo_ps(v.x, v.y) : _mm_unpackhi_ps(v.x, v.y);
    if constexpr (lane % 2 == 0)
        _mm_storel_pi(reinterpret_cast<__m64*>(&out.x), xy);
    else
        _mm_storeh_pi(reinterpret_cast<__m64*>(&out.x), xy);
    _mm_store_ss(&out.z, splat<lane>(v.z));
}

inline void scatter(glm::vec3* out, const std::uint32_t (&at)[4], const Vec3x4& v) {
    scatter<0>(out[at[0]], v);
    scatter<1>(out[at[1]], v);
    scatter<2>(out[at[2]], v);
    scatter<3>(out[at[3]], v);
}

// The 3x3 rotation of four blended quaternions, m[column][row] as glm::mat3 holds it.
struct Rotation {
    __m128 m00, m01, m02, m10, m11, m12, m20, m21, m22;
};

// glm's mat3 * vec3, row by row: (m[0][i] * v.x + m[1][i] * v.y) + m[2][i] * v.z.
inline Vec3x4 rotate(const Rotation& r, const Vec3x4& v) {
    return {add(add(mul(r.m00, v.x), mul(r.m10, v.y)), mul(r.m20, v.z)),
            add(add(mul(r.m01, v.x), mul(r.m11, v.y)), mul(r.m21, v.z)),
            add(add(mul(r.m02, v.x), mul(r.m12, v.y)), mul(r.m22, v.z))};
}

// One vertex's blend as glm does it per component (x, y, z, w in the lanes): real = first.real
// * w.x, then real += q.real * (side * w[k]); the same for dual.
template <int count>
inline void blendOne(const Influenced& v, const BlendTargets& t, __m128& real, __m128& dual) {
    const float* side = &t.hemisphere[std::size_t(v.joints.x) * kJointCount];
    const DualQuat& first = t.motion[v.joints.x];
    const __m128 w = _mm_set1_ps(v.weights.x);
    real = mul(_mm_loadu_ps(&first.real.x), w);
    dual = mul(_mm_loadu_ps(&first.dual.x), w);
    for (int k = 1; k < count; ++k) {
        const DualQuat& q = t.motion[v.joints[k]];
        const __m128 s = _mm_set1_ps(side[v.joints[k]] * v.weights[k]);
        real = add(real, mul(_mm_loadu_ps(&q.real.x), s));
        dual = add(dual, mul(_mm_loadu_ps(&q.dual.x), s));
    }
}

// Four vertices' blends normalised, four per register: the rotation's quaternion (x, y, z, r),
// the dual part and which lanes were too short to normalise.
struct Normalised {
    __m128 x, y, z, r, dx, dy, dz, dw, degenerate;
};

template <int count> inline Normalised normalise(const Influenced* e, const BlendTargets& t) {
    Normalised q;
    blendOne<count>(e[0], t, q.x, q.dx);
    blendOne<count>(e[1], t, q.y, q.dy);
    blendOne<count>(e[2], t, q.z, q.dz);
    blendOne<count>(e[3], t, q.r, q.dw);
    _MM_TRANSPOSE4_PS(q.x, q.y, q.z, q.r);
    _MM_TRANSPOSE4_PS(q.dx, q.dy, q.dz, q.dw);
    // glm::length: sqrt((x * x + y * y) + (z * z + w * w)).
    const __m128 len =
        _mm_sqrt_ps(add(add(mul(q.x, q.x), mul(q.y, q.y)), add(mul(q.z, q.z), mul(q.r, q.r))));
    // Lanes under 1e-12 keep their bind data (apply()); they divide by 1 meanwhile.
    q.degenerate = _mm_cmplt_ps(len, _mm_set1_ps(1e-12f));
    const __m128 divisor =
        _mm_or_ps(_mm_andnot_ps(q.degenerate, len), _mm_and_ps(q.degenerate, _mm_set1_ps(1.0f)));
    q.x = _mm_div_ps(q.x, divisor);
    q.y = _mm_div_ps(q.y, divisor);
    q.z = _mm_div_ps(q.z, divisor);
    q.r = _mm_div_ps(q.r, divisor);
    q.dx = _mm_div_ps(q.dx, divisor);
    q.dy = _mm_div_ps(q.dy, divisor);
    q.dz = _mm_div_ps(q.dz, divisor);
    q.dw = _mm_div_ps(q.dw, divisor);
    return q;
}

// The normalised blends of e[0..3] applied to their position, normal and detail.
inline void apply(const Influenced* e, const Normalised& q, const BlendTargets& t) {
    const __m128 one = _mm_set1_ps(1.0f), two = _mm_set1_ps(2.0f);
    const __m128 x = q.x, y = q.y, z = q.z, r = q.r;
    const __m128 xx = mul(x, x), yy = mul(y, y), zz = mul(z, z);
    const __m128 xy = mul(x, y), xz = mul(x, z), yz = mul(y, z);
    const __m128 rx = mul(r, x), ry = mul(r, y), rz = mul(r, z);
    const Rotation rot{sub(one, mul(two, add(yy, zz))), mul(two, add(xy, rz)),
                       mul(two, sub(xz, ry)),           mul(two, sub(xy, rz)),
                       sub(one, mul(two, add(xx, zz))), mul(two, add(yz, rx)),
                       mul(two, add(xz, ry)),           mul(two, sub(yz, rx)),
                       sub(one, mul(two, add(xx, yy)))};
    const std::uint32_t at[4] = {e[0].vertex, e[1].vertex, e[2].vertex, e[3].vertex};
    // rot * src + 2 * ((r * dv - dw * rv) + cross(rv, dv)), glm::cross's terms in its order.
    const __m128 dx = q.dx, dy = q.dy, dz = q.dz, dw = q.dw;
    Vec3x4 p = rotate(rot, gather(t.src[at[0]], t.src[at[1]], t.src[at[2]], t.src[at[3]]));
    p.x = add(p.x, mul(two, add(sub(mul(r, dx), mul(dw, x)), sub(mul(y, dz), mul(dy, z)))));
    p.y = add(p.y, mul(two, add(sub(mul(r, dy), mul(dw, y)), sub(mul(z, dx), mul(dz, x)))));
    p.z = add(p.z, mul(two, add(sub(mul(r, dz), mul(dw, z)), sub(mul(x, dy), mul(dx, y)))));
    scatter(t.positions, at, p);
    scatter(t.normals, at,
            rotate(rot, gather(t.srcNormal[at[0]], t.srcNormal[at[1]], t.srcNormal[at[2]],
                               t.srcNormal[at[3]])));
    if (e[0].slot >= 0 || e[1].slot >= 0 || e[2].slot >= 0 || e[3].slot >= 0) {
        // The rest detail of the lanes that have one (a zero in the others, not stored).
        static const glm::vec3 none(0.0f);
        const auto rest = [&](int l) -> const glm::vec3& {
            return e[l].slot >= 0 ? t.restDetail[std::size_t(e[l].slot)] : none;
        };
        const Vec3x4 turned = rotate(rot, gather(rest(0), rest(1), rest(2), rest(3)));
        if (e[0].slot >= 0)
            scatter<0>(t.detail[std::size_t(e[0].slot)], turned);
        if (e[1].slot >= 0)
            scatter<1>(t.detail[std::size_t(e[1].slot)], turned);
        if (e[2].slot >= 0)
            scatter<2>(t.detail[std::size_t(e[2].slot)], turned);
        if (e[3].slot >= 0)
            scatter<3>(t.detail[std::size_t(e[3].slot)], turned);
    }
    if (const int kept = _mm_movemask_ps(q.degenerate); kept != 0)
        for (int l = 0; l < 4; ++l)
            if (kept & (1 << l)) {
                const std::uint32_t v = at[l];
                t.positions[v] = t.src[v];
                t.normals[v] = t.srcNormal[v];
                if (e[l].slot >= 0)
                    t.detail[std::size_t(e[l].slot)] = t.restDetail[std::size_t(e[l].slot)];
            }
}

// In two passes over blocks of kBlock groups of four: the normalisation's square root and
// divisions are a long chain of latency, which the processor overlaps only across groups close
// together in the instruction stream (BM_DqBlendLoops/1/1, best of 5: 12.3 ns a vertex, 14.2
// with kBlock = 1; the divider's throughput bounds the normalisation at about 8 cycles a vertex).
template <int count>
void blendSimd(const Influenced* from, const Influenced* to, const BlendTargets& t) {
    constexpr std::ptrdiff_t kBlock = 16;
    Normalised block[kBlock];
    const Influenced* e = from;
    while (to - e >= 4) {
        const std::ptrdiff_t groups = std::min<std::ptrdiff_t>((to - e) / 4, kBlock);
        for (std::ptrdiff_t g = 0; g < groups; ++g)
            block[g] = normalise<count>(e + 4 * g, t);
        for (std::ptrdiff_t g = 0; g < groups; ++g)
            apply(e + 4 * g, block[g], t);
        e += 4 * groups;
    }
    blendReference<count>(e, to, t);
}

// glm's mat4x3 * point: ((m[0] * p.x + m[1] * p.y) + m[2] * p.z) + m[3], per component.
inline __m128 transform(const __m128 m[4], __m128 p) {
    return add(add(add(mul(m[0], splat<0>(p)), mul(m[1], splat<1>(p))), mul(m[2], splat<2>(p))),
               m[3]);
}

inline __m128 turn(const __m128 m[4], __m128 v) {
    return add(add(mul(m[0], splat<0>(v)), mul(m[1], splat<1>(v))), mul(m[2], splat<2>(v)));
}

#endif

} // namespace

BlendLists blendLists(const HandMesh& mesh, const std::vector<int>& slot) {
    BlendLists lists;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        Influenced e{std::uint32_t(v), v < slot.size() ? slot[v] : -1, glm::u16vec4(0),
                     glm::vec4(1, 0, 0, 0)};
        int count = 1;
        if (v < mesh.weights.size() && v < mesh.joints.size()) {
            count = 0;
            for (int k = 0; k < kMaxInfluences; ++k)
                if (mesh.weights[v][k] != 0.0f && mesh.joints[v][k] < kJointCount) {
                    e.joints[count] = mesh.joints[v][k];
                    e.weights[count] = mesh.weights[v][k];
                    ++count;
                }
            if (count == 0)
                e.weights.x = 1, count = 1;
        }
        (count == 1 ? lists.single : lists.blended[std::size_t(count - 2)]).push_back(e);
    }
    return lists;
}

DualQuat toDualQuat(const glm::mat4& m) {
    const glm::quat r = glm::normalize(glm::quat_cast(glm::mat3(m)));
    const glm::vec3 t(m[3]);
    // dual = 0.5 * (0, t) * r
    const glm::quat d = glm::quat(0, t.x, t.y, t.z) * r * 0.5f;
    return {glm::vec4(r.x, r.y, r.z, r.w), glm::vec4(d.x, d.y, d.z, d.w)};
}

PoseMotions poseMotions(const std::array<glm::mat4, kJointCount>& motion) {
    PoseMotions out;
    for (std::size_t j = 0; j < kJointCount; ++j) {
        out.motion[j] = toDualQuat(motion[j]);
        out.rigid[j] = glm::mat4x3(motion[j]);
    }
    for (std::size_t a = 0; a < kJointCount; ++a)
        for (std::size_t b = 0; b < kJointCount; ++b)
            out.hemisphere[a * kJointCount + b] =
                glm::dot(out.motion[a].real, out.motion[b].real) < 0 ? -1.0f : 1.0f;
    return out;
}

void blendSingleReference(const Influenced* from, const Influenced* to, const BlendTargets& t) {
    for (const Influenced* e = from; e != to; ++e) {
        const glm::mat4x3& m = t.rigid[e->joints.x];
        const glm::vec3 p = t.src[e->vertex], v = t.srcNormal[e->vertex];
        t.positions[e->vertex] = m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3];
        t.normals[e->vertex] = m[0] * v.x + m[1] * v.y + m[2] * v.z;
        if (e->slot >= 0) {
            const glm::vec3 d = t.restDetail[std::size_t(e->slot)];
            t.detail[std::size_t(e->slot)] = m[0] * d.x + m[1] * d.y + m[2] * d.z;
        }
    }
}

void blendDualQuaternionsReference(int count, const Influenced* from, const Influenced* to,
                                   const BlendTargets& t) {
    switch (count) {
    case 2:
        blendReference<2>(from, to, t);
        break;
    case 3:
        blendReference<3>(from, to, t);
        break;
    case 4:
        blendReference<4>(from, to, t);
        break;
    default:
        break;
    }
}

void blendSingle(const Influenced* from, const Influenced* to, const BlendTargets& t) {
#if defined(__SSE2__)
    // The matrices padded to four floats a column: whole-register loads inside the copy.
    __m128 rigid[kJointCount][4];
    for (int j = 0; j < kJointCount; ++j)
        for (int c = 0; c < 4; ++c)
            rigid[j][c] = load3(t.rigid[j][c]);
    for (const Influenced* e = from; e != to; ++e) {
        const __m128* m = rigid[e->joints.x];
        store3(t.positions[e->vertex], transform(m, load3(t.src[e->vertex])));
        store3(t.normals[e->vertex], turn(m, load3(t.srcNormal[e->vertex])));
        if (e->slot >= 0)
            store3(t.detail[std::size_t(e->slot)],
                   turn(m, load3(t.restDetail[std::size_t(e->slot)])));
    }
#else
    blendSingleReference(from, to, t);
#endif
}

void blendDualQuaternions(int count, const Influenced* from, const Influenced* to,
                          const BlendTargets& t) {
#if defined(__SSE2__)
    switch (count) {
    case 2:
        blendSimd<2>(from, to, t);
        break;
    case 3:
        blendSimd<3>(from, to, t);
        break;
    case 4:
        blendSimd<4>(from, to, t);
        break;
    default:
        break;
    }
#else
    blendDualQuaternionsReference(count, from, to, t);
#endif
}

} // namespace hc::mesh

#include "mesh_dq_blend.h"

#include "skeleton.h"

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

// Twelve bytes in and out (an 8-byte and a 4-byte access): a 16-byte access at the last
// vec3 of an array would reach past its end.
inline __m128 load3(const glm::vec3& v) {
    const __m128 xy = _mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&v.x));
    return _mm_movelh_ps(xy, _mm_load_ss(&v.z));
}

inline void store3(glm::vec3& v, __m128 a) {
    _mm_storel_pi(reinterpret_cast<__m64*>(&v.x), a);
    _mm_store_ss(&v.z, _mm_movehl_ps(a, a));
}

inline __m128 splat(__m128 a, int lane) {
    switch (lane) {
    case 0:
        return _mm_shuffle_ps(a, a, _MM_SHUFFLE(0, 0, 0, 0));
    case 1:
        return _mm_shuffle_ps(a, a, _MM_SHUFFLE(1, 1, 1, 1));
    case 2:
        return _mm_shuffle_ps(a, a, _MM_SHUFFLE(2, 2, 2, 2));
    default:
        return _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 3, 3, 3));
    }
}

// Four vec3 in SoA form (x, y, z of four vertices).
struct Soa3 {
    __m128 x, y, z;
};

inline Soa3 loadSoa(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                    const glm::vec3& d) {
    __m128 r0 = load3(a), r1 = load3(b), r2 = load3(c), r3 = load3(d);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    return {r0, r1, r2};
}

// Rows of four lanes back to (x, y, z, 0) per vertex.
inline void toAos(const Soa3& s, __m128 out[4]) {
    out[0] = s.x;
    out[1] = s.y;
    out[2] = s.z;
    out[3] = _mm_setzero_ps();
    _MM_TRANSPOSE4_PS(out[0], out[1], out[2], out[3]);
}

// The 3x3 rotation of four blended quaternions, column by column as glm::mat3 holds it.
struct Rotation {
    __m128 m[3][3];
};

// glm's mat3 * vec3, row by row: m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z.
inline Soa3 rotate(const Rotation& r, const Soa3& v) {
    Soa3 o;
    __m128* out[3] = {&o.x, &o.y, &o.z};
    for (int i = 0; i < 3; ++i)
        *out[i] = _mm_add_ps(_mm_add_ps(_mm_mul_ps(r.m[0][i], v.x), _mm_mul_ps(r.m[1][i], v.y)),
                             _mm_mul_ps(r.m[2][i], v.z));
    return o;
}

template <int count>
void blendSimd(const Influenced* from, const Influenced* to, const BlendTargets& t) {
    const __m128 one = _mm_set1_ps(1.0f), two = _mm_set1_ps(2.0f);
    const __m128 tiny = _mm_set1_ps(1e-12f);
    const Influenced* e = from;
    for (; to - e >= 4; e += 4) {
        // The blend itself one vertex per register (x, y, z, w), as glm does it per component.
        __m128 real[4], dual[4];
        for (int l = 0; l < 4; ++l) {
            const Influenced& v = e[l];
            const float* side = &t.hemisphere[std::size_t(v.joints.x) * kJointCount];
            const DualQuat& first = t.motion[v.joints.x];
            const __m128 w = _mm_set1_ps(v.weights.x);
            __m128 r = _mm_mul_ps(_mm_loadu_ps(&first.real.x), w);
            __m128 d = _mm_mul_ps(_mm_loadu_ps(&first.dual.x), w);
            for (int k = 1; k < count; ++k) {
                const DualQuat& q = t.motion[v.joints[k]];
                const __m128 s = _mm_set1_ps(side[v.joints[k]] * v.weights[k]);
                r = _mm_add_ps(r, _mm_mul_ps(_mm_loadu_ps(&q.real.x), s));
                d = _mm_add_ps(d, _mm_mul_ps(_mm_loadu_ps(&q.dual.x), s));
            }
            real[l] = r;
            dual[l] = d;
        }
        // The rest four vertices per register.
        _MM_TRANSPOSE4_PS(real[0], real[1], real[2], real[3]);
        _MM_TRANSPOSE4_PS(dual[0], dual[1], dual[2], dual[3]);
        __m128 x = real[0], y = real[1], z = real[2], r = real[3];
        // glm::length: sqrt((x * x + y * y) + (z * z + w * w)).
        const __m128 len = _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)),
                                                  _mm_add_ps(_mm_mul_ps(z, z), _mm_mul_ps(r, r))));
        // Lanes under 1e-12 keep their bind data; they divide by 1 meanwhile.
        const __m128 degenerate = _mm_cmplt_ps(len, tiny);
        const int kept = _mm_movemask_ps(degenerate);
        const __m128 divisor =
            _mm_or_ps(_mm_andnot_ps(degenerate, len), _mm_and_ps(degenerate, one));
        x = _mm_div_ps(x, divisor);
        y = _mm_div_ps(y, divisor);
        z = _mm_div_ps(z, divisor);
        r = _mm_div_ps(r, divisor);
        const __m128 dx = _mm_div_ps(dual[0], divisor), dy = _mm_div_ps(dual[1], divisor);
        const __m128 dz = _mm_div_ps(dual[2], divisor), dw = _mm_div_ps(dual[3], divisor);

        const __m128 xx = _mm_mul_ps(x, x), yy = _mm_mul_ps(y, y), zz = _mm_mul_ps(z, z);
        const __m128 xy = _mm_mul_ps(x, y), xz = _mm_mul_ps(x, z), yz = _mm_mul_ps(y, z);
        const __m128 rx = _mm_mul_ps(r, x), ry = _mm_mul_ps(r, y), rz = _mm_mul_ps(r, z);
        Rotation rot;
        rot.m[0][0] = _mm_sub_ps(one, _mm_mul_ps(two, _mm_add_ps(yy, zz)));
        rot.m[0][1] = _mm_mul_ps(two, _mm_add_ps(xy, rz));
        rot.m[0][2] = _mm_mul_ps(two, _mm_sub_ps(xz, ry));
        rot.m[1][0] = _mm_mul_ps(two, _mm_sub_ps(xy, rz));
        rot.m[1][1] = _mm_sub_ps(one, _mm_mul_ps(two, _mm_add_ps(xx, zz)));
        rot.m[1][2] = _mm_mul_ps(two, _mm_add_ps(yz, rx));
        rot.m[2][0] = _mm_mul_ps(two, _mm_add_ps(xz, ry));
        rot.m[2][1] = _mm_mul_ps(two, _mm_sub_ps(yz, rx));
        rot.m[2][2] = _mm_sub_ps(one, _mm_mul_ps(two, _mm_add_ps(xx, yy)));
        // 2 * ((r * dv - dw * rv) + cross(rv, dv)), glm::cross's terms in its order.
        const __m128 tx =
            _mm_mul_ps(two, _mm_add_ps(_mm_sub_ps(_mm_mul_ps(r, dx), _mm_mul_ps(dw, x)),
                                       _mm_sub_ps(_mm_mul_ps(y, dz), _mm_mul_ps(dy, z))));
        const __m128 ty =
            _mm_mul_ps(two, _mm_add_ps(_mm_sub_ps(_mm_mul_ps(r, dy), _mm_mul_ps(dw, y)),
                                       _mm_sub_ps(_mm_mul_ps(z, dx), _mm_mul_ps(dz, x))));
        const __m128 tz =
            _mm_mul_ps(two, _mm_add_ps(_mm_sub_ps(_mm_mul_ps(r, dz), _mm_mul_ps(dw, z)),
                                       _mm_sub_ps(_mm_mul_ps(x, dy), _mm_mul_ps(dx, y))));

        const std::uint32_t v0 = e[0].vertex, v1 = e[1].vertex, v2 = e[2].vertex, v3 = e[3].vertex;
        Soa3 p = rotate(rot, loadSoa(t.src[v0], t.src[v1], t.src[v2], t.src[v3]));
        p.x = _mm_add_ps(p.x, tx);
        p.y = _mm_add_ps(p.y, ty);
        p.z = _mm_add_ps(p.z, tz);
        const Soa3 n = rotate(
            rot, loadSoa(t.srcNormal[v0], t.srcNormal[v1], t.srcNormal[v2], t.srcNormal[v3]));
        __m128 pos[4], nor[4];
        toAos(p, pos);
        toAos(n, nor);
        for (int l = 0; l < 4; ++l) {
            const std::uint32_t v = e[l].vertex;
            if (kept & (1 << l)) {
                t.positions[v] = t.src[v];
                t.normals[v] = t.srcNormal[v];
            } else {
                store3(t.positions[v], pos[l]);
                store3(t.normals[v], nor[l]);
            }
        }
        if (e[0].slot < 0 && e[1].slot < 0 && e[2].slot < 0 && e[3].slot < 0)
            continue;
        // The rest detail of the lanes that have one (zero in the others, not stored).
        __m128 rest[4];
        for (int l = 0; l < 4; ++l)
            rest[l] =
                e[l].slot >= 0 ? load3(t.restDetail[std::size_t(e[l].slot)]) : _mm_setzero_ps();
        _MM_TRANSPOSE4_PS(rest[0], rest[1], rest[2], rest[3]);
        __m128 turned[4];
        toAos(rotate(rot, {rest[0], rest[1], rest[2]}), turned);
        for (int l = 0; l < 4; ++l) {
            if (e[l].slot < 0)
                continue;
            const std::size_t s = std::size_t(e[l].slot);
            if (kept & (1 << l))
                t.detail[s] = t.restDetail[s];
            else
                store3(t.detail[s], turned[l]);
        }
    }
    blendReference<count>(e, to, t);
}

// glm's mat4x3 * point: ((m[0] * p.x + m[1] * p.y) + m[2] * p.z) + m[3], per component.
inline __m128 transform(const __m128 m[4], __m128 p) {
    return _mm_add_ps(
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(m[0], splat(p, 0)), _mm_mul_ps(m[1], splat(p, 1))),
                   _mm_mul_ps(m[2], splat(p, 2))),
        m[3]);
}

inline __m128 turn(const __m128 m[4], __m128 v) {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(m[0], splat(v, 0)), _mm_mul_ps(m[1], splat(v, 1))),
                      _mm_mul_ps(m[2], splat(v, 2)));
}

#endif

} // namespace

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

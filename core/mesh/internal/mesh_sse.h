#pragma once
// Small SSE2 helpers for the skinning's loops (core/mesh/untangle.cpp, mesh_dq_blend.cpp,
// mesh_crease.cpp): a glm::vec3 in one register or four across the lanes, and glm's dot and
// cross products in glm's order of operations, so that code written with them gives the scalar
// code's floats lane by lane.

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>

namespace hc::mesh::sse {

// A vec3 in an SSE register (the last lane 0), read and written as 8 + 4 bytes: never past the
// end of an array.
inline __m128 load3(const glm::vec3& v) {
    return _mm_movelh_ps(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&v.x)),
                         _mm_load_ss(&v.z));
}
inline void store3(glm::vec3& out, __m128 v) {
    _mm_storel_pi(reinterpret_cast<__m64*>(&out.x), v);
    _mm_store_ss(&out.z, _mm_movehl_ps(v, v));
}
// glm::dot's order: (x + y) + z.
inline float dot3(__m128 a, __m128 b) {
    const __m128 m = _mm_mul_ps(a, b);
    return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 1, 1, 1))),
                                    _mm_movehl_ps(m, m)));
}
// glm::cross: (a.y b.z - b.y a.z, a.z b.x - b.z a.x, a.x b.y - b.x a.y).
inline __m128 cross3(__m128 a, __m128 b) {
    const __m128 ayzx = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1)),
                 bzxy = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 1, 0, 2)),
                 byzx = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 0, 2, 1)),
                 azxy = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 1, 0, 2));
    return _mm_sub_ps(_mm_mul_ps(ayzx, bzxy), _mm_mul_ps(byzx, azxy));
}
// Columns += s * glm::outerProduct(v, v): column i is (v * v[i]) * s.
inline void addOuter(__m128& c0, __m128& c1, __m128& c2, __m128 v, float s) {
    const __m128 k = _mm_set1_ps(s);
    c0 =
        _mm_add_ps(c0, _mm_mul_ps(_mm_mul_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 0, 0, 0))), k));
    c1 =
        _mm_add_ps(c1, _mm_mul_ps(_mm_mul_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 1, 1, 1))), k));
    c2 =
        _mm_add_ps(c2, _mm_mul_ps(_mm_mul_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 2, 2, 2))), k));
}

// Four vec3 across the lanes: x, y and z of four vertices.
struct Vec3x4 {
    __m128 x, y, z;
};

// (x, y) pairs two by two, then the z: 8 loads of 8 or 4 bytes and 5 shuffles.
inline Vec3x4 gather(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                     const glm::vec3& d) {
    const __m128 ab =
        _mm_loadh_pi(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&a.x)),
                     reinterpret_cast<const __m64*>(&b.x));
    const __m128 cd =
        _mm_loadh_pi(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(&c.x)),
                     reinterpret_cast<const __m64*>(&d.x));
    const __m128 zab = _mm_unpacklo_ps(_mm_load_ss(&a.z), _mm_load_ss(&b.z));
    const __m128 zcd = _mm_unpacklo_ps(_mm_load_ss(&c.z), _mm_load_ss(&d.z));
    return {_mm_shuffle_ps(ab, cd, _MM_SHUFFLE(2, 0, 2, 0)),
            _mm_shuffle_ps(ab, cd, _MM_SHUFFLE(3, 1, 3, 1)), _mm_movelh_ps(zab, zcd)};
}

// Four triangles' corners (tri[0..3], indices into p), coordinate by coordinate: x[c] holds
// the x of corner c of the four.
struct Corners4 {
    __m128 x[3], y[3], z[3];
};
inline Corners4 gatherCorners(const glm::vec3* p, const std::array<std::uint32_t, 3>* tri) {
    Corners4 out;
    for (std::size_t c = 0; c < 3; ++c) {
        const Vec3x4 v = gather(p[tri[0][c]], p[tri[1][c]], p[tri[2][c]], p[tri[3][c]]);
        out.x[c] = v.x;
        out.y[c] = v.y;
        out.z[c] = v.z;
    }
    return out;
}

} // namespace hc::mesh::sse

#endif

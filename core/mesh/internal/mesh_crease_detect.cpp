// The crease smoother's search (mesh_crease.h): the watched triangles' normals and the edges
// whose dihedral angle left its range, four at a time where SSE2 is there (the same floats and
// hits as the scalar loops), in chunks shared with the helper thread.
#include "mesh_crease.h"

#include "mesh_parallel.h"
#include "mesh_sse.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hc::mesh {
namespace {

// The detection's loops, in chunks for the helper thread (mesh_parallel.h).
constexpr std::size_t kChunks = 4;

// Whether the cosine of the angle between a and b is above c, from d = a . b and
// l = |a|^2 |b|^2 (> 0), without a square root.
bool cosineAbove(float d, float l, float c) {
    return c >= 0.0f ? d > 0.0f && d * d > c * c * l : d >= 0.0f || d * d < c * c * l;
}

} // namespace

void CreaseSmoother::watchedNormal(const std::vector<glm::vec3>& p, std::size_t k,
                                   std::vector<glm::vec3>& normal,
                                   std::vector<float>& length2) const {
    const std::array<std::uint32_t, 3>& tri = m_watchedCorners[k];
    normal[k] = glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]);
    length2[k] = glm::dot(normal[k], normal[k]);
}

void CreaseSmoother::addToRegion(std::uint32_t v, std::vector<char>& inRegion,
                                 std::vector<std::uint32_t>& region) const {
    if (m_movable[v] && !inRegion[v]) {
        inRegion[v] = 1;
        region.push_back(v);
    }
}

float CreaseSmoother::findCreases(const std::vector<glm::vec3>& p,
                                  const std::vector<std::uint32_t>* only,
                                  std::vector<glm::vec3>& normal, std::vector<float>& length2,
                                  std::vector<char>& inRegion, std::vector<std::uint32_t>& region,
                                  std::vector<std::uint32_t>& next) const {
    next.clear();
    // The normals of the watched edges' triangles (not unit), then the edges that creased:
    // their triangles' blended corners start the region.
    normal.assign(m_watchedCorners.size(), glm::vec3(0));
    length2.assign(normal.size(), 0.0f);
    if (only)
        for (const std::uint32_t e : *only) {
            watchedNormal(p, m_edgeCorners[e].left, normal, length2);
            watchedNormal(p, m_edgeCorners[e].right, normal, length2);
        }
    else
        // In chunks shared with the helper thread (mesh_parallel.h).
        runChunks(kChunks, [&](std::size_t chunk) {
            const std::size_t first = normal.size() * chunk / kChunks,
                              last = normal.size() * (chunk + 1) / kChunks;
            std::size_t k = first;
#if defined(__SSE2__)
            // Four triangles at a time: glm's operations in glm's order, the same floats.
            for (; k + 4 <= last; k += 4) {
                const sse::Corners4 t = sse::gatherCorners(p.data(), &m_watchedCorners[k]);
                const __m128 ax = t.x[0], ay = t.y[0], az = t.z[0];
                const __m128 abx = _mm_sub_ps(t.x[1], ax), aby = _mm_sub_ps(t.y[1], ay),
                             abz = _mm_sub_ps(t.z[1], az);
                const __m128 acx = _mm_sub_ps(t.x[2], ax), acy = _mm_sub_ps(t.y[2], ay),
                             acz = _mm_sub_ps(t.z[2], az);
                __m128 nx = _mm_sub_ps(_mm_mul_ps(aby, acz), _mm_mul_ps(acy, abz));
                __m128 ny = _mm_sub_ps(_mm_mul_ps(abz, acx), _mm_mul_ps(acz, abx));
                __m128 nz = _mm_sub_ps(_mm_mul_ps(abx, acy), _mm_mul_ps(acx, aby));
                __m128 l2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, nx), _mm_mul_ps(ny, ny)),
                                       _mm_mul_ps(nz, nz));
                _mm_storeu_ps(&length2[k], l2);
                _MM_TRANSPOSE4_PS(nx, ny, nz, l2); // (now one triangle's normal per register)
                sse::store3(normal[k], nx);
                sse::store3(normal[k + 1], ny);
                sse::store3(normal[k + 2], nz);
                sse::store3(normal[k + 3], l2);
            }
#endif
            for (; k < last; ++k) {
                // (Written out: the loops of every pose, kept free of calls.)
                const std::array<std::uint32_t, 3>& tri = m_watchedCorners[k];
                normal[k] = glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]);
                length2[k] = glm::dot(normal[k], normal[k]);
            }
        });
    inRegion.assign(m_vertices, 0);
    region.clear();
    float worst = 0; // radians
    auto detect = [&](std::uint32_t e) {
        const EdgeTriangles& s = m_edgeCorners[e];
        const float l = length2[s.left] * length2[s.right];
        if (!(l > 1e-30f))
            return; // a degenerate triangle has no angle to keep
        const float d = glm::dot(normal[s.left], normal[s.right]);
        if (!cosineAbove(d, l, m_cosMax[e]) && cosineAbove(d, l, m_cosMin[e]))
            return;
        next.push_back(e);
        worst = std::max(
            worst, std::abs(std::acos(std::clamp(d / std::sqrt(l), -1.0f, 1.0f)) - m_restAngle[e]));
        for (const std::uint32_t t : {s.left, s.right})
            for (const std::uint32_t v : m_watchedCorners[t])
                addToRegion(v, inRegion, region);
    };
    if (only)
        for (const std::uint32_t e : *only)
            detect(e);
    else {
        // The edges out of range, found in chunks, taken in order.
        std::array<std::vector<std::uint32_t>, kChunks> hits;
        runChunks(kChunks, [&](std::size_t chunk) {
            const std::size_t first = m_edgeCorners.size() * chunk / kChunks,
                              last = m_edgeCorners.size() * (chunk + 1) / kChunks;
            std::size_t e = first;
#if defined(__SSE2__)
            // Four edges at a time, cosineAbove() lane by lane: the same hits.
            const __m128 zero = _mm_setzero_ps(), tiny = _mm_set1_ps(1e-30f);
            auto above = [&](__m128 d, __m128 dd, __m128 l, __m128 cos) {
                const __m128 ccl = _mm_mul_ps(_mm_mul_ps(cos, cos), l);
                const __m128 whenPositive =
                    _mm_and_ps(_mm_cmpgt_ps(d, zero), _mm_cmpgt_ps(dd, ccl));
                const __m128 whenNegative = _mm_or_ps(_mm_cmpge_ps(d, zero), _mm_cmplt_ps(dd, ccl));
                const __m128 positive = _mm_cmpge_ps(cos, zero);
                return _mm_or_ps(_mm_and_ps(positive, whenPositive),
                                 _mm_andnot_ps(positive, whenNegative));
            };
            for (; e + 4 <= last; e += 4) {
                const EdgeTriangles* s = &m_edgeCorners[e];
                __m128 m0 =
                    _mm_mul_ps(sse::load3(normal[s[0].left]), sse::load3(normal[s[0].right]));
                __m128 m1 =
                    _mm_mul_ps(sse::load3(normal[s[1].left]), sse::load3(normal[s[1].right]));
                __m128 m2 =
                    _mm_mul_ps(sse::load3(normal[s[2].left]), sse::load3(normal[s[2].right]));
                __m128 m3 =
                    _mm_mul_ps(sse::load3(normal[s[3].left]), sse::load3(normal[s[3].right]));
                _MM_TRANSPOSE4_PS(m0, m1, m2, m3); // (m0: the four products' x, and so on)
                const __m128 d = _mm_add_ps(_mm_add_ps(m0, m1), m2);
                const __m128 l = _mm_mul_ps(_mm_setr_ps(length2[s[0].left], length2[s[1].left],
                                                        length2[s[2].left], length2[s[3].left]),
                                            _mm_setr_ps(length2[s[0].right], length2[s[1].right],
                                                        length2[s[2].right], length2[s[3].right]));
                const __m128 dd = _mm_mul_ps(d, d);
                const __m128 hit =
                    _mm_and_ps(_mm_cmpgt_ps(l, tiny),
                               _mm_or_ps(above(d, dd, l, _mm_loadu_ps(&m_cosMax[e])),
                                         _mm_andnot_ps(above(d, dd, l, _mm_loadu_ps(&m_cosMin[e])),
                                                       _mm_castsi128_ps(_mm_set1_epi32(-1)))));
                const int found = _mm_movemask_ps(hit);
                for (int lane = 0; lane < 4; ++lane)
                    if (found & (1 << lane))
                        hits[chunk].push_back(std::uint32_t(e + std::size_t(lane)));
            }
#endif
            for (; e < last; ++e) {
                const EdgeTriangles& s = m_edgeCorners[e];
                const float l = length2[s.left] * length2[s.right];
                const float d = glm::dot(normal[s.left], normal[s.right]);
                if (l > 1e-30f &&
                    (cosineAbove(d, l, m_cosMax[e]) || !cosineAbove(d, l, m_cosMin[e])))
                    hits[chunk].push_back(std::uint32_t(e));
            }
        });
        for (const std::vector<std::uint32_t>& list : hits)
            for (const std::uint32_t e : list)
                detect(e);
    }
    return worst;
}

} // namespace hc::mesh

// The untangling of Skinner (docs/skinning.md, "Untangling the folds"): its tables, the search
// for folds and the sweeps that unfold them. Compiled as skinning.cpp is (-O3, the same floats).
#include "skinning.h"

#include "mesh_sse.h"
#include "mesh_untangle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace hc {
namespace {

#if defined(__SSE2__)
using namespace mesh::sse;
#endif
using namespace mesh::untangling;

// Two bones move together when their motions' rotation columns differ by less than
// kTogetherTurn and their translations by less than kTogetherShift (mm): above the rounding of
// the kinematics (up to 1.5e-5 mm in the neutral hand, whose bones are all together), far
// below a visible move.
constexpr float kTogetherTurn = 1e-5f;
constexpr float kTogetherShift = 1e-3f;

} // namespace

void Skinner::prepareUntangle(const std::vector<std::vector<std::uint32_t>>& around) {
    const HandMesh& mesh = *m_mesh;
    const std::size_t n = mesh.positions.size(), nt = mesh.indices.size() / 3;
    if (n == 0 || n > std::numeric_limits<std::uint32_t>::max())
        return; // (vertex indices are 32-bit)
    // 1: blended (more than one influence); 2: one influence but relaxed, so moved off its
    // bone by its neighbours, free only after the correctives (coarse).
    m_movable.assign(n, 0);
    for (std::size_t v = 0; v < n; ++v)
        m_movable[v] = mesh.weights[v][1] > 0.0f ? 1 : m_slot[v] >= 0 ? 2 : 0;
    std::vector<std::uint32_t> watched; // the watched triangles (their index in the mesh)
    std::vector<int> watchSlot(nt, -1); // triangle -> index into watched, or -1
    std::vector<std::uint32_t> triCount(n + 1, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        if (tri[0] >= n || tri[1] >= n || tri[2] >= n)
            continue;
        for (int k = 0; k < 3; ++k)
            ++triCount[tri[k]];
        if (!m_movable[tri[0]] && !m_movable[tri[1]] && !m_movable[tri[2]])
            continue;
        const glm::vec3 a = mesh.positions[tri[0]];
        const glm::vec3 normal = glm::cross(mesh.positions[tri[1]] - a, mesh.positions[tri[2]] - a);
        const float twiceArea = glm::length(normal);
        if (twiceArea < 1e-9f)
            continue;
        std::uint32_t bones = 0, reach = 0;
        auto bonesOf = [&](std::uint32_t v) {
            std::uint32_t b = 0;
            for (int k = 0; k < kMaxInfluences; ++k)
                if (mesh.weights[v][k] > 0.0f)
                    b |= 1u << mesh.joints[v][k];
            return b;
        };
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t own = bonesOf(tri[c]);
            bones |= own;
            reach |= own;
            if (m_slot[tri[c]] >= 0) // (the relaxation moves it with its neighbours)
                for (std::uint32_t u : around[tri[c]])
                    reach |= bonesOf(u);
        }
        m_watchedBones.push_back(bones);
        m_watchedReach.push_back(reach);
        watchSlot[t] = int(watched.size());
        watched.push_back(std::uint32_t(t));
        m_watchedBone.push_back(std::uint16_t(dominantBone(mesh, t)));
        const glm::vec3 unit = normal / twiceArea;
        for (int axis = 0; axis < 3; ++axis)
            m_watchedNormal[std::size_t(axis)].push_back(unit[axis]);
        m_watchedInverseArea.push_back(2.0f / twiceArea);
        for (int c = 0; c < 3; ++c) {
            const float bind = std::max(
                glm::length(mesh.positions[tri[(c + 1) % 3]] - mesh.positions[tri[c]]), 1.0f);
            m_watchedStretch2[std::size_t(c)].push_back(kStretchTrigger * kStretchTrigger * bind *
                                                        bind);
        }
    }
    // First those whose corners neither the relaxation nor the correctives move (their search
    // runs while the blend is relaxed: skin()), then the others; each part bone by bone
    // (stable, so by triangle within a bone).
    {
        std::vector<char> displaced(n, 0);
        if (m_correctives)
            for (const std::uint32_t v : m_correctives->vertices())
                if (v < n)
                    displaced[v] = 1;
        std::vector<char> late(watched.size(), 0);
        for (std::size_t k = 0; k < watched.size(); ++k)
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t v = mesh.indices[3 * watched[k] + std::size_t(c)];
                late[k] |= char(m_slot[v] >= 0 || displaced[v]);
            }
        m_early = std::size_t(std::count(late.begin(), late.end(), 0));
        m_earlyFor = m_correctives;
        std::vector<std::size_t> order(watched.size());
        for (std::size_t k = 0; k < order.size(); ++k)
            order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
            return late[x] != late[y] ? late[x] < late[y] : m_watchedBone[x] < m_watchedBone[y];
        });
        auto permute = [&order](auto& v) {
            auto copy = v;
            for (std::size_t k = 0; k < order.size(); ++k)
                v[k] = copy[order[k]];
        };
        permute(watched);
        permute(m_watchedBone);
        for (int axis = 0; axis < 3; ++axis) {
            permute(m_watchedNormal[std::size_t(axis)]);
            permute(m_watchedStretch2[std::size_t(axis)]);
        }
        permute(m_watchedInverseArea);
        permute(m_watchedBones);
        permute(m_watchedReach);
        for (std::size_t k = 0; k < watched.size(); ++k)
            watchSlot[watched[k]] = int(k);
    }
    m_watchedCorners.resize(watched.size());
    for (std::size_t k = 0; k < watched.size(); ++k)
        for (int c = 0; c < 3; ++c)
            m_watchedCorners[k][std::size_t(c)] = mesh.indices[3 * watched[k] + std::size_t(c)];
    // Per vertex, its triangles (CSR), then its watched ones as the two other corners in
    // winding order.
    std::vector<std::uint32_t> triFirst(n + 1, 0);
    for (std::size_t v = 0; v < n; ++v)
        triFirst[v + 1] = triFirst[v] + triCount[v];
    std::vector<std::uint32_t> triOf(triFirst[n]);
    std::vector<std::uint32_t> fill(n);
    for (std::size_t v = 0; v < n; ++v)
        fill[v] = triFirst[v];
    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        if (tri[0] >= n || tri[1] >= n || tri[2] >= n)
            continue;
        for (int k = 0; k < 3; ++k)
            triOf[fill[tri[k]]++] = std::uint32_t(t);
    }
    m_cornerFirst.assign(1, 0);
    for (std::size_t v = 0; v < n; ++v) {
        for (std::uint32_t e = triFirst[v]; e < triFirst[v + 1]; ++e) {
            const int k = watchSlot[triOf[e]];
            if (k < 0)
                continue;
            const std::uint32_t* tri = &mesh.indices[3 * triOf[e]];
            const int c0 = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
            m_corners.push_back({tri[(c0 + 1) % 3], tri[(c0 + 2) % 3], std::uint32_t(k)});
        }
        m_cornerFirst.push_back(std::uint32_t(m_corners.size()));
    }
    m_ringFirst.assign(1, 0);
    for (std::size_t v = 0; v < n; ++v) {
        const std::vector<std::uint32_t>& a = around[v];
        m_ring.insert(m_ring.end(), a.begin(), a.end());
        for (std::uint32_t u : a) {
            const float limit =
                kMaxStretch * std::max(glm::length(mesh.positions[u] - mesh.positions[v]), 1.0f);
            m_ringLimit2.push_back(limit * limit);
        }
        m_ringFirst.push_back(std::uint32_t(m_ring.size()));
    }
}

Skinner::UntangleFrame Skinner::untangleFrame(const JointTransforms& pose) const {
    UntangleFrame f;
    for (std::size_t j = 0; j < kJointCount; ++j) {
        const glm::mat4 motion = pose[j] * m_inverseBind[j]; // bind -> pose
        f.motion[j] = motion;
        f.turn[j] = glm::mat3(motion);
    }
    // Bones whose joint between them is not bent move as one: a triangle all of whose bones
    // move together is carried rigidly and cannot fold (the neutral hand skips every one).
    std::array<int, kJointCount> group{};
    for (int j = 0; j < kJointCount; ++j) {
        const int parent = jointDef(j).parent;
        bool same = parent >= 0 && parent < j;
        for (int c = 0; c < 4 && same; ++c)
            same = glm::length(f.motion[std::size_t(j)][c] - f.motion[std::size_t(parent)][c]) <
                   (c < 3 ? kTogetherTurn : kTogetherShift);
        group[std::size_t(j)] = same ? group[std::size_t(parent)] : j;
    }
    f.together.fill(0);
    for (int j = 0; j < kJointCount; ++j)
        f.together[std::size_t(group[std::size_t(j)])] |= 1u << j;
    for (int j = 0; j < kJointCount; ++j)
        f.together[std::size_t(j)] = f.together[std::size_t(group[std::size_t(j)])];
    return f;
}

void Skinner::findFolds(const UntangleFrame& frame, const std::vector<glm::vec3>& p, float trigger,
                        bool coarse, const std::vector<char>* corrected, std::size_t first,
                        std::size_t last, std::vector<std::uint32_t>& starts) const {
    // The watched triangles come bone by bone (see prepareUntangle), each bone's rotation
    // once per run. All are checked, also after the correctives (a fold their samples never
    // had is theirs to miss).
    const std::vector<std::uint32_t>& bonesOf = coarse ? m_watchedReach : m_watchedBones;
    // Whether a triangle is carried rigidly, unless the correctives moved a corner (they follow
    // the joints of the neighbours).
    auto rigid = [&](std::size_t k) {
        const std::array<std::uint32_t, 3>& tri = m_watchedCorners[k];
        return (bonesOf[k] & ~frame.together[m_watchedBone[k]]) == 0 &&
               (!corrected ||
                !((*corrected)[tri[0]] | (*corrected)[tri[1]] | (*corrected)[tri[2]]));
    };
    // After the correctives an edge stretched past kStretchTrigger starts it too (their fit
    // can overshoot where the thumb's web is pushed out: P).
    const bool stretch = m_correctives != nullptr;
    const float* nx = m_watchedNormal[0].data();
    const float* ny = m_watchedNormal[1].data();
    const float* nz = m_watchedNormal[2].data();
    auto one = [&](std::size_t k) {
        const std::array<std::uint32_t, 3>& tri = m_watchedCorners[k];
        const glm::vec3 a = p[tri[0]], b = p[tri[1]], c = p[tri[2]];
        const glm::vec3 ab = b - a, ac = c - a;
        const glm::vec3 n(nx[k], ny[k], nz[k]);
        bool start = glm::dot(glm::cross(ab, ac), frame.turn[m_watchedBone[k]] * n) *
                         (0.5f * m_watchedInverseArea[k]) <
                     trigger;
        if (stretch) {
            const glm::vec3 bc = c - b;
            start = start || glm::dot(ab, ab) > m_watchedStretch2[0][k] ||
                    glm::dot(bc, bc) > m_watchedStretch2[1][k] ||
                    glm::dot(ac, ac) > m_watchedStretch2[2][k];
        }
        if (start)
            starts.push_back(std::uint32_t(k));
    };
    std::size_t k = first;
#if defined(__SSE2__)
    // Four triangles of one bone at a time, the same operations in the same order as one():
    // the same floats, lane by lane.
    const __m128 half = _mm_set1_ps(0.5f), below = _mm_set1_ps(trigger);
    for (; k + 4 <= last; k += 4) {
        int live = 0;
        for (int l = 0; l < 4; ++l)
            if (!rigid(k + std::size_t(l)))
                live |= 1 << l;
        if (live == 0)
            continue;
        if (m_watchedBone[k] != m_watchedBone[k + 3]) { // (where one bone's run ends)
            for (int l = 0; l < 4; ++l)
                if (live & (1 << l))
                    one(k + std::size_t(l));
            continue;
        }
        const glm::mat3& r = frame.turn[m_watchedBone[k]];
        const Corners4 t = gatherCorners(p.data(), &m_watchedCorners[k]);
        const __m128 ax = t.x[0], ay = t.y[0], az = t.z[0];
        const __m128 bx = t.x[1], by = t.y[1], bz = t.z[1];
        const __m128 cx = t.x[2], cy = t.y[2], cz = t.z[2];
        const __m128 abx = _mm_sub_ps(bx, ax), aby = _mm_sub_ps(by, ay), abz = _mm_sub_ps(bz, az);
        const __m128 acx = _mm_sub_ps(cx, ax), acy = _mm_sub_ps(cy, ay), acz = _mm_sub_ps(cz, az);
        // glm::cross(ab, ac)
        const __m128 crx = _mm_sub_ps(_mm_mul_ps(aby, acz), _mm_mul_ps(acy, abz));
        const __m128 cry = _mm_sub_ps(_mm_mul_ps(abz, acx), _mm_mul_ps(acz, abx));
        const __m128 crz = _mm_sub_ps(_mm_mul_ps(abx, acy), _mm_mul_ps(acx, aby));
        // r * n, row by row
        const __m128 mx = _mm_loadu_ps(nx + k), my = _mm_loadu_ps(ny + k),
                     mz = _mm_loadu_ps(nz + k);
        auto row = [&](int i) {
            return _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(r[0][i]), mx),
                                         _mm_mul_ps(_mm_set1_ps(r[1][i]), my)),
                              _mm_mul_ps(_mm_set1_ps(r[2][i]), mz));
        };
        const __m128 rx = row(0), ry = row(1), rz = row(2);
        const __m128 dot =
            _mm_add_ps(_mm_add_ps(_mm_mul_ps(crx, rx), _mm_mul_ps(cry, ry)), _mm_mul_ps(crz, rz));
        const __m128 area =
            _mm_mul_ps(dot, _mm_mul_ps(half, _mm_loadu_ps(m_watchedInverseArea.data() + k)));
        __m128 start = _mm_cmplt_ps(area, below);
        if (stretch) {
            auto length2 = [](__m128 x, __m128 y, __m128 z) {
                return _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z));
            };
            const __m128 bcx = _mm_sub_ps(cx, bx), bcy = _mm_sub_ps(cy, by),
                         bcz = _mm_sub_ps(cz, bz);
            start = _mm_or_ps(start, _mm_cmpgt_ps(length2(abx, aby, abz),
                                                  _mm_loadu_ps(m_watchedStretch2[0].data() + k)));
            start = _mm_or_ps(start, _mm_cmpgt_ps(length2(bcx, bcy, bcz),
                                                  _mm_loadu_ps(m_watchedStretch2[1].data() + k)));
            start = _mm_or_ps(start, _mm_cmpgt_ps(length2(acx, acy, acz),
                                                  _mm_loadu_ps(m_watchedStretch2[2].data() + k)));
        }
        const int found = _mm_movemask_ps(start) & live;
        for (int l = 0; l < 4; ++l)
            if (found & (1 << l))
                starts.push_back(std::uint32_t(k + std::size_t(l)));
    }
#endif
    for (; k < last; ++k)
        if (!rigid(k))
            one(k);
}

std::size_t Skinner::untangle(const UntangleFrame& frame, std::vector<glm::vec3>& p,
                              const std::vector<char>* corrected,
                              const std::vector<std::vector<std::uint32_t>>& starts) const {
    if (m_watchedCorners.empty())
        return 0;
    // After the correctives (coarse) the relaxed vertices of one influence may move too, and
    // vertices settle at a coarser step; the skin the correctives are fitted from keeps the
    // finer settings it was fitted with.
    const bool coarse = corrected != nullptr;
    const std::array<glm::mat3, kJointCount>& turn = frame.turn;
    // Reference normals (bind normals turned by the dominant bone), computed for a triangle
    // when first needed.
    std::unique_ptr<glm::vec3[]> reference; // sized once something is folded (not zeroed)
    std::vector<char> known;
    auto referenceOf = [&](std::size_t k) -> const glm::vec3& {
        if (!known[k]) {
            reference[k] =
                turn[m_watchedBone[k]] *
                glm::vec3(m_watchedNormal[0][k], m_watchedNormal[1][k], m_watchedNormal[2][k]);
            known[k] = 1;
        }
        return reference[k];
    };
    // Signed area along the reference normal, as a fraction of the bind area.
    auto areaOf = [&](std::size_t k) {
        const std::array<std::uint32_t, 3>& tri = m_watchedCorners[k];
        const glm::vec3 a = p[tri[0]];
        return glm::dot(glm::cross(p[tri[1]] - a, p[tri[2]] - a), referenceOf(k)) * 0.5f *
               m_watchedInverseArea[k];
    };
    std::vector<std::uint32_t> active;
    std::vector<char> isActive;
    // Each active vertex's position before any sweep, and its neighbours' (what its edges keep
    // to), taken when it joins: a vertex that joins late has not moved, and a neighbour that
    // has moved joined earlier.
    std::unique_ptr<glm::vec3[]> target;
    std::vector<char> captured;
    auto capture = [&](std::uint32_t v) {
        if (!captured[v]) {
            captured[v] = 1;
            target[v] = p[v];
        }
    };
    auto activate = [&](std::uint32_t v) {
        if (isActive.empty()) {
            isActive.assign(p.size(), 0);
            captured.assign(p.size(), 0);
            target.reset(new glm::vec3[p.size()]);
        }
        if ((m_movable[v] == 1 || (coarse && m_movable[v] == 2)) && !isActive[v]) {
            isActive[v] = 1;
            active.push_back(v);
            capture(v);
            for (std::uint32_t e = m_ringFirst[v]; e < m_ringFirst[v + 1]; ++e)
                capture(m_ring[e]);
        }
    };
    for (const std::vector<std::uint32_t>& list : starts)
        for (const std::uint32_t k : list)
            for (const std::uint32_t v : m_watchedCorners[k])
                activate(v);
    if (active.empty())
        return 0;
    reference.reset(new glm::vec3[m_watchedCorners.size()]);
    known.assign(m_watchedCorners.size(), 0);
    std::sort(active.begin(), active.end()); // the sweeps' order, whatever found them first
    auto grow = [&](std::size_t from) {
        for (int r = 0, rings = coarse ? kRingsAfterCorrectives : kRings; r < rings; ++r) {
            const std::size_t to = active.size();
            for (std::size_t i = from; i < to; ++i)
                for (std::uint32_t e = m_ringFirst[active[i]]; e < m_ringFirst[active[i] + 1]; ++e)
                    activate(m_ring[e]);
            from = to;
        }
    };
    grow(0);
    // (The coarser step keeps a vertex of a fold awake: its steps can be short while it
    // unfolds.)
    const float settle = coarse ? kSettledAfterCorrectives : kSettled, settle2 = settle * settle;
    std::vector<char> awake(p.size(), 0), awakeNext(p.size(), 0);
    auto wake = [&](std::uint32_t v) { awakeNext[v] = 1; };
    // Vertices whose triangles the next regrowth checks: those moved since the last one and
    // those it added (a triangle none of whose corners moved keeps its area).
    std::vector<char> dirty(p.size(), 0);
    std::vector<std::uint32_t> dirtyList;
    auto touch = [&](std::uint32_t v) {
        if (!dirty[v]) {
            dirty[v] = 1;
            dirtyList.push_back(v);
        }
    };
    for (const std::uint32_t v : active) {
        awake[v] = 1;
        touch(v);
    }
    for (int sweep = 0, last = kSweeps; sweep < last; ++sweep) {
        if (sweep > 0 && sweep % kRegrow == 0 && !dirtyList.empty()) {
            const std::size_t before = active.size();
            std::vector<std::uint32_t> check;
            check.swap(dirtyList);
            for (const std::uint32_t v : check) {
                dirty[v] = 0;
                for (std::uint32_t e = m_cornerFirst[v]; e < m_cornerFirst[v + 1]; ++e) {
                    const std::size_t k = m_corners[e].slot;
                    if (areaOf(k) < kFloor)
                        for (const std::uint32_t c : m_watchedCorners[k])
                            activate(c);
                }
            }
            grow(before);
            for (std::size_t i = before; i < active.size(); ++i) {
                awake[active[i]] = 1;
                touch(active[i]);
            }
        }
        bool moving = false;
        for (const std::uint32_t v : active) {
            if (!awake[v])
                continue;
            awake[v] = 0;
            glm::vec3 x = p[v];
            bool folded = false; // a triangle of its still turned over
#if defined(__SSE2__)
            // The same Newton steps with each vector in one SSE register: lane by lane the
            // operations and their order are the scalar code's below (glm's), so the floats are
            // the same; the 3x3 solve stays scalar.
            {
                const __m128 tv = load3(target[v]);
                __m128 xv = load3(x);
                for (int newton = 0; newton < 2; ++newton) {
                    __m128 g = _mm_sub_ps(xv, tv);
                    float diagonal = 1.0f;
                    __m128 pen0 = _mm_setzero_ps(), pen1 = pen0, pen2 = pen0;
                    bool penalised = false;
                    const __m128 edge = _mm_set1_ps(kEdge);
                    for (std::uint32_t e = m_ringFirst[v]; e < m_ringFirst[v + 1]; ++e) {
                        const std::uint32_t u = m_ring[e];
                        const __m128 d = _mm_sub_ps(xv, load3(p[u]));
                        g = _mm_add_ps(
                            g, _mm_mul_ps(edge, _mm_sub_ps(d, _mm_sub_ps(tv, load3(target[u])))));
                        diagonal += kEdge;
                        const float len2 = dot3(d, d);
                        if (len2 > m_ringLimit2[e]) {
                            const float len = std::sqrt(len2);
                            const __m128 dir = _mm_div_ps(d, _mm_set1_ps(len));
                            g = _mm_add_ps(
                                g, _mm_mul_ps(_mm_set1_ps(2.0f * kStretchStiffness *
                                                          (len - std::sqrt(m_ringLimit2[e]))),
                                              dir));
                            addOuter(pen0, pen1, pen2, dir, 2.0f * kStretchStiffness);
                            penalised = true;
                        }
                    }
                    for (std::uint32_t e = m_cornerFirst[v]; e < m_cornerFirst[v + 1]; ++e) {
                        const Corner& t = m_corners[e];
                        const __m128 b = load3(p[t.b]), cc = load3(p[t.c]);
                        const __m128 n = load3(referenceOf(t.slot));
                        const float inv = 0.5f * m_watchedInverseArea[t.slot];
                        const float a =
                            dot3(cross3(_mm_sub_ps(b, xv), _mm_sub_ps(cc, xv)), n) * inv;
                        if (a >= kFloor)
                            continue;
                        folded |= a < 0.0f;
                        // The area grows fastest along n x (c - b).
                        const __m128 ga =
                            _mm_mul_ps(cross3(n, _mm_sub_ps(cc, b)), _mm_set1_ps(inv));
                        g = _mm_sub_ps(
                            g, _mm_mul_ps(_mm_set1_ps(2.0f * kStiffness * (kFloor - a)), ga));
                        addOuter(pen0, pen1, pen2, ga, 2.0f * kStiffness);
                        penalised = true;
                    }
                    // Without a penalty the local energy is quadratic: one step solves it.
                    glm::vec3 step;
                    if (penalised) {
                        glm::mat3 penalty;
                        store3(penalty[0], pen0);
                        store3(penalty[1], pen1);
                        store3(penalty[2], pen2);
                        glm::vec3 gs;
                        store3(gs, g);
                        step = glm::inverse(glm::mat3(diagonal) + penalty) * gs;
                    } else {
                        store3(step, _mm_div_ps(g, _mm_set1_ps(diagonal)));
                    }
                    const float length = glm::length(step);
                    if (!(length <= kMaxStep)) // also catches a NaN
                        step *= length > 0 && std::isfinite(length) ? kMaxStep / length : 0.0f;
                    xv = _mm_sub_ps(xv, load3(step));
                    if (!penalised)
                        break;
                }
                store3(x, xv);
            }
#else
            for (int newton = 0; newton < 2; ++newton) {
                glm::vec3 g = x - target[v];
                float diagonal = 1.0f;
                glm::mat3 penalty(0.0f);
                bool penalised = false;
                for (std::uint32_t e = m_ringFirst[v]; e < m_ringFirst[v + 1]; ++e) {
                    const std::uint32_t u = m_ring[e];
                    const glm::vec3 d = x - p[u];
                    g += kEdge * (d - (target[v] - target[u]));
                    diagonal += kEdge;
                    const float len2 = glm::dot(d, d);
                    if (len2 > m_ringLimit2[e]) {
                        const float len = std::sqrt(len2);
                        const glm::vec3 dir = d / len;
                        g += (2.0f * kStretchStiffness * (len - std::sqrt(m_ringLimit2[e]))) * dir;
                        penalty += (2.0f * kStretchStiffness) * glm::outerProduct(dir, dir);
                        penalised = true;
                    }
                }
                for (std::uint32_t e = m_cornerFirst[v]; e < m_cornerFirst[v + 1]; ++e) {
                    const Corner& t = m_corners[e];
                    const glm::vec3 b = p[t.b], c = p[t.c];
                    const glm::vec3 n = referenceOf(t.slot);
                    const float inv = 0.5f * m_watchedInverseArea[t.slot];
                    const float a = glm::dot(glm::cross(b - x, c - x), n) * inv;
                    if (a >= kFloor)
                        continue;
                    folded |= a < 0.0f;
                    // The area grows fastest along n x (c - b).
                    const glm::vec3 ga = glm::cross(n, c - b) * inv;
                    g -= (2.0f * kStiffness * (kFloor - a)) * ga;
                    penalty += (2.0f * kStiffness) * glm::outerProduct(ga, ga);
                    penalised = true;
                }
                // Without a penalty the local energy is quadratic: one step solves it.
                glm::vec3 step =
                    penalised ? glm::inverse(glm::mat3(diagonal) + penalty) * g : g / diagonal;
                const float length = glm::length(step);
                if (!(length <= kMaxStep)) // also catches a NaN
                    step *= length > 0 && std::isfinite(length) ? kMaxStep / length : 0.0f;
                x -= step;
                if (!penalised)
                    break;
            }
#endif
            // A vertex that moved wakes its neighbours for the next sweep; one that settled
            // (and whose neighbours did) is not visited again, unless (coarse) a triangle of its
            // is still turned over.
            const bool moved = glm::dot(x - p[v], x - p[v]) > settle2;
            if (moved || (folded && coarse)) {
                moving = true;
                wake(v);
                touch(v);
            }
            if (moved)
                for (std::uint32_t e = m_ringFirst[v]; e < m_ringFirst[v + 1]; ++e)
                    wake(m_ring[e]);
            p[v] = x;
        }
        awake.swap(awakeNext);
        for (const std::uint32_t v : active)
            awakeNext[v] = 0;
        // Settled, with nothing left for a regrowth to find: the remaining sweeps would change
        // nothing.
        const bool settled = !moving && dirtyList.empty();
        // Anything still turned over after the last sweep (or once settled) gets more sweeps
        // (kMaxSweeps).
        if (settled || sweep + 1 == last) {
            bool flipped = false;
            for (std::size_t i = 0; i < active.size() && !flipped; ++i)
                for (std::uint32_t e = m_cornerFirst[active[i]];
                     e < m_cornerFirst[active[i] + 1] && !flipped; ++e)
                    flipped = areaOf(m_corners[e].slot) < 0.0f;
            if (!flipped) {
                if (settled)
                    break;
                continue; // (the last sweep)
            }
            if (settled)
                sweep = last - 1; // the idle sweeps before the extension would change nothing
            if (sweep + 1 == last && last < kMaxSweeps) {
                last = std::min(last + kSweeps / 2, kMaxSweeps);
                for (const std::uint32_t v : active)
                    awake[v] = 1;
            }
        }
    }
    // The normals stay the blended ones: the moved skin is shaded as the smooth surface the
    // blend meant, and a crease of near-degenerate triangles does not show as crumpled facets
    // (their own normals did, in D's web seen from the side).
    return active.size();
}

} // namespace hc

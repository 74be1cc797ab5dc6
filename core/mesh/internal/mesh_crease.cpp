#include "mesh_crease.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace hc::mesh {
bool setCreaseOption(CreaseOptions& o, const std::string& name, float value) {
    if (name == "trigger")
        o.trigger = value;
    else if (name == "rings")
        o.rings = int(value);
    else if (name == "sweeps")
        o.sweeps = int(value);
    else if (name == "fit")
        o.fit = value;
    else if (name == "bend")
        o.bend = value;
    else if (name == "detail")
        o.detail = value;
    else if (name == "scale-detail")
        o.scaleDetail = value != 0;
    else if (name == "blend-floor")
        o.blendFloor = value;
    else if (name == "safety-net")
        o.safetyNet = value != 0;
    else if (name == "give-up")
        o.giveUp = value;
    else if (name == "passes")
        o.passes = int(value);
    else if (name == "floor")
        o.floor = value;
    else if (name == "stiffness")
        o.stiffness = value;
    else if (name == "max-stretch")
        o.maxStretch = value;
    else if (name == "stretch-stiffness")
        o.stretchStiffness = value;
    else if (name == "max-step")
        o.maxStep = value;
    else
        return false;
    return true;
}

CreaseSmoother::CreaseSmoother(const HandModel& model, const HandMesh& mesh,
                               const CreaseOptions& options)
    : m_options(options) {
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < bind.size(); ++j)
        m_inverseBind[j] = glm::inverse(bind[j]);
    const std::size_t n = mesh.positions.size(), nt = mesh.indices.size() / 3;
    if (n == 0 || n > std::numeric_limits<std::uint32_t>::max() || mesh.weights.size() != n ||
        mesh.joints.size() != n)
        return; // nothing to smooth (apply() leaves the positions alone)
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.indices[3 * t + std::size_t(k)] >= n)
                return;
    m_vertices = n;
    m_joints = mesh.joints;
    m_weights = mesh.weights;

    m_movable.assign(n, 0);
    std::vector<char> zone(n, 0); // blended, with a thumb share
    for (std::size_t v = 0; v < n; ++v) {
        m_movable[v] = mesh.weights[v][1] > 0.0f;
        // The thumb's blend with the palm, the wrist and the index (not with its own IP).
        const std::array<float, kJointCount> w = movingWeights(mesh, v);
        const DigitJoints thumb = digitJoints(Digit::Thumb);
        const float base = w[std::size_t(idx(thumb.base))] + w[std::size_t(idx(thumb.mid))];
        const float own = base + w[std::size_t(idx(thumb.end))] + w[std::size_t(idx(thumb.tip))];
        zone[v] = m_movable[v] && base > 0.0f && own < 1.0f;
    }

    // One-rings, corners, edges.
    std::vector<std::vector<std::uint32_t>> around(n);
    std::vector<std::uint32_t> cornerCount(n + 1, 0);
    // Every triangle's edges as (smaller vertex, larger vertex, triangle), sorted below: each
    // edge's first triangle is its left, its last its right.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> halfEdges;
    halfEdges.reserve(3 * nt);
    m_triangleBone.resize(nt);
    m_bindNormal.resize(nt);
    m_inverseArea.resize(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
            around[a].push_back(b);
            around[b].push_back(a);
            ++cornerCount[a];
            halfEdges.push_back(
                {(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), std::uint32_t(t)});
        }
        const glm::vec3 normal = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                            mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        const float twiceArea = glm::length(normal);
        m_triangleBone[t] = std::uint16_t(dominantBone(mesh, t));
        m_bindNormal[t] = twiceArea > 1e-9f ? normal / twiceArea : glm::vec3(0);
        m_inverseArea[t] = twiceArea > 1e-9f ? 2.0f / twiceArea : 0.0f;
    }
    m_cornerFirst.assign(n + 1, 0);
    for (std::size_t v = 0; v < n; ++v)
        m_cornerFirst[v + 1] = m_cornerFirst[v] + cornerCount[v];
    m_corners.resize(m_cornerFirst[n]);
    {
        std::vector<std::uint32_t> fill(m_cornerFirst.begin(), m_cornerFirst.end() - 1);
        for (std::size_t t = 0; t < nt; ++t) {
            const std::uint32_t* tri = &mesh.indices[3 * t];
            for (int k = 0; k < 3; ++k)
                m_corners[fill[tri[k]]++] = {tri[(k + 1) % 3], tri[(k + 2) % 3], std::uint32_t(t)};
        }
    }
    // The bones of the zone and of two rings around it: while they all move as one (no joint
    // between them bent), the zone is carried rigidly and nothing can crease.
    {
        std::vector<char> near = zone;
        for (int ring = 0; ring < 2; ++ring) {
            std::vector<char> grown = near;
            for (std::size_t v = 0; v < n; ++v)
                if (near[v])
                    for (const std::uint32_t u : around[v])
                        grown[u] = 1;
            near.swap(grown);
        }
        for (std::size_t v = 0; v < n; ++v)
            for (int k = 0; k < kMaxInfluences && near[v]; ++k)
                if (mesh.weights[v][k] > 0.0f)
                    m_zoneBones |= 1u << mesh.joints[v][k];
    }
    m_ringFirst.push_back(0);
    m_laplacian.resize(n);
    m_meanLength.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        std::vector<std::uint32_t>& a = around[v];
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
        glm::vec3 sum(0);
        for (const std::uint32_t u : a) {
            sum += mesh.positions[u];
            m_ring.push_back(u);
            const float bind = std::max(glm::length(mesh.positions[u] - mesh.positions[v]), 1.0f);
            m_ringLimit2.push_back(m_options.maxStretch * m_options.maxStretch * bind * bind);
        }
        m_ringFirst.push_back(std::uint32_t(m_ring.size()));
        m_laplacian[v] = a.empty() ? glm::vec3(0) : mesh.positions[v] - sum / float(a.size());
        float length = 0;
        for (const std::uint32_t u : a)
            length += glm::length(mesh.positions[u] - mesh.positions[v]);
        m_meanLength[v] = a.empty() ? 0.0f : length / float(a.size());
    }

    // The watched edges: both triangles have a corner in the zone.
    std::vector<int> slot(nt, -1);
    auto inZone = [&](int t) {
        const std::uint32_t* tri = &mesh.indices[3 * std::size_t(t)];
        return zone[tri[0]] || zone[tri[1]] || zone[tri[2]];
    };
    auto slotOf = [&](int t) {
        if (slot[std::size_t(t)] < 0) {
            slot[std::size_t(t)] = int(m_watchedCorners.size());
            const std::uint32_t* tri = &mesh.indices[3 * std::size_t(t)];
            m_watchedCorners.push_back({tri[0], tri[1], tri[2]});
        }
        return std::uint32_t(slot[std::size_t(t)]);
    };
    std::sort(halfEdges.begin(), halfEdges.end());
    for (std::size_t first = 0, last = 0; first < halfEdges.size(); first = last) {
        while (last < halfEdges.size() && halfEdges[last].first == halfEdges[first].first)
            ++last;
        const int left = int(halfEdges[first].second),
                  right = last - first > 1 ? int(halfEdges[last - 1].second) : -1;
        if (right < 0 || !inZone(left) || !inZone(right) ||
            m_inverseArea[std::size_t(left)] == 0.0f || m_inverseArea[std::size_t(right)] == 0.0f)
            continue;
        const float rest = glm::degrees(std::acos(
            std::clamp(glm::dot(m_bindNormal[std::size_t(left)], m_bindNormal[std::size_t(right)]),
                       -1.0f, 1.0f)));
        m_edgeCorners.push_back({slotOf(left), slotOf(right)});
        // (Past 0 or 180 degrees no change triggers: 2 and -2, beyond any rounding of a cosine.)
        m_cosMax.push_back(rest - m_options.trigger <= 0.0f
                               ? 2.0f
                               : std::cos(glm::radians(rest - m_options.trigger)));
        m_cosMin.push_back(rest + m_options.trigger >= 180.0f
                               ? -2.0f
                               : std::cos(glm::radians(rest + m_options.trigger)));
        m_restAngle.push_back(glm::radians(rest));
    }
}

std::size_t CreaseSmoother::apply(const JointTransforms& pose, std::vector<glm::vec3>& p,
                                  std::size_t* freed) const {
    if (freed)
        *freed = 0;
    if (m_vertices == 0 || p.size() != m_vertices)
        return 0;
    {
        int first = -1;
        glm::mat4 motion(1.0f);
        bool rigid = true;
        for (int j = 0; j < kJointCount && rigid; ++j) {
            if (!(m_zoneBones >> j & 1u))
                continue;
            const glm::mat4 m = pose[std::size_t(j)] * m_inverseBind[std::size_t(j)];
            if (first < 0)
                first = j, motion = m;
            // (Rotation columns within 1e-5, translations within 1e-3 mm: the neutral hand's
            // kinematics round to 1.5e-5 mm.)
            for (int col = 0; col < 4 && rigid; ++col)
                rigid = glm::length(m[col] - motion[col]) < (col < 3 ? 1e-5f : 1e-3f);
        }
        if (rigid)
            return 0;
    }
    std::size_t moved = 0;
    // After the first pass only the edges beside the vertices it moved (and those that
    // creased) can have changed: the next pass checks those alone.
    std::vector<std::uint32_t> check, next;
    for (int pass = 0; pass < std::max(m_options.passes, 1); ++pass) {
        std::size_t f = 0;
        const std::size_t m = smoothOnce(pose, p, f, pass == 0 ? nullptr : &check, next);
        check.swap(next);
        if (freed)
            *freed += f;
        moved += m;
        if (m == 0)
            break; // nothing left to trigger, or the pass gave the input back
    }
    return moved;
}

std::size_t CreaseSmoother::smoothOnce(const JointTransforms& pose, std::vector<glm::vec3>& p,
                                       std::size_t& freed, const std::vector<std::uint32_t>* only,
                                       std::vector<std::uint32_t>& next) const {
    std::vector<glm::vec3> normal;
    std::vector<float> length2;
    std::vector<char> inRegion;
    std::vector<std::uint32_t> region;
    const float worst = findCreases(p, only, normal, length2, inRegion, region, next);
    // A fold past giveUp is skin pressed against skin where the thumb crosses the palm: local
    // smoothing cannot lay it flat (it only ever made such poses worse), so it is left alone.
    if (region.empty() || worst > glm::radians(m_options.giveUp))
        return 0;
    for (int r = 0, from = 0; r < m_options.rings; ++r) {
        const int to = int(region.size());
        for (int i = from; i < to; ++i)
            for (std::uint32_t e = m_ringFirst[region[std::size_t(i)]];
                 e < m_ringFirst[region[std::size_t(i)] + 1]; ++e)
                addToRegion(m_ring[e], inRegion, region);
        from = to;
    }
    std::sort(region.begin(), region.end()); // the sweeps' order, whatever found them first
    freed = region.size();
    // The watched edges and triangles beside the freed vertices, and each edge's change in the
    // input (for the safety net below).
    std::vector<std::uint32_t> nearEdges, nearTriangles;
    for (std::size_t e = 0; e < m_edgeCorners.size(); ++e) {
        const std::array<std::uint32_t, 3>&l = m_watchedCorners[m_edgeCorners[e].left],
                                        &r = m_watchedCorners[m_edgeCorners[e].right];
        if (inRegion[l[0]] | inRegion[l[1]] | inRegion[l[2]] | inRegion[r[0]] | inRegion[r[1]] |
            inRegion[r[2]])
            nearEdges.push_back(std::uint32_t(e));
    }
    for (std::size_t k = 0; k < m_watchedCorners.size(); ++k) {
        const std::array<std::uint32_t, 3>& tri = m_watchedCorners[k];
        if (inRegion[tri[0]] | inRegion[tri[1]] | inRegion[tri[2]])
            nearTriangles.push_back(std::uint32_t(k));
    }
    auto changeOf = [&](std::uint32_t e) {
        const EdgeTriangles& s = m_edgeCorners[e];
        const float l2 = length2[s.left] * length2[s.right];
        if (!(l2 > 1e-30f))
            return 0.0f;
        const float c =
            std::clamp(glm::dot(normal[s.left], normal[s.right]) / std::sqrt(l2), -1.0f, 1.0f);
        return std::abs(std::acos(c) - m_restAngle[e]);
    };
    if (only) // (the other passes have every watched triangle's input normal)
        for (const std::uint32_t k : nearTriangles)
            watchedNormal(p, k, normal, length2);
    next.insert(next.end(), nearEdges.begin(), nearEdges.end());
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    std::vector<float> before(nearEdges.size());
    for (std::size_t i = 0; i < nearEdges.size(); ++i)
        before[i] = std::max(changeOf(nearEdges[i]), glm::radians(m_options.trigger));

    // Bind -> pose rotation of each joint, as quaternions (for the blended rotations) and
    // matrices (for the triangles' reference normals).
    std::array<glm::quat, kJointCount> turn;
    std::array<glm::mat3, kJointCount> turnMatrix;
    for (std::size_t j = 0; j < kJointCount; ++j) {
        turnMatrix[j] = glm::mat3(pose[j] * m_inverseBind[j]);
        turn[j] = glm::normalize(glm::quat_cast(turnMatrix[j]));
    }
    auto blendedTurn = [&](std::uint32_t v) {
        const glm::u16vec4 j = m_joints[v];
        const glm::vec4 w = m_weights[v];
        const glm::quat first = turn[j[0]];
        glm::quat sum = first * w[0];
        for (int i = 1; i < kMaxInfluences; ++i) {
            if (w[i] == 0.0f)
                continue;
            const glm::quat q = turn[j[i]];
            sum = sum + q * (glm::dot(q, first) < 0 ? -w[i] : w[i]);
        }
        const float len = glm::length(sum);
        return len > 1e-12f ? sum / len : glm::quat(1, 0, 0, 0);
    };
    // Per region vertex: its input position and its turned bind Laplacian (scaled by how much
    // its edges shrank or grew, if asked: compressed skin keeps its shape at its new size).
    const std::size_t m = region.size();
    std::vector<glm::vec3> input(m), detail(m);
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t v = region[k];
        input[k] = p[v];
        float scale = m_options.detail;
        if (m_options.scaleDetail && m_meanLength[v] > 0) {
            float sum = 0;
            for (std::uint32_t e = m_ringFirst[v]; e < m_ringFirst[v + 1]; ++e)
                sum += glm::length(p[m_ring[e]] - p[v]);
            scale *= sum / float(m_ringFirst[v + 1] - m_ringFirst[v]) / m_meanLength[v];
        }
        detail[k] = glm::mat3_cast(blendedTurn(v)) * (scale * m_laplacian[v]);
    }
    // Per region vertex (CSR first), its triangles: the other corners, 1 / (2 bind area), the
    // reference normals (the bind normal turned by the dominant bone, the flip measure's; and
    // turned by the mean of its corners' blended rotations, smooth where the dominant bone
    // changes from one triangle to the next), and whether the input had it turned over.
    struct Local {
        std::uint32_t b, c;
        float inv;
        glm::vec3 dominant, blended;
        bool wasFlipped;
    };
    std::vector<std::uint32_t> first(m + 1, 0);
    std::vector<Local> local;
    local.reserve(7 * m);
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t v = region[k];
        for (std::uint32_t e = m_cornerFirst[v]; e < m_cornerFirst[v + 1]; ++e) {
            const Corner& t = m_corners[e];
            if (m_inverseArea[t.t] == 0.0f)
                continue;
            Local l{t.b,
                    t.c,
                    0.5f * m_inverseArea[t.t],
                    turnMatrix[m_triangleBone[t.t]] * m_bindNormal[t.t],
                    glm::vec3(0),
                    false};
            if (m_options.blendFloor > 0) {
                const glm::quat q0 = blendedTurn(v);
                glm::quat q1 = blendedTurn(t.b), q2 = blendedTurn(t.c);
                if (glm::dot(q1, q0) < 0)
                    q1 = -q1;
                if (glm::dot(q2, q0) < 0)
                    q2 = -q2;
                l.blended = glm::mat3_cast(glm::normalize(q0 + q1 + q2)) * m_bindNormal[t.t];
            }
            l.wasFlipped = glm::dot(glm::cross(p[t.b] - p[v], p[t.c] - p[v]), l.dominant) < 0.0f;
            local.push_back(l);
        }
        first[k + 1] = std::uint32_t(local.size());
    }

    const CreaseOptions& o = m_options;
    // One floor term: kStiffness times the squared shortfall of the signed area along n.
    auto floorTerm = [&](const Local& t, const glm::vec3& x, const glm::vec3& n, float floor,
                         glm::vec3& g, glm::mat3& h) {
        const float a = glm::dot(glm::cross(p[t.b] - x, p[t.c] - x), n) * t.inv;
        if (a >= floor)
            return false;
        // The area grows fastest along n x (c - b).
        const glm::vec3 ga = glm::cross(n, p[t.c] - p[t.b]) * t.inv;
        g -= (2.0f * o.stiffness * (floor - a)) * ga;
        h += (2.0f * o.stiffness) * glm::outerProduct(ga, ga);
        return true;
    };
    // A vertex that moved less than kSettled (mm), with neighbours that did not move either,
    // has settled and is skipped (the region's slots of each one's neighbours wake them).
    constexpr float kSettled = 1e-3f;
    std::vector<std::uint32_t> ringSlot; // per region vertex's ring entry: its slot, or m
    ringSlot.reserve(7 * m);
    for (std::size_t k = 0; k < m; ++k)
        for (std::uint32_t e = m_ringFirst[region[k]]; e < m_ringFirst[region[k] + 1]; ++e) {
            const auto it = std::lower_bound(region.begin(), region.end(), m_ring[e]);
            ringSlot.push_back(it != region.end() && *it == m_ring[e]
                                   ? std::uint32_t(it - region.begin())
                                   : std::uint32_t(m));
        }
    std::vector<char> awake(m + 1, 1), awakeNext(m + 1, 0);
    for (int sweep = 0; sweep < o.sweeps; ++sweep) {
        std::size_t slot = 0; // into ringSlot
        for (std::size_t k = 0; k < m; ++k) {
            const std::uint32_t v = region[k];
            const std::uint32_t r0 = m_ringFirst[v], r1 = m_ringFirst[v + 1];
            const std::size_t slots = slot;
            slot += r1 - r0;
            if (!awake[k])
                continue;
            glm::vec3 mean(0);
            for (std::uint32_t e = r0; e < r1; ++e)
                mean += p[m_ring[e]];
            const glm::vec3 goal = mean / float(r1 - r0) + detail[k];
            glm::vec3 x = p[v];
            for (int newton = 0; newton < 2; ++newton) {
                glm::vec3 g = o.fit * (x - input[k]) + o.bend * (x - goal);
                glm::mat3 h(o.fit + o.bend);
                bool penalised = false;
                for (std::uint32_t e = r0; e < r1; ++e) {
                    const glm::vec3 d = x - p[m_ring[e]];
                    const float len2 = glm::dot(d, d);
                    if (len2 <= m_ringLimit2[e])
                        continue;
                    const float len = std::sqrt(len2);
                    const glm::vec3 dir = d / len;
                    g += (2.0f * o.stretchStiffness * (len - std::sqrt(m_ringLimit2[e]))) * dir;
                    h += (2.0f * o.stretchStiffness) * glm::outerProduct(dir, dir);
                    penalised = true;
                }
                for (std::uint32_t e = first[k]; e < first[k + 1]; ++e) {
                    const Local& t = local[e];
                    penalised |= floorTerm(t, x, t.dominant, o.floor, g, h);
                    if (o.blendFloor > 0)
                        penalised |= floorTerm(t, x, t.blended, o.blendFloor, g, h);
                }
                glm::vec3 step = penalised ? glm::inverse(h) * g : g / (o.fit + o.bend);
                const float length = glm::length(step);
                if (!(length <= o.maxStep)) // also catches a NaN
                    step *= length > 0 && std::isfinite(length) ? o.maxStep / length : 0.0f;
                x -= step;
                if (!penalised)
                    break;
            }
            if (glm::dot(x - p[v], x - p[v]) > kSettled * kSettled) {
                awakeNext[k] = 1;
                for (std::size_t i = slots; i < slot; ++i)
                    awakeNext[ringSlot[i]] = 1;
            }
            p[v] = x;
        }
        awake.swap(awakeNext);
        std::fill(awakeNext.begin(), awakeNext.end(), 0);
    }

    // A safety net, not a step of the method: if the sweeps turned a triangle over that was
    // not, left a non-finite position or left a watched edge beside the moved vertices changed
    // by more than the trigger and more than before (edge by edge: a crease made elsewhere
    // must not pass for the one smoothed), half and then a quarter of their moves are tried,
    // and failing those the input is given back.
    if (!o.safetyNet)
        return m;
    auto passes = [&]() {
        for (const std::uint32_t k : nearTriangles) {
            const std::array<std::uint32_t, 3>& tri = m_watchedCorners[k];
            normal[k] = glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]);
            length2[k] = glm::dot(normal[k], normal[k]);
        }
        for (std::size_t i = 0; i < nearEdges.size(); ++i)
            if (!(changeOf(nearEdges[i]) <= before[i]))
                return false;
        for (std::size_t k = 0; k < m; ++k) {
            const std::uint32_t v = region[k];
            if (!std::isfinite(p[v].x) || !std::isfinite(p[v].y) || !std::isfinite(p[v].z))
                return false;
            for (std::uint32_t e = first[k]; e < first[k + 1]; ++e) {
                const Local& t = local[e];
                if (!t.wasFlipped &&
                    glm::dot(glm::cross(p[t.b] - p[v], p[t.c] - p[v]), t.dominant) < 0.0f)
                    return false;
            }
        }
        return true;
    };
    if (passes())
        return m;
    std::vector<glm::vec3> result(m);
    for (std::size_t k = 0; k < m; ++k)
        result[k] = p[region[k]];
    for (const float t : {0.5f, 0.25f}) {
        for (std::size_t k = 0; k < m; ++k)
            p[region[k]] = input[k] + t * (result[k] - input[k]);
        if (passes())
            return m;
    }
    for (std::size_t k = 0; k < m; ++k)
        p[region[k]] = input[k];
    return 0;
}

} // namespace hc::mesh

#include "mesh_skin_target.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace hc::mesh {
namespace {

// Softplus of width tau: a smooth max(0, u); its derivative is the logistic function. The
// penalties use it squared so that their gradient and Hessian are continuous where a
// constraint starts to bite (no activation set that switches between nearby poses).
struct Soft {
    float h, dh, curvature; // h, h', and h'^2 + h h'' (the second derivative of h^2 / 2)
};
Soft softplus(float u, float tau) {
    const float z = u / tau;
    if (z > 30.0f)
        return {u, 1.0f, 1.0f};
    if (z < -30.0f)
        return {0.0f, 0.0f, 0.0f};
    const float h = tau * std::log1p(std::exp(z)), dh = 1.0f / (1.0f + std::exp(-z));
    return {h, dh, dh * dh + h * dh * (1.0f - dh) / tau};
}

glm::vec3 closestOnSegment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 e = b - a;
    const float t = std::clamp(glm::dot(p - a, e) / std::max(glm::dot(e, e), 1e-9f), 0.0f, 1.0f);
    return a + e * t;
}

// The angle between two triangles' normals (radians), as SkinMeasure measures it.
float normalAngle(const std::vector<glm::vec3>& p, const std::uint32_t* a, const std::uint32_t* b) {
    const glm::vec3 n = glm::cross(p[a[1]] - p[a[0]], p[a[2]] - p[a[0]]);
    const glm::vec3 m = glm::cross(p[b[1]] - p[b[0]], p[b[2]] - p[b[0]]);
    return std::atan2(glm::length(glm::cross(n, m)), glm::dot(n, m));
}

glm::vec3 at(const JointTransforms& f, int joint) {
    return glm::vec3(f[static_cast<std::size_t>(joint)][3]);
}

// The segment (bone axis) a vertex belongs to, as SkinMeasure counts them: by its first
// influence, a phalanx or a finger's palm segment (CMC to knuckle); (-1, -1) for none.
std::array<glm::ivec2, kJointCount> segmentsByBone() {
    std::array<glm::ivec2, kJointCount> out;
    out.fill(glm::ivec2(-1));
    for (Digit d : kDigits) {
        const DigitJoints j = digitJoints(d);
        if (d != Digit::Thumb)
            out[static_cast<std::size_t>(jointDef(idx(j.base)).parent)] =
                glm::ivec2(jointDef(idx(j.base)).parent, idx(j.base));
        const JointId chain[4] = {j.base, j.mid, j.end, j.tip};
        for (int k = 0; k < 3; ++k)
            out[static_cast<std::size_t>(idx(chain[k]))] =
                glm::ivec2(idx(chain[k]), idx(chain[k + 1]));
    }
    return out;
}

} // namespace

SkinTargetSolver::SkinTargetSolver(const HandModel& model, const HandMesh& mesh,
                                   const SkinTargetOptions& options)
    : m_mesh(&mesh), m_options(options) {
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < bind.size(); ++j)
        m_inverseBind[j] = glm::inverse(bind[j]);
    const std::size_t n = mesh.positions.size(), nt = mesh.indices.size() / 3;
    if (n == 0 || mesh.weights.size() != n || mesh.joints.size() != n)
        return;

    std::vector<std::vector<std::uint32_t>> around(n);
    std::vector<std::vector<std::uint32_t>> trianglesOf(n);
    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        if (tri[0] >= n || tri[1] >= n || tri[2] >= n)
            continue;
        for (int k = 0; k < 3; ++k) {
            around[tri[k]].push_back(tri[(k + 1) % 3]);
            around[tri[(k + 1) % 3]].push_back(tri[k]);
            trianglesOf[tri[k]].push_back(std::uint32_t(t));
        }
    }
    for (std::vector<std::uint32_t>& a : around) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
    }

    m_allFirst.push_back(0);
    for (std::size_t v = 0; v < n; ++v) {
        glm::vec3 mean(0);
        for (std::uint32_t u : around[v]) {
            m_all.push_back(u);
            mean += mesh.positions[u];
        }
        m_allFirst.push_back(std::uint32_t(m_all.size()));
        m_allLaplacian.push_back(
            around[v].empty() ? glm::vec3(0) : mesh.positions[v] - mean / float(around[v].size()));
    }

    // The zone: the blended vertices with a share of the thumb's CMC or MCP (the web, the
    // thenar, the thumb's own bends) and `rings` rings of blended vertices around them.
    std::vector<char> in(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
        if (!(mesh.weights[v][1] > 0.0f) && !options.moveRigid)
            continue;
        const std::array<float, kJointCount> w = movingWeights(mesh, v);
        in[v] =
            w[std::size_t(idx(JointId::ThumbCmc))] + w[std::size_t(idx(JointId::ThumbMcp))] > 0.0f;
    }
    for (int r = 0; r < options.rings; ++r) {
        std::vector<char> next = in;
        for (std::size_t v = 0; v < n; ++v)
            if (in[v])
                for (std::uint32_t u : around[v])
                    if (mesh.weights[u][1] > 0.0f || options.moveRigid)
                        next[u] = 1;
        in.swap(next);
    }

    m_slot.assign(n, -1);
    std::vector<char> row(n, 0);
    for (std::size_t v = 0, k = 0; v < n; ++v)
        if (in[v]) {
            m_slot[v] = int(k++);
            row[v] = 1;
            for (std::uint32_t u : around[v])
                row[u] = 1;
        }
    for (std::size_t v = 0; v < n; ++v)
        if (row[v])
            m_rows.push_back(std::uint32_t(v));

    // The web edges, picked by weights alone (the ring at the wrist included, unlike
    // SkinMeasure's web), and per zone vertex the ones whose angle it changes (it is a
    // corner of either triangle).
    {
        std::vector<char> web(n, 0);
        const DigitJoints thumb = digitJoints(Digit::Thumb), index = digitJoints(Digit::Index);
        for (std::size_t v = 0; v < n; ++v) {
            const float t = weightOf(mesh, v, thumb.base) + weightOf(mesh, v, thumb.mid);
            const float palm = weightOf(mesh, v, JointId::Wrist) +
                               weightOf(mesh, v, JointId(jointDef(idx(index.base)).parent)) +
                               weightOf(mesh, v, index.base);
            web[v] = t >= 0.1f && t <= 0.9f && palm >= 0.1f && palm <= 0.9f;
        }
        std::unordered_map<std::uint64_t, std::pair<int, int>> sides;
        for (std::size_t t = 0; t < nt; ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = mesh.indices[3 * t + std::size_t(k)],
                                    b = mesh.indices[3 * t + std::size_t(k + 1) % 3];
                const std::uint64_t key =
                    (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
                auto [it, fresh] = sides.try_emplace(key, int(t), -1);
                if (!fresh)
                    it->second.second = int(t);
            }
        auto webTriangle = [&](int t) {
            return t >= 0 && web[mesh.indices[3 * std::size_t(t)]] &&
                   web[mesh.indices[3 * std::size_t(t) + 1]] &&
                   web[mesh.indices[3 * std::size_t(t) + 2]];
        };
        std::vector<std::vector<std::uint32_t>> of(n);
        std::vector<std::pair<std::uint64_t, std::pair<int, int>>> sorted(sides.begin(),
                                                                          sides.end());
        std::sort(sorted.begin(), sorted.end()); // a fixed order, whatever the hash map's
        for (const auto& [key, lr] : sorted) {
            if (!webTriangle(lr.first) || !webTriangle(lr.second))
                continue;
            WebEdge e;
            for (int c = 0; c < 3; ++c) {
                e.left[c] = mesh.indices[3 * std::size_t(lr.first) + std::size_t(c)];
                e.right[c] = mesh.indices[3 * std::size_t(lr.second) + std::size_t(c)];
            }
            e.restAngle = normalAngle(mesh.positions, e.left, e.right);
            const std::uint32_t id = std::uint32_t(m_webEdges.size());
            m_webEdges.push_back(e);
            for (int c = 0; c < 3; ++c) {
                of[e.left[c]].push_back(id);
                of[e.right[c]].push_back(id);
            }
        }
        m_webFirst.push_back(0);
        for (std::size_t v = 0; v < n; ++v)
            if (in[v]) {
                std::vector<std::uint32_t>& list = of[v];
                std::sort(list.begin(), list.end());
                list.erase(std::unique(list.begin(), list.end()), list.end());
                m_webOf.insert(m_webOf.end(), list.begin(), list.end());
                m_webFirst.push_back(std::uint32_t(m_webOf.size()));
            }
    }

    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        if (tri[0] >= n || tri[1] >= n || tri[2] >= n || !(in[tri[0]] || in[tri[1]] || in[tri[2]]))
            continue;
        const glm::vec3 cross = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                           mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        const float area = 0.5f * glm::length(cross);
        Triangle T;
        for (int c = 0; c < 3; ++c)
            T.v[c] = tri[c];
        T.bone = std::uint16_t(dominantBone(mesh, t));
        T.bindNormal = area > 1e-6f ? cross / (2.0f * area) : glm::vec3(0);
        T.inverseArea = area > 1e-6f ? 1.0f / area : 0.0f;
        m_triangles.push_back(T);
    }

    const std::array<glm::ivec2, kJointCount> segments = segmentsByBone();
    std::array<int, kJointCount> segmentOf;
    segmentOf.fill(-1);
    for (std::size_t j = 0; j < segments.size(); ++j)
        if (segments[j].x >= 0) {
            segmentOf[j] = int(m_segments.size());
            m_segments.push_back({segments[j].x, segments[j].y, 0.0f, {}});
        }
    for (std::size_t v = 0; v < n; ++v) {
        const int s = segmentOf[mesh.joints[v][0]];
        if (s < 0)
            continue;
        Segment& seg = m_segments[std::size_t(s)];
        seg.members.push_back(std::uint32_t(v));
        const glm::vec3 x = mesh.positions[v];
        seg.restMean += glm::length(x - closestOnSegment(x, at(bind, seg.from), at(bind, seg.to)));
    }
    for (Segment& seg : m_segments)
        seg.restMean /= float(std::max<std::size_t>(seg.members.size(), 1));
    m_first.push_back(0);
    m_cornerFirst.push_back(0);
    m_axisFirst.push_back(0);
    for (std::size_t v = 0; v < n; ++v) {
        if (!in[v])
            continue;
        m_zone.push_back(std::uint32_t(v));
        for (std::uint32_t u : around[v]) {
            m_neighbours.push_back(u);
            m_bindLength.push_back(
                std::max(1.0f, glm::length(mesh.positions[u] - mesh.positions[v])));
        }
        m_first.push_back(std::uint32_t(m_neighbours.size()));
        for (std::uint32_t t : trianglesOf[v]) {
            const std::uint32_t* tri = &mesh.indices[3 * t];
            const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
            const std::uint32_t b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
            const glm::vec3 cross = glm::cross(mesh.positions[b] - mesh.positions[v],
                                               mesh.positions[c] - mesh.positions[v]);
            const float area = 0.5f * glm::length(cross);
            Corner corner;
            corner.b = b;
            corner.c = c;
            corner.bone = std::uint16_t(dominantBone(mesh, t));
            corner.bindNormal = area > 1e-6f ? cross / (2.0f * area) : glm::vec3(0);
            corner.inverseArea = area > 1e-6f ? 1.0f / area : 0.0f;
            m_corners.push_back(corner);
        }
        m_cornerFirst.push_back(std::uint32_t(m_corners.size()));
        for (int i = 0; i < kMaxInfluences; ++i) {
            const glm::ivec2 axis = segments[mesh.joints[v][i]];
            if (mesh.weights[v][i] <= 0.0f || axis.x < 0)
                continue;
            const glm::vec3 x = mesh.positions[v];
            m_axes.push_back(
                {axis.x, axis.y,
                 glm::length(x - closestOnSegment(x, at(bind, axis.x), at(bind, axis.y))),
                 mesh.weights[v][i], segmentOf[mesh.joints[v][i]], 0.0f});
            // Its weight times the vertex's weight on other digits' and the palm's bones.
            float other = 0;
            for (int q = 0; q < kMaxInfluences; ++q)
                if (jointDef(mesh.joints[v][q]).digit != jointDef(mesh.joints[v][i]).digit)
                    other += mesh.weights[v][q];
            m_axes.back().across = 4.0f * mesh.weights[v][i] * other;
        }
        m_axisFirst.push_back(std::uint32_t(m_axes.size()));
    }
}

void SkinTargetSolver::solve(const JointTransforms& pose, std::vector<glm::vec3>& p) const {
    const HandMesh& mesh = *m_mesh;
    if (p.size() != mesh.positions.size() || m_zone.empty())
        return;
    const SkinTargetOptions& o = m_options;
    std::array<glm::mat3, kJointCount> turn;
    std::array<glm::quat, kJointCount> q;
    for (std::size_t j = 0; j < turn.size(); ++j) {
        turn[j] = glm::mat3(pose[j] * m_inverseBind[j]);
        q[j] = glm::normalize(glm::quat_cast(turn[j]));
    }
    // Per zone vertex its input position; per vertex its blended rotation (quaternions summed
    // in the first influence's hemisphere, normalised: continuous in the pose).
    const std::size_t nz = m_zone.size(), nv = p.size();
    std::vector<glm::vec3> input(nz);
    for (std::size_t k = 0; k < nz; ++k)
        input[k] = p[m_zone[k]];
    // The bind Laplacian of every vertex turned by its blended rotation, scaled by `detail`.
    std::vector<glm::vec3> detail(nv);
    std::vector<glm::mat3> rotation(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        const glm::quat first = q[mesh.joints[v][0]];
        glm::quat sum(0, 0, 0, 0);
        for (int i = 0; i < kMaxInfluences; ++i) {
            const float w = mesh.weights[v][i];
            if (w <= 0.0f)
                continue;
            glm::quat r = q[mesh.joints[v][i]];
            if (glm::dot(r, first) < 0.0f)
                r = -r;
            sum = sum + r * w;
        }
        rotation[v] = glm::mat3_cast(glm::normalize(sum));
        detail[v] = o.detail * (rotation[v] * m_allLaplacian[v]);
        if (o.bulge != 0.0f && m_slot[v] >= 0) {
            const std::size_t k = std::size_t(m_slot[v]);
            float now = 0, rest = 0;
            for (std::uint32_t c = m_cornerFirst[k]; c < m_cornerFirst[k + 1]; ++c) {
                const Corner& corner = m_corners[c];
                if (corner.inverseArea <= 0.0f)
                    continue;
                now += 0.5f * glm::length(glm::cross(p[corner.b] - p[v], p[corner.c] - p[v]));
                rest += 1.0f / corner.inverseArea;
            }
            const float shrink = rest > 0 ? std::clamp(1.0f - now / rest, 0.0f, 1.0f) : 0.0f;
            detail[v] += o.bulge * shrink * (glm::normalize(sum) * mesh.normals[v]);
        }
    }
    // The residual of vertex u's Laplacian from its target.
    auto residual = [&](std::uint32_t u) {
        glm::vec3 mean(0);
        const std::uint32_t a = m_allFirst[u], b = m_allFirst[u + 1];
        for (std::uint32_t e = a; e < b; ++e)
            mean += p[m_all[e]];
        return b > a ? p[u] - mean / float(b - a) - detail[u] : glm::vec3(0);
    };

    if (o.smoothIterations > 0)
        smooth(detail, rotation, p);
    if (o.globalRounds > 0)
        globalSolve(pose, detail, turn, p);
    for (std::size_t k = 0; k < nz && (o.smoothIterations > 0 || o.globalRounds > 0); ++k)
        input[k] = p[m_zone[k]];

    std::vector<float> pressure(m_segments.size(), 0.0f);
    std::vector<char> pressed(m_segments.size(), 0);
    for (const AxisTerm& t : m_axes)
        pressed[std::size_t(t.segment)] = 1;
    // Out of the palm (+z at rest: core/hand/skeleton.h), as the palm turns.
    const glm::vec3 palmFront = glm::normalize(turn[idx(JointId::Wrist)] * glm::vec3(0, 0, 1));
    for (int sweep = 0; sweep < o.sweeps; ++sweep) {
        if (o.pressure > 0)
            addPressure(pose, p, o.pressure, pressed, pressure);
        for (std::size_t k = 0; k < nz; ++k) {
            const std::uint32_t v = m_zone[k];
            const glm::vec3 x = p[v];
            // The local energy's gradient and (Gauss-Newton) Hessian at x.
            glm::vec3 mean(0);
            const std::uint32_t n0 = m_first[k], n1 = m_first[k + 1];
            for (std::uint32_t e = n0; e < n1; ++e)
                mean += p[m_neighbours[e]];
            if (n1 > n0)
                mean /= float(n1 - n0);
            const glm::vec3 target = mean + detail[v];
            glm::vec3 g = o.fit * (x - input[k]) + o.laplacian * (x - target);
            glm::mat3 h(o.fit + o.laplacian);
            if (o.bending > 0) {
                glm::vec3 gb = residual(v);
                float hb = 1;
                for (std::uint32_t e = n0; e < n1; ++e) {
                    const std::uint32_t u = m_neighbours[e];
                    const float share = 1.0f / float(m_allFirst[u + 1] - m_allFirst[u]);
                    gb -= share * residual(u);
                    hb += share * share;
                }
                g += o.bending * gb;
                h += glm::mat3(o.bending * hb);
            }

            for (std::uint32_t a = m_axisFirst[k]; o.radius > 0 && a < m_axisFirst[k + 1]; ++a) {
                const AxisTerm& t = m_axes[a];
                const glm::vec3 d = x - closestOnSegment(x, at(pose, t.from), at(pose, t.to));
                const float r = glm::length(d);
                if (r > 1e-4f) {
                    const glm::vec3 u = d / r;
                    g += o.radius * t.weight * (r - t.restRadius) * u;
                    h += o.radius * t.weight * glm::outerProduct(u, u);
                }
            }
            for (std::uint32_t a = m_axisFirst[k]; o.pressure > 0 && a < m_axisFirst[k + 1]; ++a) {
                const AxisTerm& t = m_axes[a];
                const glm::vec3 d = x - closestOnSegment(x, at(pose, t.from), at(pose, t.to));
                const float r = glm::length(d);
                if (r <= 1e-4f || t.restRadius <= 0)
                    continue;
                // With pressureLocal, only as far as the vertex itself came nearer the axis than
                // at rest (softly): a vertex at its rest radius is not inflated.
                const float share =
                    o.pressureLocal > 0
                        ? softplus((t.restRadius - r) / t.restRadius, o.pressureLocal).h
                        : 1.0f;
                // With pressureRadial, away from the axis' line, not from the segment's end: no
                // ball around the CMC joint beyond the segment.
                glm::vec3 dir = d / r;
                if (o.pressureRadial > 0) {
                    const glm::vec3 axis = glm::normalize(at(pose, t.to) - at(pose, t.from));
                    const glm::vec3 off =
                        (x - at(pose, t.from)) - glm::dot(x - at(pose, t.from), axis) * axis;
                    const float len = glm::length(off);
                    dir = len > 1e-4f ? off / len : glm::vec3(0);
                }
                // With pressurePalmar, only the part of the push toward the palm's front (the
                // thenar eminence swells there, not around the thumb's base).
                const float palmar =
                    o.pressurePalmar > 0
                        ? std::pow(std::max(0.0f, glm::dot(dir, palmFront)), o.pressurePalmar)
                        : 1.0f;
                g -= pressure[std::size_t(t.segment)] * (o.pressureAcross ? t.across : t.weight) *
                     share * palmar * dir;
            }
            for (std::uint32_t e = n0; e < n1; ++e) {
                const glm::vec3 d = x - p[m_neighbours[e]];
                const float len = glm::length(d), bindLen = m_bindLength[e];
                if (len < 1e-6f)
                    continue;
                const Soft s = softplus(len / bindLen - o.maxStretch, o.softness);
                if (s.dh <= 0.0f)
                    continue;
                const glm::vec3 u = d / (len * bindLen); // d(len / bindLen) / dx
                g += o.stretchStiffness * s.h * s.dh * u;
                h += o.stretchStiffness * s.curvature * glm::outerProduct(u, u);
            }
            const bool guard = sweep >= o.freeSweeps;
            for (std::uint32_t c = guard ? m_cornerFirst[k] : 0; guard && c < m_cornerFirst[k + 1];
                 ++c) {
                const Corner& corner = m_corners[c];
                if (corner.inverseArea <= 0.0f)
                    continue;
                const glm::vec3 nrm = turn[corner.bone] * corner.bindNormal;
                const glm::vec3 b = p[corner.b], cc = p[corner.c];
                const float area = 0.5f * glm::dot(nrm, glm::cross(b - x, cc - x));
                const Soft s = softplus(o.floor - area * corner.inverseArea, o.softness);
                if (s.dh <= 0.0f)
                    continue;
                // d(area)/dx, and of the shortfall u = floor - area / bindArea: -that / area0.
                const glm::vec3 du = -0.5f * corner.inverseArea * glm::cross(b - cc, nrm);
                g += o.flipStiffness * s.h * s.dh * du;
                h += o.flipStiffness * s.curvature * glm::outerProduct(du, du);
            }
            if (o.web > 0 && m_webFirst[k + 1] > m_webFirst[k]) {
                // Each watched edge's residual softplus(|angle - rest| - limit) and its
                // derivative in x by central differences (0.01 mm).
                const float limit = glm::radians(o.webAngle), tau = 0.05f, hstep = 0.01f;
                auto residual = [&](const WebEdge& e) {
                    const float change = std::abs(normalAngle(p, e.left, e.right) - e.restAngle);
                    return softplus(change - limit, tau).h;
                };
                for (std::uint32_t w = m_webFirst[k]; w < m_webFirst[k + 1]; ++w) {
                    const WebEdge& e = m_webEdges[m_webOf[w]];
                    const float r = residual(e);
                    glm::vec3 jac;
                    for (int c = 0; c < 3; ++c) {
                        p[v][c] = x[c] + hstep;
                        const float up = residual(e);
                        p[v][c] = x[c] - hstep;
                        const float down = residual(e);
                        p[v][c] = x[c];
                        jac[c] = (up - down) / (2 * hstep);
                    }
                    g += o.web * r * jac;
                    h += o.web * glm::outerProduct(jac, jac);
                }
            }
            glm::vec3 step = -(glm::inverse(h) * g);
            const float len = glm::length(step);
            if (len > o.maxStep)
                step *= o.maxStep / len;
            if (std::isfinite(step.x) && std::isfinite(step.y) && std::isfinite(step.z))
                p[v] = x + step;
        }
    }
}

void SkinTargetSolver::addPressure(const JointTransforms& pose, const std::vector<glm::vec3>& p,
                                   float gain, const std::vector<char>& pressed,
                                   std::vector<float>& pressure) const {
    for (std::size_t s = 0; s < m_segments.size(); ++s) {
        const Segment& seg = m_segments[s];
        if (!pressed[s] || seg.members.empty() || seg.restMean <= 0)
            continue;
        const glm::vec3 a = at(pose, seg.from), b = at(pose, seg.to);
        double sum = 0;
        for (std::uint32_t v : seg.members)
            sum += glm::length(p[v] - closestOnSegment(p[v], a, b));
        const float mean = float(sum / double(seg.members.size()));
        pressure[s] += gain * (seg.restMean - mean) / seg.restMean;
    }
}

void SkinTargetSolver::bendingOperator(const std::vector<glm::vec3>& x,
                                       const std::vector<glm::vec3>* detail, float fit, float bend,
                                       std::vector<glm::vec3>& y,
                                       std::vector<glm::vec3>& out) const {
    // y = L x (- detail) on the rows, then out = fit x + bend L^T y on the zone.
    for (std::uint32_t u : m_rows) {
        glm::vec3 mean(0);
        const std::uint32_t a = m_allFirst[u], b = m_allFirst[u + 1];
        for (std::uint32_t e = a; e < b; ++e)
            mean += x[m_all[e]];
        y[u] = b > a ? x[u] - mean / float(b - a) : glm::vec3(0);
        if (detail)
            y[u] -= (*detail)[u];
    }
    for (std::size_t k = 0; k < m_zone.size(); ++k) {
        const std::uint32_t v = m_zone[k];
        glm::vec3 lt = y[v];
        for (std::uint32_t e = m_first[k]; e < m_first[k + 1]; ++e) {
            const std::uint32_t u = m_neighbours[e];
            lt -= y[u] / float(m_allFirst[u + 1] - m_allFirst[u]);
        }
        out[k] = fit * x[v] + bend * lt;
    }
}

void SkinTargetSolver::smooth(const std::vector<glm::vec3>& detail,
                              const std::vector<glm::mat3>& rotation,
                              std::vector<glm::vec3>& p) const {
    // Minimises fit / 2 |x - input|^2 + bending / 2 sum over the rows |L x - detail|^2 over the
    // zone's positions by conjugate gradients: (fit + bending L^T L) x = fit input +
    // bending L^T (detail - L x_fixed). A fixed iteration count from the input: a continuous
    // function of it and of the pose.
    const SkinTargetOptions& o = m_options;
    const std::size_t nz = m_zone.size();
    const float fit = o.fit, bend = o.smoothBending, grad = o.smoothGradient;
    const HandMesh& mesh = *m_mesh;
    std::vector<glm::vec3> input(nz);
    for (std::size_t k = 0; k < nz; ++k)
        input[k] = p[m_zone[k]];
    std::vector<glm::vec3> y(p.size(), glm::vec3(0)); // per row vertex, scratch
    // out = fit * x + bend * L^T (L x - rhs) over the zone, for x given on the whole mesh.
    auto apply = [&](const std::vector<glm::vec3>& x, bool withDetail,
                     std::vector<glm::vec3>& out) {
        bendingOperator(x, withDetail ? &detail : nullptr, fit, bend, y, out);
        if (!(grad > 0))
            return;
        for (std::size_t k = 0; k < nz; ++k) {
            const std::uint32_t v = m_zone[k];
            glm::vec3 gsum(0);
            for (std::uint32_t e = m_first[k]; e < m_first[k + 1]; ++e) {
                const std::uint32_t u = m_neighbours[e];
                gsum += x[v] - x[u];
                if (withDetail)
                    gsum -= 0.5f *
                            ((rotation[v] + rotation[u]) * (mesh.positions[v] - mesh.positions[u]));
            }
            out[k] += grad * gsum;
        }
    };
    // Residual r = -gradient at the input: fit (input - x) - bend L^T (L x - detail) = -apply.
    std::vector<glm::vec3> r(nz), d(nz), ad(nz);
    apply(p, true, r);
    for (std::size_t k = 0; k < nz; ++k)
        r[k] = fit * input[k] - r[k];
    d = r;
    auto dot = [&](const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
        double s = 0;
        for (std::size_t k = 0; k < nz; ++k)
            s += double(a[k].x) * b[k].x + double(a[k].y) * b[k].y + double(a[k].z) * b[k].z;
        return s;
    };
    double rr = dot(r, r);
    std::vector<glm::vec3> full(p.size(), glm::vec3(0)); // the direction on the whole mesh
    for (int it = 0; it < o.smoothIterations && rr > 0; ++it) {
        for (std::size_t k = 0; k < nz; ++k)
            full[m_zone[k]] = d[k];
        apply(full, false, ad);
        const double dad = dot(d, ad);
        if (!(dad > 0))
            break;
        const float alpha = float(rr / dad);
        for (std::size_t k = 0; k < nz; ++k) {
            p[m_zone[k]] += alpha * d[k];
            r[k] -= alpha * ad[k];
        }
        const double next = dot(r, r);
        const float beta = float(next / rr);
        rr = next;
        for (std::size_t k = 0; k < nz; ++k)
            d[k] = r[k] + beta * d[k];
    }
}

void SkinTargetSolver::globalSolve(const JointTransforms& pose,
                                   const std::vector<glm::vec3>& detail,
                                   const std::array<glm::mat3, kJointCount>& turn,
                                   std::vector<glm::vec3>& p) const {
    // Each round: at the current x, the gradient g of fit / 2 |x - input|^2 + bending / 2
    // sum |L x - detail|^2 + flip / 2 sum softplus(floor - area / bind area)^2 and its
    // Gauss-Newton matrix A; a fixed number of conjugate-gradient iterations on A dx = -g;
    // x += dx, each vertex's step scaled down past maxStep (continuously).
    const SkinTargetOptions& o = m_options;
    const std::size_t nz = m_zone.size(), nt = m_triangles.size();
    const float fit = o.fit, bend = o.bending;
    std::vector<glm::vec3> input(nz);
    for (std::size_t k = 0; k < nz; ++k)
        input[k] = p[m_zone[k]];
    std::vector<glm::vec3> y(p.size(), glm::vec3(0)), full(p.size(), glm::vec3(0));
    auto quadratic = [&](const std::vector<glm::vec3>& x, bool withDetail,
                         std::vector<glm::vec3>& out) {
        bendingOperator(x, withDetail ? &detail : nullptr, fit, bend, y, out);
    };
    auto dot = [&](const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
        double s = 0;
        for (std::size_t k = 0; k < nz; ++k)
            s += double(a[k].x) * b[k].x + double(a[k].y) * b[k].y + double(a[k].z) * b[k].z;
        return s;
    };
    std::vector<std::array<glm::vec3, 3>> jac(nt);
    std::vector<float> gradScale(nt), hessScale(nt);
    std::vector<glm::vec3> g(nz), r(nz), d(nz), ad(nz), dx(nz);
    // out += sum over triangles of hessScale J (J . x), x given on the zone (by slot).
    auto flipHessian = [&](const std::vector<glm::vec3>& x, std::vector<glm::vec3>& out) {
        for (std::size_t t = 0; t < nt; ++t) {
            if (hessScale[t] <= 0)
                continue;
            float jx = 0;
            for (int c = 0; c < 3; ++c) {
                const int k = m_slot[m_triangles[t].v[c]];
                if (k >= 0)
                    jx += glm::dot(jac[t][std::size_t(c)], x[std::size_t(k)]);
            }
            for (int c = 0; c < 3; ++c) {
                const int k = m_slot[m_triangles[t].v[c]];
                if (k >= 0)
                    out[std::size_t(k)] += hessScale[t] * jx * jac[t][std::size_t(c)];
            }
        }
    };
    // The volume pressure, as in the sweeps (one update per round, gain globalPressure).
    std::vector<float> pressure(m_segments.size(), 0.0f);
    std::vector<char> pressed(m_segments.size(), 0);
    for (const AxisTerm& t : m_axes)
        pressed[std::size_t(t.segment)] = 1;
    for (int round = 0; round < o.globalRounds; ++round) {
        if (o.globalPressure > 0)
            addPressure(pose, p, o.globalPressure, pressed, pressure);
        for (std::size_t t = 0; t < nt; ++t) {
            const Triangle& T = m_triangles[t];
            hessScale[t] = gradScale[t] = 0;
            if (T.inverseArea <= 0)
                continue;
            const glm::vec3 n = turn[T.bone] * T.bindNormal;
            const glm::vec3 a = p[T.v[0]], b = p[T.v[1]], c = p[T.v[2]];
            const float area = 0.5f * glm::dot(n, glm::cross(b - a, c - a));
            const Soft s = softplus(o.floor - area * T.inverseArea, o.softness);
            if (s.dh <= 0)
                continue;
            gradScale[t] = o.flipStiffness * s.h * s.dh;
            hessScale[t] = o.flipStiffness * s.curvature;
            const float q = -0.5f * T.inverseArea;
            jac[t] = {q * glm::cross(b - c, n), q * glm::cross(c - a, n), q * glm::cross(a - b, n)};
        }
        quadratic(p, true, g);
        for (std::size_t k = 0; k < nz; ++k) {
            g[k] -= fit * input[k];
            const glm::vec3 x = p[m_zone[k]];
            for (std::uint32_t a = m_axisFirst[k]; o.globalPressure > 0 && a < m_axisFirst[k + 1];
                 ++a) {
                const AxisTerm& t = m_axes[a];
                const glm::vec3 off = x - closestOnSegment(x, at(pose, t.from), at(pose, t.to));
                const float len = glm::length(off);
                glm::vec3 dir = len > 1e-4f ? off / len : glm::vec3(0);
                if (o.pressureNormal > 0) {
                    // Along the surface's own normal: an inflation, no shear along the skin.
                    glm::vec3 nrm(0);
                    for (std::uint32_t c = m_cornerFirst[k]; c < m_cornerFirst[k + 1]; ++c)
                        nrm += glm::cross(p[m_corners[c].b] - x, p[m_corners[c].c] - x);
                    const float nl = glm::length(nrm);
                    dir = nl > 1e-8f ? nrm / nl : glm::vec3(0);
                }
                g[k] -= pressure[std::size_t(t.segment)] *
                        (o.pressureAcross > 0 ? t.across : t.weight) * dir;
            }
        }
        for (std::size_t t = 0; t < nt; ++t) {
            if (gradScale[t] <= 0)
                continue;
            for (int c = 0; c < 3; ++c) {
                const int k = m_slot[m_triangles[t].v[c]];
                if (k >= 0)
                    g[std::size_t(k)] += gradScale[t] * jac[t][std::size_t(c)];
            }
        }
        // CG on A dx = -g from dx = 0.
        std::fill(dx.begin(), dx.end(), glm::vec3(0));
        for (std::size_t k = 0; k < nz; ++k)
            r[k] = -g[k];
        d = r;
        double rr = dot(r, r);
        for (int it = 0; it < o.globalIterations && rr > 0; ++it) {
            for (std::size_t k = 0; k < nz; ++k)
                full[m_zone[k]] = d[k];
            quadratic(full, false, ad);
            flipHessian(d, ad);
            const double dad = dot(d, ad);
            if (!(dad > 0))
                break;
            const float alpha = float(rr / dad);
            for (std::size_t k = 0; k < nz; ++k) {
                dx[k] += alpha * d[k];
                r[k] -= alpha * ad[k];
            }
            const double next = dot(r, r);
            const float beta = float(next / rr);
            rr = next;
            for (std::size_t k = 0; k < nz; ++k)
                d[k] = r[k] + beta * d[k];
        }
        for (std::size_t k = 0; k < nz; ++k) {
            const float len = glm::length(dx[k]);
            const glm::vec3 step = len > o.maxStep ? dx[k] * (o.maxStep / len) : dx[k];
            if (std::isfinite(step.x) && std::isfinite(step.y) && std::isfinite(step.z))
                p[m_zone[k]] += step;
        }
    }
}

bool setSkinTargetOption(SkinTargetOptions& o, const std::string& name, float value) {
    const struct {
        const char* name;
        float* f;
        int* i;
    } table[] = {
        {"--sweeps", nullptr, &o.sweeps},
        {"--smooth", nullptr, &o.smoothIterations},
        {"--smooth-bending", &o.smoothBending, nullptr},
        {"--smooth-gradient", &o.smoothGradient, nullptr},
        {"--free", nullptr, &o.freeSweeps},
        {"--global", nullptr, &o.globalRounds},
        {"--global-iterations", nullptr, &o.globalIterations},
        {"--global-pressure", &o.globalPressure, nullptr},
        {"--rings", nullptr, &o.rings},
        {"--fit", &o.fit, nullptr},
        {"--laplacian", &o.laplacian, nullptr},
        {"--bending", &o.bending, nullptr},
        {"--detail", &o.detail, nullptr},
        {"--bulge", &o.bulge, nullptr},
        {"--radius", &o.radius, nullptr},
        {"--floor", &o.floor, nullptr},
        {"--pressure", &o.pressure, nullptr},
        {"--pressure-local", &o.pressureLocal, nullptr},
        {"--pressure-across", &o.pressureAcross, nullptr},
        {"--pressure-radial", &o.pressureRadial, nullptr},
        {"--pressure-palmar", &o.pressurePalmar, nullptr},
        {"--pressure-normal", &o.pressureNormal, nullptr},
        {"--web", &o.web, nullptr},
        {"--web-angle", &o.webAngle, nullptr},
        {"--flip", &o.flipStiffness, nullptr},
        {"--stretch", &o.maxStretch, nullptr},
        {"--stretch-stiffness", &o.stretchStiffness, nullptr},
        {"--softness", &o.softness, nullptr},
        {"--max-step", &o.maxStep, nullptr},
    };
    if (name == "--move-rigid") {
        o.moveRigid = value != 0;
        return true;
    }
    for (const auto& t : table)
        if (name == t.name) {
            if (t.f)
                *t.f = value;
            else
                *t.i = int(value);
            return true;
        }
    return false;
}

void solveSkinTarget(const HandModel& model, const HandMesh& mesh, const JointTransforms& pose,
                     std::vector<glm::vec3>& positions, const SkinTargetOptions& options) {
    SkinTargetSolver(model, mesh, options).solve(pose, positions);
}

} // namespace hc::mesh

#include "mesh_skin_target.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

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

    // The zone: the blended vertices with a share of the thumb's CMC or MCP (the web, the
    // thenar, the thumb's own bends) and `rings` rings of blended vertices around them.
    std::vector<char> in(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
        if (!(mesh.weights[v][1] > 0.0f))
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
                    if (mesh.weights[u][1] > 0.0f)
                        next[u] = 1;
        in.swap(next);
    }

    const std::array<glm::ivec2, kJointCount> segments = segmentsByBone();
    m_first.push_back(0);
    m_cornerFirst.push_back(0);
    for (std::size_t v = 0; v < n; ++v) {
        if (!in[v])
            continue;
        m_zone.push_back(std::uint32_t(v));
        glm::vec3 mean(0);
        for (std::uint32_t u : around[v]) {
            m_neighbours.push_back(u);
            m_bindLength.push_back(
                std::max(1.0f, glm::length(mesh.positions[u] - mesh.positions[v])));
            mean += mesh.positions[u];
        }
        m_first.push_back(std::uint32_t(m_neighbours.size()));
        m_bindLaplacian.push_back(
            around[v].empty() ? glm::vec3(0) : mesh.positions[v] - mean / float(around[v].size()));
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
        const glm::ivec2 axis = segments[mesh.joints[v][0]];
        m_axis.push_back(axis);
        m_restRadius.push_back(
            axis.x < 0 ? 0.0f
                       : glm::length(mesh.positions[v] - closestOnSegment(mesh.positions[v],
                                                                          at(bind, axis.x),
                                                                          at(bind, axis.y))));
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
    // Per zone vertex: its input position and its blended rotation (quaternions summed in the
    // first influence's hemisphere, normalised: continuous in the pose).
    const std::size_t nz = m_zone.size();
    std::vector<glm::vec3> input(nz);
    std::vector<glm::mat3> rotation(nz);
    for (std::size_t k = 0; k < nz; ++k) {
        const std::uint32_t v = m_zone[k];
        input[k] = p[v];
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
        rotation[k] = glm::mat3_cast(glm::normalize(sum));
    }

    for (int sweep = 0; sweep < o.sweeps; ++sweep)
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
            const glm::vec3 target = mean + rotation[k] * m_bindLaplacian[k];
            glm::vec3 g = o.fit * (x - input[k]) + o.laplacian * (x - target);
            glm::mat3 h(o.fit + o.laplacian);

            if (m_axis[k].x >= 0 && o.radius > 0) {
                const glm::vec3 c =
                    closestOnSegment(x, at(pose, m_axis[k].x), at(pose, m_axis[k].y));
                const glm::vec3 d = x - c;
                const float r = glm::length(d);
                if (r > 1e-4f) {
                    const glm::vec3 u = d / r;
                    g += o.radius * (r - m_restRadius[k]) * u;
                    h += o.radius * glm::outerProduct(u, u);
                }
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
            glm::vec3 step = -(glm::inverse(h) * g);
            const float len = glm::length(step);
            if (len > o.maxStep)
                step *= o.maxStep / len;
            if (std::isfinite(step.x) && std::isfinite(step.y) && std::isfinite(step.z))
                p[v] = x + step;
        }
}

void solveSkinTarget(const HandModel& model, const HandMesh& mesh, const JointTransforms& pose,
                     std::vector<glm::vec3>& positions, const SkinTargetOptions& options) {
    SkinTargetSolver(model, mesh, options).solve(pose, positions);
}

} // namespace hc::mesh

// SkinTargetSolver::solve: the Gauss-Seidel sweeps of a local Newton step, and the volume
// pressure they add each sweep (skin_target.h).
#include "skin_target.h"

#include "skin_target_terms.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace hc::mesh {

using skintarget::at;
using skintarget::closestOnSegment;
using skintarget::Soft;
using skintarget::softplus;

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
        detail[v] = o.detail * (glm::mat3_cast(glm::normalize(sum)) * m_allLaplacian[v]);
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
        smooth(detail, p);
    if (o.globalRounds > 0)
        globalSolve(detail, turn, p);
    for (std::size_t k = 0; k < nz && (o.smoothIterations > 0 || o.globalRounds > 0); ++k)
        input[k] = p[m_zone[k]];

    std::vector<float> pressure(m_segments.size(), 0.0f);
    std::vector<char> pressed(m_segments.size(), 0);
    for (const AxisTerm& t : m_axes)
        pressed[std::size_t(t.segment)] = 1;
    for (int sweep = 0; sweep < o.sweeps; ++sweep) {
        if (o.pressure > 0)
            addPressure(pose, p, o.pressure, pressed, pressure);
        for (std::size_t k = 0; k < nz; ++k) {
            const std::uint32_t v = m_zone[k];
            const glm::vec3 x = p[v];
            // The local energy's gradient and (Gauss-Newton) Hessian at x.
            const std::uint32_t n0 = m_first[k], n1 = m_first[k + 1];
            glm::vec3 g = o.fit * (x - input[k]);
            glm::mat3 h(o.fit);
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

            for (std::uint32_t a = m_axisFirst[k]; o.pressure > 0 && a < m_axisFirst[k + 1]; ++a) {
                const AxisTerm& t = m_axes[a];
                const glm::vec3 d = x - closestOnSegment(x, at(pose, t.from), at(pose, t.to));
                const float r = glm::length(d);
                if (r <= 1e-4f || t.restRadius <= 0)
                    continue;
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
                g -= pressure[std::size_t(t.segment)] * (o.pressureAcross ? t.across : t.weight) *
                     dir;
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
            for (std::uint32_t c = m_cornerFirst[k]; c < m_cornerFirst[k + 1]; ++c) {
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

} // namespace hc::mesh

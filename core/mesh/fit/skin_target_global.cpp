// The skin target's global stages, off by default and run by the smoothWeb() preset
// (skin_target.h): a conjugate-gradient thin-plate smoothing, and Gauss-Newton rounds with the
// flip penalty, each a fixed number of conjugate-gradient iterations.
#include "skin_target.h"

#include "skin_target_terms.h"

#include <algorithm>
#include <cmath>

namespace hc::mesh {

using skintarget::Soft;
using skintarget::softplus;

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
                              std::vector<glm::vec3>& p) const {
    // Minimises fit / 2 |x - input|^2 + bending / 2 sum over the rows |L x - detail|^2 over the
    // zone's positions by conjugate gradients: (fit + bending L^T L) x = fit input +
    // bending L^T (detail - L x_fixed). A fixed iteration count from the input: a continuous
    // function of it and of the pose.
    const SkinTargetOptions& o = m_options;
    const std::size_t nz = m_zone.size();
    const float fit = o.fit, bend = o.smoothBending;
    std::vector<glm::vec3> input(nz);
    for (std::size_t k = 0; k < nz; ++k)
        input[k] = p[m_zone[k]];
    std::vector<glm::vec3> y(p.size(), glm::vec3(0)); // per row vertex, scratch
    // out = fit * x + bend * L^T (L x - rhs) over the zone, for x given on the whole mesh.
    auto apply = [&](const std::vector<glm::vec3>& x, bool withDetail,
                     std::vector<glm::vec3>& out) {
        bendingOperator(x, withDetail ? &detail : nullptr, fit, bend, y, out);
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

void SkinTargetSolver::globalSolve(const std::vector<glm::vec3>& detail,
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
    for (int round = 0; round < o.globalRounds; ++round) {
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
        for (std::size_t k = 0; k < nz; ++k)
            g[k] -= fit * input[k];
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

} // namespace hc::mesh

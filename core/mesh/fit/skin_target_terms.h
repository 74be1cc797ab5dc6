#pragma once
// The skin target's shared terms (private to core/mesh/fit).

#include "kinematics.h"

#include <algorithm>
#include <cmath>

namespace hc::mesh::skintarget {

// Softplus of width tau: a smooth max(0, u); its derivative is the logistic function. The
// penalties use it squared so that their gradient and Hessian are continuous where a
// constraint starts to bite (no activation set that switches between nearby poses).
struct Soft {
    float h, dh, curvature; // h, h', and h'^2 + h h'' (the second derivative of h^2 / 2)
};
inline Soft softplus(float u, float tau) {
    const float z = u / tau;
    if (z > 30.0f)
        return {u, 1.0f, 1.0f};
    if (z < -30.0f)
        return {0.0f, 0.0f, 0.0f};
    const float h = tau * std::log1p(std::exp(z)), dh = 1.0f / (1.0f + std::exp(-z));
    return {h, dh, dh * dh + h * dh * (1.0f - dh) / tau};
}

inline glm::vec3 closestOnSegment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 e = b - a;
    const float t = std::clamp(glm::dot(p - a, e) / std::max(glm::dot(e, e), 1e-9f), 0.0f, 1.0f);
    return a + e * t;
}

inline glm::vec3 at(const JointTransforms& f, int joint) {
    return glm::vec3(f[static_cast<std::size_t>(joint)][3]);
}

} // namespace hc::mesh::skintarget

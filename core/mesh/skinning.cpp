#include "skinning.h"

#include <cmath>

namespace hc {

Skinner::Skinner(const HandModel& model, const HandMesh& mesh) : m_mesh(&mesh) {
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < bind.size(); ++j)
        m_inverseBind[j] = glm::inverse(bind[j]);
}

void Skinner::skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                   std::vector<glm::vec3>& normals) const {
    // Bind -> pose matrices without their constant last row: 12 floats per joint.
    std::array<glm::mat4x3, kJointCount> skinning;
    for (std::size_t j = 0; j < skinning.size(); ++j)
        skinning[j] = glm::mat4x3(pose[j] * m_inverseBind[j]);

    const HandMesh& mesh = *m_mesh;
    const std::size_t n = mesh.positions.size();
    positions.resize(n);
    normals.resize(n);
    const glm::vec3* src = mesh.positions.data();
    const glm::vec3* srcNormal = mesh.normals.data();
    const glm::u16vec4* joints = mesh.joints.data();
    const glm::vec4* weights = mesh.weights.data();
    for (std::size_t i = 0; i < n; ++i) {
        const glm::u16vec4 j = joints[i];
        const glm::vec4 w = weights[i];
        glm::mat4x3 m = skinning[j.x] * w.x;
        // Most vertices have one or two influences; skip the empty slots.
        if (w.y != 0.0f)
            m += skinning[j.y] * w.y;
        if (w.z != 0.0f)
            m += skinning[j.z] * w.z;
        if (w.w != 0.0f)
            m += skinning[j.w] * w.w;
        const glm::vec3 p = src[i];
        positions[i] = m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3];
        const glm::vec3 v = srcNormal[i];
        const glm::vec3 nn = m[0] * v.x + m[1] * v.y + m[2] * v.z;
        const float len2 = glm::dot(nn, nn);
        normals[i] = len2 > 1e-20f ? nn * (1.0f / std::sqrt(len2)) : v;
    }
}

} // namespace hc

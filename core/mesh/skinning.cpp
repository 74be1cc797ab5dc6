#include "skinning.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace hc {
namespace {

// A unit dual quaternion as 8 floats: real part (x, y, z, w), then dual part (x, y, z, w).
struct DualQuat {
    glm::vec4 real, dual;
};

DualQuat toDualQuat(const glm::mat4& m) {
    const glm::quat r = glm::normalize(glm::quat_cast(glm::mat3(m)));
    const glm::vec3 t(m[3]);
    // dual = 0.5 * (0, t) * r
    const glm::quat d = glm::quat(0, t.x, t.y, t.z) * r * 0.5f;
    return {glm::vec4(r.x, r.y, r.z, r.w), glm::vec4(d.x, d.y, d.z, d.w)};
}

} // namespace

Skinner::Skinner(const HandModel& model, const HandMesh& mesh, SkinningMethod method)
    : m_mesh(&mesh), m_method(method) {
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < bind.size(); ++j)
        m_inverseBind[j] = glm::inverse(bind[j]);
}

void Skinner::skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                   std::vector<glm::vec3>& normals) const {
    if (m_method == SkinningMethod::LinearBlend)
        skinLinear(pose, positions, normals);
    else
        skinDualQuaternion(pose, positions, normals);
}

void Skinner::skinLinear(const JointTransforms& pose, std::vector<glm::vec3>& positions,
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

void Skinner::skinDualQuaternion(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                                 std::vector<glm::vec3>& normals) const {
    // Bind -> pose motions are rigid (the skeleton's frames are rotations and translations,
    // mirrored hands included), so each is exactly one unit dual quaternion.
    std::array<DualQuat, kJointCount> motion;
    for (std::size_t j = 0; j < motion.size(); ++j)
        motion[j] = toDualQuat(pose[j] * m_inverseBind[j]);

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
        const DualQuat& first = motion[j.x];
        glm::vec4 real = first.real * w.x, dual = first.dual * w.x;
        // q and -q are the same motion: blend each in the hemisphere of the first, or a
        // vertex between two joints turned past 180 degrees apart would take the long way.
        for (int k = 1; k < kMaxInfluences; ++k) {
            if (w[k] == 0.0f)
                continue;
            const DualQuat& q = motion[j[k]];
            const float s = glm::dot(q.real, first.real) < 0 ? -w[k] : w[k];
            real += q.real * s;
            dual += q.dual * s;
        }
        const float len = glm::length(real);
        if (len < 1e-12f) {
            positions[i] = src[i];
            normals[i] = srcNormal[i];
            continue;
        }
        real /= len;
        dual /= len;
        // Rotation of the blended motion as a matrix, then its translation 2 * dual * conj(real).
        const float x = real.x, y = real.y, z = real.z, r = real.w;
        const glm::mat3 rot(1 - 2 * (y * y + z * z), 2 * (x * y + r * z), 2 * (x * z - r * y),
                            2 * (x * y - r * z), 1 - 2 * (x * x + z * z), 2 * (y * z + r * x),
                            2 * (x * z + r * y), 2 * (y * z - r * x), 1 - 2 * (x * x + y * y));
        const glm::vec3 rv(x, y, z), dv(dual.x, dual.y, dual.z);
        const glm::vec3 t = 2.0f * (r * dv - dual.w * rv + glm::cross(rv, dv));
        positions[i] = rot * src[i] + t;
        normals[i] = rot * srcNormal[i]; // a rotation keeps unit normals unit
    }
}

} // namespace hc

#include "kinematics.h"

#include <glm/gtc/matrix_transform.hpp>

namespace hc {
namespace {

// Rotation about a local axis by degrees; flexion is +x (y toward the palm side z),
// a radial turn is -z (y toward +x, the thumb side).
inline glm::mat4 rotX(double deg) {
    return glm::rotate(glm::mat4(1), glm::radians(float(deg)), glm::vec3(1, 0, 0));
}
inline glm::mat4 rotY(double deg) {
    return glm::rotate(glm::mat4(1), glm::radians(float(deg)), glm::vec3(0, 1, 0));
}
inline glm::mat4 rotZ(double deg) {
    return glm::rotate(glm::mat4(1), glm::radians(float(deg)), glm::vec3(0, 0, 1));
}

// Flexion about the joint's own (possibly oblique) axis.
inline glm::mat4 flex(const HandModel& m, int j, double deg) {
    return glm::rotate(glm::mat4(1), glm::radians(float(deg)), m.flexionAxis(j));
}

inline glm::mat4 rest(const HandModel& m, int j) {
    glm::mat4 t = glm::mat4_cast(m.restRotation(j));
    t[3] = glm::vec4(m.restOffset(j), 1);
    return t;
}

// DOF index of the finger bend letter that drives bend level `level` (0 = MCP).
inline int fingerBend(int finger, int level, BendOrder order) {
    const int base = 4 + 4 * finger; // e, i, m, q
    return base + (order == BendOrder::BaseToTip ? level : 2 - level);
}

} // namespace

JointId dofJoint(int dof, BendOrder order) {
    if (dof < 4) {
        constexpr JointId thumb[4] = {JointId::ThumbCmc, JointId::ThumbMcp, JointId::ThumbIp,
                                      JointId::ThumbCmc};
        return thumb[dof];
    }
    if (dof < 20) {
        const int finger = (dof - 4) / 4;
        const int k = (dof - 4) % 4;
        const int mcp = idx(JointId::IndexMcp) + 4 * finger;
        if (k == 3)
            return static_cast<JointId>(mcp);
        const int level = order == BendOrder::BaseToTip ? k : 2 - k;
        return static_cast<JointId>(mcp + level);
    }
    return JointId::Wrist;
}

JointTransforms forwardKinematics(const HandModel& m, const JointAngles& a) {
    JointTransforms w;
    const BendOrder order = m.bendOrder();
    // Wrist: world translation, then roll about the forearm, then pitch, then yaw - one fixed
    // order so that the pose depends on the values only.
    const int u = 20, v = 21, wy = 22;
    glm::mat4 root = glm::translate(glm::mat4(1), glm::vec3(a[23], a[24], a[25])) * rotY(a[u]);
    w[idx(JointId::Forearm)] =
        glm::translate(root, glm::vec3(0, -m.boneLength(idx(JointId::Wrist)), 0));
    w[idx(JointId::Wrist)] = root * rotX(a[v]) * rotZ(-a[wy]);
    const glm::mat4& wrist = w[idx(JointId::Wrist)];

    // Thumb: the sideways turn is about the palm normal, before the thumb's own twisted frame.
    {
        const int cmc = idx(JointId::ThumbCmc);
        glm::mat4 t = glm::translate(glm::mat4(1), m.restOffset(cmc)) *
                      glm::rotate(glm::mat4(1), glm::radians(float(-a[3])), m.thumbSpreadAxis()) *
                      glm::mat4_cast(m.restRotation(cmc)) * flex(m, cmc, a[0]);
        w[cmc] = wrist * t;
        w[cmc + 1] = w[cmc] * rest(m, cmc + 1) * flex(m, cmc + 1, a[1]);
        w[cmc + 2] = w[cmc + 1] * rest(m, cmc + 2) * flex(m, cmc + 2, a[2]);
        w[cmc + 3] = w[cmc + 2] * rest(m, cmc + 3);
    }

    for (int f = 0; f < 4; ++f) {
        const int cmc = idx(JointId::IndexCmc) + f;
        const int mcp = idx(JointId::IndexMcp) + 4 * f;
        const int spread = 7 + 4 * f; // h, l, p, t
        w[cmc] = wrist * rest(m, cmc);
        w[mcp] =
            w[cmc] * rest(m, mcp) * rotZ(-a[spread]) * flex(m, mcp, a[fingerBend(f, 0, order)]);
        w[mcp + 1] = w[mcp] * rest(m, mcp + 1) * flex(m, mcp + 1, a[fingerBend(f, 1, order)]);
        w[mcp + 2] = w[mcp + 1] * rest(m, mcp + 2) * flex(m, mcp + 2, a[fingerBend(f, 2, order)]);
        w[mcp + 3] = w[mcp + 2] * rest(m, mcp + 3);
    }

    if (m.handedness() == Handedness::Left) {
        // Mirror image in x; S * M * S keeps every joint frame right-handed.
        const glm::mat4 s = glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1));
        for (auto& t : w)
            t = s * t * s;
    }
    return w;
}

JointTransforms forwardKinematics(const HandModel& model, const PoseVector& pose,
                                  const Profile& profile) {
    return forwardKinematics(model, toAngles(pose, profile));
}

} // namespace hc

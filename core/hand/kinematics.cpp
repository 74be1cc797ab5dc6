#include "kinematics.h"

#include "forearm.h"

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

} // namespace

JointId dofJoint(int dof, BendOrder order) {
    if (dof < 0 || dof >= kDofCount)
        return JointId::Wrist;
    const DofInfo& info = dofInfo(dof);
    if (info.digit == Digit::Wrist)
        return JointId::Wrist;
    const DigitJoints joints = digitJoints(info.digit);
    if (info.kind == DofKind::Spread)
        return joints.base;
    return joints.at(bentJointLevel(info.digit, info.level, order));
}

namespace {

constexpr unsigned bit(Digit d) {
    return 1u << static_cast<unsigned>(d);
}

// The transforms of the wrist and of the digits in `digits` (bit per Digit) into `w`; the
// other digits' are left alone. `wristSolved`: w already holds this wrist (and each finger's
// fixed CMC under it), unmirrored.
void solve(const HandModel& m, const JointAngles& a, unsigned digits, JointTransforms& w,
           bool wristSolved) {
    const BendOrder order = m.bendOrder();
    // Wrist: world translation, then roll about the forearm, then pitch, then yaw - one fixed
    // order so that the pose depends on the values only. The drawn forearm rolls with the
    // hand and takes what of the pitch and yaw lies beyond the wrist's comfortable range
    // (forearm.h); the hand's frame is the same either way.
    if (!wristSolved) {
        const glm::vec3 shift(a[translationDof(0)], a[translationDof(1)], a[translationDof(2)]);
        glm::mat4 root = glm::translate(glm::mat4(1), shift) * rotY(a[kWristRollDof]);
        w[idx(JointId::Forearm)] =
            glm::translate(root * forearmTurn(a[kWristPitchDof], a[kWristYawDof]),
                           glm::vec3(0, -m.boneLength(idx(JointId::Wrist)), 0));
        w[idx(JointId::Wrist)] = root * rotX(a[kWristPitchDof]) * rotZ(-a[kWristYawDof]);
    }
    const glm::mat4& wrist = w[idx(JointId::Wrist)];

    // Each digit's chain below its base joint: rest offset, then the bend of that joint.
    const auto chain = [&](Digit d) {
        const DigitJoints j = digitJoints(d);
        for (int level = 1; level < kBendLevels; ++level) {
            const int joint = idx(j.at(level));
            w[joint] = w[idx(j.at(level - 1))] * rest(m, joint) *
                       flex(m, joint, a[bendDofAtJoint(d, level, order)]);
        }
        w[idx(j.tip)] = w[idx(j.end)] * rest(m, idx(j.tip));
    };

    // Thumb: the sideways turn is about the palm normal, before the thumb's own twisted frame.
    if (digits & bit(Digit::Thumb)) {
        const int cmc = idx(digitJoints(Digit::Thumb).base);
        const double spread = a[spreadDof(Digit::Thumb)];
        glm::mat4 t = glm::translate(glm::mat4(1), m.restOffset(cmc)) *
                      glm::rotate(glm::mat4(1), glm::radians(float(-spread)), m.thumbSpreadAxis()) *
                      glm::mat4_cast(m.restRotation(cmc)) *
                      flex(m, cmc, a[bendDofAtJoint(Digit::Thumb, 0, order)]);
        w[cmc] = wrist * t;
        chain(Digit::Thumb);
    }

    for (Digit f : kFingers) {
        if (!(digits & bit(f)))
            continue;
        const int cmc = idx(fingerCmc(f));
        const int mcp = idx(digitJoints(f).base);
        if (!wristSolved)
            w[cmc] = wrist * rest(m, cmc);
        w[mcp] = w[cmc] * rest(m, mcp) * rotZ(-a[spreadDof(f)]) *
                 flex(m, mcp, a[bendDofAtJoint(f, 0, order)]);
        chain(f);
    }

    if (m.handedness() == Handedness::Left) {
        // Mirror image in x; S * M * S keeps every joint frame right-handed.
        const glm::mat4 s = glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1));
        for (int j = 0; j < kJointCount; ++j) {
            const Digit d = jointDef(j).digit;
            if (d == Digit::Wrist || (digits & bit(d)))
                w[static_cast<std::size_t>(j)] = s * w[static_cast<std::size_t>(j)] * s;
        }
    }
}

} // namespace

JointTransforms forwardKinematics(const HandModel& m, const JointAngles& a) {
    JointTransforms w;
    solve(m, a, ~0u, w, false);
    return w;
}

void updateForwardKinematics(const HandModel& model, const JointAngles& angles, unsigned digits,
                             JointTransforms& world) {
    // A right hand's world holds the wrist as solved (a left hand's holds its mirror image,
    // and the chains hang from the unmirrored one).
    solve(model, angles, digits, world, model.handedness() == Handedness::Right);
}

JointTransforms forwardKinematics(const HandModel& model, const PoseVector& pose,
                                  const Profile& profile) {
    return forwardKinematics(model, toAngles(pose, profile));
}

} // namespace hc

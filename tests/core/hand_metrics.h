#pragma once
// Joint-geometry measurements of a posed hand, shared by the handshape tests: which digits
// are extended or curled, which tips touch, where the thumb is, how the hand is turned.

#include "kinematics.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>

namespace hc::test {

// Digit numbering of the shape tests: 0..3 = index..little, 4 = thumb.
enum Digit5 { Index, Middle, Ring, Little, Thumb };

inline int baseJoint(int d) {
    return d == Thumb ? idx(JointId::ThumbCmc) : idx(JointId::IndexMcp) + 4 * d;
}
inline int tipJoint(int d) {
    return baseJoint(d) + 3;
}

// A posed hand: joint positions in the wrist frame (mm), so wrist turns do not matter, plus
// directions in the world frame for orientation checks.
class PosedHand {
public:
    explicit PosedHand(const PoseVector& pose, const HandModel& model = HandModel::standard())
        : m_model(model), m_frames(forwardKinematics(model, pose)),
          m_toWrist(glm::inverse(m_frames[static_cast<std::size_t>(idx(JointId::Wrist))])) {}

    glm::vec3 at(int joint) const {
        return glm::vec3(m_toWrist * m_frames[static_cast<std::size_t>(joint)][3]);
    }
    glm::vec3 at(JointId j) const { return at(idx(j)); }
    glm::vec3 tip(int d) const { return at(tipJoint(d)); }
    glm::vec3 base(int d) const { return at(baseJoint(d)); }
    const HandModel& model() const { return m_model; }

    // Chord from the digit's base to its tip over the sum of its bone lengths: 1 = straight.
    float straightness(int d) const {
        float length = 0;
        for (int k = 1; k <= 3; ++k)
            length += m_model.boneLength(baseJoint(d) + k);
        return glm::length(tip(d) - base(d)) / length;
    }
    float tipDistance(int a, int b) const { return glm::length(tip(a) - tip(b)); }
    // Distance from the thumb tip to the nearest point of finger d's three bones.
    float thumbTipToFinger(int d) const {
        float best = 1e9f;
        for (int k = 0; k < 3; ++k)
            best =
                std::min(best, segment(tip(Thumb), at(baseJoint(d) + k), at(baseJoint(d) + k + 1)));
        return best;
    }
    // Distance from the thumb tip to the middle and distal phalanges of finger d.
    float thumbTipToFingerEnd(int d) const {
        const int mcp = baseJoint(d);
        return std::min(segment(tip(Thumb), at(mcp + 1), at(mcp + 2)),
                        segment(tip(Thumb), at(mcp + 2), at(mcp + 3)));
    }
    // Angle (degrees) between the base-to-tip chords of two digits (thumb from its CMC).
    float chordAngleBetween(int a, int b) const {
        return angle(tip(a) - base(a), tip(b) - base(b));
    }
    // Base-to-tip direction of a digit (wrist frame); for the thumb from its MCP, the part a
    // viewer sees sticking out (the CMC sits deep in the palm).
    glm::vec3 direction(int d) const {
        const glm::vec3 from = d == Thumb ? at(JointId::ThumbMcp) : base(d);
        return glm::normalize(tip(d) - from);
    }
    float angleBetween(int a, int b) const { return angle(direction(a), direction(b)); }
    // Base-to-tip direction of a digit in the world (scene) frame: +y up, +z to the viewer.
    glm::vec3 worldDirection(int d) const {
        const glm::vec3 from = d == Thumb ? world(idx(JointId::ThumbMcp)) : world(baseJoint(d));
        return glm::normalize(world(tipJoint(d)) - from);
    }
    // Direction the palm faces in the world frame.
    glm::vec3 worldPalmNormal() const {
        return glm::normalize(
            glm::vec3(m_frames[static_cast<std::size_t>(idx(JointId::Wrist))][2]));
    }
    // Bend (degrees) at joint `level` (0 = the knuckle) of finger d: the angle between its
    // bones, the knuckle measured against the finger's neutral direction.
    float bendAt(int d, int level) const {
        const int j = baseJoint(d) + level;
        if (level == 0) {
            const PosedHand neutral(PoseVector{}, m_model);
            return angle(at(j + 1) - at(j), neutral.at(j + 1) - neutral.at(j));
        }
        return angle(at(j) - at(j - 1), at(j + 1) - at(j));
    }
    float knuckleBend(int d) const { return bendAt(d, 0); }

    static float angle(glm::vec3 a, glm::vec3 b) {
        const float c = glm::dot(glm::normalize(a), glm::normalize(b));
        return glm::degrees(std::acos(std::clamp(c, -1.0f, 1.0f)));
    }

private:
    glm::vec3 world(int joint) const {
        return glm::vec3(m_frames[static_cast<std::size_t>(joint)][3]);
    }
    static float segment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
        const glm::vec3 ab = b - a;
        const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
        return glm::length(p - (a + t * ab));
    }
    HandModel m_model;
    JointTransforms m_frames{};
    glm::mat4 m_toWrist{1};
};

// Every digit listed is at least `threshold` straight (see PosedHand::straightness).
inline void expectStraighterThan(const PosedHand& h, std::initializer_list<int> digits,
                                 float threshold) {
    for (int d : digits)
        EXPECT_GT(h.straightness(d), threshold) << "digit " << d;
}
// Every digit listed is curled to below `threshold` straightness.
inline void expectMoreCurledThan(const PosedHand& h, std::initializer_list<int> digits,
                                 float threshold) {
    for (int d : digits)
        EXPECT_LT(h.straightness(d), threshold) << "digit " << d;
}

} // namespace hc::test

#pragma once
// Joint-geometry measurements of a posed hand: which digits are extended or curled, which tips
// touch, where the thumb is, how the hand is turned. Shared by the handshape tests
// (tests/core/hand_metrics.h) and the hand-model tuner (tools/tune/).

#include "kinematics.h"

#include <glm/glm.hpp>

namespace hc {

/// A posed hand: joint positions in the wrist frame (mm), so wrist turns do not matter, plus
/// directions in the world frame for orientation checks.
class PosedHand {
public:
    explicit PosedHand(const PoseVector& pose, const HandModel& model = HandModel::standard());

    /// Position of a joint in the wrist frame.
    glm::vec3 at(JointId j) const;
    glm::vec3 at(int joint) const { return at(JointId(joint)); }
    /// Fingertip (thumb tip) and base joint (finger MCP, thumb CMC) of a digit.
    glm::vec3 tip(Digit d) const { return at(digitJoints(d).tip); }
    glm::vec3 base(Digit d) const { return at(digitJoints(d).base); }
    const HandModel& model() const { return m_model; }

    /// Chord from the digit's base to its tip over the sum of its bone lengths: 1 = straight.
    float straightness(Digit d) const;
    /// Distance between two digits' tips (mm).
    float tipDistance(Digit a, Digit b) const { return glm::length(tip(a) - tip(b)); }
    /// Distance from the thumb tip to the nearest point of finger d's three bones.
    float thumbTipToFinger(Digit d) const;
    /// Distance from the thumb tip to the middle and distal phalanges of finger d.
    float thumbTipToFingerEnd(Digit d) const;
    /// Distance from the tip of digit d to the nearest point of the thumb's two phalanges.
    float tipToThumb(Digit d) const;
    /// Skin gap (mm) between the middle and distal phalanges of two digits: the distance
    /// between their bone segments less both bone radii; negative where the skins overlap.
    float skinGap(Digit a, Digit b) const;
    /// Angle (degrees) between the base-to-tip chords of two digits (thumb from its CMC).
    float chordAngleBetween(Digit a, Digit b) const;
    /// Base-to-tip direction of a digit (wrist frame); for the thumb from its MCP, the part a
    /// viewer sees sticking out (the CMC sits deep in the palm).
    glm::vec3 direction(Digit d) const;
    float angleBetween(Digit a, Digit b) const { return angle(direction(a), direction(b)); }
    /// Base-to-tip direction of a digit in the world (scene) frame: +y up, +z to the viewer.
    glm::vec3 worldDirection(Digit d) const;
    /// Direction the palm faces in the world frame.
    glm::vec3 worldPalmNormal() const;
    /// Bend (degrees) at joint `level` (0 = the knuckle) of digit d: the angle between its
    /// bones, the base joint measured against the digit's neutral direction.
    float bendAt(Digit d, int level) const;
    float knuckleBend(Digit d) const { return bendAt(d, 0); }

    /// Angle between two vectors in degrees.
    static float angle(glm::vec3 a, glm::vec3 b);

private:
    glm::vec3 world(JointId j) const;
    HandModel m_model;
    JointTransforms m_frames{};
    glm::mat4 m_toWrist{1};
};

} // namespace hc

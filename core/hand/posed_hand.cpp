#include "posed_hand.h"

#include "collision.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace hc {
namespace {

// Distance from p to the segment ab.
float segmentDistance(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
    const glm::vec3 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::length(p - (a + t * ab));
}

} // namespace

PosedHand::PosedHand(const PoseVector& pose, const HandModel& model)
    : m_model(model), m_frames(forwardKinematics(model, pose)),
      m_toWrist(glm::inverse(m_frames[static_cast<std::size_t>(idx(JointId::Wrist))])) {}

glm::vec3 PosedHand::at(JointId j) const {
    return glm::vec3(m_toWrist * m_frames[static_cast<std::size_t>(idx(j))][3]);
}

glm::vec3 PosedHand::world(JointId j) const {
    return glm::vec3(m_frames[static_cast<std::size_t>(idx(j))][3]);
}

float PosedHand::straightness(Digit d) const {
    const DigitJoints j = digitJoints(d);
    float length = 0;
    for (int level = 1; level <= kBendLevels; ++level)
        length += m_model.boneLength(idx(j.at(level)));
    return glm::length(tip(d) - base(d)) / length;
}

float PosedHand::thumbTipToFinger(Digit d) const {
    const DigitJoints j = digitJoints(d);
    float best = 1e9f;
    for (int level = 0; level < kBendLevels; ++level)
        best = std::min(best,
                        segmentDistance(tip(Digit::Thumb), at(j.at(level)), at(j.at(level + 1))));
    return best;
}

float PosedHand::thumbTipToFingerEnd(Digit d) const {
    const DigitJoints j = digitJoints(d);
    return std::min(segmentDistance(tip(Digit::Thumb), at(j.mid), at(j.end)),
                    segmentDistance(tip(Digit::Thumb), at(j.end), at(j.tip)));
}

float PosedHand::tipToThumb(Digit d) const {
    const DigitJoints t = digitJoints(Digit::Thumb);
    return std::min(segmentDistance(tip(d), at(t.mid), at(t.end)),
                    segmentDistance(tip(d), at(t.end), at(t.tip)));
}

float PosedHand::skinGap(Digit a, Digit b) const {
    const DigitJoints ja = digitJoints(a), jb = digitJoints(b);
    float best = 1e9f;
    for (int la = 1; la < kBendLevels; ++la)
        for (int lb = 1; lb < kBendLevels; ++lb) {
            const float between = hc::segmentDistance(at(ja.at(la)), at(ja.at(la + 1)),
                                                      at(jb.at(lb)), at(jb.at(lb + 1)));
            best = std::min(best, between - m_model.boneRadius(idx(ja.at(la + 1))) -
                                      m_model.boneRadius(idx(jb.at(lb + 1))));
        }
    return best;
}

float PosedHand::chordAngleBetween(Digit a, Digit b) const {
    return angle(tip(a) - base(a), tip(b) - base(b));
}

glm::vec3 PosedHand::direction(Digit d) const {
    const glm::vec3 from = d == Digit::Thumb ? at(digitJoints(d).mid) : base(d);
    return glm::normalize(tip(d) - from);
}

glm::vec3 PosedHand::worldDirection(Digit d) const {
    const DigitJoints j = digitJoints(d);
    const glm::vec3 from = d == Digit::Thumb ? world(j.mid) : world(j.base);
    return glm::normalize(world(j.tip) - from);
}

glm::vec3 PosedHand::worldPalmNormal() const {
    return glm::normalize(glm::vec3(m_frames[static_cast<std::size_t>(idx(JointId::Wrist))][2]));
}

float PosedHand::bendAt(Digit d, int level) const {
    const DigitJoints j = digitJoints(d);
    const JointId joint = j.at(level);
    const JointId next = j.at(level + 1);
    if (level == 0) {
        const PosedHand neutral(PoseVector{}, m_model);
        return angle(at(next) - at(joint), neutral.at(next) - neutral.at(joint));
    }
    return angle(at(joint) - at(j.at(level - 1)), at(next) - at(joint));
}

float PosedHand::angle(glm::vec3 a, glm::vec3 b) {
    const float c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(c, -1.0f, 1.0f)));
}

} // namespace hc

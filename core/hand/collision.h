#pragma once
// A collision measure for the posed hand: one capsule per bone (the phalanges of every digit,
// the thumb's metacarpal, and the four finger metacarpals standing for the palm), and
// how deep any two capsules that are not neighbours in the skeleton go into each other.
//
// Capsules of a real hand touch at rest (neighbouring knuckles, the thenar pad against the
// palm), and soft tissue gives a little where fingers press together, so the measure reports
// the depth *beyond* what the same pair has in the neutral pose: 0 for the neutral pose, and
// for a fist only the squeeze of pads against the palm.

#include "kinematics.h"

#include <string>
#include <vector>

namespace hc {

/// One bone as a capsule (world frame, mm): the segment from the parent joint to `joint`.
struct BoneCapsule {
    JointId joint;  ///< the joint at the bone's far end (the bone ends there)
    glm::vec3 a, b; ///< segment ends, parent side first
    float radius = 0;
};

/// The capsules of a posed hand, in a fixed order (the same for every pose of a model).
std::vector<BoneCapsule> boneCapsules(const HandModel& model, const JointTransforms& pose);

/// The deepest interpenetration of a pose.
struct Interpenetration {
    float depth = 0;          ///< mm beyond the same pair's overlap in the neutral pose
    JointId first = JointId::Wrist, second = JointId::Wrist; ///< the two bones (by end joint)
    /// "index PIP-DIP into middle MCP-PIP by 3.2 mm" (empty when depth is 0).
    std::string describe() const;
};

/// Measures poses of one model against its neutral pose.
class CollisionMeasure {
public:
    explicit CollisionMeasure(const HandModel& model);
    /// The deepest pair of a pose (depth 0 when nothing goes deeper than at rest).
    Interpenetration worst(const JointTransforms& pose) const;
    Interpenetration worst(const JointAngles& angles) const;
    const HandModel& model() const { return m_model; }

private:
    struct Pair {
        int i, j;         ///< indices into boneCapsules()
        float restDepth;  ///< overlap in the neutral pose (>= 0)
    };
    HandModel m_model;
    std::vector<Pair> m_pairs;
};

/// Shortest distance between segments [p0,p1] and [q0,q1].
float segmentDistance(glm::vec3 p0, glm::vec3 p1, glm::vec3 q0, glm::vec3 q1);

} // namespace hc

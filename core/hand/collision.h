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

#include <array>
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
    /// worst(pose) where it goes deeper than `floor`: then the same result to the bit; else some
    /// depth no deeper than `floor` (pairs that cannot reach beyond it are never measured). For
    /// searches that only care about what goes deeper than a bound.
    Interpenetration worst(const JointTransforms& pose, float floor) const;
    Interpenetration worst(const JointAngles& angles, float floor) const;
    /// The deepest digit bone into the drawn forearm (forearmCapsule()), beyond the same pair's
    /// overlap in the neutral pose (`first` is JointId::Forearm). The bones that start at the
    /// wrist (the metacarpals) are its neighbours and not measured.
    Interpenetration forearm(const JointTransforms& pose) const;
    const HandModel& model() const { return m_model; }

    class Run;

private:
    struct Bone {
        JointId joint;
        int parent;       ///< joint index of the bone's start
        float radius;
        bool endsAtSkin;  ///< a tip: the capsule's cap ends at the joint
        int digit;        ///< the Digit that carries it
    };
    struct Pair {
        int i, j;         ///< indices into boneCapsules()
        float restDepth;  ///< overlap in the neutral pose (>= 0)
        float reach;      ///< radii - restDepth, and some slack: what matters is closer
        int order;        ///< place in the order of measuring: of equally deep, the first wins
    };
    // The pairs of bones of two digits (or within one), and the furthest any of them reaches.
    struct Block {
        int first, second; ///< the digits
        std::size_t begin, end;
        float reach;
    };
    // A bone's capsule in a pose, with what bounds its distance to others cheaply.
    struct Bounded {
        BoneCapsule capsule;
        glm::vec3 lo, hi, centre; ///< the segment's bounding box; its midpoint
        float half = 0;           ///< half its length
    };
    // The bounding box of each digit's bones.
    struct Boxes {
        std::array<glm::vec3, kDigitCount> lo, hi;
    };
    // The deepest of some pairs (order -1: none deeper than 0).
    struct Deepest {
        float depth = 0;
        int order = -1;       ///< the pair's Pair::order
        std::size_t pair = 0; ///< index into m_pairs
        bool deeperThan(const Deepest& o) const {
            return order >= 0 && (o.order < 0 || depth > o.depth ||
                                  (depth == o.depth && order < o.order));
        }
    };
    Bounded bounded(std::size_t bone, const JointTransforms& pose) const;
    void box(int digit, const Bounded* bones, Boxes& boxes) const;
    // The deepest pair of the blocks (indices into m_blocks), exact when deeper than `floor`,
    // else no deeper.
    Deepest deepest(const std::vector<int>& blocks, const Bounded* bones, const Boxes& boxes,
                    float floor) const;
    Interpenetration result(const Deepest& d) const;

    // What a Run of poses with some digits moving measures again at every pose.
    struct Moving {
        std::vector<int> digits, bones, blocks, stillBlocks;
    };

    HandModel m_model;
    std::vector<Bone> m_bones;
    std::array<std::vector<int>, kDigitCount> m_digitBones;
    std::vector<Pair> m_pairs; ///< block by block
    std::vector<Block> m_blocks;
    std::vector<int> m_allBlocks;
    std::array<Moving, 1u << kDigitCount> m_moving; ///< by the set of moving digits
    std::vector<float> m_forearmRest; ///< each bone's overlap with the forearm at neutral (-1: not measured)
};

/// CollisionMeasure::worst(pose, floor) for a run of poses that agree, bit for bit, on the wrist
/// and on every digit outside `moving` (bit per Digit, thumb = bit 0), as the samples along a
/// straight move in which those digits stay put: the still bones' capsules, and the deepest
/// pair among them, are worked out at the first pose only (the pair again only for a lower
/// floor than that pose's).
class CollisionMeasure::Run {
public:
    Run(const CollisionMeasure& measure, unsigned moving);
    /// measure.worst(pose, floor), to the bit.
    Interpenetration worst(const JointTransforms& pose, float floor);

private:
    const CollisionMeasure* m_measure;
    const Moving* m_moving;
    std::array<Bounded, kJointCount> m_bones;
    Boxes m_boxes;
    bool m_started = false;
    Deepest m_still;          // the deepest still pair, exact when deeper than m_stillFloor
    float m_stillFloor = 0;
};

/// The drawn forearm as a capsule (world, mm): its axis from 30 mm below the wrist joint (the
/// skin's blend with the hand lies above) to its far end, the radius the flattened forearm's
/// half-thickness at the wrist (the side the curled digits come from).
BoneCapsule forearmCapsule(const HandModel& model, const JointTransforms& pose);

/// Shortest distance between segments [p0,p1] and [q0,q1].
float segmentDistance(glm::vec3 p0, glm::vec3 p1, glm::vec3 q0, glm::vec3 q1);

} // namespace hc

// The collision measure's shortcuts (core/hand/collision.h, core/hand/kinematics.h) give the
// floats of the plain computation: pairs passed over by their bounds, a floor below which
// depths need not be exact, a run of poses in which some digits stay put, and forward
// kinematics solved for a few digits only. Checked on seeded random poses (within the joint
// limits, and far beyond them, where fingers go through each other) against a brute-force
// measure written here from the public capsules.
#include "collision.h"

#include "joint_limits.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace hc {
namespace {

// Every pair of bones that are not neighbours, in boneCapsules() order, each measured beyond
// its overlap in the neutral pose; the first of the deepest wins.
class BruteForce {
public:
    explicit BruteForce(const HandModel& model) : m_model(model) {
        const auto rest = boneCapsules(model, forwardKinematics(model, JointAngles{}));
        for (std::size_t i = 0; i < rest.size(); ++i)
            for (std::size_t j = i + 1; j < rest.size(); ++j)
                if (!neighbours(rest[i].joint, rest[j].joint))
                    m_pairs.push_back({i, j, std::max(0.0f, overlap(rest[i], rest[j]))});
    }
    Interpenetration worst(const JointTransforms& pose) const {
        const auto caps = boneCapsules(m_model, pose);
        Interpenetration out;
        for (const Pair& p : m_pairs) {
            const float depth = overlap(caps[p.i], caps[p.j]) - p.rest;
            if (depth > out.depth)
                out = {depth, caps[p.i].joint, caps[p.j].joint};
        }
        return out;
    }

private:
    struct Pair {
        std::size_t i, j;
        float rest;
    };
    static float overlap(const BoneCapsule& a, const BoneCapsule& b) {
        return a.radius + b.radius - segmentDistance(a.a, a.b, b.a, b.b);
    }
    static bool palm(JointId j) {
        for (Digit d : kFingers)
            if (digitJoints(d).base == j)
                return true;
        return false;
    }
    // Bones that share a joint; the palm's metacarpals; the thumb's metacarpal on the palm.
    static bool neighbours(JointId a, JointId b) {
        const int pa = jointDef(idx(a)).parent, pb = jointDef(idx(b)).parent;
        if (pa == idx(b) || pb == idx(a) || pa == pb || (palm(a) && palm(b)))
            return true;
        const JointId thumb = digitJoints(Digit::Thumb).mid;
        return (palm(a) && b == thumb) || (palm(b) && a == thumb);
    }

    HandModel m_model;
    std::vector<Pair> m_pairs;
};

bool same(const Interpenetration& a, const Interpenetration& b) {
    return std::memcmp(&a.depth, &b.depth, sizeof a.depth) == 0 && a.first == b.first &&
           a.second == b.second;
}

JointAngles randomAngles(std::mt19937& rng, const HandModel& model, bool withinLimits) {
    std::uniform_real_distribution<double> angle(-40, 110), shift(-20, 20);
    JointAngles a{};
    for (int d = 0; d < kDofCount; ++d)
        a[d] = isTranslation(d) ? shift(rng) : angle(rng);
    return withinLimits ? clampToLimits(a, model.bendOrder()) : a;
}

std::vector<HandModel> hands() {
    HandModel left = HandModel::standard();
    left.setHandedness(Handedness::Left);
    return {HandModel::standard(), left};
}

TEST(CollisionShortcuts, TheDeepestPairIsTheBruteForceOneToTheBit) {
    for (const HandModel& model : hands()) {
        const CollisionMeasure measure(model);
        const BruteForce reference(model);
        std::mt19937 rng(7);
        int deep = 0;
        for (int n = 0; n < 4000; ++n) {
            const JointAngles a = randomAngles(rng, model, n % 2 == 0);
            const JointTransforms pose = forwardKinematics(model, a);
            const Interpenetration expected = reference.worst(pose);
            deep += expected.depth > 0;
            ASSERT_TRUE(same(measure.worst(pose), expected)) << n;
            for (float floor : {0.5f, 3.0f, 10.0f}) {
                const Interpenetration above = measure.worst(pose, floor);
                if (expected.depth > floor)
                    ASSERT_TRUE(same(above, expected)) << n << " above " << floor;
                else
                    ASSERT_LE(above.depth, floor) << n;
            }
        }
        EXPECT_GT(deep, 1000); // the poses do collide
    }
}

TEST(CollisionShortcuts, SolvingSomeDigitsGivesTheWholeSolution) {
    for (const HandModel& model : hands()) {
        std::mt19937 rng(11);
        for (int n = 0; n < 500; ++n) {
            const JointAngles before = randomAngles(rng, model, true);
            JointAngles after = randomAngles(rng, model, true);
            const unsigned digits = static_cast<unsigned>(n) % 32;
            // the wrist and the other digits as before
            for (int d = 0; d < kDofCount; ++d) {
                const Digit digit = dofInfo(d).digit;
                if (digit == Digit::Wrist || !((digits >> static_cast<unsigned>(digit)) & 1u))
                    after[d] = before[d];
            }
            JointTransforms world = forwardKinematics(model, before);
            updateForwardKinematics(model, after, digits, world);
            const JointTransforms whole = forwardKinematics(model, after);
            ASSERT_EQ(std::memcmp(&world, &whole, sizeof world), 0) << n;
        }
    }
}

TEST(CollisionShortcuts, ARunOfPosesWithStillDigitsMeasuresEachAsAWhole) {
    for (const HandModel& model : hands()) {
        const CollisionMeasure measure(model);
        std::mt19937 rng(13);
        for (int n = 0; n < 300; ++n) {
            // a straight move of the digits in `moving` (the wrist too when all move)
            const unsigned moving = static_cast<unsigned>(n) % 32;
            const JointAngles from = randomAngles(rng, model, n % 3 != 0);
            JointAngles to = randomAngles(rng, model, n % 3 != 0);
            for (int d = 0; d < kDofCount; ++d) {
                const Digit digit = dofInfo(d).digit;
                const bool moves = digit == Digit::Wrist
                                       ? moving == 31
                                       : ((moving >> static_cast<unsigned>(digit)) & 1u) != 0;
                if (!moves)
                    to[d] = from[d];
            }
            CollisionMeasure::Run run(measure, moving);
            JointTransforms world{};
            float floor = 0;
            for (int k = 0; k <= 12; ++k) {
                JointAngles at{};
                for (int d = 0; d < kDofCount; ++d)
                    at[d] = from[d] + k / 12.0 * (to[d] - from[d]);
                if (k == 0 || moving == 31)
                    world = forwardKinematics(model, at);
                else
                    updateForwardKinematics(model, at, moving, world);
                // the floor rises and falls as a search's would
                floor = k % 5 == 4 ? 0.0f : floor + 1.5f;
                const Interpenetration expected = measure.worst(world);
                const Interpenetration got = run.worst(world, floor);
                if (expected.depth > floor)
                    ASSERT_TRUE(same(got, expected)) << n << " sample " << k;
                else
                    ASSERT_LE(got.depth, floor) << n << " sample " << k;
            }
        }
    }
}

} // namespace
} // namespace hc

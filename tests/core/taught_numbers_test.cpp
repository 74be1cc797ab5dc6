// The taught numbers (db/seed/numbers.tsv) that were corrected for this hand must produce their
// ASL shapes on the default hand. As in fingerspelling_geometry_test.cpp, every check is on
// forward-kinematics joint positions in the wrist frame (+x thumb side, +y toward the fingers,
// +z out of the palm), never on the code text; orientations are checked in the world frame.

#include "hand_metrics.h"
#include "seed_codes.h"
#include "motion.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace hc {
namespace {

using namespace test;

// Every key of a number: one for a static code, each keyframe for an animation.
std::vector<PoseVector> numberKeys(const std::string& name) {
    static const std::map<std::string, std::string> codes = readSeedCodes("numbers.tsv");
    const auto it = codes.find(name);
    if (it == codes.end()) {
        ADD_FAILURE() << "no entry " << name << " in numbers.tsv";
        return {PoseVector{}};
    }
    auto motion = parseMotion(it->second);
    EXPECT_TRUE(motion.ok()) << name << ": " << (motion.ok() ? "" : motion.error().describe());
    if (!motion.ok())
        return {PoseVector{}};
    if (!motion.value().isAnimation())
        return {motion.value().pose()};
    std::vector<PoseVector> keys;
    for (const Keyframe& k : motion.value().animation().keys())
        keys.push_back(k.pose);
    if (keys.empty())
        keys.push_back(PoseVector{});
    return keys;
}

PosedHand numberHand(const std::string& name) {
    return PosedHand(numberKeys(name).front());
}

// Straightness thresholds as in fingerspelling_geometry_test.cpp: extended from 0.9 of the
// digit's length, curled below 0.6 (a fist measures 0.38-0.47 on this hand).
constexpr float kExtended = 0.9f;
constexpr float kCurled = 0.6f;

TEST(TaughtNumber, ZeroClosesTheFingertipsOnTheThumbRoundAHole) {
    const PosedHand h = numberHand("Zero");
    // Index and middle pads meet the thumb pad (tip points of touching pads are 8-20 mm apart).
    EXPECT_LT(h.tipDistance(Thumb, Index), 15.0f);
    EXPECT_LT(h.tipDistance(Thumb, Middle), 15.0f);
    EXPECT_LT(h.tipDistance(Thumb, Ring), 25.0f);
    EXPECT_LT(h.tipDistance(Thumb, Pinky), 35.0f); // shorter, a step behind
    for (Digit d : {Index, Middle, Ring, Pinky}) {
        EXPECT_LT(h.straightness(d), 0.85f) << "digit " << d; // curved round, not a flat pinch
        EXPECT_GT(h.straightness(d), 0.5f) << "digit " << d;  // nor a fist
    }
    EXPECT_GT(h.straightness(Thumb), 0.75f); // the thumb curves up, it does not fold in
    // The hole: the index's middle joint arches well away from the thumb's.
    EXPECT_GT(glm::length(h.at(JointId::IndexPip) - h.at(JointId::ThumbIp)), 35.0f);
    EXPECT_GT(std::abs(h.worldPalmNormal().x), 0.9f); // turned so the O is seen from the side
}

TEST(TaughtNumber, TenIsTheFistWithTheThumbStraightUp) {
    for (const PoseVector& key : numberKeys("Ten")) {
        const PosedHand h(key);
        expectMoreCurledThan(h, {Index, Middle, Ring, Pinky}, kCurled);
        expectStraighterThan(h, {Thumb}, kExtended);
        EXPECT_LT(PosedHand::angle(h.direction(Thumb), {0, 1, 0}), 20.0f); // straight up
        EXPECT_GT(h.tip(Thumb).y, h.base(Index).y + 10.0f); // above the index knuckle
        EXPECT_GT(h.tip(Thumb).x, h.base(Index).x);         // beside the fist, not across it
    }
}

TEST(TaughtNumber, TenShakesByRollingTheWristBackAndForth) {
    const std::vector<PoseVector> keys = numberKeys("Ten");
    ASSERT_GE(keys.size(), 3u);
    ASSERT_LE(keys.size(), 5u);
    const int u = dofIndex('u');
    int turns = 0;
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        const int before = keys[i][u] - keys[i - 1][u];
        const int after = keys[i + 1][u] - keys[i][u];
        if (before != 0 && after != 0 && (before > 0) != (after > 0))
            ++turns; // the roll changes direction here
    }
    EXPECT_GE(turns, 1);
    for (const PoseVector& key : keys) { // only the roll moves: the hand shape is held
        for (int d = 0; d < kDofCount; ++d) {
            if (d != u) {
                EXPECT_EQ(key[d], keys.front()[d]) << "DOF " << char('a' + d);
            }
        }
    }
}

TEST(TaughtNumber, TenShowsTheUprightFistWhereOneKeyStandsForIt) {
    // Contact sheets and lists show an animation by its representative key: for Ten that must
    // be the A hand upright, palm to the viewer, not a rolled key.
    static const std::map<std::string, std::string> codes = readSeedCodes("numbers.tsv");
    auto motion = parseMotion(codes.at("Ten"));
    ASSERT_TRUE(motion.ok());
    ASSERT_TRUE(motion.value().isAnimation());
    const PosedHand h(representativePose(motion.value().animation()));
    EXPECT_LT(PosedHand::angle(h.worldDirection(Thumb), {0, 1, 0}), 20.0f);
    EXPECT_GT(h.worldPalmNormal().z, 0.95f);
}

TEST(TaughtNumber, FourSpreadsStraightFingersWithTheThumbOnThePalm) {
    const PosedHand h = numberHand("Four");
    expectStraighterThan(h, {Index, Middle, Ring, Pinky}, 0.95f);
    for (Digit d : {Index, Middle, Ring})
        EXPECT_GT(h.angleBetween(d, nextFinger(d)), 5.0f) << "digit " << d; // apart
    const glm::vec3 t = h.tip(Thumb);
    // On the palm, not held out in front: the palm's skin is ~10 mm in front of the metacarpal
    // axes (z = 0) and the tip point ends the thumb's ~10 mm thick pad, so a tip resting on
    // the palm sits at z ~20; 24 allows the squeeze of static_collision_test.cpp, no more.
    EXPECT_LT(t.z, 24.0f);
    EXPECT_GT(t.z, 0.0f);                // on the palm side
    EXPECT_LT(t.x, h.base(Index).x);     // across the palm, between the index ...
    EXPECT_GT(t.x, h.base(Pinky).x);     // ... and the pinky bases
    EXPECT_LT(t.y, h.base(Middle).y);    // below the knuckles, on the palm
    EXPECT_LT(h.straightness(Thumb), kExtended); // folded
}

} // namespace
} // namespace hc

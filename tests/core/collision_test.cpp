// The capsule collision measure (core/hand/collision.h): zero at rest, large when a digit is
// driven through its neighbour or into the palm, independent of handedness and wrist motion.
#include "collision.h"
#include "code.h"

#include <gtest/gtest.h>

namespace hc {
namespace {

PoseVector pose(const char* code) {
    auto p = parseCode(code);
    EXPECT_TRUE(p) << code;
    return p ? *p : PoseVector{};
}

Interpenetration worstOf(const CollisionMeasure& m, const char* code) {
    return m.worst(forwardKinematics(m.model(), pose(code)));
}

TEST(SegmentDistance, MeasuresParallelCrossingAndEndPoints) {
    // given two parallel segments 3 mm apart
    EXPECT_NEAR(segmentDistance({0, 0, 0}, {10, 0, 0}, {0, 3, 0}, {10, 3, 0}), 3.0f, 1e-5f);
    // crossing segments (skew lines 2 mm apart in z)
    EXPECT_NEAR(segmentDistance({-5, 0, 0}, {5, 0, 0}, {0, -5, 2}, {0, 5, 2}), 2.0f, 1e-5f);
    // end point to end point when the closest points are outside both segments
    EXPECT_NEAR(segmentDistance({0, 0, 0}, {1, 0, 0}, {4, 4, 0}, {4, 8, 0}), 5.0f, 1e-5f);
    // a degenerate segment is a point
    EXPECT_NEAR(segmentDistance({0, 0, 0}, {0, 0, 0}, {-1, 2, 0}, {1, 2, 0}), 2.0f, 1e-5f);
}

TEST(Collision, NeutralPoseHasNoInterpenetration) {
    const CollisionMeasure m(HandModel::standard());
    const Interpenetration r = worstOf(m, "");
    EXPECT_EQ(r.depth, 0.0f);
    EXPECT_TRUE(r.describe().empty());
}

TEST(Collision, CapsulesCoverEveryPhalanxAndThePalm) {
    const HandModel model = HandModel::standard();
    const auto caps = boneCapsules(model, forwardKinematics(model, JointAngles{}));
    // the thumb's metacarpal and two phalanges, each finger's metacarpal and three phalanges
    EXPECT_EQ(caps.size(), 19u);
    for (const BoneCapsule& c : caps) {
        EXPECT_GT(c.radius, 5.0f);
        EXPECT_GT(glm::length(c.b - c.a), 5.0f);
    }
}

TEST(Collision, IndexDrivenIntoTheMiddleFingerIsReported) {
    const CollisionMeasure m(HandModel::standard());
    // H turns the index toward the middle finger; 8 steps = 40 degrees is far past touching.
    const Interpenetration r = worstOf(m, "H8");
    EXPECT_GT(r.depth, 8.0f);
    const std::string text = r.describe();
    EXPECT_NE(text.find("index"), std::string::npos) << text;
    EXPECT_NE(text.find("middle"), std::string::npos) << text;
}

TEST(Collision, FingersSpreadApartDoNotTouch) {
    const CollisionMeasure m(HandModel::standard());
    EXPECT_EQ(worstOf(m, "Ah2PT3").depth, 0.0f); // the paper's Five spreads them further
}

TEST(Collision, WristMotionAndHandednessDoNotChangeTheMeasure) {
    HandModel left = HandModel::standard();
    left.setHandedness(Handedness::Left);
    const CollisionMeasure right(HandModel::standard());
    const CollisionMeasure mirrored(left);
    for (const char* code : {"H8", "e9f9g9", "a6C2D6e7f10g9i7j10k9"}) {
        const float base = worstOf(right, code).depth;
        EXPECT_NEAR(worstOf(mirrored, code).depth, base, 1e-3f) << code;
        const std::string moved = std::string(code) + "u3V2w2x5y3Z4";
        EXPECT_NEAR(worstOf(right, moved.c_str()).depth, base, 1e-3f) << code;
    }
}

TEST(Collision, AFingerCurledThroughThePalmIsReported) {
    const CollisionMeasure m(HandModel::standard());
    // Bends far past the anatomical range drive the index tip through the palm.
    const Interpenetration r = worstOf(m, "e12f14g12");
    EXPECT_GT(r.depth, 5.0f) << r.describe();
}

} // namespace
} // namespace hc

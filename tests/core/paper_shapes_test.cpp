// The paper's codes (docs/spec.md §3) must produce their named handshapes on the default hand.
// Every check is on forward-kinematics joint geometry in the wrist frame (so the wrist turns
// in some codes do not matter), never on the code text. Thresholds are explained where they
// are set; docs/handmodel.md lists the measured values and which shapes are approximate.

#include "code.h"
#include "hand_metrics.h"
#include "kinematics.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace hc {
namespace {

using namespace test;

// A posed hand from code text.
class Hand : public PosedHand {
public:
    explicit Hand(std::string_view code, const HandModel& model = HandModel::standard())
        : PosedHand(parsed(code), model) {}

private:
    static PoseVector parsed(std::string_view code) {
        auto pose = parseCode(code);
        EXPECT_TRUE(pose.ok()) << code;
        return pose.ok() ? pose.value() : neutralPose();
    }
};

// Fingertip pulps are ~7-10 mm in radius and the tip joints sit at the end of the pulp, so
// two pads touching put the tip points 8-20 mm apart; 20 mm is "touching".
constexpr float kTouch = 20.0f;
// A finger reads as extended when its chord is at least 95% of its length (about 25° of total
// bend); as curled into the palm below 65%.
constexpr float kExtended = 0.95f;
constexpr float kCurled = 0.65f;

void expectExtended(const Hand& h, std::initializer_list<Digit> digits) {
    expectStraighterThan(h, digits, kExtended);
}
void expectCurled(const Hand& h, std::initializer_list<Digit> digits) {
    expectMoreCurledThan(h, digits, kCurled);
}

// ---- Table 2: numbers ----

TEST(Table2, ZeroCurvesTheFingersTowardTheThumbTip) {
    const Hand h("ac2e2f4g3i4j5k2lm3n4o2p2q2r2s2t2U4");
    const Hand n("");
    // Approximate O: the thumb code barely flexes the thumb, so the index cannot reach it
    // (docs/handmodel.md); the fingers must still curve and close a quarter of the gap.
    for (Digit d : {Index, Middle}) // 90-110° of total bend
        EXPECT_LT(h.straightness(d), 0.92f) << d;
    for (Digit d : {Ring, Pinky}) // only two steps per joint: a gentle curve
        EXPECT_LT(h.straightness(d), 0.98f) << d;
    EXPECT_LT(h.tipDistance(Thumb, Index), 0.75f * n.tipDistance(Thumb, Index));
    EXPECT_GT(h.tip(Index).z, 25.0f); // the curve is in front of the palm
}

TEST(Table2, OneExtendsTheIndexAndTheThumbHoldsTheCurledMiddle) {
    const Hand h("a3b2c2D2i4j10k5m6n9o6pq6r8s6");
    expectExtended(h, {Index});
    expectCurled(h, {Middle, Ring, Pinky});
    // Thumb pad on the curled middle finger: radii 10 + 9 mm, plus 8 mm of slack.
    EXPECT_LT(h.thumbTipToFingerEnd(Middle), 27.0f);
}

TEST(Table2, TwoIsAVWithTheThumbOverTheCurledRing) {
    const Hand h("a3b3c3DhLm6n9o6pq6r8s6T");
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_GT(h.chordAngleBetween(Index, Middle), 12.0f); // h + L open the V by 10° beyond neutral
    EXPECT_LT(h.thumbTipToFingerEnd(Ring), 27.0f);
}

TEST(Table2, VictoryPoseIsAVWithTheThumbOverTheCurledRing) {
    auto raw = parseCode("SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahL");
    ASSERT_TRUE(raw.ok());
    const Hand h(compact(raw.value()));
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_GT(h.chordAngleBetween(Index, Middle), 12.0f);
    EXPECT_LT(h.thumbTipToFingerEnd(Ring), 27.0f);
}

TEST(Table2, ThreeExtendsThumbIndexAndMiddle) {
    const Hand h("hLm6n9o6pq6r8s6T");
    expectExtended(h, {Thumb, Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_GT(h.chordAngleBetween(Thumb, Index), 30.0f);
}

TEST(Table2, FourExtendsTheFingersWithTheThumbAcrossThePalm) {
    const Hand h("a3b4c2D2eT");
    expectExtended(h, {Index, Middle, Ring, Pinky});
    const glm::vec3 t = h.tip(Thumb);
    // Tip in front of the palm, across it between the middle and pinky knuckles. Approximate:
    // it lies at knuckle height (~9 mm above the ring knuckle) rather than on the palm.
    EXPECT_GT(t.z, 0.0f);
    EXPECT_LT(t.z, 40.0f);
    EXPECT_LT(t.y, h.at(JointId::RingMcp).y + 12.0f);
    EXPECT_LT(t.x, h.at(JointId::MiddleMcp).x + 5.0f);
    EXPECT_GT(t.x, h.at(JointId::PinkyMcp).x);
}

TEST(Table2, FiveSpreadsAllDigits) {
    const Hand h("Ah2PT3");
    const Hand n("");
    expectExtended(h, {Thumb, Index, Middle, Ring, Pinky});
    EXPECT_GT(h.chordAngleBetween(Index, Pinky), n.chordAngleBetween(Index, Pinky) + 20.0f);
    EXPECT_GT(h.chordAngleBetween(Thumb, Index), 35.0f);
}

TEST(Table2, SixThumbTipMeetsPinkyTip) {
    const Hand h("a3b5c3hq4r9s4t3");
    EXPECT_LT(h.tipDistance(Thumb, Pinky), kTouch);
    expectExtended(h, {Index, Middle, Ring});
}

TEST(Table2, SevenThumbTipMeetsRingFingerTip) {
    const Hand h("a3b5c3h2m3n11o3p");
    EXPECT_LT(h.tipDistance(Thumb, Ring), kTouch);
    expectExtended(h, {Index, Middle, Pinky});
}

TEST(Table2, EightThumbTipMeetsMiddleFingerTip) {
    const Hand h("a5b4c2dh2i4j10k4T2");
    EXPECT_LT(h.tipDistance(Thumb, Middle), kTouch);
    expectExtended(h, {Index, Ring, Pinky});
}

TEST(Table2, NineThumbTipMeetsIndexTipOthersUp) {
    const Hand h("a5b2ce7f8g2PT3");
    // Approximate (docs/handmodel.md): with a5b2c the thumb pad stops ~25 mm from the index
    // tip, i.e. on the index's distal pad rather than tip to tip.
    EXPECT_LT(h.tipDistance(Thumb, Index), kTouch + 7.0f);
    expectExtended(h, {Middle, Ring, Pinky});
}

TEST(Table2, TenIsAFistWithTheThumbUp) {
    for (const char* code :
         {"A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu4w3", "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu6w3",
          "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu2w3"}) {
        const Hand h(code);
        expectCurled(h, {Index, Middle, Ring, Pinky});
        expectExtended(h, {Thumb});
        // "Up": the extended thumb points away from the wrist, beside the fist on the thumb
        // side. Approximate: it leans ~41° radially instead of standing straight up.
        EXPECT_LT(Hand::angle(h.tip(Thumb) - h.at(JointId::ThumbCmc), {0, 1, 0}), 45.0f);
        EXPECT_GT(h.tip(Thumb).x, h.at(JointId::IndexMcp).x);
    }
}

// ---- Table 1: basic handshapes ----

TEST(Table1, BentBendsTheFingersAtTheKnuckles) {
    const Hand h("a2bcD4g5Hk5o5ps5TU2");
    for (Digit d : {Index, Middle, Ring, Pinky}) {
        EXPECT_GT(h.bendAt(d, 0), 40.0f) << d;                 // the knuckle bends ...
        EXPECT_LT(h.bendAt(d, 1) + h.bendAt(d, 2), 5.0f) << d; // ... the rest stays straight
        EXPECT_GT(h.tip(d).z, 30.0f) << d;
    }
}

TEST(Table1, BentLHasTheThumbOutAndTheIndexBent) {
    const Hand h("ABe5f3i4j9k5m6n8o6pq7r8s6T2U2");
    EXPECT_GT(h.chordAngleBetween(Thumb, Index), 45.0f);
    EXPECT_LT(h.straightness(Index), kExtended);
    EXPECT_GT(h.straightness(Index), kCurled);
    expectCurled(h, {Middle, Ring, Pinky});
}

TEST(Table1, Bent5BendsSpreadFingersWithoutAFist) {
    const Hand h("ad2e6f2g3hi5j3k2lm4n3o3pq2r5s4u");
    for (Digit d : {Index, Middle, Ring, Pinky}) {
        EXPECT_LT(h.straightness(d), kExtended) << d;
        EXPECT_GT(h.straightness(d), 0.6f) << d;
        EXPECT_GT(h.tip(d).z, 25.0f) << d;
    }
    // Still a 5: the fingertips stay apart (fingertip width ~16 mm).
    for (Digit d : {Index, Middle, Ring})
        EXPECT_GT(h.tipDistance(d, nextFinger(d)), 16.0f) << d;
}

TEST(Table1, BentVHooksIndexAndMiddleOverTheCurledRing) {
    const Hand h("a4b4c3de4f4gi4j5km4n9o6q4r9s6T2u2");
    for (Digit d : {Index, Middle}) {
        EXPECT_LT(h.straightness(d), 0.92f) << d;
        EXPECT_GT(h.straightness(d), kCurled) << d;
    }
    expectCurled(h, {Ring, Pinky});
    EXPECT_LT(h.thumbTipToFingerEnd(Ring), 27.0f);
}

TEST(Table1, CurvedHoldsFingersAndThumbInFrontOfThePalm) {
    const Hand h("b2cD3g4Hk4o4ps4u2");
    for (Digit d : {Index, Middle, Ring, Pinky})
        EXPECT_GT(h.tip(d).z, 25.0f) << d;
    EXPECT_GT(h.tip(Thumb).z, 10.0f);
    // An open C: a gap between the thumb and the index tip, but not a flat hand.
    EXPECT_GT(h.tipDistance(Thumb, Index), 25.0f);
    EXPECT_LT(h.tipDistance(Thumb, Index), 85.0f);
}

TEST(Table1, Curved3CurvesIndexAndMiddleAndCurlsTheOthers) {
    const Hand h("a4de5f3gi5j4km5n9o5q5r9s5Tu2vw");
    for (Digit d : {Index, Middle}) {
        EXPECT_LT(h.straightness(d), kExtended) << d;
        EXPECT_GT(h.straightness(d), kCurled) << d;
    }
    expectCurled(h, {Ring, Pinky});
}

TEST(Table1, FlattenedOPutsTheFingertipsOnTheThumb) {
    const Hand h("a4bc2d2e4f5g3Hi2j6k3m2n4o4pqr4s4u2");
    EXPECT_LT(h.tipDistance(Thumb, Index), kTouch + 5.0f);
    EXPECT_LT(h.tipDistance(Thumb, Middle), 45.0f);
}

TEST(Table1, OpenIsFlatWithFingersTogetherAndTheThumbAlongside) {
    const Hand h("abcD4Hpt2");
    expectExtended(h, {Index, Middle, Ring, Pinky});
    for (Digit d : {Index, Middle, Ring})
        EXPECT_LT(h.chordAngleBetween(d, nextFinger(d)), 4.0f) << d; // Open closes the neutral fan
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_GT(t.x, h.at(JointId::IndexMcp).x); // beside the index, on the thumb side
    EXPECT_LT(t.x, h.at(JointId::IndexMcp).x + 30.0f);
    EXPECT_LT(std::abs(t.z), 30.0f);
}

// ---- model properties ----

TEST(HandModelGeometry, LeftHandIsTheMirrorImageOfTheRight) {
    HandModel left = HandModel::standard();
    left.setHandedness(Handedness::Left);
    for (const char* code : {"", "a3b5c3hq4r9s4t3", "a5b2ce7f8g2PT3u2v3w1x2y3z4"}) {
        auto pose = parseCode(code);
        ASSERT_TRUE(pose.ok());
        const auto r = forwardKinematics(HandModel::standard(), pose.value());
        const auto l = forwardKinematics(left, pose.value());
        for (int j = 0; j < kJointCount; ++j) {
            const glm::vec3 pr(r[static_cast<std::size_t>(j)][3]);
            const glm::vec3 pl(l[static_cast<std::size_t>(j)][3]);
            EXPECT_NEAR(pl.x, -pr.x, 1e-3f) << code << " joint " << j;
            EXPECT_NEAR(pl.y, pr.y, 1e-3f) << code << " joint " << j;
            EXPECT_NEAR(pl.z, pr.z, 1e-3f) << code << " joint " << j;
        }
    }
}

TEST(HandModelGeometry, ScaleScalesEveryJointAboutTheWrist) {
    HandModel big = HandModel::standard();
    big.scale(1.1f);
    for (const char* code : {"", "a3b4c2D2eT"}) {
        auto pose = parseCode(code);
        ASSERT_TRUE(pose.ok());
        const auto n = forwardKinematics(HandModel::standard(), pose.value());
        const auto b = forwardKinematics(big, pose.value());
        const glm::vec3 wrist(n[static_cast<std::size_t>(idx(JointId::Wrist))][3]);
        for (int j = 0; j < kJointCount; ++j) {
            const glm::vec3 expected =
                wrist + 1.1f * (glm::vec3(n[static_cast<std::size_t>(j)][3]) - wrist);
            const glm::vec3 got(b[static_cast<std::size_t>(j)][3]);
            EXPECT_LT(glm::length(got - expected), 1e-3f) << code << " joint " << j;
        }
    }
}

TEST(HandModelGeometry, NeutralIsFlatWithFingersUpAndSlightlyFanned) {
    const Hand h("");
    for (Digit d : {Index, Middle, Ring, Pinky, Thumb})
        EXPECT_GT(h.straightness(d), 0.999f) << d;
    for (Digit d : {Index, Middle, Ring, Pinky})
        EXPECT_LT(std::abs(h.tip(d).z), 12.0f) << d; // the palm plane
    // The thumb is abducted roughly in the palm plane: less than 20° out of it.
    const glm::vec3 thumb = h.tip(Thumb) - h.at(JointId::ThumbCmc);
    EXPECT_LT(glm::degrees(std::asin(thumb.z / glm::length(thumb))), 20.0f);
    for (Digit d : {Index, Middle, Ring})
        EXPECT_GT(h.chordAngleBetween(d, nextFinger(d)), 2.0f) << d;
    EXPECT_GT(h.tip(Thumb).x, h.at(JointId::IndexMcp).x + 20.0f); // thumb abducted
}

TEST(HandModelGeometry, DefaultBendOrderIsTheOneTheDocsRecord) {
    EXPECT_EQ(HandModel::standard().bendOrder(), BendOrder::TipToBase);
}

} // namespace
} // namespace hc

// The shipped manual alphabet (db/seed/fingerspelling.tsv) must produce the named handshapes on
// the default hand. Every check is on forward-kinematics joint positions, never on the code
// text: finger shapes in the wrist frame (so wrist turns do not matter), orientations in the
// world frame. The letters the 26-DOF hand can only approximate (their seed notes say so) are
// tested for what the model can do; the comments say what is missing.

#include "animation_text.h"
#include "code.h"
#include "hand_metrics.h"
#include "seed_codes.h"
#include "kinematics.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace hc {
namespace {

using namespace test;

const std::map<std::string, std::string>& seedCodes() {
    static const std::map<std::string, std::string> codes = readSeedCodes("fingerspelling.tsv");
    return codes;
}

// The keys of a letter: one key for a static code, every key for an animation.
std::vector<PoseVector> letterKeys(const std::string& letter) {
    const auto it = seedCodes().find(letter);
    if (it == seedCodes().end()) {
        ADD_FAILURE() << "no letter " << letter << " in fingerspelling.tsv";
        return {PoseVector{}};
    }
    const std::string& code = it->second;
    if (code.find(':') == std::string::npos) {
        auto pose = parseCode(code);
        EXPECT_TRUE(pose.ok()) << letter << ": " << code;
        return {pose.ok() ? pose.value() : PoseVector{}};
    }
    auto animation = parseAnimation(code);
    EXPECT_TRUE(animation.ok()) << letter << ": "
                                << (animation.ok() ? "" : animation.error().describe());
    std::vector<PoseVector> keys;
    if (animation.ok())
        for (const Keyframe& k : animation.value().keys())
            keys.push_back(k.pose);
    if (keys.empty())
        keys.push_back(PoseVector{});
    return keys;
}

// A posed hand of a letter's first key.
class Hand : public PosedHand {
public:
    explicit Hand(const PoseVector& pose) : PosedHand(pose) {}
    explicit Hand(const std::string& letter) : PosedHand(letterKeys(letter).front()) {}
};

// A digit reads as extended when its chord is at least 90% of its length (about 40° of total
// bend spread over its joints); as curled below 60% (a fist measures 0.38-0.47 on this hand,
// a hook like X about 0.75).
constexpr float kExtended = 0.9f;
constexpr float kCurled = 0.6f;
// Fingertip pulps are 7-10 mm in radius and the tip points sit at the end of the pulp, so two
// pads in contact put the tip points 8-20 mm apart.
constexpr float kTouch = 20.0f;
// A thumb pad resting on a finger: pulp radius ~10 mm plus finger radius ~9 mm plus slack.
constexpr float kRestsOn = 27.0f;
// Neighbouring fingers pressed together squeeze a little soft tissue (as in
// static_collision_test.cpp): their capsules may overlap this much, not more.
constexpr float kSqueeze = 4.0f;

void expectExtended(const Hand& h, std::initializer_list<Digit> digits) {
    expectStraighterThan(h, digits, kExtended);
}
void expectCurled(const Hand& h, std::initializer_list<Digit> digits) {
    expectMoreCurledThan(h, digits, kCurled);
}
// The point of finger d's three bones nearest p.
glm::vec3 nearestOnFinger(const Hand& h, Digit d, glm::vec3 p) {
    const DigitJoints j = digitJoints(d);
    glm::vec3 best = h.base(d);
    for (int level = 0; level < kBendLevels; ++level) {
        const glm::vec3 a = h.at(j.at(level)), b = h.at(j.at(level + 1));
        const float u = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
        const glm::vec3 q = a + u * (b - a);
        if (glm::length(p - q) < glm::length(p - best))
            best = q;
    }
    return best;
}
// Skin gap (mm) between the tip of finger a and the bones of finger b: their distance less the
// tip's radius and the radius of b's bone there (negative where the skins overlap).
float tipGapTo(const Hand& h, Digit a, Digit b) {
    const DigitJoints j = digitJoints(b);
    const glm::vec3 p = h.tip(a);
    float best = 1e9f;
    for (int level = 0; level < kBendLevels; ++level) {
        const glm::vec3 q0 = h.at(j.at(level)), q1 = h.at(j.at(level + 1));
        const float u =
            std::clamp(glm::dot(p - q0, q1 - q0) / glm::dot(q1 - q0, q1 - q0), 0.0f, 1.0f);
        best = std::min(best, glm::length(p - (q0 + u * (q1 - q0))) -
                                  h.model().boneRadius(idx(j.at(level + 1))));
    }
    return best - h.model().boneRadius(idx(digitJoints(a).tip));
}
// The most forward (palm-side) point of the curled fingers' middle joints.
float frontOfFist(const Hand& h, std::initializer_list<Digit> digits) {
    float z = -1e9f;
    for (Digit d : digits)
        z = std::max(z, h.at(digitJoints(d).mid).z);
    return z;
}

TEST(FingerspellingSeed, HoldsAllTwentySixLetters) {
    for (char c = 'A'; c <= 'Z'; ++c)
        EXPECT_TRUE(seedCodes().count(std::string(1, c))) << c;
}

TEST(LetterShape, AIsAFistWithTheThumbUpAgainstTheIndex) {
    const Hand h("A");
    expectCurled(h, {Index, Middle, Ring, Pinky});
    expectExtended(h, {Thumb});
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_GT(t.x, h.base(Index).x);                // on the thumb side of the fist, not across it
    EXPECT_GT(t.y, h.base(Index).y);                // standing up to the top of the fist
    EXPECT_LT(h.thumbTipToFinger(Index), kRestsOn); // against the index
    EXPECT_LT(Hand::angle(h.direction(Thumb), {0, 1, 0}), 25.0f); // pointing up
}

TEST(LetterShape, BHasStraightClosedFingersAndTheThumbAcrossThePalm) {
    const Hand h("B");
    expectExtended(h, {Index, Middle, Ring, Pinky});
    for (Digit d : {Index, Middle, Ring}) {
        const Digit n = nextFinger(d);
        EXPECT_LT(h.angleBetween(d, n), 8.0f) << d; // parallel or converging:
        // the fingertips no farther apart sideways than the knuckles (~20 mm, finger width)
        EXPECT_LE(std::abs(h.tip(d).x - h.tip(n).x), std::abs(h.base(d).x - h.base(n).x)) << d;
        // Closed: neighbouring fingers touch along their outer phalanges (skin gap at most
        // 1 mm) without pressing through each other.
        EXPECT_LT(h.skinGap(d, n), 1.0f) << d;
        EXPECT_GT(h.skinGap(d, n), -kSqueeze) << d;
        // ... up to the tips: the shorter finger's tip lies against its neighbour, within the
        // two radii plus 3 mm. Tip to tip the points stay 19-32 mm apart, because the fingers
        // differ in length (straight, the ring tip ends 28 mm beyond the pinky's and the
        // middle's 14 mm beyond the index's), not because the tips part.
        const Digit shorter = h.tip(d).y < h.tip(n).y ? d : n;
        EXPECT_LT(tipGapTo(h, shorter, shorter == d ? n : d), 3.0f) << d;
        // Literally: the centre of the shorter fingertip's pad (its tip point a radius back
        // along the distal phalanx) within the two fingertips' radii plus 3 mm of the longer
        // finger's axis. (Centre to centre of the two pads the pairs measure 20, 19 and 31 mm
        // against bounds of 18.5, 18.5 and 17: the length differences alone, 14, 11 and
        // 28 mm, leave no straight B within them.)
        const Digit longer = shorter == d ? n : d;
        const JointId shortTip = digitJoints(shorter).tip, longTip = digitJoints(longer).tip;
        const float rShort = h.model().boneRadius(idx(shortTip));
        const float rLong = h.model().boneRadius(idx(longTip));
        const glm::vec3 pad =
            h.tip(shorter) + glm::normalize(h.at(digitJoints(shorter).end) - h.tip(shorter)) * rShort;
        float toAxis = 1e9f;
        for (int level = 0; level < kBendLevels; ++level) {
            const glm::vec3 q0 = h.at(digitJoints(longer).at(level));
            const glm::vec3 q1 = h.at(digitJoints(longer).at(level + 1));
            const float u = std::clamp(glm::dot(pad - q0, q1 - q0) / glm::dot(q1 - q0, q1 - q0),
                                       0.0f, 1.0f);
            toAxis = std::min(toAxis, glm::length(pad - (q0 + u * (q1 - q0))));
        }
        EXPECT_LE(toAxis, rShort + rLong + 3.0f) << d;
    }
    // The thumb lies across the palm: in front of it but not standing off it, its tip past the
    // ring finger's line, below the knuckles.
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_GT(t.z, 10.0f);
    EXPECT_LT(t.z, 30.0f);
    EXPECT_LT(h.at(JointId::ThumbIp).z, 35.0f);
    EXPECT_LT(t.x, h.base(Ring).x);
    EXPECT_LT(t.y, h.base(Pinky).y);
}

TEST(LetterShape, CCurvesFingersAndThumbWithAGapAndFacesSideways) {
    const Hand h("C");
    for (Digit d : {Index, Middle, Ring, Pinky}) {
        EXPECT_LT(h.straightness(d), kExtended) << d; // curved ...
        EXPECT_GT(h.straightness(d), kCurled) << d;   // ... but not a fist
        EXPECT_GT(h.tip(d).z, 40.0f) << d;            // curving out over the palm
    }
    EXPECT_GT(h.tip(Thumb).z, 15.0f); // the thumb curves forward too
    // The C's opening: a gap between thumb and index, neither closed (O) nor flat.
    EXPECT_GT(h.tipDistance(Thumb, Index), 25.0f);
    EXPECT_LT(h.tipDistance(Thumb, Index), 70.0f);
    EXPECT_GT(std::abs(h.worldPalmNormal().x), 0.9f); // palm to the side: the C is seen edge-on
}

TEST(LetterShape, DRaisesTheIndexAndClosesTheOtherFingertipsOnTheThumb) {
    const Hand h("D");
    expectExtended(h, {Index});
    EXPECT_LT(h.tipDistance(Thumb, Middle), kTouch);
    EXPECT_LT(h.tipDistance(Thumb, Ring), kTouch + 5.0f);
    EXPECT_LT(h.straightness(Pinky), kExtended);
    EXPECT_LT(h.tipDistance(Thumb, Pinky), 45.0f); // the pinky follows, a step behind
}

TEST(LetterShape, EBendsTheFingertipsDownOntoTheTuckedThumb) {
    const Hand h("E");
    expectCurled(h, {Index, Middle, Ring, Pinky});
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_LT(t.x, h.base(Index).x); // across the palm
    EXPECT_GT(t.z, 10.0f);
    for (Digit d : {Index, Middle, Ring}) {
        EXPECT_GT(h.tip(d).y, t.y) << d;         // fingertips above the thumb ...
        EXPECT_LT(h.tip(d).y - t.y, 25.0f) << d; // ... resting on it:
        EXPECT_LT(h.tipToThumb(d), kRestsOn) << d; // each tip touches the thumb
    }
    // The fingertips curl down (the end joints bent hard), not the knuckles into a fist.
    for (Digit d : {Index, Middle, Ring})
        EXPECT_LT(h.knuckleBend(d), 75.0f) << d;
}

TEST(LetterShape, FTouchesThumbAndIndexAndSpreadsTheOthers) {
    const Hand h("F");
    EXPECT_LT(h.tipDistance(Thumb, Index), kTouch);
    expectExtended(h, {Middle, Ring, Pinky});
    EXPECT_GT(h.angleBetween(Middle, Pinky), 20.0f); // spread, not together
}

TEST(LetterShape, GPointsIndexAndThumbSidewaysInParallel) {
    const Hand h("G");
    expectExtended(h, {Index, Thumb});
    expectCurled(h, {Middle, Ring, Pinky});
    EXPECT_LT(h.angleBetween(Thumb, Index), 30.0f);
    // Sideways: nearly horizontal in the world (the wrist and the drawn forearm share the bend).
    EXPECT_LT(std::abs(h.worldDirection(Index).y), 0.3f);
    EXPECT_GT(std::abs(h.worldDirection(Index).x), 0.9f);
}

TEST(LetterShape, HPointsIndexAndMiddleSidewaysTogether) {
    const Hand h("H");
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_LT(h.angleBetween(Index, Middle), 8.0f);
    EXPECT_LT(h.tipDistance(Index, Middle), 30.0f);
    EXPECT_LT(std::abs(h.worldDirection(Index).y), 0.3f);
    EXPECT_LT(std::abs(h.worldDirection(Middle).y), 0.3f);
}

TEST(LetterShape, IRaisesOnlyThePinky) {
    const Hand h("I");
    expectExtended(h, {Pinky});
    expectCurled(h, {Index, Middle, Ring});
    EXPECT_GT(h.tip(Thumb).z, frontOfFist(h, {Index, Middle})); // thumb across the front
}

TEST(LetterShape, JIsTheIHandTurningAndMovingDown) {
    const auto keys = letterKeys("J");
    ASSERT_GE(keys.size(), 4u);
    for (const PoseVector& k : keys) { // the I shape is held throughout
        const Hand h(k);
        expectExtended(h, {Pinky});
        expectCurled(h, {Index, Middle, Ring});
    }
    // The wrist rolls and moves: the pinky tip travels down and round.
    EXPECT_NE(keys.front()[dofIndex('u')], keys.back()[dofIndex('u')]);
    EXPECT_LT(keys.back()[dofIndex('y')], keys.front()[dofIndex('y')]);
    EXPECT_NE(keys.back()[dofIndex('x')], keys.front()[dofIndex('x')]);
}

TEST(LetterShape, KRaisesTheIndexAnglesTheMiddleAndPutsTheThumbBetween) {
    const Hand h("K");
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_GT(h.knuckleBend(Middle), 50.0f); // the middle finger angled well forward (not V)
    EXPECT_LT(h.knuckleBend(Index), 10.0f);  // the index straight up
    // The thumb points up between the two, its tip against the middle finger as near its
    // middle phalanx as this thumb reaches (approximate: just below the middle joint; 22.7 mm
    // from it with the code that read poorly on the contact sheet, docs/handmodel.md).
    EXPECT_GT(h.direction(Thumb).y, 0.8f);
    EXPECT_LT(h.thumbTipToFinger(Middle), kRestsOn);
    EXPECT_LT(glm::length(h.tip(Thumb) - h.at(JointId::MiddlePip)), 15.0f);
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_GT(t.x, h.base(Middle).x); // between the index and middle finger
    EXPECT_LT(t.x, h.base(Index).x + 10.0f);
    EXPECT_GT(t.y, h.base(Index).y + 10.0f); // up in the gap, above the knuckles
    // The forearm turns the palm a little toward the signer's right (world -x), so the forward
    // angle of the middle finger shows from the front.
    EXPECT_LT(h.worldPalmNormal().x, -0.2f);
    EXPECT_GT(h.worldPalmNormal().z, 0.8f);
}

TEST(LetterShape, LHasTheIndexUpAndTheThumbOutAtARightAngle) {
    const Hand h("L");
    expectExtended(h, {Index, Thumb});
    expectCurled(h, {Middle, Ring, Pinky});
    EXPECT_GT(h.angleBetween(Thumb, Index), 70.0f);
    EXPECT_LT(h.angleBetween(Thumb, Index), 100.0f);
    EXPECT_LT(std::abs(h.direction(Thumb).z), 0.4f); // out to the side, in the palm plane
}

// M, N and T put the thumb under three, two and one folded fingers: the tip lies behind the
// folded fingers (nearer the palm than their middle joints) and comes out between the last
// folded finger and the next.
void expectFoldedOverTheThumb(const Hand& h, std::initializer_list<Digit> folded) {
    const glm::vec3 t = h.tip(Thumb);
    for (Digit d : folded) {
        EXPECT_GT(h.knuckleBend(d), 60.0f) << d;                 // folded forward at the knuckle
        EXPECT_GT(h.at(digitJoints(d).mid).z, t.z + 5.0f) << d; // draped over the thumb
        EXPECT_GT(h.straightness(d), 0.45f) << d;                // folded, not a tight fist
    }
    EXPECT_GT(t.z, 10.0f); // on the palm side, in front of the palm
}

// M and N close the folded fingers round the thumb like a fist round a rod: each folded finger
// bent at least 75 degrees at the knuckle and 70 at the middle joint, so that it comes down
// over the thumb with its tip below the knuckle, pointing toward the heel of the palm, near the
// palm (the thumb's thickness in front of it) and resting on the thumb; from the side the
// fingers and the thumb close into one shape. (Bent mostly at the knuckles with the tips
// hooked, middle joints 60 degrees, the fingers would stand 57-70 mm out of the palm, their
// tip-to-base chord 0.79 of their length, and read as a claw.) The thumb tip comes out between
// the last folded finger and the next, touching both, below their knuckles.
void expectFoldedDownOverTheThumb(const Hand& h, std::initializer_list<Digit> folded, Digit next) {
    expectFoldedOverTheThumb(h, folded);
    for (Digit d : folded) {
        EXPECT_GT(h.knuckleBend(d), 75.0f) << d;
        EXPECT_GT(h.bendAt(d, 1), 70.0f) << d;
        EXPECT_LT(h.straightness(d), 0.7f) << d;
        EXPECT_LT(h.tip(d).y, h.base(d).y - 25.0f) << d; // down toward the heel of the palm
        EXPECT_LT(h.tip(d).z, 40.0f) << d;               // back at the palm, not standing out
        EXPECT_LT(h.tipToThumb(d), kRestsOn) << d;       // on the thumb
    }
    const Digit last = *(folded.end() - 1);
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_LT(h.thumbTipToFinger(last), kRestsOn);
    EXPECT_LT(h.thumbTipToFinger(next), kRestsOn);
    // Between the two fingers themselves, not only between their knuckles' lines: ulnar of
    // the last folded finger's nearest point, radial of the next finger's.
    EXPECT_LT(t.x, nearestOnFinger(h, last, t).x);
    EXPECT_GT(t.x, nearestOnFinger(h, next, t).x);
    EXPECT_LT(t.x, h.base(last).x);
    EXPECT_GT(t.x, h.base(next).x);
    EXPECT_LT(t.y, h.base(last).y); // under the folded fingers, below their knuckles
}

TEST(LetterShape, MFoldsThreeFingersDownOverTheThumb) {
    const Hand h("M");
    expectCurled(h, {Pinky});
    expectFoldedDownOverTheThumb(h, {Index, Middle, Ring}, Pinky);
}

TEST(LetterShape, NFoldsTwoFingersDownOverTheThumb) {
    const Hand h("N");
    expectCurled(h, {Ring, Pinky});
    expectFoldedDownOverTheThumb(h, {Index, Middle}, Ring);
}

TEST(LetterShape, OClosesEveryFingertipOnTheThumbTip) {
    const Hand h("O");
    for (Digit d : {Index, Middle})
        EXPECT_LT(h.tipDistance(Thumb, d), kTouch) << d;
    EXPECT_LT(h.tipDistance(Thumb, Ring), kTouch + 5.0f);
    EXPECT_LT(h.tipDistance(Thumb, Pinky), 35.0f); // the pinky is shorter and lags
    for (Digit d : {Index, Middle, Ring, Pinky}) {
        EXPECT_LT(h.straightness(d), kExtended) << d; // round, not a pinch of straight fingers
        EXPECT_GT(h.straightness(d), 0.5f) << d;      // nor a fist
    }
    EXPECT_GT(std::abs(h.worldPalmNormal().x), 0.9f); // seen from the side
}

TEST(LetterShape, PIsTheKPointingDown) {
    const Hand h("P");
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_GT(h.knuckleBend(Middle), 50.0f);
    EXPECT_LT(h.thumbTipToFinger(Middle), kRestsOn);
    EXPECT_LT(glm::length(h.tip(Thumb) - h.at(JointId::MiddlePip)), 15.0f); // as in K
    EXPECT_LT(h.worldDirection(Index).y, 0.3f);   // index forward, no longer up
    EXPECT_LT(h.worldDirection(Middle).y, -0.4f); // middle finger down
}

TEST(LetterShape, QIsTheGPointingDown) {
    const Hand h("Q");
    expectExtended(h, {Index, Thumb});
    expectCurled(h, {Middle, Ring, Pinky});
    EXPECT_LT(h.angleBetween(Thumb, Index), 30.0f);
    EXPECT_LT(h.worldDirection(Index).y, -0.5f);
    EXPECT_LT(h.worldDirection(Thumb).y, -0.3f);
}

TEST(LetterShape, RCrossesTheIndexInFrontOfTheMiddle) {
    const Hand h("R");
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    // The index starts on the thumb side of the middle finger and ends well past it on its far
    // side (a finger's width, 20 mm), so the cross shows from the front.
    EXPECT_GT(h.base(Index).x, h.base(Middle).x);
    EXPECT_LT(h.tip(Index).x, h.tip(Middle).x - 20.0f);
    EXPECT_GT(h.tip(Index).z, h.tip(Middle).z + 15.0f); // in front ...
    EXPECT_GT(h.skinGap(Index, Middle), -kSqueeze);      // ... not through it
    EXPECT_LT(h.skinGap(Index, Middle), 10.0f);          // and close, crossed rather than apart
}

TEST(LetterShape, SIsAFistWithTheThumbAcrossTheFingers) {
    const Hand h("S");
    expectCurled(h, {Index, Middle, Ring, Pinky});
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_GT(t.z, frontOfFist(h, {Index, Middle})); // in front of the curled fingers
    EXPECT_LT(t.x, h.base(Index).x - 3.0f);          // across them, not beside them (A)
    EXPECT_LT(h.thumbTipToFinger(Index), kRestsOn);
    EXPECT_LT(h.thumbTipToFinger(Middle), 35.0f);
    // Approximate: the real S thumb covers the middle finger too. Within the joint limits
    // (core/hand/joint_limits.h) and 4 mm of capsule depth no thumb in front of a fist of this
    // hand (index and middle MCP 60-90°, PIP 90-110°, DIP 60-90°; or all fingers turned
    // radially up to 20°) gets its tip further across than this one, x = 22.9 mm: over the
    // index, at the edge of the middle finger (docs/handmodel.md). The palm turns a little
    // toward the signer's right (world -x), so from the front the thumb, which lies in front of
    // the fingers, is seen across the index and reaching the middle finger.
    EXPECT_LT(h.worldPalmNormal().x, -0.2f);
    EXPECT_GT(h.worldPalmNormal().z, 0.8f);
}

TEST(LetterShape, TPutsTheThumbTipUnderTheIndexBesideTheMiddle) {
    const Hand h("T");
    expectCurled(h, {Middle, Ring, Pinky});
    expectFoldedOverTheThumb(h, {Index});
    EXPECT_LT(h.straightness(Index), 0.8f);
    const glm::vec3 t = h.tip(Thumb);
    // Between the index and middle knuckles, under the folded index.
    EXPECT_GT(t.x, h.base(Middle).x);
    EXPECT_LT(t.x, h.base(Index).x);
    EXPECT_LT(t.z, h.at(JointId::IndexPip).z);
    EXPECT_LT(h.thumbTipToFinger(Index), kRestsOn);
    EXPECT_LT(h.thumbTipToFinger(Middle), kRestsOn);
}

TEST(LetterShape, UHoldsIndexAndMiddleUpTogether) {
    const Hand h("U");
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_LT(h.angleBetween(Index, Middle), 8.0f);
    EXPECT_LT(h.tipDistance(Index, Middle), 24.0f);
    EXPECT_LT(h.thumbTipToFinger(Ring), kRestsOn);
}

TEST(LetterShape, VSpreadsIndexAndMiddle) {
    const Hand h("V");
    expectExtended(h, {Index, Middle});
    expectCurled(h, {Ring, Pinky});
    EXPECT_GT(h.angleBetween(Index, Middle), 18.0f);
    EXPECT_GT(h.tipDistance(Index, Middle), 45.0f);
}

TEST(LetterShape, WSpreadsThreeFingersAndHoldsThePinkyWithTheThumb) {
    const Hand h("W");
    expectExtended(h, {Index, Middle, Ring});
    expectCurled(h, {Pinky});
    EXPECT_GT(h.angleBetween(Index, Middle), 8.0f);
    EXPECT_GT(h.angleBetween(Middle, Ring), 8.0f);
    // The thumb tip presses on the curled pinky's middle or distal phalanx from the front (its
    // nail side faces the viewer when curled): touching it, in front of it.
    EXPECT_LT(h.thumbTipToFingerEnd(Pinky), kRestsOn);
    EXPECT_GT(h.tip(Thumb).z, h.at(JointId::PinkyDip).z);
    EXPECT_GT(h.tip(Thumb).z, h.tip(Pinky).z);
}

TEST(LetterShape, XHooksTheIndex) {
    const Hand h("X");
    expectCurled(h, {Middle, Ring, Pinky});
    // Hooked (about 140° over the two finger joints) but not folded into the fist, which
    // measures 0.38-0.47.
    EXPECT_LT(h.straightness(Index), 0.85f);
    EXPECT_GT(h.straightness(Index), 0.5f);
    EXPECT_LT(h.knuckleBend(Index), 20.0f); // the bend is in the finger, not the knuckle
    EXPECT_GT(h.bendAt(Index, 1), 60.0f);   // a crook: bent at the middle joint
    EXPECT_GT(h.bendAt(Index, 2), 40.0f);   // and at the end joint
    EXPECT_GT(h.tip(Index).y, h.tip(Middle).y + 30.0f); // raised above the fist
    // The thumb lies across the front of the curled middle finger.
    const glm::vec3 t = h.tip(Thumb);
    EXPECT_LT(h.thumbTipToFinger(Middle), kRestsOn);
    EXPECT_GT(t.z, h.at(JointId::MiddlePip).z + 5.0f);
    EXPECT_LT(t.x, h.base(Index).x);
    // The palm turns toward the signer's left (world +x) by at least 30°, so the hook is seen
    // in profile from the front rather than pointing at the viewer.
    EXPECT_GT(h.worldPalmNormal().x, 0.5f);
    EXPECT_GT(h.worldPalmNormal().z, 0.5f); // still facing forward more than sideways
}

TEST(LetterShape, YStretchesThumbAndPinky) {
    const Hand h("Y");
    expectExtended(h, {Thumb, Pinky});
    expectCurled(h, {Index, Middle, Ring});
    EXPECT_GT(h.angleBetween(Thumb, Pinky), 90.0f); // pointing apart
}

TEST(LetterShape, ZIsTheIndexHandMovingAcrossAndDown) {
    const auto keys = letterKeys("Z");
    ASSERT_GE(keys.size(), 4u);
    for (const PoseVector& k : keys) {
        const Hand h(k);
        expectExtended(h, {Index});
        expectCurled(h, {Middle, Ring, Pinky});
    }
    const int x = dofIndex('x'), y = dofIndex('y');
    // Across (x changes, y holds), diagonal (both change), across again.
    EXPECT_NE(keys[0][x], keys[1][x]);
    EXPECT_EQ(keys[0][y], keys[1][y]);
    EXPECT_NE(keys[1][x], keys[2][x]);
    EXPECT_LT(keys[2][y], keys[1][y]);
    EXPECT_NE(keys[2][x], keys[3][x]);
    EXPECT_EQ(keys[2][y], keys[3][y]);
    EXPECT_EQ(keys[0][x], keys[2][x]); // the strokes line up: a Z, not a zigzag drift
}

} // namespace
} // namespace hc

// The layout questions of the DOF table and the skeleton (core/notation/dof.h,
// core/hand/skeleton.h) agree with the letter binding of docs/spec.md §2.2.

#include "dof.h"
#include "joint_limits.h"
#include "kinematics.h"
#include "skeleton.h"

#include <gtest/gtest.h>

#include <set>

namespace hc {
namespace {

TEST(DofLayout, EachDigitTakesThreeBendsThenItsSidewaysTurn) {
    EXPECT_EQ(bendDof(Digit::Thumb, 0), dofIndex('a'));
    EXPECT_EQ(spreadDof(Digit::Thumb), dofIndex('d'));
    EXPECT_EQ(bendDof(Digit::Ring, 1), dofIndex('n'));
    EXPECT_EQ(bendDof(Digit::Pinky, 2), dofIndex('s'));
    EXPECT_EQ(spreadDof(Digit::Pinky), dofIndex('t'));
    EXPECT_EQ(kWristRollDof, dofIndex('u'));
    EXPECT_EQ(kWristPitchDof, dofIndex('v'));
    EXPECT_EQ(kWristYawDof, dofIndex('w'));
    EXPECT_EQ(translationDof(0), dofIndex('x'));
    EXPECT_EQ(translationDof(2), dofIndex('z'));
}

TEST(DofLayout, TheTableNamesEveryDigitOneWay) {
    // Bends by their place among the digit's letters (the joint depends on the bend order).
    EXPECT_EQ(dofInfo(dofIndex('e')).name, "index bend 1");
    EXPECT_EQ(dofInfo(dofIndex('q')).name, "pinky bend 1");
    EXPECT_EQ(dofInfo(dofIndex('c')).name, "thumb bend 3");
    EXPECT_EQ(dofInfo(dofIndex('t')).name, "pinky MCP sideways");
    for (int d = 0; d < kDofCount; ++d) {
        const DofInfo& info = dofInfo(d);
        if (info.digit != Digit::Wrist) {
            EXPECT_EQ(info.name.substr(0, digitName(info.digit).size()), digitName(info.digit))
                << info.letter;
        }
    }
}

TEST(DofLayout, FingersAreTheDigitsAfterTheThumb) {
    EXPECT_FALSE(isFinger(Digit::Thumb));
    EXPECT_FALSE(isFinger(Digit::Wrist));
    for (Digit f : kFingers)
        EXPECT_TRUE(isFinger(f));
    EXPECT_EQ(kFingers[0], Digit::Index);
    EXPECT_EQ(kFingers[3], Digit::Pinky);
}

TEST(SkeletonLayout, DigitJointsRunBaseToTipAndFingersHangFromTheirCmc) {
    EXPECT_EQ(digitJoints(Digit::Thumb).base, JointId::ThumbCmc);
    EXPECT_EQ(digitJoints(Digit::Thumb).tip, JointId::ThumbTip);
    EXPECT_EQ(digitJoints(Digit::Ring).at(1), JointId::RingPip);
    EXPECT_EQ(digitJoints(Digit::Pinky).at(3), JointId::PinkyTip);
    for (Digit f : kFingers) {
        EXPECT_EQ(jointDef(idx(digitJoints(f).base)).parent, idx(fingerCmc(f)));
        EXPECT_EQ(jointDef(idx(fingerCmc(f))).digit, f);
    }
}

TEST(SkeletonLayout, BendOrderReversesTheFingerLettersButNeverTheThumbs) {
    EXPECT_EQ(bendDofAtJoint(Digit::Index, 0, BendOrder::BaseToTip), dofIndex('e'));
    EXPECT_EQ(bendDofAtJoint(Digit::Index, 0, BendOrder::TipToBase), dofIndex('g'));
    EXPECT_EQ(bendDofAtJoint(Digit::Pinky, 2, BendOrder::TipToBase), dofIndex('q'));
    EXPECT_EQ(bendDofAtJoint(Digit::Thumb, 0, BendOrder::TipToBase), dofIndex('a'));
    EXPECT_EQ(bendDofAtJoint(Digit::Thumb, 2, BendOrder::TipToBase), dofIndex('c'));
}

TEST(SkeletonLayout, JointNamesFollowTheBendOrder) {
    EXPECT_EQ(jointNameOfDof(dofIndex('e'), BendOrder::TipToBase), "index DIP");
    EXPECT_EQ(jointNameOfDof(dofIndex('e'), BendOrder::BaseToTip), "index MCP");
    EXPECT_EQ(jointNameOfDof(dofIndex('g'), BendOrder::TipToBase), "index MCP");
    EXPECT_EQ(jointNameOfDof(dofIndex('r'), BendOrder::TipToBase), "pinky PIP");
    // The thumb's letters never reverse; a sideways turn is its base joint's; wrist letters.
    EXPECT_EQ(jointNameOfDof(dofIndex('a'), BendOrder::TipToBase), "thumb CMC");
    EXPECT_EQ(jointNameOfDof(dofIndex('c'), BendOrder::TipToBase), "thumb IP");
    EXPECT_EQ(jointNameOfDof(dofIndex('h'), BendOrder::TipToBase), "index MCP");
    EXPECT_EQ(jointNameOfDof(kWristRollDof, BendOrder::TipToBase), "wrist");
    EXPECT_EQ(jointName(JointId::RingTip), "ring tip");
    // The shipped hand's order decides.
    HandModel model = HandModel::standard();
    ASSERT_EQ(model.bendOrder(), BendOrder::TipToBase);
    EXPECT_EQ(jointNameOfDof(model, dofIndex('e')), "index DIP");
    model.setBendOrder(BendOrder::BaseToTip);
    EXPECT_EQ(jointNameOfDof(model, dofIndex('e')), "index MCP");
}

TEST(SkeletonLayout, EveryMovableDigitJointIsBentByExactlyOneLetter) {
    for (BendOrder order : {BendOrder::BaseToTip, BendOrder::TipToBase}) {
        std::set<JointId> bent;
        for (int d = 0; d < kDofCount; ++d)
            if (dofInfo(d).kind == DofKind::Bend) {
                EXPECT_TRUE(bent.insert(dofJoint(d, order)).second) << dofInfo(d).letter;
            }
        EXPECT_EQ(bent.size(), 15u);
        // The sideways turn acts on the base joint; the wrist letters on the wrist.
        EXPECT_EQ(dofJoint(spreadDof(Digit::Middle), order), JointId::MiddleMcp);
        EXPECT_EQ(dofJoint(kWristYawDof, order), JointId::Wrist);
        EXPECT_EQ(dofJoint(translationDof(1), order), JointId::Wrist);
    }
}

TEST(SkeletonLayout, OutOfRangeDofsAreAnsweredSafely) {
    EXPECT_EQ(dofJoint(-1, BendOrder::TipToBase), JointId::Wrist);
    EXPECT_EQ(dofJoint(kDofCount, BendOrder::BaseToTip), JointId::Wrist);
    EXPECT_LT(dofRange(kDofCount, BendOrder::BaseToTip).min, -1e300);
}

TEST(JointLimitsLayout, RangesFollowTheJointALetterBends) {
    EXPECT_EQ(dofRange(dofIndex('e'), BendOrder::BaseToTip).joint, "index MCP flexion");
    EXPECT_EQ(dofRange(dofIndex('e'), BendOrder::TipToBase).joint, "index DIP flexion");
    EXPECT_EQ(dofRange(dofIndex('r'), BendOrder::TipToBase).joint, "pinky PIP flexion");
    EXPECT_EQ(dofRange(dofIndex('a'), BendOrder::TipToBase).joint, "thumb CMC flexion");
    EXPECT_EQ(dofRange(dofIndex('d'), BendOrder::TipToBase).joint, "thumb CMC abduction");
    EXPECT_EQ(dofRange(dofIndex('p'), BendOrder::TipToBase).joint, "ring MCP abduction");
    EXPECT_EQ(dofRange(kWristRollDof, BendOrder::TipToBase).joint, "forearm supination/pronation");
    EXPECT_EQ(dofRange(translationDof(0), BendOrder::TipToBase).joint, "wrist translation");
}

TEST(JointLimitsLayout, ViolationMessagesNameTheJointTheLetterBends) {
    // given: 'e' at 120 degrees, past both the MCP's 90 and the DIP's 90
    JointAngles angles{};
    angles[dofIndex('e')] = 120;
    // then: the message names the joint of the order
    EXPECT_NE(describe(checkLimits(angles, BendOrder::TipToBase)).find("index DIP flexion"),
              std::string::npos);
    EXPECT_NE(describe(checkLimits(angles, BendOrder::BaseToTip)).find("index MCP flexion"),
              std::string::npos);
}

} // namespace
} // namespace hc

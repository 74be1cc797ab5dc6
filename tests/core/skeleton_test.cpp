#include "code.h"
#include "kinematics.h"
#include "skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace hc {
namespace {

glm::vec3 pos(const JointTransforms& t, int j) {
    return glm::vec3(t[static_cast<std::size_t>(j)][3]);
}

TEST(Skeleton, HasSixteenMovableJointsAndTheTwoStandardSetups) {
    EXPECT_EQ(rigJoints(RigSetup::Joints16).size(), 16u);
    EXPECT_EQ(rigJoints(RigSetup::Joints24).size(), 24u);
    EXPECT_EQ(rigJoints(RigSetup::Joints26).size(), 26u);
    int movable = 0;
    for (int j = 0; j < kJointCount; ++j)
        movable += jointDef(j).movable ? 1 : 0;
    EXPECT_EQ(movable, 16);
}

TEST(Skeleton, ParentsPrecedeChildrenSoOnePassComputesTheHierarchy) {
    EXPECT_EQ(jointDef(0).parent, -1);
    for (int j = 1; j < kJointCount; ++j) {
        EXPECT_GE(jointDef(j).parent, 0) << jointDef(j).name;
        EXPECT_LT(jointDef(j).parent, j) << jointDef(j).name;
    }
}

TEST(Skeleton, EveryDofDrivesAMovableJoint) {
    for (BendOrder order : {BendOrder::BaseToTip, BendOrder::TipToBase})
        for (int d = 0; d < kDofCount; ++d)
            EXPECT_TRUE(jointDef(idx(dofJoint(d, order))).movable) << dofInfo(d).letter;
    // The bend order of docs/spec.md §2.4: which joint 'e' bends.
    EXPECT_EQ(dofJoint(dofIndex('e'), BendOrder::BaseToTip), JointId::IndexMcp);
    EXPECT_EQ(dofJoint(dofIndex('e'), BendOrder::TipToBase), JointId::IndexDip);
    EXPECT_EQ(dofJoint(dofIndex('a'), BendOrder::TipToBase), JointId::ThumbCmc);
}

TEST(Kinematics, NeutralHandIsInTheSpecFrame) {
    const auto t = forwardKinematics(HandModel::standard(), neutralPose());
    EXPECT_NEAR(glm::length(pos(t, idx(JointId::Wrist))), 0, 1e-4);
    // Fingers up (+y), thumb toward +x, palm plane near z = 0.
    for (JointId tip : {JointId::IndexTip, JointId::MiddleTip, JointId::RingTip, JointId::PinkyTip})
        EXPECT_GT(pos(t, idx(tip)).y, 140) << idx(tip);
    EXPECT_GT(pos(t, idx(JointId::ThumbTip)).x, pos(t, idx(JointId::IndexTip)).x);
    EXPECT_GT(pos(t, idx(JointId::IndexMcp)).x, pos(t, idx(JointId::PinkyMcp)).x);
    // Frames stay orthonormal.
    for (const glm::mat4& m : t) {
        const glm::mat3 r(m);
        EXPECT_NEAR(glm::determinant(r), 1, 1e-4);
    }
}

TEST(Kinematics, PoseDependsOnTheCodeNotOnTheKeystrokeOrder) {
    // given: the paper's raw victory keystrokes, shuffled many times
    std::string raw = "SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahLuvwUxyz";
    const HandModel model = HandModel::standard();
    const auto reference = forwardKinematics(model, *parseCode(raw));
    std::mt19937 rng(7);
    for (int i = 0; i < 20; ++i) {
        std::shuffle(raw.begin(), raw.end(), rng);
        const auto t = forwardKinematics(model, *parseCode(raw));
        for (int j = 0; j < kJointCount; ++j)
            EXPECT_EQ(t[j], reference[j]);
    }
}

TEST(Kinematics, FlexionCurlsTowardThePalmAndSpreadTurnsTowardTheThumb) {
    const HandModel model = HandModel::standard();
    const auto n = forwardKinematics(model, neutralPose());
    const auto bent = forwardKinematics(model, *parseCode("i3j3k3"));
    EXPECT_GT(pos(bent, idx(JointId::MiddleTip)).z, pos(n, idx(JointId::MiddleTip)).z + 30);
    const auto spread = forwardKinematics(model, *parseCode("l4"));
    EXPECT_GT(pos(spread, idx(JointId::MiddleTip)).x, pos(n, idx(JointId::MiddleTip)).x + 10);
    const auto pitch = forwardKinematics(model, *parseCode("v2"));
    EXPECT_GT(pos(pitch, idx(JointId::MiddleTip)).z, 50); // wrist flexion: palm side
}

TEST(Kinematics, TranslationMovesTheWholeHandInCentimetres) {
    const HandModel model = HandModel::standard();
    const auto n = forwardKinematics(model, neutralPose());
    const auto t = forwardKinematics(model, *parseCode("x2Y3z"));
    for (int j = 0; j < kJointCount; ++j) {
        const glm::vec3 d = pos(t, j) - pos(n, j);
        EXPECT_NEAR(d.x, 20, 1e-3);
        EXPECT_NEAR(d.y, -30, 1e-3);
        EXPECT_NEAR(d.z, 10, 1e-3);
    }
}

TEST(Kinematics, ScalingTheHandScalesEveryJointAboutTheWrist) {
    HandModel big = HandModel::standard();
    big.scale(1.2f);
    const auto code = *parseCode("a4b3c3DhLm4n9o6pq5r9s6T");
    const auto a = forwardKinematics(HandModel::standard(), code);
    const auto b = forwardKinematics(big, code);
    for (int j = 0; j < kJointCount; ++j)
        EXPECT_LT(glm::length(pos(b, j) - 1.2f * pos(a, j)), 1e-3f) << jointDef(j).name;
}

TEST(Kinematics, ScalingOneBoneMovesOnlyItsDescendants) {
    HandModel m = HandModel::standard();
    const auto before = forwardKinematics(m, neutralPose());
    m.scaleBone(idx(JointId::IndexPip), 1.5f);
    const auto after = forwardKinematics(m, neutralPose());
    EXPECT_EQ(pos(after, idx(JointId::IndexMcp)), pos(before, idx(JointId::IndexMcp)));
    EXPECT_EQ(pos(after, idx(JointId::MiddleTip)), pos(before, idx(JointId::MiddleTip)));
    const float grown =
        glm::length(pos(after, idx(JointId::IndexPip)) - pos(after, idx(JointId::IndexMcp)));
    EXPECT_NEAR(grown, m.boneLength(idx(JointId::IndexPip)), 1e-3);
    EXPECT_NEAR(m.boneLength(idx(JointId::IndexPip)),
                1.5f * glm::length(pos(before, idx(JointId::IndexPip)) -
                                   pos(before, idx(JointId::IndexMcp))),
                1e-3);
    EXPECT_GT(pos(after, idx(JointId::IndexTip)).y, pos(before, idx(JointId::IndexTip)).y + 15);
}

TEST(Kinematics, InvalidScaleFactorsAreIgnored) {
    HandModel m = HandModel::standard();
    const float before = m.boneLength(idx(JointId::IndexPip));
    m.scaleBone(idx(JointId::IndexPip), -1);
    m.scaleBone(idx(JointId::IndexPip), std::numeric_limits<float>::quiet_NaN());
    m.scale(0);
    EXPECT_EQ(m.boneLength(idx(JointId::IndexPip)), before);
}

TEST(Kinematics, LeftHandIsTheMirrorImageWithTheSameCode) {
    HandModel left = HandModel::standard();
    left.setHandedness(Handedness::Left);
    const auto code = *parseCode("a3b5c3hq4r9s4t3u2v");
    const auto r = forwardKinematics(HandModel::standard(), code);
    const auto l = forwardKinematics(left, code);
    for (int j = 0; j < kJointCount; ++j) {
        const glm::vec3 pr = pos(r, j), pl = pos(l, j);
        EXPECT_NEAR(pl.x, -pr.x, 1e-4);
        EXPECT_NEAR(pl.y, pr.y, 1e-4);
        EXPECT_NEAR(pl.z, pr.z, 1e-4);
        EXPECT_NEAR(glm::determinant(glm::mat3(l[j])), 1, 1e-4); // still a rotation
    }
}

} // namespace
} // namespace hc

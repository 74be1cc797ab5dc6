#include "joint_limits.h"

#include "code.h"

#include <gtest/gtest.h>

namespace hc {
namespace {

PoseVector pose(std::initializer_list<std::pair<char, int>> items) {
    PoseVector v{};
    for (auto [c, n] : items)
        v[dofIndex(c)] = n;
    return v;
}

TEST(Limits, NeutralPoseIsInsideEveryRange) {
    EXPECT_TRUE(checkLimits(toAngles(neutralPose(), paperProfile()), BendOrder::TipToBase).empty());
}

TEST(Limits, ReportsEveryDofOutsideItsRangeInLetterOrder) {
    // given: index PIP at 150 degrees and wrist roll at 120 degrees
    const PoseVector v = pose({{'f', 15}, {'u', 6}, {'e', 3}});
    // when
    const auto out = checkLimits(toAngles(v, paperProfile()), BendOrder::BaseToTip);
    // then
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].dof, dofIndex('f'));
    EXPECT_DOUBLE_EQ(out[0].value, 150);
    EXPECT_EQ(out[1].dof, dofIndex('u'));
    EXPECT_NE(describe(out).find("u: 120"), std::string::npos);
}

TEST(Limits, BendOrderDecidesWhichJointALetterBends) {
    // DIP flexion stops at 90 and MCP hyperextension at -30: 'e' is MCP or DIP by order.
    const auto angles = toAngles(pose({{'e', -2}}), paperProfile()); // -20 degrees
    EXPECT_TRUE(checkLimits(angles, BendOrder::BaseToTip).empty());  // MCP may hyperextend
    EXPECT_EQ(checkLimits(angles, BendOrder::TipToBase).size(), 1u); // DIP only -10
}

TEST(Limits, ClampingKeepsWholeStepsInsideTheRange) {
    const PoseVector v = pose({{'f', 30}, {'u', -9}, {'a', 2}, {'x', 50}});
    const PoseVector c = clampToLimits(v, paperProfile(), BendOrder::BaseToTip);
    EXPECT_EQ(c[dofIndex('f')], 11); // PIP 110
    EXPECT_EQ(c[dofIndex('u')], -4); // roll -80, a whole step inside -90
    EXPECT_EQ(c[dofIndex('a')], 2);  // inside: unchanged
    EXPECT_EQ(c[dofIndex('x')], 50); // translations are unbounded
    EXPECT_TRUE(checkLimits(toAngles(c, paperProfile()), BendOrder::BaseToTip).empty());
}

TEST(Limits, ClampedAnglesAreInsideAndUnchangedWhenAlreadyInside) {
    JointAngles a{};
    a[dofIndex('v')] = 200;
    a[dofIndex('g')] = 45;
    const JointAngles c = clampToLimits(a, BendOrder::TipToBase);
    EXPECT_DOUBLE_EQ(c[dofIndex('v')], 80);
    EXPECT_DOUBLE_EQ(c[dofIndex('g')], 45);
}

} // namespace
} // namespace hc

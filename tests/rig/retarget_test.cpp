// The same code gives the same handshape on a third-party rig: the WebXR generic hand (fetched
// at test time), a Mixamo-named and a VRM-named rig the tests build, both hands of each. The
// checks are those of tests/core/fingerspelling_geometry_test.cpp on the rig's posed joints,
// and, for every built-in shape (the manual alphabet and the paper's codes), the rig's digits
// against our own hand's in the same pose.

#include "asl_builtin.h"
#include "code.h"
#include "export.h"
#include "motion.h"
#include "paper_codes.h"
#include "posed_hand.h"
#include "test_rig.h"

#include <gtest/gtest.h>

#include <memory>

namespace hc::rig::test {
namespace {

constexpr Digit kAll[] = {Digit::Thumb, Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky};

std::ostream& operator<<(std::ostream& out, Handedness h) {
    return out << (h == Handedness::Left ? "left" : "right");
}

struct RigCase {
    const char* name;
    Naming naming; // WebXr: the downloaded asset
    Handedness side;
};

std::ostream& operator<<(std::ostream& out, const RigCase& c) {
    return out << c.name << " " << c.side;
}

class Retarget : public ::testing::TestWithParam<RigCase> {
protected:
    void SetUp() override {
        const RigCase& c = GetParam();
        if (c.naming != Naming::WebXr) {
            m_hand = std::make_unique<RiggedHand>(buildRig(c.naming, c.side));
            return;
        }
        std::string why;
        const auto path = webxrHand(c.side, why);
        ASSERT_TRUE(path) << why;
        auto hand = RiggedHand::load(*path);
        ASSERT_TRUE(hand.ok()) << hand.error().message;
        m_hand = std::make_unique<RiggedHand>(std::move(hand.value()));
    }
    PoseVector shape(std::string_view name) const {
        const auto pose = builtinAslPose(name);
        EXPECT_TRUE(pose) << name;
        return pose.value_or(PoseVector{});
    }
    std::unique_ptr<RiggedHand> m_hand;
};

TEST_P(Retarget, KnowsItsSide) {
    EXPECT_EQ(m_hand->side(), GetParam().side);
    // The thumb on the thumb's side of the frame: +x for a right hand, -x for a left one.
    const RigPose neutral(*m_hand, PoseVector{});
    const float x = neutral.at(JointId::ThumbTip).x - neutral.at(JointId::PinkyTip).x;
    EXPECT_EQ(x > 0, GetParam().side == Handedness::Right) << x;
    EXPECT_NEAR(glm::length(neutral.at(JointId::Wrist)), 0.0f, 1e-3f);
}

TEST_P(Retarget, AHasTheFingersCurled) {
    const RigPose a(*m_hand, shape("A"));
    for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky})
        EXPECT_LT(a.straightness(d), 0.6f) << digitName(d);
    EXPECT_GT(a.straightness(Digit::Thumb), 0.9f);
}

TEST_P(Retarget, BHasTheFingersStraightAndTogether) {
    const RigPose b(*m_hand, shape("B"));
    for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky})
        EXPECT_GT(b.straightness(d), 0.9f) << digitName(d);
    EXPECT_LT(b.angleBetween(Digit::Index, Digit::Middle), 8.0f);
    EXPECT_LT(b.angleBetween(Digit::Middle, Digit::Ring), 8.0f);
}

TEST_P(Retarget, VHasTwoFingersUpAndApart) {
    const RigPose v(*m_hand, shape("V"));
    EXPECT_GT(v.straightness(Digit::Index), 0.9f);
    EXPECT_GT(v.straightness(Digit::Middle), 0.9f);
    EXPECT_LT(v.straightness(Digit::Ring), 0.6f);
    EXPECT_LT(v.straightness(Digit::Pinky), 0.6f);
    EXPECT_GT(v.angleBetween(Digit::Index, Digit::Middle), 18.0f);
    // 45 mm on our hand, whose middle finger is 93 mm long: the same share of the rig's.
    const RigPose neutral(*m_hand, PoseVector{});
    const float middle =
        glm::length(neutral.at(JointId::MiddleTip) - neutral.at(JointId::MiddleMcp));
    EXPECT_GT(v.tipDistance(Digit::Index, Digit::Middle), 0.48f * middle);
    // Up: the fingers point along +y.
    EXPECT_GT(v.direction(Digit::Index).y, 0.8f);
    EXPECT_GT(v.direction(Digit::Middle).y, 0.8f);
}

// Every built-in shape: each digit as straight as ours and pointing the same way (the rig's
// palm and bone lengths are its own, so only close, not equal).
TEST_P(Retarget, EveryBuiltInShapeMatchesOurHand) {
    std::vector<std::string_view> names;
    for (const auto& [name, code] : builtinAslTable())
        names.push_back(name);
    for (const PaperCode& p : kPaperCodes)
        names.push_back(p.reference);
    ASSERT_GT(names.size(), 40u);
    for (std::string_view name : names) {
        const PoseVector pose = shape(name);
        const RigPose rig(*m_hand, pose);
        const PosedHand ours(pose, m_hand->proportions());
        for (Digit d : kAll) {
            EXPECT_NEAR(rig.straightness(d), ours.straightness(d), 0.05f)
                << name << " " << digitName(d);
            const float angle = glm::degrees(std::acos(
                std::clamp(glm::dot(rig.direction(d), ours.worldDirection(d)), -1.0f, 1.0f)));
            EXPECT_LT(angle, 12.0f) << name << " " << digitName(d);
        }
    }
}

// Each bone of the rig points exactly where ours does: the retargeting's definition.
TEST_P(Retarget, BonesTakeOurBonesDirections) {
    const PoseVector pose = shape("V");
    const JointTransforms rig = m_hand->joints(toAngles(pose, paperProfile()));
    const JointTransforms ours = forwardKinematics(m_hand->proportions(), pose);
    for (Digit d : kAll) {
        const DigitJoints j = digitJoints(d);
        for (int level = 0; level < 2; ++level) {
            const auto dir = [&](const JointTransforms& t) {
                return glm::normalize(glm::vec3(t[std::size_t(idx(j.at(level + 1)))][3]) -
                                      glm::vec3(t[std::size_t(idx(j.at(level)))][3]));
            };
            EXPECT_GT(glm::dot(dir(rig), dir(ours)), 0.9999f) << digitName(d) << " " << level;
        }
    }
}

TEST_P(Retarget, MirroredIsTheMirrorImage) {
    const PoseVector pose = shape("V");
    const JointTransforms plain = m_hand->joints(toAngles(pose, paperProfile()));
    m_hand->setMirrored(true);
    EXPECT_NE(m_hand->side(), GetParam().side);
    const JointTransforms mirrored = m_hand->joints(toAngles(pose, paperProfile()));
    for (int j = 0; j < kJointCount; ++j) {
        const glm::vec3 a(plain[std::size_t(j)][3]), b(mirrored[std::size_t(j)][3]);
        EXPECT_NEAR(a.x, -b.x, 1e-3f);
        EXPECT_NEAR(a.y, b.y, 1e-3f);
    }
}

TEST_P(Retarget, SkinFollowsTheBones) {
    std::vector<glm::vec3> positions, normals;
    const JointAngles fist = toAngles(shape("A"), paperProfile());
    m_hand->skin(fist, positions, normals);
    ASSERT_EQ(positions.size(), m_hand->vertexCount());
    ASSERT_EQ(normals.size(), positions.size());
    // Every vertex near the posed skeleton: no part left behind at the rest pose.
    const JointTransforms t = m_hand->joints(fist);
    float farthest = 0;
    for (const glm::vec3& v : positions) {
        float nearest = 1e9f;
        for (int j = idx(JointId::Wrist); j < kJointCount; ++j)
            nearest = std::min(nearest, glm::length(v - glm::vec3(t[std::size_t(j)][3])));
        farthest = std::max(farthest, nearest);
        EXPECT_NEAR(glm::length(normals[std::size_t(&v - positions.data())]), 1.0f, 1e-3f);
    }
    EXPECT_LT(farthest, 70.0f);
}

// The built rigs are our own hand, rigged in another frame and other units: retargeted, they
// are our hand again, joint for joint, in every built-in shape.
TEST_P(Retarget, ARigOfOurHandIsOurHand) {
    if (GetParam().naming == Naming::WebXr)
        GTEST_SKIP() << "the WebXR hand is a hand of its own";
    for (const auto& [name, code] : builtinAslTable()) {
        const PoseVector pose = shape(name);
        const JointTransforms rig = m_hand->joints(toAngles(pose, paperProfile()));
        HandModel ours = HandModel::standard();
        ours.setHandedness(GetParam().side);
        const JointTransforms fk = forwardKinematics(ours, pose);
        for (int j = idx(JointId::Wrist); j < kJointCount; ++j) {
            if (!jointDef(j).movable && j != idx(digitJoints(jointDef(j).digit).tip))
                continue; // (a Mixamo or VRM hand has no metacarpal nodes)
            EXPECT_LT(
                glm::length(glm::vec3(rig[std::size_t(j)][3]) - glm::vec3(fk[std::size_t(j)][3])),
                0.05f)
                << name << " " << jointDef(j).name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Rigs, Retarget,
                         ::testing::Values(RigCase{"webxr", Naming::WebXr, Handedness::Right},
                                           RigCase{"webxr", Naming::WebXr, Handedness::Left},
                                           RigCase{"mixamo", Naming::Mixamo, Handedness::Right},
                                           RigCase{"mixamo", Naming::Mixamo, Handedness::Left},
                                           RigCase{"vrm", Naming::Vrm, Handedness::Right},
                                           RigCase{"vrm", Naming::Vrm, Handedness::Left}),
                         [](const auto& info) {
                             return std::string(info.param.name) +
                                    (info.param.side == Handedness::Left ? "Left" : "Right");
                         });

} // namespace
} // namespace hc::rig::test

namespace hc::rig::test {
namespace {

// Our own hand exported as glTF (core/interop) and read back as a rigged hand: its joints are
// found by our names, and retargeted it is our hand again in every built-in shape.
TEST(ExportedHand, RetargetsToOurHand) {
    for (Handedness side : {Handedness::Right, Handedness::Left}) {
        interop::ExportInput in;
        auto motion = parseMotion("");
        ASSERT_TRUE(motion.ok());
        in.clips.push_back(interop::Clip{"neutral", *motion, paperProfile()});
        in.model.setHandedness(side);
        auto glb = interop::glbBytes(in);
        ASSERT_TRUE(glb.ok()) << glb.error().describe();
        auto file = parseRig(reinterpret_cast<const std::uint8_t*>(glb->data()), glb->size(), "");
        ASSERT_TRUE(file.ok()) << file.error().message;
        auto hand = RiggedHand::create(std::move(file.value()));
        ASSERT_TRUE(hand.ok()) << hand.error().message;
        EXPECT_EQ(hand->side(), side);
        EXPECT_GE(hand->map().at(JointId::IndexCmc), 0); // "index_cmc"
        HandModel ours = HandModel::standard();
        ours.setHandedness(side);
        for (const auto& [name, code] : builtinAslTable()) {
            const PoseVector pose = *builtinAslPose(name);
            const JointTransforms rig = hand->joints(toAngles(pose, paperProfile()));
            const JointTransforms fk = forwardKinematics(ours, pose);
            for (int j = idx(JointId::Wrist); j < kJointCount; ++j)
                EXPECT_LT(glm::length(glm::vec3(rig[std::size_t(j)][3]) -
                                      glm::vec3(fk[std::size_t(j)][3])),
                          0.05f)
                    << name << " " << jointDef(j).name;
        }
    }
}

} // namespace
} // namespace hc::rig::test

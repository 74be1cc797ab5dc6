// The drawn forearm (core/hand/forearm.h, docs/spec.md §4.4): it takes what of a pose's wrist
// rotation lies beyond the wrist's comfortable range, leaves the hand where the code puts it,
// and moves smoothly in spelled words and animations.

#include "forearm.h"

#include "asl_builtin.h"
#include "code.h"
#include "collision.h"
#include "fingerspelling.h"
#include "kinematics.h"
#include "seed_codes.h"
#include "shipped_poses.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace hc {
namespace {

std::size_t at(JointId j) {
    return static_cast<std::size_t>(idx(j));
}

// The hand's direction (the wrist frame's +y) in the forearm's frame: the visible wrist bend,
// flexion (+ toward the palm) and deviation (+ toward the thumb), degrees.
WristBend visibleBend(const JointTransforms& t) {
    const glm::mat3 forearm(t[at(JointId::Forearm)]);
    const glm::vec3 hand = glm::transpose(forearm) * glm::vec3(t[at(JointId::Wrist)][1]);
    return {glm::degrees(std::atan2(double(hand.z), double(hand.y))),
            glm::degrees(std::asin(std::clamp(double(hand.x), -1.0, 1.0)))};
}

// Angle (degrees) between two rotations, from the quaternion of the one into the other (in
// double, so that a turn of a hundredth of a degree is measured, not rounded).
double angleBetween(const glm::mat4& a, const glm::mat4& b) {
    const glm::dquat q = glm::quat_cast(glm::dmat3(glm::transpose(glm::mat3(a)) * glm::mat3(b)));
    const double v = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    return glm::degrees(2 * std::atan2(v, std::abs(q.w)));
}

// FNV-1a over the bits of every joint position of the hand (wrist and digits, as `pose`
// reports them) of the poses of `codes`.
unsigned long long handJointHash(const std::vector<PoseVector>& poses) {
    const HandModel model = HandModel::standard();
    unsigned long long h = 1469598103934665603ull;
    for (const PoseVector& p : poses) {
        const JointTransforms t = forwardKinematics(model, p);
        for (int j = idx(JointId::Wrist); j < kJointCount; ++j) {
            const glm::vec3 v(t[static_cast<std::size_t>(j)][3]);
            unsigned char b[sizeof v];
            std::memcpy(b, &v, sizeof v);
            for (unsigned char c : b)
                h = (h ^ c) * 1099511628211ull;
        }
    }
    return h;
}

TEST(Forearm, TheHandIsTheRolledPitchedAndYawedWristOfEveryShippedPose) {
    // The hand hangs from the wrist frame alone; that frame is the pose's translation, roll,
    // pitch and yaw, to the bit, whatever the forearm does.
    const HandModel model = HandModel::standard();
    for (const test::Shape& s : test::shippedShapes()) {
        const JointAngles a = toAngles(s.pose, paperProfile());
        const glm::vec3 shift(a[translationDof(0)], a[translationDof(1)], a[translationDof(2)]);
        const auto rot = [](double deg, glm::vec3 axis) {
            return glm::rotate(glm::mat4(1), glm::radians(float(deg)), axis);
        };
        const glm::mat4 wrist = glm::translate(glm::mat4(1), shift) *
                                rot(a[kWristRollDof], {0, 1, 0}) *
                                rot(a[kWristPitchDof], {1, 0, 0}) *
                                rot(-a[kWristYawDof], {0, 0, 1});
        const JointTransforms t = forwardKinematics(model, a);
        EXPECT_EQ(std::memcmp(&t[at(JointId::Wrist)], &wrist, sizeof wrist), 0) << s.name;
    }
}

TEST(Forearm, LeavesEveryJointPositionOfThePoseWhereItWas) {
    // The paper's codes (db/seed/paper.tsv, never changed) and the letters whose forearm turns
    // most, as shipped: the hash of their joints on the hand whose forearm turned with the
    // roll alone.
    std::vector<PoseVector> poses;
    for (const test::SeedEntry& e : test::readSeedEntries("paper.tsv")) {
        const Result<Motion> m = parseMotion(e.code);
        ASSERT_TRUE(m.ok()) << e.name;
        if (!m->isAnimation())
            poses.push_back(m->pose());
        else
            for (const Keyframe& k : m->animation().keys())
                poses.push_back(k.pose);
    }
    for (const char* code : {"a5b2c4d3e7f10g9i7j10k9m7n10o9q7r10s9u4v4",
                             "ab2C2D6i7j10k9m7n10o9q7r10s9u4v4", "a3b3D2hk6Lm7n10o9q7r10s9v4",
                             "ab2C2D6i7j10k9m7n10o9q7r10s9v4", "w2V3U", "W3v2u3xYz"})
        poses.push_back(parseCode(code).value());
    EXPECT_EQ(handJointHash(poses), 0xe386b73a36aa0145ull) << std::hex << handJointHash(poses);
}

TEST(Forearm, TheVisibleWristBendStaysWithinItsComfortableRange) {
    const HandModel model = HandModel::standard();
    const WristComfort c = kWristComfort;
    constexpr double kRounding = 1e-3;
    for (const test::Shape& s : test::shippedShapes()) {
        const WristBend b = visibleBend(forwardKinematics(model, s.pose));
        EXPECT_LE(b.flexion, c.flexion + kRounding) << s.name;
        EXPECT_GE(b.flexion, -c.extension - kRounding) << s.name;
        EXPECT_LE(b.deviation, c.radial + kRounding) << s.name;
        EXPECT_GE(b.deviation, -c.ulnar - kRounding) << s.name;
    }
    // Past every joint limit too.
    for (double v = -180; v <= 180; v += 7.5)
        for (double w = -180; w <= 180; w += 7.5) {
            JointAngles a{};
            a[kWristPitchDof] = v;
            a[kWristYawDof] = w;
            const WristBend b = visibleBend(forwardKinematics(model, a));
            ASSERT_LE(b.flexion, c.flexion + kRounding) << v << " " << w;
            ASSERT_GE(b.flexion, -c.extension - kRounding) << v << " " << w;
            ASSERT_LE(b.deviation, c.radial + kRounding) << v << " " << w;
            ASSERT_GE(b.deviation, -c.ulnar - kRounding) << v << " " << w;
        }
}

TEST(Forearm, ASmallBendStaysInTheWrist) {
    // Within half the comfortable range the forearm does not move.
    const HandModel model = HandModel::standard();
    JointAngles a{};
    a[kWristRollDof] = 40;
    a[kWristPitchDof] = 25;
    a[kWristYawDof] = -15;
    const JointTransforms t = forwardKinematics(model, a);
    EXPECT_NEAR(forearmDirection(t).y, 1.0f, 1e-6f);
    const WristBend b = visibleBend(t);
    EXPECT_NEAR(b.flexion, 25, 1e-3);
    EXPECT_NEAR(b.deviation, -15, 1e-3);
}

TEST(Forearm, GHPAndQTurnTheForearm) {
    // Each of them bends the wrist 80 degrees: the wrist keeps 53, the forearm turns 27 out of
    // the vertical: G and H across the body, P and Q forward.
    const HandModel model = HandModel::standard();
    for (const char* name : {"G", "H", "P", "Q"}) {
        const JointTransforms t = forwardKinematics(model, builtinAslPose(name).value());
        const glm::vec3 d = forearmDirection(t);
        const double fromVertical = glm::degrees(std::acos(double(d.y)));
        EXPECT_GT(fromVertical, 20) << name;
        EXPECT_LT(fromVertical, 45) << name;
        if (std::string(name) == "G" || std::string(name) == "H")
            EXPECT_GT(std::abs(d.x), std::abs(d.z)) << name << ": sideways";
        else
            EXPECT_GT(d.z, std::abs(d.x)) << name << ": toward the viewer";
    }
    // The point `pose` reports, 100 mm down the neutral forearm.
    const glm::vec3 p = forearmPoint(forwardKinematics(model, JointAngles{}), 100);
    EXPECT_NEAR(glm::length(p - glm::vec3(0, -100, 0)), 0.0f, 1e-4f);
}

// The largest turn of the forearm between two samples of `a` (`perFrame` samples a frame),
// of the hand over the same step, and the largest ratio of the two where the hand turns.
struct Turn {
    double forearm = 0, hand = 0, ratio = 0, still = 0;
};
Turn largestTurn(const Animation& a, int perFrame) {
    const HandModel model = HandModel::standard();
    Turn out;
    JointTransforms last = forwardKinematics(model, a.sample(0, paperProfile()));
    for (int i = 1; i <= int(a.lastFrame()) * perFrame; ++i) {
        const JointTransforms t =
            forwardKinematics(model, a.sample(double(i) / perFrame, paperProfile()));
        const double forearm = angleBetween(last[at(JointId::Forearm)], t[at(JointId::Forearm)]);
        const double hand = angleBetween(last[at(JointId::Wrist)], t[at(JointId::Wrist)]);
        out.forearm = std::max(out.forearm, forearm);
        out.hand = std::max(out.hand, hand);
        if (hand > 0.01)
            out.ratio = std::max(out.ratio, forearm / hand);
        else
            out.still = std::max(out.still, forearm);
        last = t;
    }
    return out;
}

TEST(Forearm, MovesSmoothlyInSpelledWordsAndAnimations) {
    // The forearm's share is a smooth function of the wrist's angles, so between two samples
    // it never turns much more than the hand does (it takes the roll and at most what the
    // pitch and yaw add), and not at all while the hand holds still: no flip between keys.
    // At 30 fps it turns no more than the hand's fastest turn of the same run.
    std::vector<std::pair<std::string, Animation>> runs;
    for (const char* word : {"ABCDEFGHIJKLMNOPQRSTUVWXYZ", "GPHQGQPH", "HELLO", "QUIZ JAG",
                             "0123456789", "PYG"})
        for (double lps : {2.0, 6.0}) {
            SpellOptions o;
            o.lettersPerSecond = lps;
            runs.emplace_back(std::string(word) + " @" + std::to_string(int(lps)),
                              fingerspell(word, builtinLetterProvider(), o).value().animation);
        }
    for (const std::string& f : test::seedFiles())
        for (const test::SeedEntry& e : test::readSeedEntries(f)) {
            const Result<Motion> m = parseMotion(e.code);
            if (m.ok() && m->isAnimation())
                runs.emplace_back(e.name, m->animation());
        }
    ASSERT_GT(runs.size(), 20u);
    double worstRatio = 0;
    for (const auto& [name, animation] : runs) {
        const Turn frame = largestTurn(animation, 1);
        EXPECT_LE(frame.forearm, frame.hand + 1e-6) << name;
        const Turn fine = largestTurn(animation, 8);
        EXPECT_LE(fine.ratio, 1.5) << name;
        EXPECT_LE(fine.still, 1e-3) << name;
        worstRatio = std::max(worstRatio, fine.ratio);
    }
    std::printf("[ forearm  ] largest forearm/hand turn ratio %.3f\n", worstRatio);
}

TEST(Forearm, AFistBentTowardThePalmClearsTheForearm) {
    // Past the wrist's comfortable range the forearm turns with the hand, so even a fist
    // flexed 80 degrees (tests/core/static_collision_test.cpp measures the shipped poses)
    // keeps its fingers off the forearm.
    const CollisionMeasure measure(HandModel::standard());
    for (const char* code : {"a6Bc8d7e7f10g9i7j10k9m7n10o9q7r10s9v4",
                             "a6Bc8d7e7f10g9i7j10k9m7n10o9q7r10s9V4", "e9f11g9i9j11k9m9n11o9q9r11s9v4"}) {
        const Interpenetration r =
            measure.forearm(forwardKinematics(measure.model(), parseCode(code).value()));
        EXPECT_EQ(r.depth, 0.0f) << code << ": " << r.describe();
    }
}

} // namespace
} // namespace hc

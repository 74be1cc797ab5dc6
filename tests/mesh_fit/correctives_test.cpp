// Pose-space correctives (core/mesh/correctives.h, fitted by core/mesh/fit/correctives_fit.h):
// the fit reproduces what it is fitted to, the packed form survives a round trip and rejects
// damage, the build's correctives belong to the default mesh only, and they do most of the
// untangling's work on poses they were not fitted on.

#include "correctives.h"
#include "correctives_fit.h"
#include "joint_limits.h"
#include "sample_poses.h"
#include "skin_quality.h"
#include "skinning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace hc {
namespace {

const HandModel& rightModel() {
    static const HandModel m = [] {
        HandModel model = HandModel::standard();
        model.setHandedness(Handedness::Right);
        model.setBendOrder(BendOrder::BaseToTip); // 'e' bends the index MCP
        return model;
    }();
    return m;
}

const HandMesh& rightMesh() {
    static const HandMesh m = buildHandMesh(rightModel());
    return m;
}

BoneMotions motionsOf(const JointAngles& a) {
    const JointTransforms bind = forwardKinematics(rightModel(), JointAngles{});
    const JointTransforms pose = forwardKinematics(rightModel(), a);
    BoneMotions m;
    for (std::size_t j = 0; j < kJointCount; ++j)
        m[j] = pose[j] * glm::inverse(bind[j]);
    return m;
}

// A made-up displacement the tables can hold closely: for the vertices of the index knuckle
// blended with the palm (so that the knuckle's bend is what changes their neighbourhood), along the
// index MCP's own x axis, proportional to how far that knuckle bends past 30 degrees (a hinge:
// piecewise linear in the joint's rotation).
glm::vec3 madeUp(const HandMesh& mesh, std::size_t v, const JointAngles& a, const BoneMotions& m) {
    const std::array<float, kJointCount> w = movingWeights(mesh, v);
    if (mesh.joints[v][0] != idx(JointId::IndexMcp) || !(w[idx(JointId::Wrist)] > 0.0f))
        return glm::vec3(0);
    const double bend = a[static_cast<std::size_t>(bendDof(Digit::Index, 0))];
    const float amount = float(std::max(0.0, bend - 30.0) / 60.0); // mm
    return glm::mat3(m[idx(JointId::IndexMcp)]) * glm::vec3(amount, 0, 0);
}

std::vector<JointAngles> indexBends(int count, double from, double to) {
    std::vector<JointAngles> out;
    for (int i = 0; i < count; ++i) {
        JointAngles a{};
        a[static_cast<std::size_t>(bendDof(Digit::Index, 0))] =
            from + (to - from) * double(i) / double(count - 1);
        out.push_back(a);
    }
    return out;
}

SkinCorrectives fitMadeUp() {
    const std::vector<JointAngles> poses = indexBends(61, -20, 90);
    std::vector<BoneMotions> motions;
    for (const JointAngles& a : poses)
        motions.push_back(motionsOf(a));
    const HandMesh& mesh = rightMesh();
    CorrectiveFitOptions options;
    options.minDisplacement = 0.01f;
    return fitSkinCorrectives(
        mesh, motions,
        [&](std::size_t i, std::vector<glm::vec3>& d) {
            for (std::size_t v = 0; v < d.size(); ++v)
                d[v] = madeUp(mesh, v, poses[i], motions[i]);
        },
        options);
}

TEST(Correctives, TheFitReproducesAHingeItWasFittedTo) {
    const SkinCorrectives c = fitMadeUp();
    ASSERT_FALSE(c.empty());
    const HandMesh& mesh = rightMesh();
    // Poses between the fitted ones.
    float worst = 0;
    for (const JointAngles& a : indexBends(23, -15, 85)) {
        const BoneMotions m = motionsOf(a);
        std::vector<glm::vec3> p(mesh.positions.size(), glm::vec3(0));
        c.apply(m, p);
        for (std::size_t v = 0; v < p.size(); ++v)
            worst = std::max(worst, glm::length(p[v] - madeUp(mesh, v, a, m)));
    }
    // The hinge's kink falls between knots: a knot spacing of 20 degrees rounds it by less than
    // a tenth of its slope times the spacing (1/60 mm per degree x 20 degrees / 10).
    EXPECT_LT(worst, 0.04f);
}

TEST(Correctives, TheBindPoseGetsNoDisplacement) {
    const SkinCorrectives* c = defaultSkinCorrectives(rightMesh());
    ASSERT_NE(c, nullptr);
    std::vector<glm::vec3> p(rightMesh().positions.size(), glm::vec3(0));
    c->apply(motionsOf(JointAngles{}), p);
    for (const glm::vec3& d : p)
        ASSERT_LT(glm::length(d), 1e-5f);
}

TEST(Correctives, PackingRoundTripsExactly) {
    const SkinCorrectives c = fitMadeUp();
    const std::vector<std::uint32_t> words = c.pack();
    const SkinCorrectives back = SkinCorrectives::unpack(words.data(), words.size());
    EXPECT_EQ(back.pack(), words);
    EXPECT_EQ(back.vertexCount(), c.vertexCount());
}

TEST(Correctives, DamagedPackingsGiveNone) {
    const std::vector<std::uint32_t> words = fitMadeUp().pack();
    EXPECT_TRUE(SkinCorrectives::unpack(nullptr, 0).empty());
    EXPECT_TRUE(SkinCorrectives::unpack(words.data(), words.size() - 1).empty());
    std::vector<std::uint32_t> bad = words;
    bad[0] ^= 1u; // magic
    EXPECT_TRUE(SkinCorrectives::unpack(bad.data(), bad.size()).empty());
    bad = words;
    bad[1] += 1; // version
    EXPECT_TRUE(SkinCorrectives::unpack(bad.data(), bad.size()).empty());
    bad = words;
    bad[2] = 5; // fewer mesh vertices than the vertex indices reach
    EXPECT_TRUE(SkinCorrectives::unpack(bad.data(), bad.size()).empty());
    bad = words;
    bad[7] = 999; // the first table's joint
    EXPECT_TRUE(SkinCorrectives::unpack(bad.data(), bad.size()).empty());
}

TEST(Correctives, TheBuildsBelongToTheDefaultMeshAndItsMirrorOnly) {
    EXPECT_NE(defaultSkinCorrectives(rightMesh()), nullptr);
    HandModel left = rightModel();
    left.setHandedness(Handedness::Left);
    EXPECT_NE(defaultSkinCorrectives(buildHandMesh(left)), nullptr);
    HandMesh other = rightMesh();
    std::size_t blended = 0;
    while (!(other.weights[blended][1] > 0.0f))
        ++blended;
    other.weights[blended] = glm::vec4(1, 0, 0, 0);
    EXPECT_EQ(defaultSkinCorrectives(other), nullptr);
    EXPECT_EQ(Skinner(rightModel(), other).correctives(), nullptr);
    EXPECT_EQ(Skinner(rightModel(), rightMesh()).correctives(),
              defaultSkinCorrectives(rightMesh()));
}

// On random poses (another seed than the build's fit), the correctives alone turn over far
// fewer triangles than the relaxed blend, and the untangling after them moves fewer vertices.
TEST(Correctives, TheyDoMostOfTheUntanglingOnPosesTheyWereNotFittedOn) {
    const HandModel& model = rightModel();
    const Skinner skinner(model, rightMesh());
    ASSERT_NE(skinner.correctives(), nullptr);
    Skinner without(model, rightMesh());
    without.setCorrectives(nullptr);
    const SkinMeasure measure(model, rightMesh());
    int relaxedFlips = 0, correctedFlips = 0;
    std::size_t movedWithout = 0, movedWith = 0;
    std::vector<glm::vec3> p, n;
    for (const JointAngles& a : correctiveSamplePoses(model, 30, 99)) {
        const JointTransforms pose = forwardKinematics(model, a);
        skinner.skin(pose, p, n, SkinCorrection::Relax);
        relaxedFlips += measure.measure(pose, p).flippedTriangles;
        skinner.skin(pose, p, n, SkinCorrection::Corrected);
        correctedFlips += measure.measure(pose, p).flippedTriangles;
        std::size_t moved = 0;
        skinner.skin(pose, p, n, SkinCorrection::Untangle, &moved);
        movedWith += moved;
        EXPECT_EQ(measure.measure(pose, p).flippedTriangles, 0);
        without.skin(pose, p, n, SkinCorrection::Untangle, &moved);
        movedWithout += moved;
    }
    std::cout << "30 random poses: flips relaxed " << relaxedFlips << ", corrected "
              << correctedFlips << "; vertices untangled " << movedWithout << " without, "
              << movedWith << " after the correctives\n";
    EXPECT_GT(relaxedFlips, 300);
    EXPECT_LT(correctedFlips, relaxedFlips / 4);
    EXPECT_LT(movedWith, movedWithout / 2);
}

} // namespace
} // namespace hc

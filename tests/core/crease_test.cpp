// The crease smoother (core/mesh/internal/mesh_crease.h) after the shipped skinning: it takes the
// creases out of the web of the poses it can lay flat, leaves a pose without creases bit for bit,
// never turns a triangle over, never moves a rigidly skinned vertex and never makes the web worse.
//     build/tests/core_tests --gtest_filter='Crease.*'

#include "correctives.h"
#include "mesh_crease.h"
#include "profile.h"
#include "sample_poses.h"
#include "shipped_poses.h"
#include "skin_quality.h"
#include "skinning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace hc {
namespace {

// The bound of tests/core/skin_quality_test.cpp (not to be loosened to pass).
constexpr float kMaxWebDihedralChange = 60.0f; // degrees

// The smoother's input: the shipped skin without its own crease smoothing.
Skinner uncreased(const HandModel& model, const HandMesh& mesh) {
    Skinner s(model, mesh);
    s.setSmoothsCreases(false);
    return s;
}

struct Fixture {
    HandModel model = HandModel::standard();
    HandMesh mesh = buildHandMesh(model);
    Skinner skinner = uncreased(model, mesh);
    SkinMeasure measure{model, mesh};
    mesh::CreaseSmoother smoother{model, mesh};
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

JointTransforms poseOf(const std::string& name) {
    return forwardKinematics(fixture().model, toAngles(test::shippedPose(name), paperProfile()));
}

TEST(Crease, WatchesTheThumbsBlendZone) {
    EXPECT_GT(fixture().smoother.watchedEdges(), 1000u);
}

TEST(Crease, LeavesAPoseWithoutCreasesBitForBit) {
    const Fixture& f = fixture();
    const JointTransforms pose = forwardKinematics(f.model, JointAngles{});
    std::vector<glm::vec3> p, normals;
    f.skinner.skin(pose, p, normals);
    const std::vector<glm::vec3> before = p;
    EXPECT_EQ(f.smoother.apply(pose, p), 0u);
    ASSERT_EQ(p.size(), before.size());
    for (std::size_t v = 0; v < p.size(); ++v)
        ASSERT_EQ(std::memcmp(&p[v], &before[v], sizeof(glm::vec3)), 0) << v;
}

// Poses whose web creases past the bound in the shipped skin and comes under it with the stage.
TEST(Crease, TakesTheWebsCreaseOutOfMilderPoses) {
    const Fixture& f = fixture();
    for (const std::string name : {"Victory", "Bent", "Eight", "X", "Nine", "D", "U"}) {
        const JointTransforms pose = poseOf(name);
        std::vector<glm::vec3> p, normals;
        f.skinner.skin(pose, p, normals);
        const SkinQuality shipped = f.measure.measure(pose, p);
        EXPECT_GT(f.smoother.apply(pose, p), 0u) << name;
        const SkinQuality q = f.measure.measure(pose, p);
        EXPECT_GT(shipped.webDihedralChange, kMaxWebDihedralChange) << name;
        EXPECT_LE(q.webDihedralChange, kMaxWebDihedralChange) << name;
        EXPECT_EQ(q.flippedTriangles, 0) << name;
    }
}

// Over every shipped pose: no flips added, no rigid vertex moved, the web no worse, finite; and
// every pose it changes (it gives up on, or gives back, those where the thumb presses the skin
// into a pocket) ends within the web's bound.
TEST(Crease, NeverMakesAShippedPoseWorse) {
    const Fixture& f = fixture();
    int improved = 0;
    for (const test::Shape& s : test::shippedShapes()) {
        const JointTransforms pose = forwardKinematics(f.model, toAngles(s.pose, paperProfile()));
        std::vector<glm::vec3> p, normals;
        f.skinner.skin(pose, p, normals);
        const std::vector<glm::vec3> before = p;
        const SkinQuality shipped = f.measure.measure(pose, p);
        const std::size_t moved = f.smoother.apply(pose, p);
        const SkinQuality q = f.measure.measure(pose, p);
        if (moved > 0) {
            EXPECT_LE(q.webDihedralChange, kMaxWebDihedralChange) << s.name;
        }
        EXPECT_LE(q.flippedTriangles, shipped.flippedTriangles) << s.name;
        EXPECT_LE(q.webDihedralChange, shipped.webDihedralChange + 1e-3f) << s.name;
        improved += q.webDihedralChange < shipped.webDihedralChange - 1.0f;
        for (std::size_t v = 0; v < p.size(); ++v) {
            ASSERT_TRUE(std::isfinite(p[v].x) && std::isfinite(p[v].y) && std::isfinite(p[v].z))
                << s.name << " v" << v;
            if (f.mesh.weights[v][1] == 0.0f) {
                ASSERT_EQ(p[v], before[v]) << s.name << " v" << v;
            }
        }
    }
    EXPECT_GT(improved, 20);
}

// Out-of-sample poses (the correctives' sampler, another seed than their fit's): no flip added,
// the web no worse.
TEST(Crease, RandomPosesGetNoNewFlips) {
    const Fixture& f = fixture();
    int moved = 0;
    for (const JointAngles& a : correctiveSamplePoses(f.model, 40, 3)) {
        const JointTransforms pose = forwardKinematics(f.model, a);
        std::vector<glm::vec3> p, normals;
        f.skinner.skin(pose, p, normals);
        const SkinQuality shipped = f.measure.measure(pose, p);
        moved += f.smoother.apply(pose, p) > 0;
        const SkinQuality q = f.measure.measure(pose, p);
        EXPECT_LE(q.flippedTriangles, shipped.flippedTriangles);
        EXPECT_LE(q.webDihedralChange, shipped.webDihedralChange + 1e-3f);
    }
    EXPECT_GT(moved, 0);
}

// A left hand (the mirrored mesh, its own bind normals and bone rotations) smooths to the
// mirror of the right.
TEST(Crease, LeftHandSmoothsToTheMirrorOfTheRight) {
    HandModel leftModel = HandModel::standard();
    leftModel.setHandedness(Handedness::Left);
    const HandMesh leftMesh = buildHandMesh(leftModel);
    const Skinner leftSkinner = uncreased(leftModel, leftMesh);
    const mesh::CreaseSmoother leftSmoother(leftModel, leftMesh);
    const Fixture& f = fixture();
    for (const std::string name : {"Victory", "Curved 3"}) {
        const JointTransforms right = poseOf(name);
        JointAngles angles{};
        for (const test::Shape& s : test::shippedShapes())
            if (s.name == name)
                angles = toAngles(s.pose, paperProfile());
        const JointTransforms left = forwardKinematics(leftModel, angles);
        std::vector<glm::vec3> r, l, normals;
        f.skinner.skin(right, r, normals);
        leftSkinner.skin(left, l, normals);
        EXPECT_GT(f.smoother.apply(right, r), 0u) << name;
        EXPECT_GT(leftSmoother.apply(left, l), 0u) << name;
        ASSERT_EQ(l.size(), r.size());
        for (std::size_t v = 0; v < r.size(); ++v)
            ASSERT_NEAR(glm::length(l[v] - r[v] * glm::vec3(-1, 1, 1)), 0.0f, 0.05f)
                << name << " v" << v;
    }
}

TEST(Crease, IsDeterministic) {
    const Fixture& f = fixture();
    const JointTransforms pose = poseOf("Victory");
    std::vector<glm::vec3> a, b, normals;
    f.skinner.skin(pose, a, normals);
    b = a;
    f.smoother.apply(pose, a);
    f.smoother.apply(pose, b);
    ASSERT_EQ(a, b);
}

TEST(Crease, BadInputNeitherCrashesNorSpreads) {
    const Fixture& f = fixture();
    const JointTransforms pose = poseOf("Victory");
    std::vector<glm::vec3> wrongSize(10, glm::vec3(1));
    EXPECT_EQ(f.smoother.apply(pose, wrongSize), 0u);
    EXPECT_EQ(wrongSize, std::vector<glm::vec3>(10, glm::vec3(1)));
    // A NaN in the input: the stage gives back what it was given or stays finite elsewhere.
    std::vector<glm::vec3> p, normals;
    f.skinner.skin(pose, p, normals);
    const std::size_t bad = 0;
    p[bad] = glm::vec3(std::numeric_limits<float>::quiet_NaN());
    const std::vector<glm::vec3> before = p;
    f.smoother.apply(pose, p);
    for (std::size_t v = 0; v < p.size(); ++v)
        if (v != bad && std::isfinite(before[v].x)) {
            EXPECT_TRUE(std::isfinite(p[v].x) && std::isfinite(p[v].y) && std::isfinite(p[v].z))
                << v;
        }
    // An empty mesh: nothing to do.
    const HandMesh empty;
    const mesh::CreaseSmoother none(f.model, empty);
    std::vector<glm::vec3> nothing;
    EXPECT_EQ(none.apply(pose, nothing), 0u);
    EXPECT_EQ(none.watchedEdges(), 0u);
}

} // namespace
} // namespace hc

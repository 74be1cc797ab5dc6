// The offline skin target (core/mesh/fit/skin_target.h) over every shipped entry
// (db/seed/*.tsv) at every key of every animation, against the bounds of
// tests/core/skin_quality_test.cpp, and its contract: it moves only blended vertices, stays
// finite and no worse on flips on random poses, is deterministic and continuous in the pose
// where its input is. The worst figure of each measure, and its pose, is what tools/skintarget
// prints (built with -DHANDCODE_TOOLS=ON):
//     build/tests/mesh_fit_tests --gtest_filter='SkinTarget.*'
//     build/tools/skintarget db/seed/*.tsv

#include "joint_limits.h"
#include "motion.h"
#include "profile.h"
#include "shipped_poses.h"
#include "skin_quality.h"
#include "skin_target.h"
#include "skinning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>

namespace hc {
namespace {

// The bounds of tests/core/skin_quality_test.cpp (not to be loosened to pass).
constexpr int kMaxFlippedTriangles = 0;
constexpr float kMaxEdgeStretch = 3.0f;
constexpr float kMaxWebDihedralChange = 60.0f;   // degrees
constexpr float kMaxSegmentRadiusChange = 0.06f; // +-6 % of the bind mean radius
// Poses 0.5 degrees apart in every rotation where the blend folds: no vertex of the target
// moves more than this (mm) further than the same vertex of its input moves.
constexpr float kMaxJump = 2.5f;

using test::Shape;
using test::shippedShapes;

// The solver's input is what the build fits the correctives from: the untangled skin without
// them.
Skinner untangling(const HandModel& model, const HandMesh& mesh) {
    Skinner s(model, mesh);
    s.setCorrectives(nullptr);
    return s;
}

struct Fixture {
    HandModel model = HandModel::standard();
    HandMesh mesh = buildHandMesh(model);
    Skinner skinner = untangling(model, mesh);
    SkinMeasure measure{model, mesh};
    mesh::SkinTargetSolver solver{model, mesh};

    // The untangled skin of `angles` and its target.
    void solve(const JointAngles& angles, std::vector<glm::vec3>& skinned,
               std::vector<glm::vec3>& target, JointTransforms& pose) const {
        pose = forwardKinematics(model, angles);
        std::vector<glm::vec3> normals;
        skinner.skin(pose, skinned, normals);
        target = skinned;
        solver.solve(pose, target);
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

struct Worst {
    SkinQuality q;
    std::string flipped, stretch, web, radius;
};

// The worst of each measure of the target over the shipped poses (computed once).
const Worst& shippedWorst() {
    static const Worst w = [] {
        const Fixture& f = fixture();
        Worst out;
        std::vector<glm::vec3> skinned, target;
        JointTransforms pose;
        for (const Shape& s : shippedShapes()) {
            f.solve(toAngles(s.pose, paperProfile()), skinned, target, pose);
            const SkinQuality q = f.measure.measure(pose, target);
            if (q.flippedTriangles > out.q.flippedTriangles || out.flipped.empty())
                out.q.flippedTriangles = q.flippedTriangles, out.flipped = s.name;
            if (q.edgeStretch > out.q.edgeStretch)
                out.q.edgeStretch = q.edgeStretch, out.stretch = s.name;
            if (q.webDihedralChange > out.q.webDihedralChange)
                out.q.webDihedralChange = q.webDihedralChange, out.web = s.name;
            if (q.segmentRadiusChange > out.q.segmentRadiusChange)
                out.q.segmentRadiusChange = q.segmentRadiusChange, out.radius = s.name;
        }
        return out;
    }();
    return w;
}

JointAngles randomAngles(const HandModel& model, std::mt19937& random) {
    JointAngles a{};
    for (int dof = 0; dof < 23; ++dof) { // the rotations (x, y, z only translate)
        const DofRange r = dofRange(dof, model.bendOrder());
        const double lo = std::isfinite(r.min) ? r.min : -90,
                     hi = std::isfinite(r.max) ? r.max : 90;
        a[static_cast<std::size_t>(dof)] = std::uniform_real_distribution<double>(lo, hi)(random);
    }
    return a;
}

bool finite(const std::vector<glm::vec3>& p) {
    return std::all_of(p.begin(), p.end(), [](const glm::vec3& x) {
        return std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z);
    });
}

TEST(SkinTarget, NoTriangleFlipsInAnyShippedShape) {
    EXPECT_LE(shippedWorst().q.flippedTriangles, kMaxFlippedTriangles) << shippedWorst().flipped;
}

TEST(SkinTarget, NoEdgeStretchesPastTheBound) {
    EXPECT_LE(shippedWorst().q.edgeStretch, kMaxEdgeStretch) << shippedWorst().stretch;
}

// Every segment, the thumb's metacarpal included (the shipped skin misses it: 12.8 % in D).
TEST(SkinTarget, FingerSegmentsKeepTheirVolume) {
    EXPECT_LE(shippedWorst().q.segmentRadiusChange, kMaxSegmentRadiusChange)
        << shippedWorst().radius;
}

// The web's dihedral bound is not asked of the target itself: without the crease stage that
// follows the correctives in the shipped skin, the target's web still creases (91.6 degrees
// worst, Nineteen @10). The shipped skin's web is held to the bound in
// tests/core/skin_quality_test.cpp.

// The other preset, SkinTargetOptions::smoothWeb(), brings O's web within the bound (the
// defaults leave 112 degrees) and Ten (paper)'s (138): 49 and 55 degrees measured, no flip
// (figures measured with the ring around the thumb's base at the wrist counted as web).
TEST(SkinTarget, TheWebPresetSmoothsTheWebOfOAndTen) {
    const Fixture& f = fixture();
    const mesh::SkinTargetSolver web(f.model, f.mesh, mesh::SkinTargetOptions::smoothWeb());
    std::vector<glm::vec3> skinned, normals;
    int checked = 0;
    for (const Shape& s : shippedShapes()) {
        if (s.name != "O" && s.name != "Ten (paper) @0")
            continue;
        ++checked;
        const JointTransforms pose = forwardKinematics(f.model, toAngles(s.pose, paperProfile()));
        f.skinner.skin(pose, skinned, normals);
        web.solve(pose, skinned);
        const SkinQuality q = f.measure.measure(pose, skinned);
        EXPECT_LE(q.webDihedralChange, kMaxWebDihedralChange) << s.name;
        EXPECT_EQ(q.flippedTriangles, 0) << s.name;
    }
    EXPECT_EQ(checked, 2);
}

TEST(SkinTarget, MovesOnlyBlendedVertices) {
    const Fixture& f = fixture();
    std::vector<glm::vec3> skinned, target;
    JointTransforms pose;
    std::size_t moved = 0;
    for (const Shape& s : shippedShapes()) {
        if (s.name != "D" && s.name != "W" && s.name != "A")
            continue;
        f.solve(toAngles(s.pose, paperProfile()), skinned, target, pose);
        for (std::size_t v = 0; v < target.size(); ++v) {
            if (f.mesh.weights[v][1] > 0.0f) {
                moved += target[v] != skinned[v];
                continue;
            }
            ASSERT_EQ(target[v], skinned[v]) << s.name << ", vertex " << v;
        }
    }
    EXPECT_GT(moved, 0u);
}

TEST(SkinTarget, StaysFiniteAndNoWorseOnRandomPosesWithinTheLimits) {
    const Fixture& f = fixture();
    std::mt19937 random(2026);
    std::vector<glm::vec3> skinned, target;
    JointTransforms pose;
    for (int i = 0; i < 20; ++i) {
        f.solve(randomAngles(f.model, random), skinned, target, pose);
        ASSERT_TRUE(finite(target)) << "pose " << i;
        EXPECT_LE(f.measure.measure(pose, target).flippedTriangles,
                  f.measure.measure(pose, skinned).flippedTriangles)
            << "pose " << i;
    }
}

TEST(SkinTarget, IsDeterministic) {
    const Fixture& f = fixture();
    const mesh::SkinTargetSolver other(f.model, f.mesh);
    std::mt19937 random(7);
    const JointTransforms pose = forwardKinematics(f.model, randomAngles(f.model, random));
    std::vector<glm::vec3> skinned, normals;
    f.skinner.skin(pose, skinned, normals);
    std::vector<glm::vec3> a = skinned, b = skinned, c = skinned;
    f.solver.solve(pose, a);
    f.solver.solve(pose, b);
    other.solve(pose, c);
    EXPECT_EQ(a, b);
    EXPECT_EQ(a, c);
}

// The largest distance a target vertex moves beyond its input's move when every rotation of
// each start pose turns `step` degrees further.
float extraMove(const std::vector<JointAngles>& starts, double step) {
    const Fixture& f = fixture();
    float worst = 0;
    for (const JointAngles& a : starts) {
        JointAngles b = a;
        for (int dof = 0; dof < 23; ++dof)
            b[static_cast<std::size_t>(dof)] += step;
        std::vector<glm::vec3> skinnedA, targetA, skinnedB, targetB;
        JointTransforms pose;
        f.solve(a, skinnedA, targetA, pose);
        f.solve(b, skinnedB, targetB, pose);
        for (std::size_t v = 0; v < targetA.size(); ++v)
            worst = std::max(worst, glm::length(targetB[v] - targetA[v]) -
                                        glm::length(skinnedB[v] - skinnedA[v]));
    }
    return worst;
}

std::vector<JointAngles> shippedAngles(std::initializer_list<const char*> names) {
    std::vector<JointAngles> out;
    for (const Shape& s : shippedShapes())
        if (std::find(names.begin(), names.end(), s.name) != names.end())
            out.push_back(toAngles(s.pose, paperProfile()));
    EXPECT_EQ(out.size(), names.size());
    return out;
}

// Continuous in the pose where its input is: the shipped skin of poses the blend does not
// fold (the untangling leaves them alone; A, S and B do fold, at the finger knuckles). Every
// rotation turned 0.5 degrees further moves no target vertex more than 0.15 mm beyond its
// input's move (0.04 mm measured), 0.1 degrees no more than 0.03 mm
// (0.008 mm): the excess shrinks with the step.
TEST(SkinTarget, IsContinuousWhereItsInputIs) {
    const std::vector<JointAngles> starts =
        shippedAngles({"C", "F", "OK", "Flattened O", "Cylinder Grasp", "Five"});
    const float half = extraMove(starts, 0.5), tenth = extraMove(starts, 0.1);
    std::cout << "largest extra move of the target, unfolded poses: " << half
              << " mm over 0.5 degrees, " << tenth << " mm over 0.1\n";
    EXPECT_LE(half, 0.15f);
    EXPECT_LE(tenth, 0.03f);
}

// Where the blend folds (D, W, O, U) the shipped untangling that makes the input is not
// continuous itself (its folds join in rounds, settled vertices stop): W's input moves 2.6 mm
// for 0.06 degrees, 0.17 mm for 0.01; D's 0.46 mm for 0.004. The target follows it within
// 2.5 mm over 0.5 degrees (1.9 mm measured over every shipped pose, K;
// tools/skintarget --continuity 0.5).
TEST(SkinTarget, FollowsItsInputWhereTheBlendFolds) {
    const float half = extraMove(shippedAngles({"D", "W", "O", "U"}), 0.5);
    std::cout << "largest extra move of the target, folded poses: " << half
              << " mm over 0.5 degrees\n";
    EXPECT_LE(half, kMaxJump);
}

} // namespace
} // namespace hc

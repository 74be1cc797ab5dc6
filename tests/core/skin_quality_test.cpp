// Skin quality over every shipped entry (db/seed/*.tsv) at every key of every animation: the
// measures of core/mesh/skin_quality.h, bounded. The worst entry per measure is printed for
// both skinning methods, with and without the relaxation (docs/skinning.md, "Skin quality"):
//     build/tests/core_tests --gtest_filter='SkinQuality.*'

#include "correctives.h"
#include "joint_limits.h"
#include "motion.h"
#include "profile.h"
#include "sample_poses.h"
#include "shipped_poses.h"
#include "skin_quality.h"
#include "skinning.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <string>

namespace hc {
namespace {

// The bounds (not to be loosened to pass; docs/skinning.md, "Skin quality", has the figures).
// All are met: the flips by the untangling, the edge stretch, the segment radius by the
// correctives fitted to the offline skin target (it keeps the thenar's volume), the web
// dihedral because the taught shapes' thumbs come round in front of the palm (a metacarpal
// pressed flat across it folds the web past 150 degrees) and the web leaves out the ring around
// the thumb's base at the wrist (skin_quality.h; the report prints it).
constexpr int kMaxFlippedTriangles = 0;
constexpr float kMaxEdgeStretch = 3.0f;          // skinned / bind edge length
constexpr float kMaxWebDihedralChange = 60.0f;   // degrees
constexpr float kMaxSegmentRadiusChange = 0.06f; // +-6 % of the bind mean radius

using test::Shape;
using test::shippedShapes;

struct Worst {
    SkinQuality q;
    // The entries that give each worst figure.
    std::string flipped, stretch, web, wrist, webStretch, radius, radiusBeside;
};

Worst measureAll(SkinningMethod method, SkinCorrection correction) {
    const HandModel model = HandModel::standard();
    static const HandMesh mesh = buildHandMesh(model);
    static const std::vector<Shape> shapes = shippedShapes();
    const Skinner skinner(model, mesh, method, correction);
    const SkinMeasure measure(model, mesh);
    Worst w;
    std::vector<glm::vec3> positions, normals;
    for (const Shape& s : shapes) {
        const JointTransforms pose = forwardKinematics(model, toAngles(s.pose, paperProfile()));
        skinner.skin(pose, positions, normals);
        const SkinQuality q = measure.measure(pose, positions);
        if (q.flippedTriangles > w.q.flippedTriangles || w.flipped.empty()) {
            w.q.flippedTriangles = q.flippedTriangles, w.flipped = s.name;
            w.q.flippedByBone = q.flippedByBone;
            w.q.flippedAgainstBlend = q.flippedAgainstBlend;
        }
        if (q.edgeStretch > w.q.edgeStretch)
            w.q.edgeStretch = q.edgeStretch, w.stretch = s.name;
        if (q.webDihedralChange > w.q.webDihedralChange)
            w.q.webDihedralChange = q.webDihedralChange, w.web = s.name;
        if (q.thumbWristDihedralChange > w.q.thumbWristDihedralChange)
            w.q.thumbWristDihedralChange = q.thumbWristDihedralChange, w.wrist = s.name;
        if (q.webEdgeStretch > w.q.webEdgeStretch)
            w.q.webEdgeStretch = q.webEdgeStretch, w.webStretch = s.name;
        if (q.segmentRadiusChange > w.q.segmentRadiusChange) {
            w.q.segmentRadiusChange = q.segmentRadiusChange, w.radius = s.name;
            w.q.worstSegmentJoint = q.worstSegmentJoint;
        }
        if (q.radiusChangeBesideThenar > w.q.radiusChangeBesideThenar)
            w.q.radiusChangeBesideThenar = q.radiusChangeBesideThenar, w.radiusBeside = s.name;
    }
    return w;
}

// The shipped skinning is dual quaternions with the untangling (Skinner's defaults).
const Worst& worst(SkinningMethod method, SkinCorrection correction = SkinCorrection::Untangle) {
    static const Worst dq = measureAll(SkinningMethod::DualQuaternion, SkinCorrection::Untangle);
    static const Worst linear = measureAll(SkinningMethod::LinearBlend, SkinCorrection::Untangle);
    static const Worst relaxedDq =
        measureAll(SkinningMethod::DualQuaternion, SkinCorrection::Relax);
    static const Worst relaxedLinear =
        measureAll(SkinningMethod::LinearBlend, SkinCorrection::Relax);
    static const Worst correctedDq =
        measureAll(SkinningMethod::DualQuaternion, SkinCorrection::Corrected);
    static const Worst plainDq = measureAll(SkinningMethod::DualQuaternion, SkinCorrection::None);
    static const Worst plainLinear = measureAll(SkinningMethod::LinearBlend, SkinCorrection::None);
    const bool dual = method == SkinningMethod::DualQuaternion;
    if (correction == SkinCorrection::Corrected)
        return dual ? correctedDq : relaxedLinear; // (the correctives are fitted to DQS)
    if (correction == SkinCorrection::None)
        return dual ? plainDq : plainLinear;
    if (correction == SkinCorrection::Relax)
        return dual ? relaxedDq : relaxedLinear;
    return dual ? dq : linear;
}

TEST(SkinQuality, CoversEveryShippedEntryAndKey) {
    const std::vector<Shape> shapes = shippedShapes();
    EXPECT_GT(shapes.size(), 60u);
    EXPECT_TRUE(std::any_of(shapes.begin(), shapes.end(),
                            [](const Shape& s) { return s.name == "Ten @10"; }));
}

// What the report prints: a finite, non-negative figure for each measure, named by the
// shipped pose that gives it (no name only for a measure that is 0 everywhere).
void expectWorstOfShippedPoses(const Worst& w, const std::set<std::string>& names) {
    const auto expectNamed = [&](const char* measure, double value, const std::string& at) {
        EXPECT_TRUE(std::isfinite(value) && value >= 0) << measure << " " << value;
        if (at.empty())
            EXPECT_EQ(value, 0) << measure << " has a worst figure but no pose";
        else
            EXPECT_EQ(names.count(at), 1u) << measure << " at " << at << ", not a shipped pose";
    };
    EXPECT_FALSE(w.flipped.empty()); // set by the first pose measured
    expectNamed("flipped triangles", w.q.flippedTriangles, w.flipped);
    expectNamed("flipped against the blend", w.q.flippedAgainstBlend, w.flipped);
    expectNamed("edge stretch", w.q.edgeStretch, w.stretch);
    expectNamed("web dihedral change", w.q.webDihedralChange, w.web);
    expectNamed("at the wrist", w.q.thumbWristDihedralChange, w.wrist);
    expectNamed("web edge stretch", w.q.webEdgeStretch, w.webStretch);
    expectNamed("segment radius", w.q.segmentRadiusChange, w.radius);
    expectNamed("beside the thenar", w.q.radiusChangeBesideThenar, w.radiusBeside);
    // The flips by dominant bone are the same flips, counted once each.
    int byBone = 0;
    for (int n : w.q.flippedByBone)
        byBone += n;
    EXPECT_EQ(byBone, w.q.flippedTriangles) << w.flipped;
    EXPECT_EQ(w.q.worstSegmentJoint >= 0, !w.radius.empty()) << w.radius;
}

TEST(SkinQuality, ReportsTheWorstEntryPerMeasure) {
    const std::vector<Shape> shapes = shippedShapes();
    std::set<std::string> names;
    for (const Shape& s : shapes)
        names.insert(s.name);
    std::cout << shapes.size() << " shipped poses (entries and animation keys)\n";
    for (SkinCorrection c : {SkinCorrection::None, SkinCorrection::Relax, SkinCorrection::Corrected,
                             SkinCorrection::Untangle})
        for (SkinningMethod m : {SkinningMethod::LinearBlend, SkinningMethod::DualQuaternion}) {
            if (c == SkinCorrection::Corrected && m == SkinningMethod::LinearBlend)
                continue;
            const Worst& w = worst(m, c);
            expectWorstOfShippedPoses(w, names);
            std::cout << (m == SkinningMethod::LinearBlend ? "linear blend" : "dual quaternion")
                      << (c == SkinCorrection::None        ? ", plain"
                          : c == SkinCorrection::Relax     ? ", relaxed"
                          : c == SkinCorrection::Corrected ? ", relaxed and corrected (in motion)"
                                                           : ", corrected and untangled")
                      << ":\n  flipped triangles   " << w.q.flippedTriangles << "  (" << w.flipped
                      << "; against the blended rotations " << w.q.flippedAgainstBlend
                      << ")\n  edge stretch        " << w.q.edgeStretch << "  (" << w.stretch
                      << ")\n  web dihedral change " << w.q.webDihedralChange << " deg  (" << w.web
                      << ")\n  at the wrist        " << w.q.thumbWristDihedralChange << " deg  ("
                      << w.wrist << ")\n  web edge stretch    " << w.q.webEdgeStretch << "  ("
                      << w.webStretch << ")\n  segment radius      "
                      << 100 * w.q.segmentRadiusChange << " %  (" << w.radius << ", "
                      << (w.q.worstSegmentJoint >= 0 ? jointDef(w.q.worstSegmentJoint).name : "-")
                      << ")\n  beside the thenar   " << 100 * w.q.radiusChangeBesideThenar
                      << " %  (" << w.radiusBeside << ")\n";
        }
    // Where the worst pose's flips are (before the untangling), by dominant bone.
    const Worst& w = worst(SkinningMethod::DualQuaternion, SkinCorrection::Relax);
    std::cout << "flipped triangles of " << w.flipped << " by dominant bone:";
    for (int j = 0; j < kJointCount; ++j)
        if (w.q.flippedByBone[static_cast<std::size_t>(j)] > 0)
            std::cout << " " << jointDef(j).name << " "
                      << w.q.flippedByBone[static_cast<std::size_t>(j)];
    std::cout << "\n  against the corners' blended rotations: " << w.q.flippedAgainstBlend << "\n";
}

// The shipped skinning and its measure on the default mesh, set up once.
struct ShippedSkin {
    HandModel model = HandModel::standard();
    HandMesh mesh = buildHandMesh(model);
    Skinner skinner{model, mesh};
    SkinMeasure measure{model, mesh};
};

const ShippedSkin& shippedSkin() {
    static const ShippedSkin s;
    return s;
}

// The list behind the count (meshpreview --flips paints it): the same triangles, each once.
TEST(SkinQuality, FlippedListsTheTrianglesTheCountCounts) {
    const ShippedSkin& f = shippedSkin();
    std::vector<glm::vec3> positions, normals;
    for (const Shape& s : shippedShapes()) {
        if (s.name != "D" && s.name != "A" && s.name != "B")
            continue;
        const JointTransforms pose = forwardKinematics(f.model, toAngles(s.pose, paperProfile()));
        f.skinner.skin(pose, positions, normals);
        std::vector<std::uint32_t> list = f.measure.flipped(pose, positions);
        EXPECT_EQ(int(list.size()), f.measure.measure(pose, positions).flippedTriangles) << s.name;
        EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
        EXPECT_TRUE(std::adjacent_find(list.begin(), list.end()) == list.end());
        for (std::uint32_t t : list)
            EXPECT_LT(t, f.mesh.indices.size() / 3);
    }
}

TEST(SkinQuality, NoTriangleFlipsInAnyShippedShape) {
    const Worst& w = worst(SkinningMethod::DualQuaternion);
    EXPECT_LE(w.q.flippedTriangles, kMaxFlippedTriangles) << w.flipped;
}

TEST(SkinQuality, NoEdgeStretchesPastTheBound) {
    const Worst& w = worst(SkinningMethod::DualQuaternion);
    EXPECT_LE(w.q.edgeStretch, kMaxEdgeStretch) << w.stretch;
}

TEST(SkinQuality, ThumbIndexWebKeepsItsDihedralAngles) {
    const Worst& w = worst(SkinningMethod::DualQuaternion);
    EXPECT_LE(w.q.webDihedralChange, kMaxWebDihedralChange) << w.web;
}

// The web is the skin between the thumb and the index: the ring around the thumb's base at the
// wrist joint, which shares the forearm's blend, is measured beside it. Ten (paper) deviates
// the wrist toward the thumb; the drawn forearm takes what lies beyond the wrist's comfortable
// range (core/hand/forearm.h), so its ring stays smooth. Held straight instead (the
// forearm's transform set by hand), the wrist takes the whole deviation and creases that
// ring, not the web.
TEST(SkinQuality, TheWebLeavesOutTheRingAtTheWrist) {
    const ShippedSkin& f = shippedSkin();
    const JointAngles a = toAngles(test::shippedPose("Ten (paper) @0"), paperProfile());
    JointTransforms pose = forwardKinematics(f.model, a);
    std::vector<glm::vec3> positions, normals;
    f.skinner.skin(pose, positions, normals);
    EXPECT_LE(f.measure.measure(pose, positions).thumbWristDihedralChange,
              kMaxWebDihedralChange);

    const glm::vec3 shift(a[translationDof(0)], a[translationDof(1)], a[translationDof(2)]);
    pose[static_cast<std::size_t>(idx(JointId::Forearm))] = glm::translate(
        glm::rotate(glm::translate(glm::mat4(1), shift), glm::radians(float(a[kWristRollDof])),
                    glm::vec3(0, 1, 0)),
        glm::vec3(0, -f.model.boneLength(idx(JointId::Wrist)), 0));
    f.skinner.skin(pose, positions, normals);
    const SkinQuality q = f.measure.measure(pose, positions);
    EXPECT_LE(q.webDihedralChange, kMaxWebDihedralChange);
    EXPECT_GT(q.thumbWristDihedralChange, kMaxWebDihedralChange);
    for (const SkinMeasure::WebEdge& e : f.measure.webCreases(positions, 0.0f))
        for (const std::uint32_t v : {e.a, e.b})
            EXPECT_EQ(weightOf(f.mesh, v, JointId::Forearm), 0.0f) << v;
}

TEST(SkinQuality, FingerSegmentsKeepTheirVolume) {
    const Worst& w = worst(SkinningMethod::DualQuaternion);
    EXPECT_LE(w.q.segmentRadiusChange, kMaxSegmentRadiusChange) << w.radius;
}

// The same bound over every segment but the thumb's metacarpal (its thenar and web vertices
// move partly with the palm as the thumb crosses it; it alone missed the bound before the
// correctives).
TEST(SkinQuality, SegmentsBesideTheThenarKeepTheirVolume) {
    const Worst& w = worst(SkinningMethod::DualQuaternion);
    EXPECT_LE(w.q.radiusChangeBesideThenar, kMaxSegmentRadiusChange) << w.radiusBeside;
}

// Beyond the library, poses none of it holds: 100 random hand shapes within the joint limits
// (hc::correctiveSamplePoses, seed 7: not the build's fit, seed 2026) and 200 with every
// rotation at one end of its range (seed 11). The default skin turns no triangle over in
// any (tools/correctives --random 100, and --random 200 --corners, print the same).
TEST(SkinQuality, NoTriangleFlipsInRandomOrExtremePoses) {
    const HandModel model = HandModel::standard();
    const HandMesh mesh = buildHandMesh(model);
    const Skinner skinner(model, mesh);
    const SkinMeasure measure(model, mesh);
    std::vector<JointAngles> poses = correctiveSamplePoses(model, 100, 7);
    std::vector<JointAngles> extremes = correctiveSamplePoses(model, 200, 7);
    std::mt19937 pick(11);
    for (JointAngles& a : extremes)
        for (int dof = 0; dof <= kWristYawDof; ++dof) {
            const DofRange r = dofRange(dof, model.bendOrder());
            const double lo = std::isfinite(r.min) ? r.min : -90,
                         hi = std::isfinite(r.max) ? r.max : 90;
            a[std::size_t(dof)] = pick() % 2 ? hi : lo;
        }
    poses.insert(poses.end(), extremes.begin(), extremes.end());
    std::vector<glm::vec3> positions, normals;
    int flipped = 0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const JointTransforms pose = forwardKinematics(model, poses[i]);
        skinner.skin(pose, positions, normals);
        const int f = measure.measure(pose, positions).flippedTriangles;
        EXPECT_EQ(f, 0) << (i < 100 ? "random pose " : "extreme pose ") << i;
        flipped += f;
    }
    EXPECT_EQ(flipped, kMaxFlippedTriangles);
}

} // namespace
} // namespace hc

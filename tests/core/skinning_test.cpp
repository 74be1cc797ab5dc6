#include "joint_limits.h"
#include "skin_quality.h"
#include "skinning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace hc {
namespace {

HandModel baseToTip(Handedness h = Handedness::Right) {
    HandModel m = HandModel::standard();
    m.setBendOrder(BendOrder::BaseToTip);
    m.setHandedness(h);
    return m;
}

const HandMesh& mesh(Handedness h) {
    static const HandMesh right = buildHandMesh(baseToTip());
    static const HandMesh left = buildHandMesh(baseToTip(Handedness::Left));
    return h == Handedness::Right ? right : left;
}

// Joint angles (degrees) of a pose that bends every finger by the same three angles.
JointAngles fingers(double mcp, double pip, double dip) {
    JointAngles a{};
    for (Digit d : kDigits) {
        if (d == Digit::Thumb)
            continue;
        a[static_cast<std::size_t>(bendDof(d, 0))] = mcp; // e, i, m, q under base-to-tip
        a[static_cast<std::size_t>(bendDof(d, 1))] = pip;
        a[static_cast<std::size_t>(bendDof(d, 2))] = dip;
    }
    return a;
}

struct Skinned {
    std::vector<glm::vec3> positions, normals;
};

// `withCorrectives` false: the Skinner without the build's correctives (the untangling then
// starts from the relaxed blend).
Skinned skin(const JointAngles& a, Handedness h = Handedness::Right,
             SkinCorrection upTo = SkinCorrection::Untangle, std::size_t* untangled = nullptr,
             bool withCorrectives = true) {
    const HandModel model = baseToTip(h);
    Skinner skinner(model, mesh(h));
    if (!withCorrectives)
        skinner.setCorrectives(nullptr);
    Skinned s;
    skinner.skin(forwardKinematics(model, a), s.positions, s.normals, upTo, untangled);
    return s;
}

// Largest ratio of a skinned edge to its bind length (bind lengths under 1 mm count as 1 mm:
// stretching at the scale of the mesh, not of its smallest edges).
float edgeStretch(const HandMesh& m, const std::vector<glm::vec3>& p) {
    float hi = 0;
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
        const std::uint32_t a = m.indices[i], b = m.indices[i % 3 == 2 ? i - 2 : i + 1];
        const float bind = std::max(1.0f, glm::length(m.positions[a] - m.positions[b]));
        hi = std::max(hi, glm::length(p[a] - p[b]) / bind);
    }
    return hi;
}

// Nearest skin of the two bones at a joint to the joint centre, over the bone radius: the skin
// never pinches into the bone (other parts of the hand may touch it, as in a fist).
float skinClearance(const HandModel& model, const HandMesh& m, const std::vector<glm::vec3>& p,
                    const JointTransforms& fk, int joint) {
    const glm::vec3 c(fk[static_cast<std::size_t>(joint)][3]);
    float best = 1e30f;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const int j = m.joints[i][0]; // the largest influence comes first
        if (j == joint || j == jointDef(joint).parent)
            best = std::min(best, glm::length(p[i] - c));
    }
    return best / model.boneRadius(joint + 1);
}

void expectSaneDeformation(const JointAngles& a, const char* name) {
    const Skinned s = skin(a);
    const HandMesh& m = mesh(Handedness::Right);
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
        for (int k = 0; k < 3; ++k)
            ASSERT_TRUE(std::isfinite(s.positions[i][k]) && std::isfinite(s.normals[i][k])) << name;
        ASSERT_NEAR(glm::length(s.normals[i]), 1.0f, 1e-4f) << name;
    }
    const float stretch = edgeStretch(m, s.positions);
    EXPECT_LT(stretch, 3.5f) << name << ": an edge is stretched " << stretch << " times";
    const HandModel model = baseToTip();
    const JointTransforms fk = forwardKinematics(model, a);
    for (int j = idx(JointId::ThumbMcp); j < kJointCount; ++j) {
        if (jointDef(j).movable && jointDef(jointDef(j).parent).digit == jointDef(j).digit) {
            EXPECT_GT(skinClearance(model, m, s.positions, fk, j), 0.4f)
                << name << " " << jointDef(j).name;
        }
    }
}

TEST(Skinner, NeutralPoseReproducesTheBindMesh) {
    const HandMesh& m = mesh(Handedness::Right);
    const Skinned s = skin(JointAngles{});
    ASSERT_EQ(s.positions.size(), m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        ASSERT_NEAR(glm::length(s.positions[i] - m.positions[i]), 0.0f, 1e-3f);
        ASSERT_GT(glm::dot(s.normals[i], m.normals[i]), 0.9999f);
    }
}

TEST(Skinner, FingertipVerticesFollowTheTipJoint) {
    const HandModel model = baseToTip();
    const HandMesh& m = mesh(Handedness::Right);
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    JointAngles a = fingers(0, 0, 0);
    auto set = [&a](int dof, double v) { a[static_cast<std::size_t>(dof)] = v; };
    set(bendDof(Digit::Index, 0), 45), set(bendDof(Digit::Index, 1), 60);
    set(bendDof(Digit::Index, 2), 30); // index bent
    set(bendDof(Digit::Thumb, 0), 30), set(bendDof(Digit::Thumb, 1), 20);
    set(bendDof(Digit::Thumb, 2), 30), set(spreadDof(Digit::Thumb), -10); // thumb across
    const JointTransforms pose = forwardKinematics(model, a);
    const Skinned s = skin(a);
    for (JointId tip : {JointId::IndexTip, JointId::ThumbTip, JointId::PinkyTip}) {
        const glm::vec3 before = jointPosition(bind, tip), after = jointPosition(pose, tip);
        // The 20 bind vertices nearest the tip end up near the moved tip.
        std::vector<std::pair<float, std::size_t>> nearest;
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            nearest.push_back({glm::length(m.positions[i] - before), i});
        std::partial_sort(nearest.begin(), nearest.begin() + 20, nearest.end());
        const float r = model.boneRadius(idx(tip));
        for (int k = 0; k < 20; ++k)
            EXPECT_LT(glm::length(s.positions[nearest[static_cast<std::size_t>(k)].second] - after),
                      r)
                << jointDef(idx(tip)).name;
    }
}

TEST(Skinner, MovesTheWholeHandRigidlyWithTheWristTranslation) {
    JointAngles a{};
    a[translationDof(0)] = 12, a[translationDof(1)] = -30, a[translationDof(2)] = 7;
    const Skinned s = skin(a);
    const HandMesh& m = mesh(Handedness::Right);
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        ASSERT_NEAR(glm::length(s.positions[i] - m.positions[i] - glm::vec3(12, -30, 7)), 0.0f,
                    1e-3f);
}

TEST(Skinner, TheForearmTurnsRigidlyWithItsJoint) {
    // Within half the wrist's comfortable range (core/hand/forearm.h) a pitch leaves the
    // forearm where it is; beyond it, the forearm's skin turns rigidly with its joint.
    for (double pitch : {20.0, 80.0}) {
        JointAngles a{};
        a[kWristPitchDof] = pitch;
        const Skinned s = skin(a);
        const HandMesh& m = mesh(Handedness::Right);
        const glm::mat4 forearm =
            forwardKinematics(baseToTip(Handedness::Right), a)[idx(JointId::Forearm)] *
            glm::inverse(forwardKinematics(baseToTip(Handedness::Right),
                                           JointAngles{})[idx(JointId::Forearm)]);
        std::size_t count = 0;
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            if (m.joints[i][0] == idx(JointId::Forearm) && m.weights[i][0] == 1.0f) {
                ++count;
                const glm::vec3 moved(forearm * glm::vec4(m.positions[i], 1));
                ASSERT_NEAR(glm::length(s.positions[i] - moved), 0.0f, 1e-3f) << pitch;
                if (pitch < 30) {
                    ASSERT_NEAR(glm::length(s.positions[i] - m.positions[i]), 0.0f, 1e-3f);
                }
            }
        EXPECT_GT(count, 2000u);
        expectSaneDeformation(a, "wrist pitch");
    }
}

TEST(Skinner, FistBendsWithoutTearingOrNaN) {
    expectSaneDeformation(fingers(90, 100, 70), "fist");
}

TEST(Skinner, ClawOAndFlatShapesDeformSanely) {
    expectSaneDeformation(fingers(0, 90, 70), "claw");
    JointAngles o = fingers(40, 60, 40);
    o[bendDof(Digit::Thumb, 0)] = 40, o[bendDof(Digit::Thumb, 1)] = 20;
    o[bendDof(Digit::Thumb, 2)] = 20, o[spreadDof(Digit::Thumb)] = 10;
    expectSaneDeformation(o, "O");
    JointAngles flat{};
    flat[3] = -20, flat[7] = -5, flat[15] = 5, flat[19] = 10; // fingers together, thumb in
    expectSaneDeformation(flat, "flat");
    JointAngles spread{};
    spread[7] = 15, spread[15] = -15, spread[19] = -25, spread[3] = 20;
    expectSaneDeformation(spread, "spread");
}

TEST(Skinner, LeftHandSkinsToTheMirrorOfTheRight) {
    JointAngles a = fingers(50, 70, 20);
    a[bendDof(Digit::Thumb, 0)] = 20, a[spreadDof(Digit::Thumb)] = 10, a[kWristRollDof] = 40;
    a[kWristPitchDof] = 20, a[kWristYawDof] = -20, a[translationDof(0)] = 15;
    ASSERT_NE(defaultSkinCorrectives(mesh(Handedness::Left)), nullptr);
    // The blend and the correctives mirror to rounding; the untangling (60 sweeps of a stiff
    // solve, the left mesh's triangles wound the other way) to 10 micrometres.
    struct Case {
        SkinCorrection upTo;
        bool correctives;
        float tolerance;
    };
    for (const Case& c :
         {Case{SkinCorrection::Relax, false, 1e-3f}, Case{SkinCorrection::Corrected, true, 1e-3f},
          Case{SkinCorrection::Untangle, true, 1e-2f},
          Case{SkinCorrection::Untangle, false, 1e-2f}}) {
        std::size_t moved = 0;
        const Skinned r = skin(a, Handedness::Right, c.upTo, &moved, c.correctives);
        const Skinned l = skin(a, Handedness::Left, c.upTo, nullptr, c.correctives);
        if (c.upTo == SkinCorrection::Untangle && !c.correctives) {
            EXPECT_GT(moved, 0u); // the pose folds something, so the mirror covers the solve
        }
        if (c.upTo == SkinCorrection::Corrected) { // the correctives did move something
            const Skinned relaxed = skin(a, Handedness::Right, SkinCorrection::Relax);
            EXPECT_NE(relaxed.positions, r.positions);
        }
        ASSERT_EQ(l.positions.size(), r.positions.size());
        for (std::size_t i = 0; i < r.positions.size(); ++i) {
            ASSERT_NEAR(glm::length(l.positions[i] - r.positions[i] * glm::vec3(-1, 1, 1)), 0.0f,
                        c.tolerance)
                << int(c.upTo) << " " << c.correctives;
            ASSERT_NEAR(glm::length(l.normals[i] - r.normals[i] * glm::vec3(-1, 1, 1)), 0.0f,
                        c.tolerance);
        }
    }
}

// The untangling moves nothing where the blend (with or without the correctives) folded
// nothing, and neither it nor the correctives move a vertex that one bone carries rigidly.
// (Without the correctives it moves only blended vertices.)
TEST(Skinner, UntanglingLeavesUnfoldedSkinAndRigidVerticesAlone) {
    const HandMesh& m = mesh(Handedness::Right);
    JointAngles gentle = fingers(20, 20, 10);
    for (bool correctives : {false, true}) {
        std::size_t moved = 1;
        const Skinned plain = skin(gentle, Handedness::Right,
                                   correctives ? SkinCorrection::Corrected : SkinCorrection::Relax,
                                   nullptr, correctives);
        const Skinned same =
            skin(gentle, Handedness::Right, SkinCorrection::Untangle, &moved, correctives);
        EXPECT_EQ(moved, 0u);
        EXPECT_EQ(plain.positions, same.positions);
        EXPECT_EQ(plain.normals, same.normals);
    }

    JointAngles fist = fingers(90, 100, 70);
    fist[bendDof(Digit::Thumb, 0)] = 60;
    std::size_t moved = 0;
    const Skinned relaxed = skin(fist, Handedness::Right, SkinCorrection::Relax);
    const Skinned untangled =
        skin(fist, Handedness::Right, SkinCorrection::Untangle, &moved, false);
    EXPECT_GT(moved, 0u);
    std::size_t changed = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        if (relaxed.positions[v] == untangled.positions[v])
            continue;
        ++changed;
        EXPECT_GT(m.weights[v][1], 0.0f) << "vertex " << v << " has one influence";
    }
    EXPECT_GT(changed, 0u);
    EXPECT_LE(changed, moved);

    // After the correctives a vertex of one influence that the relaxation moves (a neighbour
    // has other weights) may be untangled too; one whose neighbours all share its one bone
    // never moves.
    std::vector<char> carried(m.positions.size(), 1);
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        carried[v] = m.weights[v][1] == 0.0f;
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m.indices[i + k], b = m.indices[i + (k + 1) % 3];
            if (m.weights[a][1] != 0.0f || m.weights[b][1] != 0.0f ||
                m.joints[a][0] != m.joints[b][0])
                carried[a] = carried[b] = 0;
        }
    const Skinned corrected = skin(fist, Handedness::Right, SkinCorrection::Untangle);
    changed = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        if (relaxed.positions[v] != corrected.positions[v]) {
            ++changed;
            EXPECT_FALSE(carried[v]) << "vertex " << v << " is carried by one bone";
        }
    EXPECT_GT(changed, 0u);
}

// Random poses anywhere within the joint limits (not only the shipped ones): the untangled skin
// stays finite, never moves a vertex further than a few centimetres from the blend, and turns
// over no more triangles than the blend did.
TEST(Skinner, UntanglingStaysSaneOnRandomPosesWithinTheLimits) {
    const HandModel model = baseToTip();
    const HandMesh& m = mesh(Handedness::Right);
    const Skinner skinner(model, m);
    const SkinMeasure measure(model, m);
    std::mt19937 random(2026);
    std::vector<glm::vec3> relaxed, untangled, normals;
    for (int i = 0; i < 40; ++i) {
        JointAngles a{};
        for (int dof = 0; dof < 23; ++dof) { // the rotations (x, y, z only translate)
            const DofRange r = dofRange(dof, model.bendOrder());
            const double lo = std::isfinite(r.min) ? r.min : -90,
                         hi = std::isfinite(r.max) ? r.max : 90;
            a[static_cast<std::size_t>(dof)] =
                std::uniform_real_distribution<double>(lo, hi)(random);
        }
        const JointTransforms pose = forwardKinematics(model, a);
        skinner.skin(pose, relaxed, normals, SkinCorrection::Relax);
        skinner.skin(pose, untangled, normals, SkinCorrection::Untangle);
        float furthest = 0;
        for (std::size_t v = 0; v < untangled.size(); ++v) {
            ASSERT_TRUE(std::isfinite(untangled[v].x) && std::isfinite(untangled[v].y) &&
                        std::isfinite(untangled[v].z))
                << "pose " << i << ", vertex " << v;
            furthest = std::max(furthest, glm::length(untangled[v] - relaxed[v]));
        }
        EXPECT_LT(furthest, 30.0f) << "pose " << i;
        EXPECT_LE(measure.measure(pose, untangled).flippedTriangles,
                  measure.measure(pose, relaxed).flippedTriangles)
            << "pose " << i;
    }
}

TEST(Skinner, ReusesTheOutputBuffers) {
    const HandModel model = baseToTip();
    const Skinner skinner(model, mesh(Handedness::Right));
    std::vector<glm::vec3> p, n;
    skinner.skin(forwardKinematics(model, fingers(10, 10, 10)), p, n);
    const glm::vec3* before = p.data();
    skinner.skin(forwardKinematics(model, fingers(80, 90, 60)), p, n);
    EXPECT_EQ(p.data(), before);
    EXPECT_EQ(&skinner.mesh(), &mesh(Handedness::Right));
}

} // namespace
} // namespace hc

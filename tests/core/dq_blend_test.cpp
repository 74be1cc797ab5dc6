// The dual-quaternion skinning's per-vertex loops (core/mesh/internal/mesh_dq_blend.h): the SSE2
// loops give the scalar reference's floats bit for bit over the default mesh, for poses within
// the joint limits, far past them and arbitrary rigid motions (joints more than 180 degrees
// apart, where the hemisphere signs matter), for every list length and for blends too short to
// normalise; and the reference is the shipped Skinner's plain blend.
//     build/tests/core_tests --gtest_filter='DqBlend*'

#include "joint_limits.h"
#include "mesh_dq_blend.h"
#include "skinning.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace hc {
namespace {

using mesh::BlendTargets;
using mesh::DualQuat;
using mesh::Influenced;

// The per-pose tables the loops read, as Skinner::skinDualQuaternion makes them.
struct Motions : mesh::PoseMotions {
    int opposed = 0; // pairs of joints in opposite hemispheres

    explicit Motions(const std::array<glm::mat4, kJointCount>& m)
        : mesh::PoseMotions(mesh::poseMotions(m)) {
        for (const float sign : hemisphere)
            opposed += sign < 0;
    }
};

// The default mesh's vertices by number of influences, as Skinner::prepareBlend sorts them;
// every third vertex has a relaxation slot with a rest detail of its own.
struct Lists {
    HandModel model = HandModel::standard();
    HandMesh mesh = buildHandMesh(model);
    std::array<std::vector<Influenced>, kMaxInfluences> byCount; // [0]: one influence
    std::vector<glm::vec3> restDetail;

    Lists() {
        std::vector<int> slot(mesh.positions.size(), -1);
        for (std::size_t v = 0; v < mesh.positions.size(); v += 3) {
            slot[v] = int(restDetail.size());
            restDetail.push_back(0.3f * mesh.normals[v] +
                                 glm::vec3(0.01f * float(v % 7), -0.02f, 0.005f));
        }
        mesh::BlendLists sorted = mesh::blendLists(mesh, slot);
        byCount[0] = std::move(sorted.single);
        for (std::size_t k = 0; k < sorted.blended.size(); ++k)
            byCount[k + 1] = std::move(sorted.blended[k]);
    }
};

const Lists& lists() {
    static const Lists l;
    return l;
}

// One run's outputs, all starting from the same filler so that a write one loop makes and
// the other not shows too.
struct Outputs {
    std::vector<glm::vec3> positions, normals, detail;
    Outputs(std::size_t vertices, std::size_t slots)
        : positions(vertices, glm::vec3(-7.0f)), normals(vertices, glm::vec3(-7.0f)),
          detail(slots, glm::vec3(-7.0f)) {}
};

BlendTargets targetsOf(const HandMesh& mesh, const std::vector<glm::vec3>& restDetail,
                       const Motions& m, Outputs& out) {
    return {mesh.positions.data(), mesh.normals.data(), restDetail.data(),
            out.positions.data(),  out.normals.data(),  out.detail.data(),
            m.motion.data(),       m.hemisphere.data(), m.rigid.data()};
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]) == 0;
}

// Where the first difference is, for the failure message (9 digits tell floats apart).
std::string firstDifference(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof a[i]) != 0) {
            std::ostringstream s;
            s << std::setprecision(9) << "at " << i << ": (" << a[i].x << ", " << a[i].y << ", "
              << a[i].z << ") vs (" << b[i].x << ", " << b[i].y << ", " << b[i].z << ")";
            return s.str();
        }
    return "in size";
}

// The SIMD and the reference loops over [from, to) of a list with `count` influences (1: the
// rigid one) give the same bits everywhere.
void expectSameBits(int count, const Influenced* from, const Influenced* to, const HandMesh& mesh,
                    const std::vector<glm::vec3>& restDetail, const Motions& m,
                    const std::string& what) {
    Outputs reference(mesh.positions.size(), restDetail.size());
    Outputs simd(mesh.positions.size(), restDetail.size());
    const BlendTargets r = targetsOf(mesh, restDetail, m, reference);
    const BlendTargets s = targetsOf(mesh, restDetail, m, simd);
    if (count == 1) {
        mesh::blendSingleReference(from, to, r);
        mesh::blendSingle(from, to, s);
    } else {
        mesh::blendDualQuaternionsReference(count, from, to, r);
        mesh::blendDualQuaternions(count, from, to, s);
    }
    EXPECT_TRUE(sameBits(reference.positions, simd.positions))
        << what << ", count " << count << ": positions differ "
        << firstDifference(reference.positions, simd.positions);
    EXPECT_TRUE(sameBits(reference.normals, simd.normals))
        << what << ", count " << count << ": normals differ "
        << firstDifference(reference.normals, simd.normals);
    EXPECT_TRUE(sameBits(reference.detail, simd.detail))
        << what << ", count " << count << ": detail differs "
        << firstDifference(reference.detail, simd.detail);
}

// Every list of the default mesh whole; with `cuts` also cut so that its tail after whole groups
// of four is 0, 1, 2 and 3 long and its groups start at each offset, and its first 0 to 7.
void expectSameBitsOverTheMesh(const Motions& m, const std::string& what, bool cuts) {
    const Lists& l = lists();
    for (int count = 1; count <= kMaxInfluences; ++count) {
        const std::vector<Influenced>& list = l.byCount[std::size_t(count - 1)];
        ASSERT_GE(list.size(), 8u) << "count " << count;
        const Influenced* begin = list.data();
        const Influenced* end = begin + list.size();
        expectSameBits(count, begin, end, l.mesh, l.restDetail, m, what);
        if (!cuts)
            continue;
        for (int cut = 1; cut < 4; ++cut) {
            expectSameBits(count, begin, end - cut, l.mesh, l.restDetail, m,
                           what + ", " + std::to_string(cut) + " off the end");
            expectSameBits(count, begin + cut, end, l.mesh, l.restDetail, m,
                           what + ", " + std::to_string(cut) + " off the start");
        }
        for (int n = 0; n < 8; ++n)
            expectSameBits(count, begin, begin + n, l.mesh, l.restDetail, m,
                           what + ", the first " + std::to_string(n));
    }
}

std::array<glm::mat4, kJointCount> bindToPose(const HandModel& model, const JointAngles& a) {
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    const JointTransforms pose = forwardKinematics(model, a);
    std::array<glm::mat4, kJointCount> m;
    for (std::size_t j = 0; j < kJointCount; ++j)
        m[j] = pose[j] * glm::inverse(bind[j]);
    return m;
}

// Rotation DOFs uniform in [lo, hi] (the limits where `withinLimits`, else the given range).
JointAngles randomAngles(std::mt19937& random, const HandModel& model, bool withinLimits,
                         double range) {
    JointAngles a{};
    for (int dof = 0; dof < 23; ++dof) { // the rotations (x, y, z only translate)
        double lo = -range, hi = range;
        if (withinLimits) {
            const DofRange r = dofRange(dof, model.bendOrder());
            lo = std::isfinite(r.min) ? r.min : -90;
            hi = std::isfinite(r.max) ? r.max : 90;
        }
        a[std::size_t(dof)] = std::uniform_real_distribution<double>(lo, hi)(random);
    }
    return a;
}

TEST(DqBlend, NeutralPoseIsBitIdentical) {
    const Motions m(bindToPose(lists().model, JointAngles{}));
    expectSameBitsOverTheMesh(m, "neutral", true);
}

TEST(DqBlend, RandomPosesWithinTheLimitsAreBitIdentical) {
    std::mt19937 random(4242);
    for (int i = 0; i < 12; ++i) {
        const Motions m(bindToPose(lists().model, randomAngles(random, lists().model, true, 0)));
        expectSameBitsOverTheMesh(m, "pose " + std::to_string(i) + " within the limits", i < 2);
    }
}

// Every rotation anywhere in +-170 degrees: joints end up turned past 180 degrees from each
// other, so blends take the second quaternion's sign from the hemisphere table.
TEST(DqBlend, PosesFarPastTheLimitsAreBitIdentical) {
    std::mt19937 random(7);
    int opposed = 0;
    for (int i = 0; i < 8; ++i) {
        const Motions m(bindToPose(lists().model, randomAngles(random, lists().model, false, 170)));
        opposed += m.opposed;
        expectSameBitsOverTheMesh(m, "pose " + std::to_string(i) + " past the limits", i < 2);
    }
    EXPECT_GT(opposed, 0);
}

// Each joint an arbitrary rigid motion (random unit quaternion, translation up to 100 mm): a
// quarter of the pairs of joints or more in opposite hemispheres.
TEST(DqBlend, ArbitraryRigidMotionsAreBitIdentical) {
    std::mt19937 random(99);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    std::uniform_real_distribution<float> shift(-100.0f, 100.0f);
    for (int i = 0; i < 8; ++i) {
        std::array<glm::mat4, kJointCount> motions;
        for (glm::mat4& mm : motions) {
            const glm::quat q = glm::normalize(
                glm::quat(gauss(random), gauss(random), gauss(random), gauss(random)));
            mm = glm::mat4_cast(q);
            mm[3] = glm::vec4(shift(random), shift(random), shift(random), 1.0f);
        }
        const Motions m(motions);
        EXPECT_GT(m.opposed, kJointCount * kJointCount / 8);
        expectSameBitsOverTheMesh(m, "rigid motions " + std::to_string(i), i < 2);
    }
}

// Blends shorter than 1e-12 (no weight at all, two weights that cancel, a tiny one) in every
// lane of a group and in the tail, among ordinary ones: those keep their bind position, normal
// and detail, in both loops.
TEST(DqBlend, BlendsTooShortToNormaliseKeepTheBind) {
    const Lists& l = lists();
    std::mt19937 random(5);
    const Motions m(bindToPose(l.model, randomAngles(random, l.model, true, 0)));
    for (int count = 2; count <= kMaxInfluences; ++count) {
        const std::vector<Influenced>& source = l.byCount[std::size_t(count - 1)];
        std::vector<Influenced> list(source.begin(), source.begin() + 23);
        std::vector<std::size_t> degenerate;
        for (std::size_t i = 0; i < list.size(); i += 3) {
            Influenced& e = list[i];
            switch (i % 4) {
            case 0:
                e.weights = glm::vec4(0);
                break;
            case 1: // joint 1 cancelling itself: the same quaternion, opposite weights
                e.joints = glm::u16vec4(1);
                e.weights = glm::vec4(0.5f, -0.5f, 0, 0);
                break;
            default:
                e.weights = glm::vec4(1e-14f, 0, 0, 0);
                break;
            }
            degenerate.push_back(i);
        }
        expectSameBits(count, list.data(), list.data() + list.size(), l.mesh, l.restDetail, m,
                       "too short");
        Outputs out(l.mesh.positions.size(), l.restDetail.size());
        mesh::blendDualQuaternions(count, list.data(), list.data() + list.size(),
                                   targetsOf(l.mesh, l.restDetail, m, out));
        for (const std::size_t i : degenerate) {
            const Influenced& e = list[i];
            EXPECT_EQ(out.positions[e.vertex], l.mesh.positions[e.vertex]) << i;
            EXPECT_EQ(out.normals[e.vertex], l.mesh.normals[e.vertex]) << i;
            if (e.slot >= 0) {
                EXPECT_EQ(out.detail[std::size_t(e.slot)], l.restDetail[std::size_t(e.slot)]) << i;
            }
        }
    }
}

// The reference is the shipped skinning: Skinner's plain dual-quaternion blend (no correction,
// so no relaxation slot) gives the same floats as the reference loops.
TEST(DqBlend, ReferenceIsTheSkinnersPlainBlend) {
    const Lists& l = lists();
    const Skinner skinner(l.model, l.mesh, SkinningMethod::DualQuaternion, SkinCorrection::None);
    std::mt19937 random(11);
    for (int i = 0; i < 4; ++i) {
        const JointAngles a = i == 0 ? JointAngles{} : randomAngles(random, l.model, true, 0);
        const JointTransforms pose = forwardKinematics(l.model, a);
        std::array<glm::mat4, kJointCount> motions;
        for (std::size_t j = 0; j < kJointCount; ++j)
            motions[j] = pose[j] * skinner.inverseBind()[j];
        const Motions m(motions);
        std::vector<glm::vec3> positions, normals;
        skinner.skin(pose, positions, normals);
        Outputs out(l.mesh.positions.size(), l.restDetail.size());
        const BlendTargets t = targetsOf(l.mesh, l.restDetail, m, out);
        for (int count = 1; count <= kMaxInfluences; ++count) {
            const std::vector<Influenced>& list = l.byCount[std::size_t(count - 1)];
            if (count == 1)
                mesh::blendSingleReference(list.data(), list.data() + list.size(), t);
            else
                mesh::blendDualQuaternionsReference(count, list.data(), list.data() + list.size(),
                                                    t);
        }
        EXPECT_TRUE(sameBits(positions, out.positions))
            << "pose " << i << ": " << firstDifference(positions, out.positions);
        EXPECT_TRUE(sameBits(normals, out.normals))
            << "pose " << i << ": " << firstDifference(normals, out.normals);
    }
}

} // namespace
} // namespace hc

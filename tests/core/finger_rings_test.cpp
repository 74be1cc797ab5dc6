// No rings: the neutral hand's fingers must not swell into a band at each PIP
// and DIP joint. Measured on the bind mesh, so it is the shape itself, not the skinning.
#include "handmesh.h"
#include "kinematics.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace hc {
namespace {

struct Ring {
    double joint = 0;  ///< mean distance from the finger's axis of the skin at the joint
    double shafts = 0; ///< the same, averaged over the two shafts beside it
    double bulge() const { return joint - shafts; }
};

// Mean distance from the axis of the vertices the finger dominates, in a slab of the axis
// (signed distance from the joint along it, mm). Proximal side: the segment `from`->`joint`;
// distal side: `joint`->`to`.
Ring ringAt(const HandMesh& mesh, const JointTransforms& bind, Digit digit, JointId from,
            JointId joint, JointId to) {
    const DigitJoints dj = digitJoints(digit);
    const glm::vec3 a = jointPosition(bind, from), j = jointPosition(bind, joint),
                    b = jointPosition(bind, to);
    const glm::vec3 down = glm::normalize(j - a), up = glm::normalize(b - j);
    double sum[3] = {}, count[3] = {};
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const JointId owner = JointId(mesh.joints[v][0]);
        if (owner != dj.base && owner != dj.mid && owner != dj.end)
            continue;
        const glm::vec3 p = mesh.positions[v] - j;
        const float along = glm::dot(p, up) >= 0 ? glm::dot(p, up) : glm::dot(p, down);
        const glm::vec3 axis = glm::dot(p, up) >= 0 ? up : down;
        const double r = glm::length(p - axis * along);
        int bin = -1;
        if (std::abs(along) < 1.5f)
            bin = 0;
        else if (along < -4.5f && along > -7.5f)
            bin = 1;
        else if (along > 4.5f && along < 7.5f)
            bin = 2;
        if (bin >= 0) {
            sum[bin] += r;
            ++count[bin];
        }
    }
    Ring ring;
    EXPECT_GT(count[0], 10);
    EXPECT_GT(count[1], 10);
    EXPECT_GT(count[2], 10);
    ring.joint = sum[0] / std::max(1.0, count[0]);
    ring.shafts = 0.5 * (sum[1] / std::max(1.0, count[1]) + sum[2] / std::max(1.0, count[2]));
    return ring;
}

// The skin at a finger's PIP and DIP joints stands out from the shafts beside it (4.5-7.5 mm
// either side) by at most kMaxBulge on average: a joint a little wider than its shafts, as
// real fingers are, but no ring: 0.29-0.42 mm, against 0.61-0.84 with wider blends at the
// joints (docs/skinning.md, "Rings at the finger joints").
constexpr double kMaxBulge = 0.45; // mm

TEST(FingerRings, NoJointSwellsIntoARing) {
    const HandModel model = HandModel::standard();
    const HandMesh mesh = buildHandMesh(model);
    const JointTransforms bind = forwardKinematics(model, PoseVector{});
    double worst = 0;
    std::string where;
    for (Digit d : {Digit::Index, Digit::Middle, Digit::Ring, Digit::Pinky}) {
        const DigitJoints dj = digitJoints(d);
        const Ring pip = ringAt(mesh, bind, d, dj.base, dj.mid, dj.end);
        const Ring dip = ringAt(mesh, bind, d, dj.mid, dj.end, dj.tip);
        for (const auto& [name, ring] : {std::pair{"PIP", pip}, std::pair{"DIP", dip}}) {
            std::printf("  digit %d %s: joint %.2f mm, shafts %.2f mm, bulge %.2f mm\n", int(d),
                        name, ring.joint, ring.shafts, ring.bulge());
            if (ring.bulge() > worst) {
                worst = ring.bulge();
                where = "digit " + std::to_string(int(d)) + " " + name;
            }
        }
    }
    EXPECT_LE(worst, kMaxBulge) << where;
}

} // namespace
} // namespace hc

// handcollisions: the worst bone-capsule interpenetration (core/hand/collision.h) of every entry
// of library seed or export files, at every key of an animation, one line per entry:
//   build/tools/handcollisions db/seed/*.tsv | sort -k2 -t$'\t' -g -r
// and a small authoring aid that searches a few DOF of a code for the pose that puts a joint
// nearest a target point (wrist frame, mm) without going deeper than a tolerance:
//   build/tools/handcollisions --fit CODE --dofs abcd [--range -4:10] [--joint thumb_tip]
//                              [--target X,Y,Z] [--tolerance MM] [--top N]
// Poses outside the joint limits (core/hand/joint_limits.h) are skipped.
// Built with -DHANDCODE_TOOLS=ON.
#include "code.h"
#include "collision.h"
#include "joint_limits.h"
#include "motion.h"
#include "posed_hand.h"
#include "profile.h"
#include "seed_entries.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

int listFiles(int argc, char** argv) {
    hc::CollisionMeasure m(hc::HandModel::standard());
    for (int f = 1; f < argc; ++f) {
        std::vector<hc::tools::SeedEntry> entries;
        if (!hc::tools::readSeedEntries(argv[f], entries))
            std::fprintf(stderr, "handcollisions: cannot read %s\n", argv[f]);
        for (const hc::tools::SeedEntry& e : entries) {
            if (!e.error.empty()) {
                std::printf("%s: ERR %s\n", e.name.c_str(), e.error.c_str());
                continue;
            }
            float worst = 0;
            std::string d;
            for (const hc::PoseVector& p : e.poses) {
                auto r = m.worst(hc::forwardKinematics(m.model(), p));
                if (r.depth > worst) {
                    worst = r.depth;
                    d = r.describe();
                }
            }
            std::printf("%s\t%.1f\t%s\t%s\n", e.name.c_str(), double(worst), e.category.c_str(),
                        d.c_str());
        }
    }
    return 0;
}

struct Candidate {
    hc::PoseVector pose;
    float depth, distance, score;
};

int fit(int argc, char** argv) {
    std::string code, dofs = "abcd", jointName = "thumb_tip";
    int lo = -4, hi = 10, top = 12;
    float tolerance = 2.0f;
    bool hasTarget = false;
    glm::vec3 target(0);
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--fit")
            code = value;
        else if (key == "--dofs")
            dofs = value;
        else if (key == "--range")
            std::sscanf(value.c_str(), "%d:%d", &lo, &hi);
        else if (key == "--joint")
            jointName = value;
        else if (key == "--tolerance")
            tolerance = std::strtof(value.c_str(), nullptr);
        else if (key == "--top")
            top = std::atoi(value.c_str());
        else if (key == "--target")
            hasTarget =
                std::sscanf(value.c_str(), "%f,%f,%f", &target.x, &target.y, &target.z) == 3;
    }
    auto start = hc::parseCode(code);
    if (!start || dofs.empty() || dofs.size() > 4 || lo > hi) {
        std::fprintf(stderr, "bad --fit code, --dofs (1-4 letters) or --range\n");
        return 2;
    }
    int joint = -1;
    for (int j = 0; j < hc::kJointCount; ++j)
        if (hc::jointDef(j).name == jointName)
            joint = j;
    if (joint < 0) {
        std::fprintf(stderr, "unknown joint '%s'\n", jointName.c_str());
        return 2;
    }
    const hc::CollisionMeasure m(hc::HandModel::standard());
    std::vector<Candidate> all;
    const int n = int(dofs.size()), span = hi - lo + 1;
    int total = 1;
    for (int i = 0; i < n; ++i)
        total *= span;
    for (int k = 0; k < total; ++k) {
        hc::PoseVector p = *start;
        for (int i = 0, r = k; i < n; ++i, r /= span)
            p[std::size_t(hc::dofIndex(dofs[std::size_t(i)]))] = lo + r % span;
        // Only poses a hand can take (core/hand/joint_limits.h).
        if (!hc::checkLimits(hc::toAngles(p, hc::paperProfile()), m.model().bendOrder()).empty())
            continue;
        const float depth = m.worst(hc::forwardKinematics(m.model(), p)).depth;
        const float distance =
            hasTarget ? glm::length(hc::PosedHand(p).at(hc::JointId(joint)) - target) : 0.0f;
        all.push_back({p, depth, distance, 10 * std::max(0.0f, depth - tolerance) + distance});
    }
    std::sort(all.begin(), all.end(),
              [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
    for (int i = 0; i < std::min(top, int(all.size())); ++i) {
        const Candidate& c = all[std::size_t(i)];
        const glm::vec3 at = hc::PosedHand(c.pose).at(hc::JointId(joint));
        std::printf("%-44s depth %5.1f  %s (%6.1f %6.1f %6.1f) %5.1f mm from target  %s\n",
                    hc::compact(c.pose).c_str(), double(c.depth), jointName.c_str(), double(at.x),
                    double(at.y), double(at.z), double(c.distance),
                    m.worst(hc::forwardKinematics(m.model(), c.pose)).describe().c_str());
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::string(argv[1]) == "--fit")
        return fit(argc, argv);
    return listFiles(argc, argv);
}

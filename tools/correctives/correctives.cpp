// correctives: how well the pose-space correctives (core/mesh/correctives.h) do, with and
// without the untangling after them, over every entry of seed/export files and over random
// poses they were not fitted on. Built with -DHANDCODE_TOOLS=ON.
//   build/tools/correctives [--samples N] [--knot RAD] [--ridge R] [--smooth S] [--min MM]
//                           [--to target|untangle] [--with-shipped K] [--random N
//                           [--corners]] [--each] [--where NAME] db/seed/*.tsv
// Without --samples it evaluates the build's embedded correctives; with it, it fits its own
// (seed 2026, as the build) with the given options, to the offline skin target (the build's)
// or to the untangling alone (--to untangle). Per skinning it prints the worst flips,
// web dihedral, segment radius and stretch over the files' poses, the total flips and the
// mean time per pose, and the flips over N random poses (seed 7; --corners: every DOF at one
// end of its range). --with-shipped K adds the files' poses K times to the fit (in-sample:
// for comparison only; the build never fits on them). --where NAME lists the pose's flipped
// triangles after the correctives and after the untangling.
#include "correctives.h"
#include "correctives_fit.h"
#include "joint_limits.h"
#include "kinematics.h"
#include "motion.h"
#include "profile.h"
#include "sample_poses.h"
#include "seed_entries.h"
#include "skin_quality.h"
#include "skinning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

using Shape = hc::tools::NamedAngles;

std::vector<Shape> readShapes(const std::vector<std::string>& files) {
    return hc::tools::readNamedAngles(files, "correctives");
}

struct Row {
    const char* name;
    hc::SkinCorrection correction;
    bool correctives;
};

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    long samples = 0, randoms = 100, withShipped = 0;
    bool each = false, corners = false;
    std::string where;
    hc::CorrectiveTarget to = hc::CorrectiveTarget::SkinTarget;
    hc::CorrectiveFitOptions options;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto number = [&](double& out) {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "correctives: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            out = std::strtod(argv[++i], nullptr);
        };
        double x = 0;
        if (a == "--samples")
            number(x), samples = long(x);
        else if (a == "--with-shipped")
            number(x), withShipped = long(x);
        else if (a == "--random")
            number(x), randoms = long(x);
        else if (a == "--knot")
            number(x), options.knotSpacing = float(x);
        else if (a == "--ridge")
            number(options.ridge);
        else if (a == "--smooth")
            number(options.smooth);
        else if (a == "--min")
            number(x), options.minDisplacement = float(x);
        else if (a == "--to" && i + 1 < argc) {
            const std::string t = argv[++i];
            to =
                t == "untangle" ? hc::CorrectiveTarget::Untangle : hc::CorrectiveTarget::SkinTarget;
        } else if (a == "--corners")
            corners = true;
        else if (a == "--where" && i + 1 < argc)
            where = argv[++i];
        else if (a == "--each")
            each = true;
        else
            files.push_back(a);
    }
    hc::HandModel model = hc::HandModel::standard();
    model.setHandedness(hc::Handedness::Right);
    const hc::HandMesh mesh = hc::buildHandMesh(model);
    hc::SkinCorrectives fitted;
    const hc::SkinCorrectives* correctives = hc::defaultSkinCorrectives(mesh);
    if (samples > 0) {
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<hc::JointAngles> poses =
            hc::correctiveSamplePoses(model, std::size_t(samples), 2026);
        for (long k = 0; k < withShipped; ++k)
            for (const Shape& s : readShapes(files))
                poses.push_back(s.angles);
        fitted = hc::fitCorrectives(model, mesh, poses, to, options);
        std::printf("fitted on %ld poses in %.1f s: %zu vertices\n", samples,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                    fitted.vertexCount());
        correctives = &fitted;
        std::printf("%s", fitted.summary().c_str());
    }
    if (!correctives) {
        std::fprintf(stderr, "correctives: the build has none for this mesh\n");
        return 1;
    }
    hc::Skinner skinner(model, mesh);
    skinner.setCorrectives(correctives);
    const hc::SkinMeasure measure(model, mesh);
    const std::vector<Shape> shapes = readShapes(files);
    std::vector<Shape> random;
    for (const hc::JointAngles& a : hc::correctiveSamplePoses(model, std::size_t(randoms), 7))
        random.push_back({"random", a});
    if (corners) {
        // Every rotational DOF at one end of its range or the other (seeded): the extremes.
        std::mt19937 pick(11);
        for (Shape& s : random)
            for (int dof = 0; dof <= hc::kWristYawDof; ++dof) {
                const hc::DofRange r = hc::dofRange(dof, model.bendOrder());
                const double lo = std::isfinite(r.min) ? r.min : -90,
                             hi = std::isfinite(r.max) ? r.max : 90;
                s.angles[std::size_t(dof)] = pick() % 2 ? hi : lo;
            }
    }

    if (!where.empty()) {
        // The flipped triangles of one pose: after the correctives, and after the untangling.
        for (const Shape& s : shapes) {
            if (s.name != where)
                continue;
            const hc::JointTransforms pose = hc::forwardKinematics(model, s.angles);
            std::vector<glm::vec3> relaxed, corrected, untangled, n;
            skinner.skin(pose, relaxed, n, hc::SkinCorrection::Relax);
            skinner.skin(pose, corrected, n, hc::SkinCorrection::Corrected);
            std::size_t moved = 0;
            skinner.skin(pose, untangled, n, hc::SkinCorrection::Untangle, &moved);
            const hc::HandMesh& m = mesh;
            auto show = [&](const char* what, const std::vector<glm::vec3>& p) {
                for (std::uint32_t t : measure.flipped(pose, p)) {
                    std::printf("%s: triangle %u", what, t);
                    for (int c = 0; c < 3; ++c) {
                        const std::uint32_t v = m.indices[3 * t + std::uint32_t(c)];
                        std::printf("  v%u corrected by %.2f mm, untangled %.2f mm", v,
                                    glm::length(corrected[v] - relaxed[v]),
                                    glm::length(untangled[v] - corrected[v]));
                    }
                    std::printf("\n");
                }
            };
            show("corrected", corrected);
            show("untangled", untangled);
            std::printf("%zu vertices untangled\n", moved);
        }
        return 0;
    }
    const Row rows[] = {
        {"relaxed", hc::SkinCorrection::Relax, false},
        {"untangled (no correctives)", hc::SkinCorrection::Untangle, false},
        {"corrected", hc::SkinCorrection::Corrected, true},
        {"corrected + untangled", hc::SkinCorrection::Untangle, true},
    };
    std::vector<glm::vec3> p, n;
    for (const Row& row : rows) {
        skinner.setCorrectives(row.correctives ? correctives : nullptr);
        hc::SkinQuality worst;
        std::string flippedAt, webAt, radiusAt;
        int totalFlips = 0;
        double seconds = 0;
        std::size_t moved = 0;
        for (const Shape& s : shapes) {
            const hc::JointTransforms pose = hc::forwardKinematics(model, s.angles);
            std::size_t untangled = 0;
            const auto t0 = std::chrono::steady_clock::now();
            skinner.skin(pose, p, n, row.correction, &untangled);
            seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            moved += untangled;
            const hc::SkinQuality q = measure.measure(pose, p);
            totalFlips += q.flippedTriangles;
            if (each)
                std::printf(
                    "  %-28s flipped %4d  web %6.1f  radius %5.1f %%  stretch %4.2f  moved %zu\n",
                    s.name.c_str(), q.flippedTriangles, q.webDihedralChange,
                    100 * q.segmentRadiusChange, q.edgeStretch, untangled);
            if (q.flippedTriangles > worst.flippedTriangles)
                worst.flippedTriangles = q.flippedTriangles, flippedAt = s.name;
            if (q.webDihedralChange > worst.webDihedralChange)
                worst.webDihedralChange = q.webDihedralChange, webAt = s.name;
            if (q.segmentRadiusChange > worst.segmentRadiusChange)
                worst.segmentRadiusChange = q.segmentRadiusChange, radiusAt = s.name;
            worst.edgeStretch = std::max(worst.edgeStretch, q.edgeStretch);
            worst.radiusChangeBesideThenar =
                std::max(worst.radiusChangeBesideThenar, q.radiusChangeBesideThenar);
        }
        if (row.correction == hc::SkinCorrection::Corrected || !row.correctives) {
            std::array<int, hc::kJointCount> byBone{};
            for (const Shape& s : shapes) {
                const hc::JointTransforms pose = hc::forwardKinematics(model, s.angles);
                skinner.skin(pose, p, n, row.correction);
                const hc::SkinQuality q = measure.measure(pose, p);
                for (int j = 0; j < hc::kJointCount; ++j)
                    byBone[std::size_t(j)] += q.flippedByBone[std::size_t(j)];
            }
            std::printf("  flips by bone:");
            for (int j = 0; j < hc::kJointCount; ++j)
                if (byBone[std::size_t(j)])
                    std::printf(" %s %d", std::string(hc::jointDef(j).name).c_str(),
                                byBone[std::size_t(j)]);
            std::printf("\n");
        }
        int randomFlips = 0, randomWorst = 0;
        for (const Shape& s : random) {
            const hc::JointTransforms pose = hc::forwardKinematics(model, s.angles);
            skinner.skin(pose, p, n, row.correction);
            const int f = measure.measure(pose, p).flippedTriangles;
            randomFlips += f;
            randomWorst = std::max(randomWorst, f);
        }
        std::printf("%s:\n  shipped (%zu poses): flips worst %d (%s) total %d;  web %.1f (%s);  "
                    "radius %.1f %% (%s), beside thenar %.1f %%;  stretch %.2f\n"
                    "  %.3f ms per pose, %.0f vertices untangled per pose\n"
                    "  random (%zu poses): flips total %d, worst %d\n",
                    row.name, shapes.size(), worst.flippedTriangles, flippedAt.c_str(), totalFlips,
                    worst.webDihedralChange, webAt.c_str(), 100 * worst.segmentRadiusChange,
                    radiusAt.c_str(), 100 * worst.radiusChangeBesideThenar, worst.edgeStretch,
                    1e3 * seconds / double(std::max<std::size_t>(shapes.size(), 1)),
                    double(moved) / double(std::max<std::size_t>(shapes.size(), 1)), random.size(),
                    randomFlips, randomWorst);
    }
    return 0;
}

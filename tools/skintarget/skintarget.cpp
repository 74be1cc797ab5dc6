// skintarget: the offline skin target (core/mesh/fit/skin_target.h) over every entry
// of library seed or export files, at every key of an animation, or over random poses within
// the joint limits: the skin-quality measures (core/mesh/skin_quality.h) of the shipped
// skinning and of the target, and the solver's time. Built with -DHANDCODE_TOOLS=ON.
//   build/tools/skintarget [--each] [OPTIONS] db/seed/*.tsv
//   build/tools/skintarget --random N [--seed S] [OPTIONS]
// OPTIONS set SkinTargetOptions by name (core/mesh/fit/skin_target.cpp, setSkinTargetOption;
// the usage message lists them), each with a number. --preset web starts from
// SkinTargetOptions::smoothWeb() (give it first: later OPTIONS override it).
// --each prints every pose; the summary prints the worst of each measure before -> after.
// --only NAME solves that pose alone; --where NAME prints that pose's worst web edges.
// --continuity DEG solves each pose again with every rotation DEG further and prints how much
// further than its input the target moves.
// --input relaxed feeds the solver the relaxed blend without the untangling (the shipped
// skin's untangling is not continuous in the pose where the blend folds).
#include "handmesh.h"
#include "joint_limits.h"
#include "kinematics.h"
#include "motion.h"
#include "profile.h"
#include "seed_entries.h"
#include "skin_quality.h"
#include "skin_target.h"
#include "skinning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

using Shape = hc::tools::NamedAngles;

std::vector<Shape> readShapes(const std::vector<std::string>& files) {
    return hc::tools::readNamedAngles(files, "skintarget");
}

std::vector<Shape> randomShapes(const hc::HandModel& model, int count, unsigned seed) {
    std::mt19937 random(seed);
    std::vector<Shape> out;
    for (int i = 0; i < count; ++i) {
        hc::JointAngles a{};
        for (int dof = 0; dof < 23; ++dof) { // the rotations (x, y, z only translate)
            const hc::DofRange r = hc::dofRange(dof, model.bendOrder());
            const double lo = std::isfinite(r.min) ? r.min : -90,
                         hi = std::isfinite(r.max) ? r.max : 90;
            a[static_cast<std::size_t>(dof)] =
                std::uniform_real_distribution<double>(lo, hi)(random);
        }
        out.push_back({"random " + std::to_string(i), a});
    }
    return out;
}

struct Worst {
    float value = 0;
    std::string at;
    void take(float v, const std::string& name) {
        if (v > value || at.empty())
            value = v, at = name;
    }
};

struct Worsts {
    Worst flipped, stretch, web, radius, beside;
    long allFlipped = 0;
    void take(const hc::SkinQuality& q, const std::string& name) {
        flipped.take(float(q.flippedTriangles), name);
        stretch.take(q.edgeStretch, name);
        web.take(q.webDihedralChange, name);
        radius.take(q.segmentRadiusChange, name);
        beside.take(q.radiusChangeBesideThenar, name);
        allFlipped += q.flippedTriangles;
    }
};

float angleDegrees(const glm::vec3& a, const glm::vec3& b) {
    const float len = glm::length(a) * glm::length(b);
    if (len <= 1e-20f)
        return 0;
    return glm::degrees(std::acos(std::clamp(glm::dot(a, b) / len, -1.0f, 1.0f)));
}

// --where: the web edges (as SkinMeasure picks them) whose dihedral changed most, worst first.
void printWorstWebEdges(const hc::HandMesh& mesh, const std::vector<glm::vec3>& p,
                        const std::vector<char>& zone) {
    const std::size_t nv = mesh.positions.size(), nt = mesh.indices.size() / 3;
    std::vector<char> web(nv, 0);
    const hc::DigitJoints thumb = hc::digitJoints(hc::Digit::Thumb),
                          index = hc::digitJoints(hc::Digit::Index);
    for (std::size_t v = 0; v < nv; ++v) {
        const float t = hc::weightOf(mesh, v, thumb.base) + hc::weightOf(mesh, v, thumb.mid);
        const float palm =
            hc::weightOf(mesh, v, hc::JointId::Wrist) +
            hc::weightOf(mesh, v, hc::JointId(hc::jointDef(hc::idx(index.base)).parent)) +
            hc::weightOf(mesh, v, index.base);
        web[v] = t >= 0.1f && t <= 0.9f && palm >= 0.1f && palm <= 0.9f;
    }
    std::map<std::uint64_t, std::pair<int, int>> edges;
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
            auto it = edges.find(key);
            if (it == edges.end())
                edges[key] = {int(t), -1};
            else
                it->second.second = int(t);
        }
    auto normal = [&](const std::vector<glm::vec3>& x, int t) {
        const std::uint32_t* i = &mesh.indices[3 * std::size_t(t)];
        return glm::cross(x[i[1]] - x[i[0]], x[i[2]] - x[i[0]]);
    };
    auto webTriangle = [&](int t) {
        return t >= 0 && web[mesh.indices[3 * t]] && web[mesh.indices[3 * t + 1]] &&
               web[mesh.indices[3 * t + 2]];
    };
    std::vector<std::pair<float, std::uint64_t>> list;
    for (const auto& [key, lr] : edges)
        if (webTriangle(lr.first) && webTriangle(lr.second))
            list.push_back({std::abs(angleDegrees(normal(p, lr.first), normal(p, lr.second)) -
                                     angleDegrees(normal(mesh.positions, lr.first),
                                                  normal(mesh.positions, lr.second))),
                            key});
    std::sort(list.rbegin(), list.rend());
    for (std::size_t k = 0; k < std::min<std::size_t>(12, list.size()); ++k) {
        const std::uint32_t a = std::uint32_t(list[k].second >> 32),
                            b = std::uint32_t(list[k].second);
        std::printf("  web edge %u-%u: %.1f deg", a, b, double(list[k].first));
        for (std::uint32_t v : {a, b}) {
            std::printf("  v%u%s (%.1f %.1f %.1f)", v, zone[v] ? "" : " FIXED", double(p[v].x),
                        double(p[v].y), double(p[v].z));
            for (int i = 0; i < hc::kMaxInfluences; ++i)
                if (mesh.weights[v][i] > 0)
                    std::printf(" %s %.2f",
                                std::string(hc::jointDef(mesh.joints[v][i]).name).c_str(),
                                double(mesh.weights[v][i]));
        }
        std::printf("\n");
    }
}

int usage() {
    std::fprintf(stderr,
                 "usage: skintarget [--each] [--only NAME] [--where NAME] [--continuity DEG] "
                 "[--input shipped|relaxed] [--preset web] [OPTIONS] seed files...\n"
                 "       skintarget --random N [--seed S] [...]\n"
                 "OPTIONS (SkinTargetOptions): --sweeps --smooth --smooth-bending --global "
                 "--global-iterations --rings --fit --bending --detail --floor --pressure "
                 "--pressure-across --pressure-radial --flip --stretch --stretch-stiffness "
                 "--softness --max-step, each with a number\n");
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    bool each = false;
    int randomCount = 0;
    unsigned seed = 2026;
    std::string only, where;
    float continuity = 0;
    std::string input = "shipped";
    hc::mesh::SkinTargetOptions o;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool value = i + 1 < argc;
        auto number = [&]() { return float(std::atof(argv[++i])); };
        if (a == "--preset" && value) {
            if (std::string(argv[++i]) == "web")
                o = hc::mesh::SkinTargetOptions::smoothWeb();
        } else if (a == "--input" && value)
            input = argv[++i];
        else if (a == "--continuity" && value)
            continuity = number();
        else if (a == "--where" && value)
            where = argv[++i];
        else if (a == "--each")
            each = true;
        else if (a == "--random" && value)
            randomCount = int(number());
        else if (a == "--seed" && value)
            seed = unsigned(number());
        else if (a == "--only" && value)
            only = argv[++i];
        else if (value && hc::mesh::setSkinTargetOption(o, a, float(std::atof(argv[i + 1]))))
            ++i;
        else if (!a.empty() && a[0] == '-')
            return usage();
        else
            files.push_back(a);
    }
    const hc::HandModel model = hc::HandModel::standard();
    const std::vector<Shape> shapes =
        randomCount > 0 ? randomShapes(model, randomCount, seed) : readShapes(files);
    if (shapes.empty())
        return usage();
    const hc::HandMesh mesh = hc::buildHandMesh(model);
    // The solver's input: the untangled skin without the correctives (what the build fits
    // them from), or the blend relaxed but not untangled.
    hc::Skinner skinner(model, mesh, hc::SkinningMethod::DualQuaternion,
                        input == "relaxed" ? hc::SkinCorrection::Relax
                                           : hc::SkinCorrection::Untangle);
    skinner.setCorrectives(nullptr);
    const hc::SkinMeasure measure(model, mesh);
    const auto setupStart = std::chrono::steady_clock::now();
    const hc::mesh::SkinTargetSolver solver(model, mesh, o);
    const double setupMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - setupStart)
            .count();

    Worsts before, after;
    Worst moved;
    double totalMs = 0, worstMs = 0;
    int worse = 0, nonFinite = 0;
    std::vector<glm::vec3> positions, normals, target;
    for (const Shape& s : shapes) {
        if (!only.empty() && s.name != only)
            continue;
        const hc::JointTransforms pose = hc::forwardKinematics(model, s.angles);
        skinner.skin(pose, positions, normals);
        target = positions;
        const auto start = std::chrono::steady_clock::now();
        solver.solve(pose, target);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        totalMs += ms;
        worstMs = std::max(worstMs, ms);
        float furthest = 0;
        bool finite = true;
        for (std::size_t v = 0; v < target.size(); ++v) {
            finite = finite && std::isfinite(target[v].x) && std::isfinite(target[v].y) &&
                     std::isfinite(target[v].z);
            furthest = std::max(furthest, glm::length(target[v] - positions[v]));
        }
        nonFinite += !finite;
        if (continuity > 0) {
            // The same pose with every rotation turned `continuity` degrees further: how much
            // further than its input each target vertex moves.
            hc::JointAngles turned = s.angles;
            for (int dof = 0; dof < 23; ++dof)
                turned[std::size_t(dof)] += continuity;
            const hc::JointTransforms pose2 = hc::forwardKinematics(model, turned);
            std::vector<glm::vec3> positions2, target2;
            skinner.skin(pose2, positions2, normals);
            target2 = positions2;
            solver.solve(pose2, target2);
            float extra = 0, input = 0;
            std::size_t at = 0;
            for (std::size_t v = 0; v < target.size(); ++v) {
                const float d =
                    glm::length(target2[v] - target[v]) - glm::length(positions2[v] - positions[v]);
                input = std::max(input, glm::length(positions2[v] - positions[v]));
                if (d > extra)
                    extra = d, at = v;
            }
            std::printf("%-24s %.3f deg further: the target moves up to %.3f mm more than its "
                        "input (vertex %zu); the input up to %.3f mm\n",
                        s.name.c_str(), double(continuity), double(extra), at, double(input));
        }
        const hc::SkinQuality qb = measure.measure(pose, positions);
        const hc::SkinQuality qa = measure.measure(pose, target);
        if (s.name == where) {
            std::printf("%s flipped by dominant bone:", s.name.c_str());
            for (int j = 0; j < hc::kJointCount; ++j)
                if (qa.flippedByBone[std::size_t(j)] > 0)
                    std::printf(" %s %d", std::string(hc::jointDef(j).name).c_str(),
                                qa.flippedByBone[std::size_t(j)]);
            std::printf("; against the blended rotations %d -> %d\n", qb.flippedAgainstBlend,
                        qa.flippedAgainstBlend);
            std::vector<char> inZone(mesh.positions.size(), 0);
            for (std::uint32_t v : solver.zone())
                inZone[v] = 1;
            std::printf("%s before:\n", s.name.c_str());
            printWorstWebEdges(mesh, positions, inZone);
            std::printf("%s after:\n", s.name.c_str());
            printWorstWebEdges(mesh, target, inZone);
        }
        moved.take(furthest, s.name);
        worse += qa.flippedTriangles > qb.flippedTriangles;
        before.take(qb, s.name);
        after.take(qa, s.name);
        if (each)
            std::printf(
                "%-24s flipped %3d -> %3d  stretch %.2f -> %.2f  web %5.1f -> %5.1f  "
                "radius %4.1f -> %4.1f %%  beside %4.1f -> %4.1f %%  moved %4.1f mm  "
                "%.1f ms\n",
                s.name.c_str(), qb.flippedTriangles, qa.flippedTriangles, double(qb.edgeStretch),
                double(qa.edgeStretch), double(qb.webDihedralChange), double(qa.webDihedralChange),
                100.0 * double(qb.segmentRadiusChange), 100.0 * double(qa.segmentRadiusChange),
                100.0 * double(qb.radiusChangeBesideThenar),
                100.0 * double(qa.radiusChangeBesideThenar), double(furthest), ms);
    }
    auto row = [](const char* label, const Worst& b, const Worst& a, double scale,
                  const char* unit) {
        std::printf("  %-20s %6.2f%s (%s) -> %6.2f%s (%s)\n", label, scale * double(b.value), unit,
                    b.at.c_str(), scale * double(a.value), unit, a.at.c_str());
    };
    std::printf("%zu poses, %zu zone vertices, setup %.1f ms; worst before (shipped skin) -> "
                "after (target):\n",
                shapes.size(), solver.zone().size(), setupMs);
    row("flipped triangles", before.flipped, after.flipped, 1, "");
    std::printf("  %-20s %6ld -> %6ld\n", "flipped (all poses)", before.allFlipped,
                after.allFlipped);
    row("edge stretch", before.stretch, after.stretch, 1, "");
    row("web dihedral change", before.web, after.web, 1, " deg");
    row("segment radius", before.radius, after.radius, 100, " %");
    row("beside the thenar", before.beside, after.beside, 100, " %");
    std::printf("  furthest move %.1f mm (%s); poses with more flips after: %d; non-finite: %d\n",
                double(moved.value), moved.at.c_str(), worse, nonFinite);
    std::printf("  solver time: mean %.1f ms, worst %.1f ms per pose\n",
                totalMs / double(shapes.size()), worstMs);
    return 0;
}

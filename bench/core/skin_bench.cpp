// Hand mesh generation, loading and CPU skinning (targets: FK + skin of one pose <= 0.5 ms;
// loading the default mesh costs a copy, not a build).

#include "code.h"
#include "motion.h"
#include "profile.h"
#include "seed_codes.h"
#include "skinning.h"

#include <benchmark/benchmark.h>

#include <algorithm>

namespace {

hc::JointAngles fist() {
    hc::JointAngles a{};
    for (hc::Digit d : hc::kDigits) {
        if (d == hc::Digit::Thumb)
            continue;
        a[static_cast<std::size_t>(hc::bendDof(d, 0))] = 90;
        a[static_cast<std::size_t>(hc::bendDof(d, 1))] = 100;
        a[static_cast<std::size_t>(hc::bendDof(d, 2))] = 70;
    }
    a[static_cast<std::size_t>(hc::bendDof(hc::Digit::Thumb, 0))] = 30;
    a[static_cast<std::size_t>(hc::bendDof(hc::Digit::Thumb, 1))] = 20;
    a[hc::kWristPitchDof] = 20;
    return a;
}

const hc::HandMesh& sharedMesh() {
    static const hc::HandMesh mesh = hc::buildHandMesh(hc::HandModel::standard());
    return mesh;
}

void BM_GenerateHandMesh(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    for (auto _ : state) {
        hc::HandMesh mesh = hc::generateHandMesh(model);
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    state.counters["vertices"] = double(sharedMesh().positions.size());
}
BENCHMARK(BM_GenerateHandMesh)->Unit(benchmark::kMillisecond)->Iterations(3);

// What a process pays at start-up for the default mesh: the embedded copy, unpacked.
void BM_LoadDefaultHandMesh(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    for (auto _ : state) {
        hc::HandMesh mesh = hc::buildHandMesh(model);
        benchmark::DoNotOptimize(mesh.positions.data());
    }
}
BENCHMARK(BM_LoadDefaultHandMesh)->Unit(benchmark::kMillisecond);

// Setting up a Skinner (inverse bind matrices, the relaxation's and the untangling's tables):
// paid once per view, at start-up. Argument: the correction (2 untangle, 1 relax, 0 none).
void BM_SkinnerSetup(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::SkinCorrection correction = state.range(0) == 2   ? hc::SkinCorrection::Untangle
                                          : state.range(0) == 1 ? hc::SkinCorrection::Relax
                                                                : hc::SkinCorrection::None;
    for (auto _ : state) {
        const hc::Skinner skinner(model, sharedMesh(), hc::SkinningMethod::DualQuaternion,
                                  correction);
        benchmark::DoNotOptimize(&skinner);
    }
}
BENCHMARK(BM_SkinnerSetup)->Arg(2)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The shipped shape the blend folds most (D of db/seed/fingerspelling.tsv: the thumb's web
// turned inside out as the thumb crosses the palm), for the untangling's worst case.
hc::JointAngles letterD() {
    const auto pose = hc::parseCode("a5BcD4i4j7k5m8n8o2p2q4r7s5");
    return pose.ok() ? hc::toAngles(pose.value(), hc::paperProfile()) : hc::JointAngles{};
}

// 3 the correctives, 2 untangle (after them: the default), 1 the relaxation alone, 0 none.
hc::SkinCorrection correctionOf(std::int64_t arg) {
    return arg == 3   ? hc::SkinCorrection::Corrected
           : arg == 2 ? hc::SkinCorrection::Untangle
           : arg == 1 ? hc::SkinCorrection::Relax
                      : hc::SkinCorrection::None;
}

// One pose of the default mesh: FK plus skinning of positions and normals. Arguments: the
// method (0 dual quaternion, 1 linear blend), the correction (correctionOf) and the pose (0 a fist,
// 1 the letter D, 2 the neutral hand, which nothing folds: the untangling only looks).
void BM_FkAndSkinOnePose(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::SkinCorrection correction = correctionOf(state.range(1));
    const hc::Skinner skinner(model, sharedMesh(),
                              state.range(0) == 0 ? hc::SkinningMethod::DualQuaternion
                                                  : hc::SkinningMethod::LinearBlend,
                              correction);
    std::vector<glm::vec3> positions, normals;
    const hc::JointAngles a = state.range(2) == 0   ? fist()
                              : state.range(2) == 1 ? letterD()
                                                    : hc::JointAngles{};
    std::size_t untangled = 0;
    for (auto _ : state) {
        skinner.skin(hc::forwardKinematics(model, a), positions, normals, correction, &untangled);
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    state.counters["vertices"] = double(sharedMesh().positions.size());
    state.counters["relaxed"] = double(skinner.relaxedVertices());
    state.counters["untangled"] = double(untangled);
    state.counters["one_influence"] =
        double(std::count_if(sharedMesh().weights.begin(), sharedMesh().weights.end(),
                             [](const glm::vec4& w) { return w.y == 0.0f; }));
}
BENCHMARK(BM_FkAndSkinOnePose)
    ->Args({0, 3, 0})
    ->Args({0, 3, 1})
    ->Args({0, 3, 2})
    ->Args({0, 2, 0})
    ->Args({0, 2, 1})
    ->Args({0, 2, 2})
    ->Args({0, 1, 2})
    ->Args({0, 1, 0})
    ->Args({0, 1, 1})
    ->Args({0, 0, 0})
    ->Args({1, 1, 0})
    ->Args({1, 0, 0})
    ->Unit(benchmark::kMillisecond);

// Every shipped pose in turn (each entry of db/seed/*.tsv, each key of each animation, as
// tests/core/skin_quality_test.cpp measures them): the mean cost of FK + skinning per pose
// over the library. Argument: the correction (correctionOf). Counters: the poses, and the
// worst single pose in ms (timed once each, outside the loop).
void BM_FkAndSkinEveryShippedPose(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::SkinCorrection correction = correctionOf(state.range(0));
    const hc::Skinner skinner(model, sharedMesh(), hc::SkinningMethod::DualQuaternion, correction);
    std::vector<hc::JointAngles> poses;
    hc::MotionOptions stored;
    stored.ignoreWhitespace = false;
    for (const std::string& file : hc::test::seedFiles())
        for (const hc::test::SeedEntry& e : hc::test::readSeedEntries(file)) {
            const hc::Result<hc::Motion> m = hc::parseMotion(e.code, stored);
            if (!m.ok())
                continue;
            if (!m->isAnimation())
                poses.push_back(hc::toAngles(m->pose(), hc::paperProfile()));
            else
                for (const hc::Keyframe& k : m->animation().keys())
                    poses.push_back(hc::toAngles(k.pose, hc::paperProfile()));
        }
    if (poses.empty()) {
        state.SkipWithError("no shipped poses");
        return;
    }
    std::vector<glm::vec3> positions, normals;
    for (auto _ : state) {
        for (const hc::JointAngles& a : poses) {
            skinner.skin(hc::forwardKinematics(model, a), positions, normals, correction);
            benchmark::DoNotOptimize(positions.data());
            benchmark::ClobberMemory();
        }
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(poses.size()));
    state.counters["poses"] = double(poses.size());
    state.counters["per_pose_ms"] = benchmark::Counter(
        double(poses.size()) * 1e-3,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FkAndSkinEveryShippedPose)->Arg(2)->Arg(3)->Arg(1)->Unit(benchmark::kMillisecond);

} // namespace

// Hand mesh generation, loading and CPU skinning (targets: FK + skin of one pose <= 0.5 ms;
// loading the default mesh costs a copy, not a build).

#include "code.h"
#include "profile.h"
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

// One pose of the default mesh: FK plus skinning of positions and normals. Arguments: the
// method (0 dual quaternion, 1 linear blend), the correction (2 untangle, the default; 1 the
// relaxation alone; 0 none) and the pose (0 a fist, 1 the letter D, 2 the neutral hand, which
// nothing folds: the untangling only looks).
void BM_FkAndSkinOnePose(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::SkinCorrection correction = state.range(1) == 2   ? hc::SkinCorrection::Untangle
                                          : state.range(1) == 1 ? hc::SkinCorrection::Relax
                                                                : hc::SkinCorrection::None;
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

} // namespace

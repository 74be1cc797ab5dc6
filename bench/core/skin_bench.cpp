// Hand mesh generation, loading and CPU skinning (targets: FK + skin of one pose <= 0.5 ms;
// loading the default mesh costs a copy, not a build).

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

// One pose of the default mesh: FK plus skinning of positions and normals (first argument 0:
// dual quaternion, 1: linear blend; second 1: with the relaxation of the blend zones, the
// default, 0: without).
void BM_FkAndSkinOnePose(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::Skinner skinner(
        model, sharedMesh(),
        state.range(0) == 0 ? hc::SkinningMethod::DualQuaternion : hc::SkinningMethod::LinearBlend,
        state.range(1) == 1 ? hc::SkinCorrection::Relax : hc::SkinCorrection::None);
    std::vector<glm::vec3> positions, normals;
    const hc::JointAngles a = fist();
    for (auto _ : state) {
        skinner.skin(hc::forwardKinematics(model, a), positions, normals);
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    state.counters["vertices"] = double(sharedMesh().positions.size());
    state.counters["relaxed"] = double(skinner.relaxedVertices());
    state.counters["one_influence"] =
        double(std::count_if(sharedMesh().weights.begin(), sharedMesh().weights.end(),
                             [](const glm::vec4& w) { return w.y == 0.0f; }));
}
BENCHMARK(BM_FkAndSkinOnePose)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond);

} // namespace

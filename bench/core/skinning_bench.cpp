// Hand mesh generation and CPU skinning (targets: FK + skin of one pose <= 0.5 ms).

#include "skinning.h"

#include <benchmark/benchmark.h>

namespace {

hc::JointAngles fist() {
    hc::JointAngles a{};
    for (int f = 0; f < 4; ++f) {
        a[static_cast<std::size_t>(4 + 4 * f)] = 90;
        a[static_cast<std::size_t>(5 + 4 * f)] = 100;
        a[static_cast<std::size_t>(6 + 4 * f)] = 70;
    }
    a[0] = 30, a[1] = 20, a[21] = 20;
    return a;
}

const hc::HandMesh& sharedMesh() {
    static const hc::HandMesh mesh = hc::buildHandMesh(hc::HandModel::standard());
    return mesh;
}

void BM_BuildHandMesh(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    for (auto _ : state) {
        hc::HandMesh mesh = hc::buildHandMesh(model);
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    state.counters["vertices"] = double(sharedMesh().positions.size());
}
BENCHMARK(BM_BuildHandMesh)->Unit(benchmark::kMillisecond)->Iterations(3);

// One pose of the default mesh: FK plus linear blend skinning of positions and normals.
void BM_FkAndSkinOnePose(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::Skinner skinner(model, sharedMesh());
    std::vector<glm::vec3> positions, normals;
    const hc::JointAngles a = fist();
    for (auto _ : state) {
        skinner.skin(hc::forwardKinematics(model, a), positions, normals);
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    state.counters["vertices"] = double(sharedMesh().positions.size());
}
BENCHMARK(BM_FkAndSkinOnePose)->Unit(benchmark::kMillisecond);

} // namespace

// Forward kinematics of one pose (target: <= 2 us on one core).
#include "kinematics.h"

#include <benchmark/benchmark.h>

namespace {

hc::PoseVector victory() {
    // a4b3c3DhLm4n9o6pq5r9s6T, written out so the benchmark does not time the parser.
    return {4, 3, 3, -1, 0, 0, 0, 1, 0, 0, 0, -1, 4, 9, 6, 1, 5, 9, 6, -1, 0, 0, 0, 0, 0, 0};
}

void BM_ForwardKinematics(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    hc::PoseVector pose = victory();
    for (auto _ : state) {
        pose[hc::kWristRollDof] =
            static_cast<int>(state.iterations() & 3); // vary the wrist a little
        hc::JointTransforms t = hc::forwardKinematics(model, pose);
        benchmark::DoNotOptimize(t);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematics);

void BM_ForwardKinematicsLeftHand(benchmark::State& state) {
    hc::HandModel model = hc::HandModel::standard();
    model.setHandedness(hc::Handedness::Left);
    const hc::PoseVector pose = victory();
    for (auto _ : state) {
        hc::JointTransforms t = hc::forwardKinematics(model, pose);
        benchmark::DoNotOptimize(t);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematicsLeftHand);

} // namespace

#include "animation.h"
#include "animation_text.h"
#include "code.h"
#include "profile.h"

#include <benchmark/benchmark.h>

#include <random>
#include <string>

namespace {

hc::Animation tenKeyAnimation(hc::Interpolation mode) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> value(-20, 20);
    std::vector<hc::Keyframe> keys;
    for (int k = 0; k < 10; ++k) {
        hc::Keyframe key{k * 12.0, {}};
        for (int d = 0; d < hc::kDofCount; ++d)
            key.pose[d] = value(rng);
        keys.push_back(key);
    }
    return hc::Animation::fromKeys(std::move(keys), 30, mode).value();
}

// One frame of a 10-key animation: what the 3D view does every display frame.
void sampleOneFrame(benchmark::State& state) {
    const hc::Animation a = tenKeyAnimation(static_cast<hc::Interpolation>(state.range(0)));
    const hc::Profile& profile = hc::paperProfile();
    double frame = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(a.sample(frame, profile));
        frame += 0.37;
        if (frame > 110)
            frame = 0;
    }
    state.SetLabel(std::string(hc::interpolationName(a.interpolation())));
}
BENCHMARK(sampleOneFrame)->DenseRange(0, 3);

// Parsing a 1000-key animation text (a long fingerspelled passage, one key a line).
void parse1000Keys(benchmark::State& state) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> value(-9, 9);
    std::string text = "# fps=30 interpolation=flat\n";
    for (int k = 0; k < 1000; ++k) {
        hc::PoseVector p{};
        for (int d = 0; d < hc::kDofCount; ++d)
            p[d] = value(rng);
        text += std::to_string(k * 6) + ":" + hc::compact(p) + "\n";
    }
    for (auto _ : state) {
        hc::Result<hc::Animation> a = hc::parseAnimation(text);
        benchmark::DoNotOptimize(a);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(parse1000Keys);

} // namespace

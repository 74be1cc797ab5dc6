// Code parsing and compaction throughput on the paper's codes (target: >= 5M codes/s for
// parse + compact on one core).

#include "code.h"

#include <benchmark/benchmark.h>

#include <string>
#include <string_view>
#include <vector>

namespace {

const std::vector<std::string_view> kCodes = {
    "SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahL",
    "a2bcD4g5Hk5o5ps5TU2",
    "ABe5f3i4j9k5m6n8o6pq7r8s6T2U2",
    "ad2e6f2g3hi5j3k2lm4n3o3pq2r5s4u",
    "a4b4c3de4f4gi4j5km4n9o6q4r9s6T2u2",
    "b2cD3g4Hk4o4ps4u2",
    "a4de5f3gi5j4km5n9o5q5r9s5Tu2vw",
    "a4bc2d2e4f5g3Hi2j6k3m2n4o4pqr4s4u2",
    "abcD4Hpt2",
    "ac2e2f4g3i4j5k2lm3n4o2p2q2r2s2t2U4",
    "a3b2c2D2i4j10k5m6n9o6pq6r8s6",
    "a3b3c3DhLm6n9o6pq6r8s6T",
    "hLm6n9o6pq6r8s6T",
    "a3b4c2D2eT",
    "Ah2PT3",
    "a3b5c3hq4r9s4t3",
    "a3b5c3h2m3n11o3p",
    "a5b4c2dh2i4j10k4T2",
    "a5b2ce7f8g2PT3",
    "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu4w3",
};

std::vector<hc::PoseVector> parsedCodes() {
    std::vector<hc::PoseVector> out;
    for (auto c : kCodes)
        out.push_back(*hc::parseCode(c));
    return out;
}

void BM_Parse(benchmark::State& state) {
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = hc::parseCode(kCodes[i]);
        benchmark::DoNotOptimize(r);
        i = i + 1 == kCodes.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Parse);

void BM_Compact(benchmark::State& state) {
    const auto poses = parsedCodes();
    std::size_t i = 0;
    for (auto _ : state) {
        std::string s = hc::compact(poses[i]);
        benchmark::DoNotOptimize(s);
        i = i + 1 == poses.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Compact);

void BM_ParseAndCompact(benchmark::State& state) {
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = hc::compactCode(kCodes[i]);
        benchmark::DoNotOptimize(r);
        i = i + 1 == kCodes.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseAndCompact);

// The streaming path of `handcode-cli compact`: parse, then append to a reused buffer.
void BM_ParseAndAppendCompact(benchmark::State& state) {
    std::string out;
    out.reserve(1 << 16);
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = hc::parseCode(kCodes[i]);
        if (r)
            hc::appendCompact(out, *r);
        out += '\n';
        if (out.size() > (1 << 15))
            out.clear();
        benchmark::DoNotOptimize(out.data());
        i = i + 1 == kCodes.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseAndAppendCompact);

void BM_ParseWithReference(benchmark::State& state) {
    for (auto _ : state) {
        auto r = hc::parseCode("a2 0B0 h");
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseWithReference);

} // namespace

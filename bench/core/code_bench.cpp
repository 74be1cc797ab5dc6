// Code parsing and compaction throughput on the paper's codes (target: >= 5M codes/s for
// parse + compact on one core).

#include "code.h"
#include "paper_codes.h"

#include <benchmark/benchmark.h>

#include <string>
#include <string_view>
#include <vector>

namespace {

// The paper's raw victory keystrokes and every code of its Tables 1 and 2.
const std::vector<std::string_view> kCodes = [] {
    std::vector<std::string_view> codes = {hc::kPaperVictoryRaw};
    for (const hc::PaperCode& p : hc::kPaperCodes)
        codes.push_back(p.code);
    return codes;
}();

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

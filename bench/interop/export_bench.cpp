// Exporting a spelled ten-letter word (HYPERLINKS at 4 letters a second, the collision-aware
// transitions of `spell`) as .glb in memory and to a file, and as BVH (docs/interop.md,
// "Speed"): the default mesh, its skin and the baked animation.

#include "export.h"

#include "fingerspelling.h"
#include "spelling_path.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

namespace {

hc::interop::ExportInput hyperlinks() {
    hc::SpellOptions options;
    options.lettersPerSecond = 4;
    options.planner = hc::builtinTransitionPlanner();
    auto spelling = hc::fingerspell("HYPERLINKS", hc::builtinLetterProvider(), options);
    hc::interop::ExportInput in;
    if (spelling)
        in.clips.push_back({"HYPERLINKS", hc::Motion(spelling->animation), hc::paperProfile()});
    return in;
}

void BM_ExportGlbInMemory(benchmark::State& state) {
    const hc::interop::ExportInput in = hyperlinks();
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto glb = hc::interop::glbBytes(in);
        bytes = glb ? glb->size() : 0;
        benchmark::DoNotOptimize(bytes);
    }
    state.counters["bytes"] = double(bytes);
}
BENCHMARK(BM_ExportGlbInMemory)->Unit(benchmark::kMillisecond);

void BM_ExportGlbToFile(benchmark::State& state) {
    const hc::interop::ExportInput in = hyperlinks();
    const std::string path =
        (std::filesystem::temp_directory_path() / "handcode_export_bench.glb").string();
    for (auto _ : state)
        if (!hc::interop::writeExport(in, hc::interop::Format::Glb, path))
            state.SkipWithError("cannot write the file");
    std::remove(path.c_str());
}
BENCHMARK(BM_ExportGlbToFile)->Unit(benchmark::kMillisecond);

void BM_ExportBvh(benchmark::State& state) {
    const hc::interop::ExportInput in = hyperlinks();
    for (auto _ : state)
        benchmark::DoNotOptimize(hc::interop::bvhText(in));
}
BENCHMARK(BM_ExportBvh)->Unit(benchmark::kMillisecond);

} // namespace

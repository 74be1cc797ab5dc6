// Library benchmarks: prefix search on a 100,000-entry library (median and p95 reported as
// counters, target p95 <= 5 ms) and a bulk import into an empty library.
#include "library.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

constexpr int kEntries = 100'000;

// Words students and teachers would use in names and notes.
const std::vector<std::string> kWords = {
    "flat",   "flattened", "bent",    "curved",  "open",   "closed", "spread", "hook",   "claw",
    "pinch",  "grip",      "grasp",   "wave",    "point",  "thumb",  "index",  "middle", "ring",
    "little", "palm",      "fist",    "circle",  "tap",    "twist",  "roll",   "pitch",  "lift",
    "press",  "hold",      "release", "knuckle", "tip",    "fan",    "cup",    "bowl",   "pen",
    "tool",   "scalpel",   "ball",    "letter",  "number", "sign",   "hello",  "thanks", "please",
    "sorry",  "friend",    "family",  "school",  "teacher"};
const std::vector<std::string> kCategories = {"fingerspelling", "number",  "handshape",
                                              "manipulative",   "gesture", "custom"};

std::string randomCode(std::mt19937& rng) {
    std::string code;
    std::uniform_int_distribution<int> count(1, 9);
    for (char c = 'a'; c <= 'z'; ++c)
        if (rng() % 3 == 0) {
            code += static_cast<char>(rng() % 4 == 0 ? c - 'a' + 'A' : c);
            if (int n = count(rng); n > 1)
                code += std::to_string(n);
        }
    return code;
}

/// Library export text of `n` synthetic entries (deterministic).
std::string syntheticLibrary(int n) {
    std::mt19937 rng(42);
    auto word = [&] { return kWords[rng() % kWords.size()]; };
    std::string text = "# handcode-library 1 profile=paper\n";
    for (int i = 0; i < n; ++i) {
        std::string name = word() + " " + word() + " " + std::to_string(i);
        std::string notes;
        for (int w = 0; w < 8; ++w)
            notes += (w ? " " : "") + word();
        text += name + "\t" + kCategories[rng() % kCategories.size()] + "\t" + randomCode(rng) +
                "\t" + notes + "\t" + word() + "," + word() + "\n";
    }
    return text;
}

std::string scratchFile(const char* name) {
    // One folder per run, removed at exit (the libraries are about 40 MB each).
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("handcode-bench-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                            ("handcode-bench-" + std::to_string(::getpid())),
                                        ec);
        });
        return d;
    }();
    auto path = dir / name;
    std::filesystem::remove(path);
    return path.string();
}

hc::db::Library& bigLibrary() {
    static std::unique_ptr<hc::db::Library> library = [] {
        hc::db::OpenOptions options;
        options.seed = false;
        auto lib = hc::db::Library::open(scratchFile("big.sqlite"), options);
        if (!lib)
            std::abort();
        auto report = (*lib)->importText(syntheticLibrary(kEntries), "big.tsv");
        if (!report.ok())
            std::abort();
        return std::move(lib.value());
    }();
    return *library;
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// One search per iteration; the per-query latencies give median and p95 in milliseconds, of
// wall time and of this thread's CPU time (the steadier figure on a busy machine).
void searchBench(benchmark::State& state, std::vector<std::string> queries) {
    hc::db::Library& library = bigLibrary();
    std::vector<double> wall, cpu;
    std::size_t i = 0, found = 0;
    for (auto _ : state) {
        double cpuStart = threadCpuMs();
        auto start = std::chrono::steady_clock::now();
        auto result = library.search(queries[i++ % queries.size()]);
        auto end = std::chrono::steady_clock::now();
        cpu.push_back(threadCpuMs() - cpuStart);
        if (!result) {
            state.SkipWithError("search failed");
            break;
        }
        found += result->size();
        wall.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
    if (wall.empty())
        return;
    state.counters["median_ms"] = percentile(wall, 0.5);
    state.counters["p95_ms"] = percentile(wall, 0.95);
    state.counters["cpu_median_ms"] = percentile(cpu, 0.5);
    state.counters["cpu_p95_ms"] = percentile(cpu, 0.95);
    state.counters["results"] = static_cast<double>(found) / static_cast<double>(wall.size());
}

void BM_SearchCommonPrefix(benchmark::State& state) {
    searchBench(state, {"fla", "ben", "cur", "gri", "wav", "poi", "thu", "fis", "pal", "tea"});
}
BENCHMARK(BM_SearchCommonPrefix)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SearchTwoWords(benchmark::State& state) {
    searchBench(state, {"flat cla", "bent ho", "open fi", "grip pen", "wave hel"});
}
BENCHMARK(BM_SearchTwoWords)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SearchRareWord(benchmark::State& state) {
    searchBench(state, {"1234", "99999", "5000", "flat 77", "zebra", "scalpel grip 4"});
}
BENCHMARK(BM_SearchRareWord)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Whole import of 100,000 entries into a new, empty library (one transaction).
void BM_Import100k(benchmark::State& state) {
    std::string text = syntheticLibrary(kEntries);
    for (auto _ : state) {
        state.PauseTiming();
        std::string path = scratchFile("import.sqlite");
        hc::db::OpenOptions options;
        options.seed = false;
        auto lib = hc::db::Library::open(path, options);
        state.ResumeTiming();
        auto report = (*lib)->importText(text, "big.tsv");
        if (!report.ok())
            state.SkipWithError("import failed");
    }
    state.SetItemsProcessed(state.iterations() * kEntries);
}
BENCHMARK(BM_Import100k)->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

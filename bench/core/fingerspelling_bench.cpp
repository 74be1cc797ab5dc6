#include "animation_text.h"
#include "fingerspelling.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

// A sentence of ordinary length: what the desktop app does when a student presses Spell.
void spellSentence(benchmark::State& state) {
    const std::string text = "THE QUICK BROWN FOX JUMPS OVER THE LAZY DOG 1234567890";
    const hc::LetterProvider& provider = hc::builtinLetterProvider();
    for (auto _ : state)
        benchmark::DoNotOptimize(hc::fingerspell(text, provider));
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(text.size()));
}
BENCHMARK(spellSentence);

// A long text end to end, as `handcode-cli spell` prints it.
void spellAndFormatLongText(benchmark::State& state) {
    std::string text;
    while (text.size() < static_cast<std::size_t>(state.range(0)))
        text += "FINGERSPELLING JAZZ HELLO 42 ";
    const hc::LetterProvider& provider = hc::builtinLetterProvider();
    hc::SpellOptions options;
    options.lettersPerSecond = 10;
    for (auto _ : state) {
        auto s = hc::fingerspell(text, provider, options);
        benchmark::DoNotOptimize(hc::formatAnimation(s.value().animation));
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(text.size()));
}
BENCHMARK(spellAndFormatLongText)->Arg(1000)->Arg(50000);

} // namespace

#include "spelling_path.h"

namespace {

// A 10-letter word with the collision-aware planner (core/hand/spelling_path.h) at the fluent
// speed: every transition checked, via poses searched where the straight one collides.
void spellTenLettersWithPlanner(benchmark::State& state) {
    const std::string word = "HYPERLINKS";
    const hc::LetterProvider& provider = hc::builtinLetterProvider();
    hc::SpellOptions options;
    options.lettersPerSecond = 4;
    options.planner = hc::builtinTransitionPlanner();
    for (auto _ : state)
        benchmark::DoNotOptimize(hc::fingerspell(word, provider, options));
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(word.size()));
}
BENCHMARK(spellTenLettersWithPlanner)->Unit(benchmark::kMillisecond);

} // namespace

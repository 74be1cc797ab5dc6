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
// speed, planned cold: the built-in planner's cache is emptied before every word, so every
// transition is checked and via poses are searched where the straight one collides (what a
// word typed for the first time costs).
void spellTenLettersWithPlanner(benchmark::State& state) {
    const std::string word = "HYPERLINKS";
    const hc::LetterProvider& provider = hc::builtinLetterProvider();
    hc::SpellOptions options;
    options.lettersPerSecond = 4;
    options.planner = hc::builtinTransitionPlanner();
    for (auto _ : state) {
        hc::builtinTransitionCache().clear();
        benchmark::DoNotOptimize(hc::fingerspell(word, provider, options));
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(word.size()));
}
BENCHMARK(spellTenLettersWithPlanner)->Unit(benchmark::kMillisecond);

// The same word again and again (a word replayed, or typed before): every transition's via
// poses come from the cache; the sequencing is the rest.
void spellTenLettersWithPlannerWarm(benchmark::State& state) {
    const std::string word = "HYPERLINKS";
    const hc::LetterProvider& provider = hc::builtinLetterProvider();
    hc::SpellOptions options;
    options.lettersPerSecond = 4;
    options.planner = hc::builtinTransitionPlanner();
    hc::builtinTransitionCache().clear();
    benchmark::DoNotOptimize(hc::fingerspell(word, provider, options));
    const std::size_t planned = hc::builtinTransitionCache().stats().misses;
    for (auto _ : state)
        benchmark::DoNotOptimize(hc::fingerspell(word, provider, options));
    if (hc::builtinTransitionCache().stats().misses != planned)
        state.SkipWithError("a transition was planned again");
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(word.size()));
}
BENCHMARK(spellTenLettersWithPlannerWarm)->Unit(benchmark::kMicrosecond);

} // namespace

// The memory of a planner's answers (core/hand/transition_cache.h) and the built-in planner
// behind it (core/hand/spelling_path.h).
#include "spelling_path.h"
#include "transition_cache.h"

#include "asl_builtin.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

namespace hc {
namespace {

PoseVector letter(char c) {
    return builtinAslPose(std::string(1, c)).value();
}

// A pose per number, and a planner whose answer tells the question apart.
PoseVector numbered(int n) {
    PoseVector p{};
    p[0] = n % 7;
    p[1] = n / 7;
    return p;
}

struct CountingPlanner {
    std::atomic<int> calls{0};
    TransitionPlanner callback() {
        return [this](const PoseVector& from, const PoseVector& to, int maxVias, double share) {
            ++calls;
            PoseVector via = from;
            via[2] = to[0] + maxVias;
            via[3] = static_cast<int>(share * 100);
            return std::vector<PoseVector>{via};
        };
    }
};

TEST(TransitionCache, AnswersAQuestionAskedBeforeFromMemory) {
    CountingPlanner planner;
    TransitionCache cache(planner.callback());
    const auto first = cache.viaPoses(numbered(1), numbered(2), 3, 0.25);
    const auto again = cache.viaPoses(numbered(1), numbered(2), 3, 0.25);
    EXPECT_EQ(first, again);
    EXPECT_EQ(planner.calls, 1);
    const TransitionCacheStats s = cache.stats();
    EXPECT_EQ(s.hits, 1u);
    EXPECT_EQ(s.misses, 1u);
    EXPECT_EQ(s.size, 1u);
}

TEST(TransitionCache, EveryPartOfTheQuestionCounts) {
    CountingPlanner planner;
    TransitionCache cache(planner.callback());
    cache.viaPoses(numbered(1), numbered(2), 3, 0.25);
    EXPECT_NE(cache.viaPoses(numbered(2), numbered(2), 3, 0.25),
              cache.viaPoses(numbered(1), numbered(3), 3, 0.25));
    cache.viaPoses(numbered(1), numbered(2), 4, 0.25);
    cache.viaPoses(numbered(1), numbered(2), 3, 0.125);
    EXPECT_EQ(planner.calls, 5);
    EXPECT_EQ(cache.stats().size, 5u);
}

TEST(TransitionCache, ManyFreeFramesShareTheAnswerOfTheMostViasThePlannerUses) {
    CountingPlanner planner;
    TransitionCache cache(planner.callback(), 100, 2);
    const auto two = cache.viaPoses(numbered(1), numbered(2), 2, 0);
    EXPECT_EQ(cache.viaPoses(numbered(1), numbered(2), 8, 0), two);
    EXPECT_EQ(planner.calls, 1);
    cache.viaPoses(numbered(1), numbered(2), 1, 0);
    EXPECT_EQ(planner.calls, 2);
}

TEST(TransitionCache, KeepsAtMostItsCapacityForgettingTheOldestFirst) {
    CountingPlanner planner;
    TransitionCache cache(planner.callback(), 10);
    for (int n = 0; n < 25; ++n)
        cache.viaPoses(numbered(n), numbered(0), 2, 0);
    EXPECT_EQ(cache.stats().size, 10u);
    // the last ten are there, the ones before are planned again
    const int before = planner.calls;
    for (int n = 15; n < 25; ++n)
        cache.viaPoses(numbered(n), numbered(0), 2, 0);
    EXPECT_EQ(planner.calls, before);
    cache.viaPoses(numbered(0), numbered(0), 2, 0);
    EXPECT_EQ(planner.calls, before + 1);
    EXPECT_EQ(cache.stats().size, 10u);

    cache.clear();
    EXPECT_EQ(cache.stats().size, 0u);
    EXPECT_EQ(cache.stats().hits, 0u);
}

TEST(TransitionCache, ThreadsAskingAtOnceGetThePlannersAnswers) {
    CountingPlanner planner;
    TransitionCache cache(planner.callback(), 50);
    CountingPlanner reference; // outlives the callback, which counts into it
    const TransitionPlanner direct = reference.callback();
    std::atomic<int> wrong{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int n = 0; n < 2000; ++n) {
                const int q = (n * 7 + t * 13) % 80; // more questions than the cache holds
                if (cache.viaPoses(numbered(q), numbered(q + 1), 2, 0.5) !=
                    direct(numbered(q), numbered(q + 1), 2, 0.5))
                    ++wrong;
            }
        });
    for (std::thread& t : threads)
        t.join();
    EXPECT_EQ(wrong, 0);
    const TransitionCacheStats s = cache.stats();
    EXPECT_EQ(s.hits + s.misses, 8000u);
    EXPECT_LE(s.size, 50u);
}

TEST(TransitionCache, ThePathPlannerAnswersTheSameForAnyNumberOfViasFromItsMost) {
    const SpellingPathPlanner planner;
    const int most = SpellingPathPlanner::kMostVias;
    int planned = 0;
    for (char a = 'A'; a <= 'Z'; ++a)
        for (char b = 'A'; b <= 'Z'; ++b) {
            const auto vias = planner.viaPoses(letter(a), letter(b), most, 0.25);
            EXPECT_EQ(planner.viaPoses(letter(a), letter(b), most + 6, 0.25), vias) << a << b;
            planned += vias.size() == static_cast<std::size_t>(most);
        }
    EXPECT_GT(planned, 0); // some pairs do use them all
}

TEST(TransitionCache, TheBuiltinPlannerRemembersAWord) {
    // given a cold cache
    TransitionCache& cache = builtinTransitionCache();
    cache.clear();
    SpellOptions options;
    options.lettersPerSecond = 4;
    options.planner = builtinTransitionPlanner();
    SpellOptions uncached = options;
    uncached.planner = SpellingPathPlanner().callback();
    // when a word is spelled twice
    const Spelling first = fingerspell("HYPERLINKS", builtinLetterProvider(), options).value();
    const TransitionCacheStats cold = cache.stats();
    const Spelling second = fingerspell("HYPERLINKS", builtinLetterProvider(), options).value();
    const TransitionCacheStats warm = cache.stats();
    // then the second time every transition comes from memory, and both are the planner's
    EXPECT_EQ(cold.hits, 0u);
    EXPECT_EQ(cold.misses, 11u); // from the rest, nine between letters, back to the rest
    EXPECT_EQ(warm.misses, cold.misses);
    EXPECT_EQ(warm.hits, 11u);
    const Spelling planned = fingerspell("HYPERLINKS", builtinLetterProvider(), uncached).value();
    EXPECT_EQ(first.animation, planned.animation);
    EXPECT_EQ(second.animation, planned.animation);
}

} // namespace
} // namespace hc

// The transition planner's output (core/hand/spelling_path.h) pinned for every ordered pair of
// letters A..Z: a speed-up of the planner, or a cache in front of it, must plan the very same
// via poses. Each line holds one hash per first letter (FNV-1a over the plans of its 26
// pairs, folded to 32 bits), so a change points at the letters it touches. The hashes are
// those of the plain search (every sample of every candidate measured) on the shipped letter
// shapes; a new letter shape moves them, and a change meant to move
// the paths takes the new ones from the failure messages.
#include "spelling_path.h"

#include "asl_builtin.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace hc {
namespace {

struct Fnv {
    std::uint64_t h = 1469598103934665603ull;
    void add(long long v) {
        for (int i = 0; i < 8; ++i) {
            h ^= static_cast<std::uint64_t>(v >> (8 * i)) & 0xff;
            h *= 1099511628211ull;
        }
    }
    void add(const PoseVector& p) {
        for (int v : p)
            add(v);
    }
    std::uint32_t folded() const { return static_cast<std::uint32_t>(h ^ (h >> 32)); }
};

std::string hex(std::uint32_t v) {
    char buf[9];
    std::snprintf(buf, sizeof buf, "%08x", v);
    return buf;
}

PoseVector letter(char c) {
    return builtinAslPose(std::string(1, c)).value();
}

// One hash per first letter of the planner's direct answers (the letters' own poses).
std::string viaHashes(const SpellingPathPlanner& planner, int maxVias, double share) {
    std::string out;
    for (char a = 'A'; a <= 'Z'; ++a) {
        Fnv f;
        for (char b = 'A'; b <= 'Z'; ++b) {
            const std::vector<PoseVector> vias =
                planner.viaPoses(letter(a), letter(b), maxVias, share);
            f.add(static_cast<long long>(vias.size()));
            for (const PoseVector& v : vias)
                f.add(v);
        }
        out += (out.empty() ? "" : " ") + hex(f.folded());
    }
    return out;
}

// One hash per first letter of the spelled pairs' keys: the sequencer's own calls (J's and Z's
// motion ends, the free frames of the speed, the anticipation it implies).
std::string spelledHashes(const TransitionPlanner& planner, double lps) {
    SpellOptions options;
    options.lettersPerSecond = lps;
    options.restAtEnds = false;
    options.planner = planner;
    std::string out;
    for (char a = 'A'; a <= 'Z'; ++a) {
        Fnv f;
        for (char b = 'A'; b <= 'Z'; ++b) {
            const Result<Spelling> s =
                fingerspell(std::string{a, b}, builtinLetterProvider(), options);
            EXPECT_TRUE(s.ok()) << a << b;
            if (!s.ok())
                continue;
            f.add(static_cast<long long>(s->animation.size()));
            for (const Keyframe& k : s->animation.keys()) {
                f.add(static_cast<long long>(k.frame * 1000));
                f.add(k.pose);
            }
        }
        out += (out.empty() ? "" : " ") + hex(f.folded());
    }
    return out;
}

// maxVias 1: only single vias may be tried; the shares of 2 and 4 letters per second.
constexpr const char* kOneViaCitation =
    "870c4fa3 26f9d839 3e965a62 f102bd03 5b77b782 bf886c90 ebfc62e8 a3e8f3e1 f004d0da "
    "f004d0da ef301b33 1b58db20 b4be2267 f3c1e4b4 2aaf0b46 5068c435 d2b2a308 46b23f7c "
    "6baefbaf 7b915c3f f91da999 ad46e215 42ce17b3 efb1d349 adcccd75 4dc13161";
constexpr const char* kOneViaFluent =
    "6df049e6 f0a34f30 5ffe24cc 8b3c90d0 3c3d7dca 8571680d 2a0c7e40 b178a2ff 6430441d "
    "6430441d 513c50a1 b3aae13e c505c97a ba5fa875 4ecbf402 ac6bf211 d52df833 938b08e7 "
    "e3df497a 1c6383bb 61f0e812 83821c1b 29cb5c4b 27d9f54c adcccd75 f3bce4a1";
// Spelled at 2 letters per second (8 free frames, no anticipation) and at 4 (3 or 4 free
// frames, a quarter of the way anticipated): the keys' frames as well as their poses.
constexpr const char* kSpelledAt2 =
    "95351705 5d034c43 d758c401 73fcbd00 53b93d3e c3bfd97b 716fec26 445c5492 a9717053 "
    "a63f399b c6867668 f4c41f5c d9d3d4ef 27880e0c 94942e30 51e170ba 3245eebf 3acde588 "
    "18894426 abfac68b b024ba4c b5bf29eb 5aaef877 67cfa45f f14c24c4 1e3fc242";
constexpr const char* kSpelledAt4 =
    "b5bc0ecb 02e678f6 c1e4f5df 3b5666a3 55702607 28b93353 1b53c8c8 c1cb4cb1 c9d78876 "
    "8a950622 f44c73ea 1e9fc5ce 88193311 301c795f 7ec6accf a65abadf bc4a4188 9421d100 "
    "3b7b83c2 752ac65a 6f9a7f0a 30338ba2 9f4918ce c9d06cbc 5e037ee4 1752c71c";

TEST(SpellingPathGolden, DirectPlansOfEveryLetterPairAreUnchanged) {
    const SpellingPathPlanner planner;
    EXPECT_EQ(viaHashes(planner, 1, anticipation(2)), kOneViaCitation);
    EXPECT_EQ(viaHashes(planner, 1, anticipation(4)), kOneViaFluent);
}

TEST(SpellingPathGolden, SpelledPairsAreUnchanged) {
    const TransitionPlanner planner = SpellingPathPlanner().callback();
    EXPECT_EQ(spelledHashes(planner, 2), kSpelledAt2);
    EXPECT_EQ(spelledHashes(planner, 4), kSpelledAt4);
}

TEST(SpellingPathGolden, TheBuiltinPlannersCacheGivesThePlannersAnswers) {
    builtinTransitionCache().clear();
    EXPECT_EQ(spelledHashes(builtinTransitionPlanner(), 4), kSpelledAt4); // planned
    EXPECT_EQ(spelledHashes(builtinTransitionPlanner(), 4), kSpelledAt4); // remembered
    EXPECT_GT(builtinTransitionCache().stats().hits, 600u);
}

} // namespace
} // namespace hc

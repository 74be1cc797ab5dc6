// The transition planner's output (core/hand/spelling_path.h) pinned for every ordered pair of
// letters A..Z: a speed-up of the planner, or a cache in front of it, must plan the very same
// via poses. Each line holds one hash per first letter (FNV-1a over the plans of its 26
// pairs, folded to 32 bits), so a change points at the letters it touches. The hashes are
// those of the plain search (every sample of every candidate measured); a change meant to move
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
    "51505b87 23257efb e6a5f8f1 5476b9b8 9c5bb525 1d56dd69 29e07245 5bb438e1 605ce674 "
    "605ce674 a90b17df 408b2205 5c3b4993 db61d11a fea473bc 6b3d2590 cdff23e0 b8786c63 "
    "fed0e72f 1e584d42 5d3344cf e482939b 8751c813 90965f11 a4c5c534 fb35b439";
constexpr const char* kOneViaFluent =
    "42f6d83a 1a0070fa c81fbd44 8d278db9 9e8544db 1237bedb 8f33afe7 daa33e20 0a08ecda "
    "0a08ecda 70a7b209 58d41428 202016c9 556ed9e0 dcac9616 216e2d3a 079b1c86 92a4310d "
    "d5c890b0 cba43d4a 7fe0c7c2 e482939b 8751c813 2c0cab6f a4c5c534 bf3d98da";
// Spelled at 2 letters per second (8 free frames, no anticipation) and at 4 (3 or 4 free
// frames, a quarter of the way anticipated).
constexpr const char* kSpelledAt2 =
    "207f7ae2 5e51d3cb 02975657 76c96cb0 8884c640 19eb9531 e906cec4 cc2f61a8 ac9ae51d "
    "324866e7 18895eb3 14e09af3 1354ff24 e6063a30 eab808ca a8180302 fc74b203 40075316 "
    "f3644f96 a39103ea 7bc391ff c6207810 eb9e9c19 13ae4155 cec707b5 f8c2dbb8";
constexpr const char* kSpelledAt4 =
    "6ec5d463 e40c7325 a282119d 9b9ffc14 901ee548 a87af9cd b3cf7d1e 6f287c20 83554e9d "
    "a4bb756c f37f1f05 c39656ce 9e6e4a9e 73e6a2c2 17e06e52 57c94a5e 38858727 4e305ae0 "
    "b301f9e2 dbc9d87d 23f00848 c78131b5 28ded021 1cd6c8a9 e2767c53 44fa2cef";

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

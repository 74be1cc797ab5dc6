// Planned transitions pass through their via keys (core/notation/fingerspelling.h): over every
// ordered pair of letters, at a teaching and a fluent speed, the hand is still moving at each via.
#include "fingerspelling.h"
#include "spelling_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace hc {
namespace {

// The least speed at a via, as a share of its transition's mean speed (path length over
// duration). A key that is stopped at gives 0. Passed through, a via is at about the speed of
// one ease over the transition (1.5x the mean halfway); the slowest sit near the end of a
// transition or beside a much shorter piece of the path, which the hand may not cross so fast
// that it would run back along it (0.72 of the mean at the least, N->C at 4 letters a second).
constexpr double kMinShareOfMean = 0.5;
// Frames either side of a key over which a speed is measured.
constexpr double kDelta = 1e-3;

double distance(const StepValues& a, const StepValues& b) {
    double sum = 0;
    for (int d = 0; d < kDofCount; ++d)
        sum += (a[d] - b[d]) * (a[d] - b[d]);
    return std::sqrt(sum);
}

double distance(const PoseVector& a, const PoseVector& b) {
    double sum = 0;
    for (int d = 0; d < kDofCount; ++d)
        sum += double(a[d] - b[d]) * double(a[d] - b[d]);
    return std::sqrt(sum);
}

// Speed (steps per second over all DOFs) just before and just after `frame`: the lesser.
double speedAt(const Animation& a, double frame) {
    const StepValues at = a.sampleSteps(frame);
    const double before = distance(at, a.sampleSteps(frame - kDelta));
    const double after = distance(a.sampleSteps(frame + kDelta), at);
    return std::min(before, after) / kDelta * a.fps();
}

SpellOptions planned(double lps) {
    SpellOptions o;
    o.lettersPerSecond = lps;
    o.restAtEnds = false;
    o.planner = builtinTransitionPlanner();
    return o;
}

struct Slowest {
    double speed = INFINITY; // steps per second
    double mean = 0;         // of its transition
    std::string pair;
    double frame = 0;
};

TEST(ViaVelocity, EveryViaKeyOfEveryLetterPairIsPassedThroughAtSpeed) {
    for (double lps : {2.0, 4.0}) {
        int vias = 0;
        Slowest slowest, slowestShare;
        double leastShare = INFINITY;
        for (char a = 'A'; a <= 'Z'; ++a)
            for (char b = 'A'; b <= 'Z'; ++b) {
                const std::string word{a, b};
                const Result<Spelling> s = fingerspell(word, builtinLetterProvider(), planned(lps));
                ASSERT_TRUE(s.ok()) << word;
                ASSERT_EQ(s->letters.size(), 2u);
                const Animation& anim = s->animation;
                // The transition: from the end of the first letter to the start of the second.
                const double from = s->letters[0].lastFrame, to = s->letters[1].firstFrame;
                double length = 0;
                const Keyframe* previous = nullptr;
                for (const Keyframe& k : anim.keys()) {
                    if (k.frame >= from && k.frame <= to) {
                        if (previous)
                            length += distance(previous->pose, k.pose);
                        previous = &k;
                    }
                }
                const double mean = length / ((to - from) / anim.fps());
                for (const Keyframe& k : anim.keys()) {
                    // Every key inside a transition is a via, passed through; the letters'
                    // keys rest.
                    const bool inside = k.frame > from && k.frame < to;
                    EXPECT_EQ(k.through, inside)
                        << word << " at " << lps << " lps, frame " << k.frame;
                    if (!inside)
                        continue;
                    ++vias;
                    const double speed = speedAt(anim, k.frame);
                    EXPECT_GE(speed, kMinShareOfMean * mean)
                        << word << " at " << lps << " lps, via at frame " << k.frame;
                    if (speed < slowest.speed)
                        slowest = {speed, mean, word, k.frame};
                    if (speed / mean < leastShare) {
                        leastShare = speed / mean;
                        slowestShare = {speed, mean, word, k.frame};
                    }
                }
            }
        EXPECT_GT(vias, 0) << lps;
        std::printf("%g lps: %d via keys; slowest %s (frame %g) %.2f steps/s (mean of its "
                    "transition %.1f); least share of the mean %s (frame %g) %.2f of %.1f "
                    "steps/s = %.2f\n",
                    lps, vias, slowest.pair.c_str(), slowest.frame, slowest.speed, slowest.mean,
                    slowestShare.pair.c_str(), slowestShare.frame, slowestShare.speed,
                    slowestShare.mean, leastShare);
    }
}

} // namespace
} // namespace hc

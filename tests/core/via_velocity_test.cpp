// Planned transitions pass through their via keys (core/notation/fingerspelling.h): over every
// ordered pair of letters, at a teaching and a fluent rate (letters per second), the hand is
// still moving at each via and everywhere between its first via and its last.
#include "fingerspelling.h"
#include "spelling_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace hc {
namespace {

// The least speed allowed at a via and between the vias, as a share of the pace there: the
// transition's mean speed (its path's length over its duration), or the mean speed of the
// segment the hand is on (of either segment, at a via) when that is less, since a segment's
// mean is as fast as the hand can cross all of it. Where the planner keys two vias close
// together on neighbouring frames (M->S) that segment is slow whatever the interpolation.
// Resting vias give 0; passed through, the least is 0.87 (K->A at 4 letters a second, where
// whole frames put the vias a little off the one ease).
constexpr double kMinShareOfPace = 0.75;
// Frames either side of a point over which a speed is measured.
constexpr double kDelta = 1e-3;
// Spacing of the checks between the vias, in frames.
constexpr double kBetweenStep = 0.05;

double distance(const StepValues& a, const StepValues& b) {
    double sum = 0;
    for (int d = 0; d < kDofCount; ++d)
        sum += (a[d] - b[d]) * (a[d] - b[d]);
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
    double share = INFINITY;
    double speed = 0; // steps per second
    double pace = 0;
    std::string pair;
    double frame = 0;

    void offer(double speedHere, double paceHere, const std::string& word, double at) {
        if (speedHere / paceHere < share)
            *this = {speedHere / paceHere, speedHere, paceHere, word, at};
    }
    std::string describe() const {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%.2f (%s, frame %g: %.1f of %.1f steps/s)", share,
                      pair.c_str(), frame, speed, pace);
        return buf;
    }
};

TEST(ViaVelocity, EveryViaKeyOfEveryLetterPairIsPassedThroughAtSpeed) {
    for (double lps : {2.0, 4.0}) {
        int vias = 0;
        Slowest atVia, ofMean, between;
        double slowestVia = INFINITY;
        std::string slowestViaPair;
        for (char a = 'A'; a <= 'Z'; ++a)
            for (char b = 'A'; b <= 'Z'; ++b) {
                const std::string word{a, b};
                const Result<Spelling> s = fingerspell(word, builtinLetterProvider(), planned(lps));
                ASSERT_TRUE(s.ok()) << word;
                ASSERT_EQ(s->letters.size(), 2u);
                const Animation& anim = s->animation;
                // The transition: from the end of the first letter to the start of the second.
                const double from = s->letters[0].lastFrame, to = s->letters[1].firstFrame;
                std::vector<Keyframe> keys;
                for (const Keyframe& k : anim.keys()) {
                    if (k.frame >= from && k.frame <= to)
                        keys.push_back(k);
                    // Every key inside a transition is a via, passed through; the letters'
                    // keys rest.
                    EXPECT_EQ(k.through, k.frame > from && k.frame < to)
                        << word << " at " << lps << " lps, frame " << k.frame;
                }
                // Mean speed of each segment and of the whole transition, steps per second.
                std::vector<double> secant;
                double length = 0;
                for (std::size_t j = 0; j + 1 < keys.size(); ++j) {
                    const double d = stepDistance(keys[j].pose, keys[j + 1].pose);
                    secant.push_back(d / (keys[j + 1].frame - keys[j].frame) * anim.fps());
                    length += d;
                }
                const double mean = length / (to - from) * anim.fps();
                for (std::size_t j = 1; j + 1 < keys.size(); ++j) {
                    ++vias;
                    const double f = keys[j].frame;
                    const double speed = speedAt(anim, f);
                    const double pace = std::min({mean, secant[j - 1], secant[j]});
                    EXPECT_GE(speed, kMinShareOfPace * pace)
                        << word << " at " << lps << " lps, via at frame " << f;
                    atVia.offer(speed, pace, word, f);
                    ofMean.offer(speed, mean, word, f);
                    if (speed < slowestVia) {
                        slowestVia = speed;
                        slowestViaPair = word + " frame " + std::to_string(int(f));
                    }
                }
                // Between the first via and the last the hand never slows to a stop.
                for (std::size_t j = 1; j + 2 < keys.size(); ++j)
                    for (double f = keys[j].frame; f < keys[j + 1].frame; f += kBetweenStep) {
                        const double speed = speedAt(anim, f);
                        const double pace = std::min(mean, secant[j]);
                        EXPECT_GE(speed, kMinShareOfPace * pace)
                            << word << " at " << lps << " lps, frame " << f;
                        between.offer(speed, pace, word, f);
                    }
            }
        EXPECT_GT(vias, 0) << lps;
        std::printf("%g lps, %d via keys: slowest via %.1f steps/s (%s); least share of the "
                    "pace at a via %s, between vias %s; least share of the transition's mean "
                    "at a via %s\n",
                    lps, vias, slowestVia, slowestViaPair.c_str(), atVia.describe().c_str(),
                    between.describe().c_str(), ofMean.describe().c_str());
    }
}

} // namespace
} // namespace hc

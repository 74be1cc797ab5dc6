// handtransitions: how deep the frames between two fingerspelled letters go, for every ordered
// pair of letters A..Z, beyond the worse of the two letters themselves (core/hand/collision.h):
// straight interpolation without coarticulation (the sequencer before the planner) against the
// default sequencer with core/hand/spelling_path.h's planner, at each speed given.
//   build/tools/handtransitions [LPS...]        (default: 0.5 1 2 4 6)
// With HANDTRANSITIONS_VERBOSE=1 in the environment it also lists every pair over 2 mm.
// Prints per speed the worst pair of each and how many pairs exceed 2 mm. Built with
// -DHANDCODE_TOOLS=ON; the figures are quoted in docs/fingerspelling.md.
#include "fingerspelling.h"
#include "spelling_path.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr float kTolerance = 2.0f; // mm, as in tests/core/spelling_path_test.cpp

struct Worst {
    float excess = 0;
    std::string pair, what;
    int frame = 0, over = 0;
};

float letterDepth(const hc::SpellingPathPlanner& planner, char letter) {
    float d = 0;
    const auto shape = hc::builtinLetterProvider()(std::string(1, letter));
    for (const hc::Keyframe& k : shape->motion.keys())
        d = std::max(d, planner.depth(k.pose).depth);
    return d;
}

Worst measure(const hc::SpellingPathPlanner& planner, const hc::SpellOptions& options) {
    Worst out;
    for (char a = 'A'; a <= 'Z'; ++a)
        for (char b = 'A'; b <= 'Z'; ++b) {
            const std::string word{a, b};
            const auto s = hc::fingerspell(word, hc::builtinLetterProvider(), options);
            if (!s) {
                std::fprintf(stderr, "%s: %s\n", word.c_str(), s.error().describe().c_str());
                std::exit(1);
            }
            const hc::FrameDepth deepest = planner.deepestFrame(s->animation);
            const float excess = deepest.worst.depth -
                                 std::max(letterDepth(planner, a), letterDepth(planner, b));
            out.over += excess > kTolerance;
            if (excess > kTolerance && std::getenv("HANDTRANSITIONS_VERBOSE"))
                std::printf("  %s +%.1f mm at frame %d: %s\n", word.c_str(), double(excess),
                            deepest.frame, deepest.worst.describe().c_str());
            if (excess > out.excess)
                out = {excess, word, deepest.worst.describe(), deepest.frame, out.over};
        }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<double> speeds;
    for (int i = 1; i < argc; ++i)
        speeds.push_back(std::atof(argv[i]));
    if (speeds.empty())
        speeds = {0.5, 1, 2, 4, 6};
    const hc::SpellingPathPlanner planner;
    for (double lps : speeds) {
        hc::SpellOptions before;
        before.lettersPerSecond = lps;
        before.restAtEnds = false;
        before.coarticulation = 0;
        hc::SpellOptions after = before;
        after.coarticulation = 1;
        after.planner = planner.callback();
        for (const auto& [label, options] : {std::pair{"straight", before}, {"planned", after}}) {
            const Worst w = measure(planner, options);
            std::printf("%4.1f lps  %-8s  worst %-2s +%.1f mm at frame %d (%s); pairs over %.0f mm: "
                        "%d\n",
                        lps, label, w.pair.c_str(), double(w.excess), w.frame, w.what.c_str(),
                        double(kTolerance), w.over);
        }
    }
}

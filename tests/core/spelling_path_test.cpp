// Collision-aware fingerspelling transitions (core/hand/spelling_path.h) on the built-in letters.
#include "spelling_path.h"

#include "asl_builtin.h"
#include "joint_limits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace hc {
namespace {

// How much deeper than the worse of its two letters any frame between them may go (mm). The
// planner aims at 1 mm; the frames land off its samples and keys round to whole steps. The
// transitions into and out of R (its index crosses in front of the middle finger) come closest.
constexpr float kTolerance = 3.0f;

const SpellingPathPlanner& planner() {
    static const SpellingPathPlanner p;
    return p;
}

PoseVector letter(char c) {
    return builtinAslPose(std::string(1, c)).value();
}

float letterDepth(char c) {
    float d = 0;
    const std::optional<LetterShape> shape = builtinLetterProvider()(std::string(1, c));
    for (const Keyframe& k : shape->motion.keys())
        d = std::max(d, planner().depth(k.pose).depth);
    return d;
}

SpellOptions planned(double lps) {
    SpellOptions o;
    o.lettersPerSecond = lps;
    o.restAtEnds = false;
    o.planner = builtinTransitionPlanner();
    return o;
}

TEST(SpellingPath, EveryLetterPairStaysWithinToleranceOfItsLettersAtEverySpeed) {
    for (double lps : {0.5, 4.0, 6.0}) {
        float worst = 0;
        std::string worstPair;
        for (char a = 'A'; a <= 'Z'; ++a)
            for (char b = 'A'; b <= 'Z'; ++b) {
                const std::string word{a, b};
                const Result<Spelling> s = fingerspell(word, builtinLetterProvider(), planned(lps));
                ASSERT_TRUE(s.ok()) << word;
                const FrameDepth deepest = planner().deepestFrame(s->animation);
                const float excess =
                    deepest.worst.depth - std::max(letterDepth(a), letterDepth(b));
                EXPECT_LE(excess, kTolerance) << word << " at " << lps << " lps, frame "
                                              << deepest.frame << ": "
                                              << deepest.worst.describe();
                if (excess > worst) {
                    worst = excess;
                    worstPair = word;
                }
            }
        RecordProperty("worst_at_" + std::to_string(int(lps * 10)), worstPair);
    }
}

TEST(SpellingPath, StraightInterpolationWouldPassTheThumbThroughTheFingers) {
    // given: A (fist, thumb up beside the index) to N (thumb tucked under the folded index and
    // middle). Found by measuring pathDepth({a, b}) - allowedDepth(a, b) for all 676 ordered
    // pairs on the default hand: A->N and N->A go furthest beyond what is allowed (the thumb
    // 19.2 mm into the index against 4.8 mm allowed); 330 pairs exceed it at all.
    const PoseVector from = letter('A'), to = letter('N');
    // then: the straight segment goes deeper than both letters...
    const PathDepth straight = planner().pathDepth({from, to});
    EXPECT_GT(straight.worst.depth, planner().allowedDepth(from, to));
    // ...and the planned one does not
    const std::vector<PoseVector> vias = planner().viaPoses(from, to, 10);
    ASSERT_FALSE(vias.empty());
    std::vector<PoseVector> path{from};
    path.insert(path.end(), vias.begin(), vias.end());
    path.push_back(to);
    EXPECT_LE(planner().pathDepth(path).worst.depth, planner().allowedDepth(from, to));
}

TEST(SpellingPath, NoViaWhereTheStraightPathIsClear) {
    // A repeat needs nothing; nor does any pair whose straight segment is acceptable.
    EXPECT_TRUE(planner().viaPoses(letter('B'), letter('B'), 10).empty());
    for (char a = 'A'; a <= 'Z'; ++a)
        for (char b = 'A'; b <= 'Z'; ++b)
            if (planner().pathDepth({letter(a), letter(b)}).worst.depth <=
                planner().allowedDepth(letter(a), letter(b))) {
                EXPECT_TRUE(planner().viaPoses(letter(a), letter(b), 10).empty()) << a << b;
            }
}

TEST(SpellingPath, RespectsTheNumberOfFreeFrames) {
    const PoseVector from = letter('A'), to = letter('N'); // a pair that needs vias (above)
    ASSERT_FALSE(planner().viaPoses(from, to, 10).empty());
    EXPECT_TRUE(planner().viaPoses(from, to, 0).empty());
    EXPECT_LE(planner().viaPoses(from, to, 1).size(), 1u);
    EXPECT_LE(planner().viaPoses(from, to, 2).size(), 2u);
}

TEST(SpellingPath, IsDeterministic) {
    const std::string word = "QUICK BROWN FOX";
    const Spelling a = fingerspell(word, builtinLetterProvider(), planned(4)).value();
    const Spelling b = fingerspell(word, builtinLetterProvider(), planned(4)).value();
    EXPECT_EQ(a.animation, b.animation);
}

TEST(SpellingPath, NoFrameLeavesTheAnatomicalRangesAtAnySpeed) {
    const BendOrder order = HandModel::standard().bendOrder();
    for (double lps = 0.5; lps <= 6.0; lps += 0.5) {
        SpellOptions options = planned(lps);
        options.restAtEnds = true;
        const Spelling s =
            fingerspell("ABCDEFGHIJKLMNOPQRSTUVWXYZ HPKRCH", builtinLetterProvider(), options)
                .value();
        for (int f = 0; f <= int(s.animation.lastFrame()); ++f) {
            const auto violations = checkLimits(s.animation.sample(f, paperProfile()), order);
            EXPECT_TRUE(violations.empty()) << lps << " lps, frame " << f << ": "
                                            << describe(violations);
        }
    }
}

TEST(SpellingPath, PlannedSpellingKeepsTheLettersAndTheirFrames) {
    for (double lps : {0.5, 4.0, 6.0}) {
        SpellOptions plain = planned(lps);
        plain.planner = nullptr;
        const Spelling a = fingerspell("HPKRCH", builtinLetterProvider(), plain).value();
        const Spelling b = fingerspell("HPKRCH", builtinLetterProvider(), planned(lps)).value();
        ASSERT_EQ(a.letters.size(), b.letters.size());
        for (std::size_t i = 0; i < a.letters.size(); ++i) {
            EXPECT_EQ(a.letters[i].firstFrame, b.letters[i].firstFrame) << lps;
            EXPECT_EQ(a.animation.sampleSteps(a.letters[i].firstFrame),
                      b.animation.sampleSteps(b.letters[i].firstFrame))
                << lps << " " << i;
        }
        EXPECT_GT(b.animation.size(), a.animation.size()) << "no via pose at " << lps;
    }
}

} // namespace
} // namespace hc

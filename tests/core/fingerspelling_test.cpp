#include "fingerspelling.h"

#include "animation_text.h"
#include "asl_builtin.h"
#include "code.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace hc {
namespace {

constexpr int kU = kWristRollDof;
constexpr int kX = translationDof(0);

Spelling spell(std::string_view word, const SpellOptions& options = {},
               const LetterProvider& provider = builtinLetterProvider()) {
    Result<Spelling> r = fingerspell(word, provider, options);
    EXPECT_TRUE(r.ok()) << word << ": " << (r.ok() ? "" : r.error().describe());
    return r.ok() ? r.value() : Spelling{};
}

std::string errorOf(std::string_view word, const SpellOptions& options = {},
                    const LetterProvider& provider = builtinLetterProvider()) {
    Result<Spelling> r = fingerspell(word, provider, options);
    return r.ok() ? "(no error)" : r.error().describe();
}

PoseVector builtin(std::string_view name) {
    std::optional<PoseVector> pose = builtinAslPose(name);
    EXPECT_TRUE(pose.has_value()) << name;
    return pose.value_or(PoseVector{});
}

// The pose sampled at a frame, rounded back to whole steps (exact at and between equal keys).
PoseVector poseAt(const Animation& a, double frame) {
    const StepValues steps = a.sampleSteps(frame);
    PoseVector out{};
    for (int d = 0; d < kDofCount; ++d)
        out[d] = static_cast<int>(std::lround(steps[d]));
    return out;
}

double middle(const SpelledLetter& l) {
    return (l.firstFrame + l.lastFrame) / 2.0;
}

PoseVector slid(PoseVector pose, int steps) {
    pose[kX] += steps;
    return pose;
}

// Range of one DOF over every frame of a letter's window.
int rangeOver(const Animation& a, const SpelledLetter& l, int dof) {
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    for (int f = l.firstFrame; f <= l.lastFrame; ++f) {
        lo = std::min(lo, a.sampleSteps(f)[dof]);
        hi = std::max(hi, a.sampleSteps(f)[dof]);
    }
    return static_cast<int>(std::lround(hi - lo));
}

// ---- letters in order --------------------------------------------------------------------

TEST(Fingerspell, HelloHoldsEachLetterInOrder) {
    // when
    const Spelling s = spell("HELLO");
    // then: five holds, each at its letter's pose in the middle, the repeated L slid sideways
    ASSERT_EQ(s.letters.size(), 5u);
    const char* names[] = {"H", "E", "L", "L", "O"};
    for (std::size_t i = 0; i < 5; ++i) {
        const SpelledLetter& l = s.letters[i];
        EXPECT_EQ(l.name, names[i]);
        EXPECT_EQ(l.column, static_cast<int>(i) + 1);
        EXPECT_LT(l.firstFrame, l.lastFrame) << i;
        const PoseVector expected =
            l.slid ? slid(builtin(names[i]), SpellOptions{}.doubleLetterSlide) : builtin(names[i]);
        EXPECT_EQ(poseAt(s.animation, middle(l)), expected) << names[i];
        EXPECT_EQ(poseAt(s.animation, l.firstFrame), expected) << names[i];
        EXPECT_EQ(poseAt(s.animation, l.lastFrame), expected) << names[i];
        if (i > 0) {
            EXPECT_LT(s.letters[i - 1].lastFrame, l.firstFrame);
        }
    }
}

TEST(Fingerspell, IsCaseInsensitive) {
    EXPECT_EQ(spell("hello").animation, spell("HELLO").animation);
    EXPECT_EQ(spell("HeLlO").animation, spell("HELLO").animation);
}

TEST(Fingerspell, StartsAndEndsAtNeutral) {
    const Spelling s = spell("HI");
    ASSERT_FALSE(s.animation.empty());
    EXPECT_EQ(s.animation.keys().front().frame, 0);
    EXPECT_EQ(s.animation.keys().front().pose, neutralPose());
    EXPECT_EQ(s.animation.keys().back().pose, neutralPose());
    EXPECT_GT(s.animation.keys().back().frame, s.letters.back().lastFrame);
}

TEST(Fingerspell, WithoutRestAtEndsTheFirstKeyIsTheFirstLetter) {
    SpellOptions options;
    options.restAtEnds = false;
    const Spelling s = spell("HI", options);
    EXPECT_EQ(s.letters.front().firstFrame, 0);
    EXPECT_EQ(s.animation.keys().front().pose, builtin("H"));
    EXPECT_EQ(s.animation.keys().back().pose, builtin("I"));
    EXPECT_EQ(s.animation.lastFrame(), s.letters.back().lastFrame);
}

TEST(Fingerspell, UsesFlatInterpolationAtTheRequestedFps) {
    SpellOptions options;
    options.fps = 24;
    const Spelling s = spell("AB", options);
    EXPECT_EQ(s.animation.interpolation(), Interpolation::Flat);
    EXPECT_EQ(s.animation.fps(), 24);
}

// ---- timing ------------------------------------------------------------------------------

TEST(Fingerspell, DefaultIsTwoLettersPerSecondAtThirtyFps) {
    // 15 frames a letter: every letter starts 15 frames after the previous one.
    const Spelling s = spell("ABCD");
    for (std::size_t i = 1; i < s.letters.size(); ++i)
        EXPECT_EQ(s.letters[i].firstFrame - s.letters[i - 1].firstFrame, 15) << i;
    EXPECT_EQ(s.animation.fps(), 30);
}

TEST(Fingerspell, ARestPoseAndAnEndHoldFrameTheWord) {
    SpellOptions options;
    options.rest = relaxedRestPose();
    options.endHoldSeconds = 0.6;
    const Spelling s = spell("AB", options);
    const auto& keys = s.animation.keys();
    ASSERT_GE(keys.size(), 5u);
    EXPECT_EQ(keys.front().pose, relaxedRestPose());
    EXPECT_EQ(keys.back().pose, relaxedRestPose());
    // B is held for its slot's hold and the end hold, then the hand relaxes.
    const Keyframe& held = keys[keys.size() - 2];
    EXPECT_EQ(held.pose, builtin("B"));
    EXPECT_NEAR(held.frame - s.letters.back().firstFrame,
                options.holdFraction * options.fps / options.lettersPerSecond + 0.6 * options.fps,
                1.0);
    const Spelling plain = spell("AB");
    EXPECT_EQ(plain.animation.keys().back().pose, neutralPose());
    EXPECT_NEAR(s.animation.duration() - plain.animation.duration(), 0.6, 1.0 / 30);
    // The relaxed rest is neither the neutral hand nor a letter.
    EXPECT_NE(relaxedRestPose(), neutralPose());
    for (char c = 'A'; c <= 'Z'; ++c)
        EXPECT_NE(relaxedRestPose(), builtin(std::string(1, c))) << c;
}

TEST(Fingerspell, EndHoldOutsideItsRangeIsRefused) {
    SpellOptions options;
    options.endHoldSeconds = 6;
    EXPECT_NE(errorOf("AB", options).find("end hold must be between 0 and 5"), std::string::npos);
    options.endHoldSeconds = -1;
    EXPECT_NE(errorOf("AB", options).find("end hold"), std::string::npos);
}

TEST(Fingerspell, TheLessonsRangeLivesInCore) {
    EXPECT_DOUBLE_EQ(clampLessonLettersPerSecond(0.1), kLessonMinLettersPerSecond);
    EXPECT_DOUBLE_EQ(clampLessonLettersPerSecond(9), kLessonMaxLettersPerSecond);
    EXPECT_DOUBLE_EQ(clampLessonLettersPerSecond(3), 3);
    EXPECT_DOUBLE_EQ(clampLessonLettersPerSecond(std::nan("")), kDefaultLettersPerSecond);
    EXPECT_GE(kLessonMinLettersPerSecond, kMinLettersPerSecond);
    EXPECT_LE(kLessonMaxLettersPerSecond, kMaxLettersPerSecond);
}

TEST(Fingerspell, TimingScalesWithLettersPerSecond) {
    SpellOptions slow, fast;
    slow.lettersPerSecond = 1;
    fast.lettersPerSecond = 3;
    const Spelling a = spell("WORLD", slow), b = spell("WORLD", fast);
    ASSERT_EQ(a.letters.size(), b.letters.size());
    for (std::size_t i = 0; i < a.letters.size(); ++i) {
        EXPECT_EQ(a.letters[i].firstFrame, 3 * b.letters[i].firstFrame) << i;
        EXPECT_EQ(a.letters[i].lastFrame, 3 * b.letters[i].lastFrame) << i;
    }
    EXPECT_EQ(a.animation.lastFrame(), 3 * b.animation.lastFrame());
    // Five letters at 1 per second take five seconds plus the way back to neutral.
    EXPECT_GE(a.animation.duration(), 5.0);
    EXPECT_LT(a.animation.duration(), 6.0);
}

TEST(Fingerspell, HoldsTakeTheHoldFractionOfASlot) {
    SpellOptions options;
    options.lettersPerSecond = 1; // 30-frame slots
    options.holdFraction = 0.5;
    const Spelling s = spell("AB", options);
    EXPECT_EQ(s.letters[0].lastFrame - s.letters[0].firstFrame, 15);
    EXPECT_EQ(s.letters[1].firstFrame - s.letters[0].lastFrame, 15);
}

TEST(Fingerspell, FramesAreWholeAndAscendAtEverySpeed) {
    for (double fps : {20.0, 24.0, 29.97, 30.0, 60.0}) {
        for (double lps : {0.25, 1.0, 2.5, 3.7, 7.0, 10.0}) {
            SpellOptions options;
            options.fps = fps;
            options.lettersPerSecond = lps;
            const Spelling s = spell("JAZZ HELLO-ZIP 42", options);
            ASSERT_EQ(s.letters.size(), 14u) << fps << " " << lps;
            for (const Keyframe& k : s.animation.keys())
                EXPECT_EQ(k.frame, std::floor(k.frame)) << fps << " " << lps;
            for (std::size_t i = 1; i < s.letters.size(); ++i)
                EXPECT_LT(s.letters[i - 1].lastFrame, s.letters[i].firstFrame);
        }
    }
}

TEST(Fingerspell, LettersAreReachedAtTheDocumentedFramesAtEverySpeed) {
    // Letter i is reached at T + i * S (S = fps / lps, T = S - hold), rounded to whole frames.
    for (double lps : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
        SpellOptions options;
        options.lettersPerSecond = lps;
        options.planner = [](const PoseVector&, const PoseVector&, int, double) {
            return std::vector<PoseVector>{};
        };
        const Spelling s = spell("HELLO", options);
        const double slot = 30.0 / lps;
        const double transition = slot - 0.4 * slot;
        ASSERT_EQ(s.letters.size(), 5u);
        for (std::size_t i = 0; i < 5; ++i) {
            EXPECT_EQ(s.letters[i].firstFrame, std::lround(transition + double(i) * slot))
                << lps << " " << i;
            EXPECT_EQ(s.letters[i].lastFrame, std::lround(transition + double(i) * slot + 0.4 * slot))
                << lps << " " << i;
            EXPECT_EQ(s.letterAt(s.letters[i].firstFrame / 30.0), int(i)) << lps;
        }
    }
}

// ---- coarticulation ----------------------------------------------------------------------

TEST(Fingerspell, AnticipationGrowsWithSpeedFromTheCitationSpeed) {
    EXPECT_EQ(anticipation(0.5), 0.0);
    EXPECT_EQ(anticipation(kCitationLettersPerSecond), 0.0);
    EXPECT_DOUBLE_EQ(anticipation(4), 0.25);
    EXPECT_DOUBLE_EQ(anticipation(6), kMaxAnticipation);
    EXPECT_DOUBLE_EQ(anticipation(10), kMaxAnticipation);
    for (double lps = 0.5; lps < 6; lps += 0.5)
        EXPECT_LE(anticipation(lps), anticipation(lps + 0.5)) << lps;
}

TEST(Fingerspell, AtFluentSpeedTheHoldEndsOnTheWayToTheNextLetter) {
    SpellOptions options;
    options.lettersPerSecond = 4;
    const Spelling s = spell("AB", options);
    const PoseVector a = builtin("A"), b = builtin("B");
    // The letter is reached exactly, then its second key is a quarter of the way to B...
    EXPECT_EQ(poseAt(s.animation, s.letters[0].firstFrame), a);
    const PoseVector end = poseAt(s.animation, s.letters[0].lastFrame);
    EXPECT_EQ(end, anticipated(a, b, 0.25));
    EXPECT_NE(end, a);
    for (int d = 0; d < kDofCount; ++d) {
        // ...every DOF between the two letters, the ones B does not change where they were.
        EXPECT_LE(std::min(a[d], b[d]), end[d]) << d;
        EXPECT_GE(std::max(a[d], b[d]), end[d]) << d;
        if (a[d] == b[d]) {
            EXPECT_EQ(end[d], a[d]) << d;
        }
    }
    // The last letter is held exactly: nothing after it to anticipate but the rest.
    EXPECT_EQ(poseAt(s.animation, s.letters[1].lastFrame), b);
}

TEST(Fingerspell, AnticipationMovesFurtherAtHigherSpeed) {
    const auto moved = [](double lps) {
        SpellOptions options;
        options.lettersPerSecond = lps;
        const Spelling s = spell("AB", options);
        const PoseVector end = poseAt(s.animation, s.letters[0].lastFrame);
        int total = 0;
        for (int d = 0; d < kDofCount; ++d)
            total += std::abs(end[d] - builtin("A")[d]);
        return total;
    };
    EXPECT_EQ(moved(2), 0);
    EXPECT_LT(moved(3), moved(4));
    EXPECT_LT(moved(4), moved(6));
}

TEST(Fingerspell, NoCoarticulationKeepsEveryHoldExact) {
    SpellOptions options;
    options.lettersPerSecond = 6;
    options.coarticulation = 0;
    const Spelling s = spell("WORLD", options);
    const char* names[] = {"W", "O", "R", "L", "D"};
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_EQ(poseAt(s.animation, s.letters[i].lastFrame), builtin(names[i])) << names[i];
}

TEST(Fingerspell, APauseHoldsTheLetterExactlyAtAnySpeed) {
    SpellOptions options;
    options.lettersPerSecond = 6;
    const Spelling s = spell("AB C", options);
    EXPECT_EQ(poseAt(s.animation, s.letters[1].lastFrame), builtin("B"));
}

TEST(Fingerspell, CoarticulationOutOfRangeIsAnError) {
    SpellOptions options;
    options.coarticulation = 1.5;
    EXPECT_NE(errorOf("A", options).find("coarticulation must be between 0 and 1"),
              std::string::npos);
}

// ---- transition planner ------------------------------------------------------------------

// Poses that differ in the first DOF only: `steps` of it.
PoseVector along(int steps) {
    PoseVector p{};
    p[0] = steps;
    return p;
}

// A and B 27 steps apart in one DOF, so that shares of the path are easy to count.
const LetterProvider& lineLetters() {
    static const LetterProvider provider = [](std::string_view name) {
        return std::optional<LetterShape>(LetterShape::fromPose(along(name == "A" ? 0 : 27)));
    };
    return provider;
}

TEST(Fingerspell, PlannerViasAreKeyedWhereOneEaseOverTheTransitionReachesThem) {
    // given: a planner that always asks for two via poses, 7/27 and 20/27 of the way, which the
    // ease 3t^2 - 2t^3 reaches at a third and two thirds of its time; it records its offers
    std::vector<int> offered;
    SpellOptions options;
    options.lettersPerSecond = 1; // 30-frame slots: hold 12 frames, transition 18
    options.restAtEnds = false;
    options.planner = [&](const PoseVector&, const PoseVector&, int maxVias, double) {
        offered.push_back(maxVias);
        return std::vector<PoseVector>{along(7), along(20)};
    };
    // when
    const Spelling s = spell("AB", options, lineLetters());
    // then: the transition 12 -> 30 has 17 free frames; the vias go at 12 + 6 and 12 + 12, as
    // keys passed through, and the hand moves exactly as without them
    ASSERT_EQ(offered, std::vector<int>{17});
    EXPECT_EQ(s.letters[0].lastFrame, 12);
    EXPECT_EQ(s.letters[1].firstFrame, 30);
    ASSERT_EQ(s.animation.size(), 6u); // A, A, two vias, B, B
    EXPECT_EQ(s.animation.keys()[2], (Keyframe{18, along(7), true}));
    EXPECT_EQ(s.animation.keys()[3], (Keyframe{24, along(20), true}));
    for (std::size_t k : {0u, 1u, 4u, 5u})
        EXPECT_FALSE(s.animation.keys()[k].through) << k;
    SpellOptions straight = options;
    straight.planner = nullptr;
    const Spelling plain = spell("AB", straight, lineLetters());
    for (double f = 12; f <= 30; f += 0.25)
        EXPECT_NEAR(s.animation.sampleSteps(f)[0], plain.animation.sampleSteps(f)[0], 1e-9) << f;
}

TEST(Fingerspell, ViasCrowdedAtOneEndOfThePathStillGetAFrameEach) {
    // given: three vias within the first 2 steps of 27, all of which one ease reaches in the
    // transition's first three frames
    SpellOptions options;
    options.lettersPerSecond = 1;
    options.restAtEnds = false;
    options.planner = [](const PoseVector&, const PoseVector&, int, double) {
        return std::vector<PoseVector>{along(0), along(1), along(2)};
    };
    // when
    const Spelling s = spell("AB", options, lineLetters());
    // then: whole frames, one each, in order, after the hold and before B
    ASSERT_EQ(s.animation.size(), 7u);
    for (std::size_t k = 2; k < 5; ++k) {
        EXPECT_TRUE(s.animation.keys()[k].through) << k;
        EXPECT_EQ(s.animation.keys()[k].frame, std::round(s.animation.keys()[k].frame)) << k;
        EXPECT_GT(s.animation.keys()[k].frame, s.animation.keys()[k - 1].frame) << k;
    }
    EXPECT_LT(s.animation.keys()[4].frame, 30);
}

TEST(Fingerspell, PlannedTransitionsNeverStopAtAViaAndHoldsStayStill) {
    // given: N -> C at 2 letters per second (no anticipation: exact holds) and a planner that
    // offers one via, halfway but with the thumb's base bent 3 steps further
    SpellOptions options;
    options.restAtEnds = false;
    options.planner = [](const PoseVector& from, const PoseVector& to, int, double) {
        PoseVector via = from;
        for (int d = 0; d < kDofCount; ++d)
            via[d] = (from[d] + to[d]) / 2;
        via[0] += 3;
        return std::vector<PoseVector>{via};
    };
    // when
    const Spelling s = spell("NC", options);
    // then: the hand is moving at the via and still through both holds
    ASSERT_EQ(s.animation.size(), 5u);
    const Keyframe& via = s.animation.keys()[2];
    ASSERT_TRUE(via.through);
    const auto speed = [&](double f0, double f1) {
        const StepValues a = s.animation.sampleSteps(f0), b = s.animation.sampleSteps(f1);
        double sum = 0;
        for (int d = 0; d < kDofCount; ++d)
            sum += (b[d] - a[d]) * (b[d] - a[d]);
        return std::sqrt(sum) / (f1 - f0);
    };
    EXPECT_GT(speed(via.frame - 1e-3, via.frame), 0.5);
    EXPECT_GT(speed(via.frame, via.frame + 1e-3), 0.5);
    for (const SpelledLetter& l : s.letters)
        for (double f = l.firstFrame; f <= l.lastFrame; f += 0.25)
            EXPECT_EQ(poseAt(s.animation, f), builtin(l.name)) << l.name << " " << f;
}

TEST(Fingerspell, PlannerGetsOnlyTheFramesThatAreFree) {
    // given: 10 letters per second at 30 fps (3-frame slots) and a planner asking for too many
    SpellOptions options;
    options.lettersPerSecond = 10;
    options.planner = [](const PoseVector&, const PoseVector&, int maxVias, double) {
        return std::vector<PoseVector>(static_cast<std::size_t>(maxVias) + 5, PoseVector{});
    };
    // when
    const Spelling s = spell("ABC", options);
    // then: the extras are dropped, the letters keep their frames, the keys still ascend
    ASSERT_EQ(s.letters.size(), 3u);
    SpellOptions plain = options;
    plain.planner = nullptr;
    const Spelling reference = spell("ABC", plain);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(s.letters[i].firstFrame, reference.letters[i].firstFrame);
        EXPECT_EQ(s.letters[i].lastFrame, reference.letters[i].lastFrame);
    }
    for (std::size_t i = 1; i < s.animation.size(); ++i)
        EXPECT_LT(s.animation.keys()[i - 1].frame, s.animation.keys()[i].frame);
}

TEST(Fingerspell, DoubleLetterDiffersFromTheSingleOneAtEverySpeed) {
    for (double lps : {0.5, 2.0, 4.0, 6.0}) {
        SpellOptions options;
        options.lettersPerSecond = lps;
        const Spelling one = spell("L", options), two = spell("LL", options);
        ASSERT_EQ(two.letters.size(), 2u);
        EXPECT_NE(one.animation, two.animation);
        EXPECT_GT(two.animation.lastFrame(), one.animation.lastFrame()) << lps;
        EXPECT_NE(poseAt(two.animation, two.letters[0].firstFrame),
                  poseAt(two.animation, two.letters[1].firstFrame))
            << lps;
    }
}

TEST(Fingerspell, JAndZMoveAtEverySpeed) {
    for (double lps : {0.5, 1.0, 2.0, 4.0, 6.0}) {
        SpellOptions options;
        options.lettersPerSecond = lps;
        const Spelling s = spell("JZ", options);
        EXPECT_GT(rangeOver(s.animation, s.letters[0], kU), 0) << lps;
        EXPECT_GT(rangeOver(s.animation, s.letters[1], kX), 0) << lps;
        EXPECT_GT(rangeOver(s.animation, s.letters[1], dofIndex('y')), 0) << lps;
    }
}

// ---- repeated letters, pauses ------------------------------------------------------------

TEST(Fingerspell, DoubleLetterIsDistinguishableBySlide) {
    const Spelling s = spell("HELLO");
    const SpelledLetter& first = s.letters[2];
    const SpelledLetter& second = s.letters[3];
    EXPECT_FALSE(first.slid);
    EXPECT_TRUE(second.slid);
    const PoseVector a = poseAt(s.animation, middle(first));
    const PoseVector b = poseAt(s.animation, middle(second));
    EXPECT_NE(a, b);
    EXPECT_EQ(b[kX] - a[kX], SpellOptions{}.doubleLetterSlide);
    // Everything but the wrist translation stays the L.
    PoseVector unslid = b;
    unslid[kX] = a[kX];
    EXPECT_EQ(unslid, a);
}

TEST(Fingerspell, LongRunsAlternateTheSlide) {
    const Spelling s = spell("AAAA");
    ASSERT_EQ(s.letters.size(), 4u);
    EXPECT_FALSE(s.letters[0].slid);
    EXPECT_TRUE(s.letters[1].slid);
    EXPECT_FALSE(s.letters[2].slid);
    EXPECT_TRUE(s.letters[3].slid);
    for (std::size_t i = 1; i < 4; ++i)
        EXPECT_NE(poseAt(s.animation, middle(s.letters[i - 1])),
                  poseAt(s.animation, middle(s.letters[i])));
}

TEST(Fingerspell, DifferentLettersWithTheSamePoseAlsoSlide) {
    // given: a library where V and Two share a pose, so "V2" could look like one long hold
    const LetterProvider provider = letterProviderFrom(
        [](std::string_view name) { return builtinAslPose(name == "Two" ? "V" : name); });
    // when
    const Spelling s = spell("V2", {}, provider);
    // then
    EXPECT_TRUE(s.letters[1].slid);
    EXPECT_NE(poseAt(s.animation, middle(s.letters[0])), poseAt(s.animation, middle(s.letters[1])));
}

TEST(Fingerspell, NoSlideWithoutARepeat) {
    for (const Spelling& s : {spell("ALA"), spell("L L"), spell("HELO")})
        for (const SpelledLetter& l : s.letters)
            EXPECT_FALSE(l.slid) << l.name;
}

TEST(Fingerspell, SpaceBetweenWordsHoldsTheLastLetterForOneSlot) {
    const Spelling joined = spell("ABC");
    const Spelling spaced = spell("AB C");
    ASSERT_EQ(spaced.letters.size(), 3u);
    // C starts one slot (15 frames) later than without the space...
    EXPECT_EQ(spaced.letters[2].firstFrame, joined.letters[2].firstFrame + 15);
    // ...and the B is still held well into the pause.
    EXPECT_EQ(poseAt(spaced.animation, spaced.letters[1].lastFrame + 10), builtin("B"));
    EXPECT_NE(poseAt(joined.animation, joined.letters[1].lastFrame + 10), builtin("B"));
}

TEST(Fingerspell, SeparatorRunsCountOnceAndEndsAreIgnored) {
    const Animation one = spell("AB C").animation;
    EXPECT_EQ(spell("AB   C").animation, one);
    EXPECT_EQ(spell("AB-C").animation, one);
    EXPECT_EQ(spell("AB - C").animation, one);
    EXPECT_EQ(spell("  AB C  ").animation, one);
    EXPECT_EQ(spell("-AB C-").animation, one);
}

// ---- motion letters ----------------------------------------------------------------------

TEST(Fingerspell, JAndZMoveTheWristDuringTheirSlot) {
    const Spelling s = spell("AJZ");
    ASSERT_EQ(s.letters.size(), 3u);
    EXPECT_FALSE(s.letters[0].motion);
    const SpelledLetter& j = s.letters[1];
    const SpelledLetter& z = s.letters[2];
    EXPECT_TRUE(j.motion);
    EXPECT_TRUE(z.motion);
    // J rolls the wrist and moves it; Z traces its strokes in x and y.
    EXPECT_GT(rangeOver(s.animation, j, kU), 0);
    EXPECT_GT(rangeOver(s.animation, j, dofIndex('y')), 0);
    EXPECT_GT(rangeOver(s.animation, z, kX), 0);
    EXPECT_GT(rangeOver(s.animation, z, dofIndex('y')), 0);
    // A static letter does not move during its hold.
    for (int d = 0; d < kDofCount; ++d)
        EXPECT_EQ(rangeOver(s.animation, s.letters[0], d), 0) << d;
}

TEST(Fingerspell, SynthesizedMotionKeepsTheHandshape) {
    // Only the wrist moves: every finger DOF stays at the resolver's pose.
    const PoseVector start = builtin("Z");
    const std::optional<Animation> z = synthesizedMotion("z", start);
    ASSERT_TRUE(z.has_value());
    EXPECT_GE(z->size(), 4u);
    for (const Keyframe& k : z->keys())
        for (int d = 0; d < kDofCount; ++d)
            if (dofInfo(d).digit != Digit::Wrist) {
                EXPECT_EQ(k.pose[d], start[d]) << d;
            }
    EXPECT_FALSE(synthesizedMotion("A", start).has_value());
}

TEST(Fingerspell, SynthesizedJStartsFromTheIHandWhenJIsUnknown) {
    const LetterProvider provider = letterProviderFrom(
        [](std::string_view name) { return name == "J" ? std::nullopt : builtinAslPose(name); });
    const std::optional<LetterShape> j = provider("J");
    ASSERT_TRUE(j.has_value());
    EXPECT_TRUE(j->isMotion());
    for (int d = 0; d < kDofCount; ++d)
        if (dofInfo(d).digit != Digit::Wrist) {
            EXPECT_EQ(j->motion.keys().front().pose[d], builtin("I")[d]) << d;
        }
}

TEST(Fingerspell, ProviderMotionIsTimeScaledIntoTheSlot) {
    // given: a provider whose W is a three-key motion at frames 0, 100 and 400
    PoseVector p0{}, p1{}, p2{};
    p0[kU] = 1;
    p1[kU] = 2;
    p2[kU] = 3;
    const Animation wave = Animation::fromKeys({{0, p0}, {100, p1}, {400, p2}}).value();
    const LetterProvider provider = [&](std::string_view name) -> std::optional<LetterShape> {
        if (name == "W")
            return LetterShape{wave};
        return LetterShape::fromPose(builtin(name));
    };
    SpellOptions options;
    options.lettersPerSecond = 1; // 30-frame slots; the motion takes 70 % = 21 frames
    // when
    const Spelling s = spell("AW", options, provider);
    // then: the keys keep their relative timing inside the letter's window
    const SpelledLetter& w = s.letters[1];
    EXPECT_TRUE(w.motion);
    EXPECT_EQ(w.lastFrame - w.firstFrame, 21);
    EXPECT_EQ(poseAt(s.animation, w.firstFrame), p0);
    EXPECT_EQ(poseAt(s.animation, w.firstFrame + std::lround(21 * 0.25)), p1);
    EXPECT_EQ(poseAt(s.animation, w.lastFrame), p2);
}

TEST(Fingerspell, RepeatedMotionLetterSlidesEveryKey) {
    const Spelling s = spell("JAZZ");
    ASSERT_EQ(s.letters.size(), 4u);
    EXPECT_TRUE(s.letters[3].slid);
    const int shift = SpellOptions{}.doubleLetterSlide;
    const int span = s.letters[2].lastFrame - s.letters[2].firstFrame;
    ASSERT_EQ(s.letters[3].lastFrame - s.letters[3].firstFrame, span);
    for (int f = 0; f <= span; ++f)
        EXPECT_EQ(poseAt(s.animation, s.letters[3].firstFrame + f),
                  slid(poseAt(s.animation, s.letters[2].firstFrame + f), shift))
            << f;
}

// ---- digits ------------------------------------------------------------------------------

TEST(Fingerspell, DigitsUseTheNumberShapes) {
    const Spelling s = spell("R2D2");
    ASSERT_EQ(s.letters.size(), 4u);
    EXPECT_EQ(s.letters[1].name, "Two");
    EXPECT_EQ(poseAt(s.animation, middle(s.letters[1])), builtin("Two"));
    EXPECT_EQ(poseAt(s.animation, middle(s.letters[3])), builtin("Two"));
    const char* names[] = {"Zero", "One", "Two",   "Three", "Four",
                           "Five", "Six", "Seven", "Eight", "Nine"};
    const Spelling all = spell("0123456789");
    for (std::size_t i = 0; i < 10; ++i) {
        EXPECT_EQ(all.letters[i].name, names[i]);
        EXPECT_EQ(poseAt(all.animation, middle(all.letters[i])), builtin(names[i])) << i;
    }
}

TEST(Fingerspell, LetterNameMapsLettersAndDigitsOnly) {
    EXPECT_EQ(letterName('q'), "Q");
    EXPECT_EQ(letterName('Q'), "Q");
    EXPECT_EQ(letterName('7'), "Seven");
    EXPECT_FALSE(letterName('!').has_value());
    EXPECT_FALSE(letterName(' ').has_value());
}

// ---- errors ------------------------------------------------------------------------------

TEST(Fingerspell, PunctuationIsAnErrorWithItsColumn) {
    EXPECT_EQ(errorOf("HE!LO"), "column 3: cannot fingerspell '!'");
    EXPECT_EQ(errorOf("DON'T"), "column 4: cannot fingerspell '''");
    EXPECT_EQ(errorOf("A.B"), "column 2: cannot fingerspell '.'");
}

TEST(Fingerspell, NonAsciiIsAnErrorCountingCharactersNotBytes) {
    EXPECT_EQ(errorOf("CAFÉ"), "column 4: cannot fingerspell 'É'");
    EXPECT_EQ(errorOf("ÉÉX!"), "column 1: cannot fingerspell 'É'");
    EXPECT_EQ(errorOf("\xC3\xA9\xA9"), "column 1: cannot fingerspell 'é'");
    // A stray byte or a control character is shown escaped, never raw.
    EXPECT_EQ(errorOf("AB\xFF"), "column 3: cannot fingerspell '\\xFF'");
    EXPECT_EQ(errorOf("A\nB"), "column 2: cannot fingerspell '\\x0A'");
    EXPECT_EQ(errorOf(std::string_view("A\0B", 3)), "column 2: cannot fingerspell '\\x00'");
}

TEST(Fingerspell, UnknownLetterNameIsAnErrorWithItsColumn) {
    const LetterProvider noQ = letterProviderFrom(
        [](std::string_view name) { return name == "Q" ? std::nullopt : builtinAslPose(name); });
    EXPECT_EQ(errorOf("QUIZ", {}, noQ), "column 1: cannot fingerspell 'Q' (no shape named 'Q')");
    EXPECT_EQ(errorOf("a q", {}, noQ), "column 3: cannot fingerspell 'q' (no shape named 'Q')");
    EXPECT_EQ(errorOf("AB", {}, LetterProvider{}),
              "column 1: cannot fingerspell 'A' (no shape named 'A')");
}

TEST(Fingerspell, NothingToSpellIsAnError) {
    EXPECT_NE(errorOf("").find("nothing to fingerspell"), std::string::npos);
    EXPECT_NE(errorOf("  - ").find("nothing to fingerspell"), std::string::npos);
}

TEST(Fingerspell, LettersPerSecondOutOfRangeIsAnError) {
    for (double lps :
         {0.0, 0.2, 10.5, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        SpellOptions options;
        options.lettersPerSecond = lps;
        EXPECT_NE(errorOf("HELLO", options).find("letters per second must be between 0.25 and 10"),
                  std::string::npos)
            << lps;
    }
    SpellOptions edge;
    edge.lettersPerSecond = 0.25;
    EXPECT_EQ(errorOf("A", edge), "(no error)");
    edge.lettersPerSecond = 10;
    EXPECT_EQ(errorOf("A", edge), "(no error)");
}

TEST(Fingerspell, TooFewFramesPerLetterIsAnError) {
    SpellOptions options;
    options.lettersPerSecond = 10;
    options.fps = 15; // 1.5 frames a letter
    EXPECT_NE(errorOf("A", options).find("fewer than 2 frames per letter"), std::string::npos);
    options.fps = 0;
    EXPECT_NE(errorOf("A", options).find("fps must be above 0"), std::string::npos);
}

TEST(Fingerspell, TooLongAWordIsAnErrorNotAHugeTimeline) {
    SpellOptions options;
    options.lettersPerSecond = 0.25; // 120 frames a letter: 8334 letters pass kMaxFrame
    const std::string word(20000, 'A');
    const std::string error = errorOf(word, options);
    EXPECT_NE(error.find("too long to fingerspell"), std::string::npos) << error;
}

// ---- text format -------------------------------------------------------------------------

TEST(Fingerspell, TextParsesBackToTheSameKeys) {
    SpellOptions planned;
    planned.planner = [](const PoseVector& from, const PoseVector& to, int, double) {
        PoseVector via = from;
        for (int d = 0; d < kDofCount; ++d)
            via[d] = (from[d] + to[d]) / 2;
        return std::vector<PoseVector>{via};
    };
    for (const char* word : {"HELLO", "JAZZ", "R2D2 C3PO", "quiz-whiz"}) {
        const Animation a = spell(word).animation;
        const std::string text = formatAnimation(a);
        EXPECT_EQ(text.rfind("# fps=30 interpolation=flat\n", 0), 0u) << text;
        Result<Animation> back = parseAnimation(text);
        ASSERT_TRUE(back.ok()) << back.error().describe() << "\n" << text;
        EXPECT_EQ(back->keys(), a.keys()) << word;
        EXPECT_EQ(*back, a) << word;
        // Vias are written as through keys (FRAME~:CODE) and read back as such.
        const Animation b = spell(word, planned).animation;
        const std::string withVias = formatAnimation(b);
        EXPECT_NE(withVias.find("~:"), std::string::npos) << withVias;
        Result<Animation> backWithVias = parseAnimation(withVias);
        ASSERT_TRUE(backWithVias.ok()) << backWithVias.error().describe() << "\n" << withVias;
        EXPECT_EQ(*backWithVias, b) << word;
    }
}

} // namespace
} // namespace hc

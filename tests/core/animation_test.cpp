#include "animation.h"
#include "animation_text.h"
#include "code.h"
#include "profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>

namespace hc {
namespace {

constexpr int kE = 4;  // DOF index of 'e' (index MCP bend)
constexpr int kU = 20; // DOF index of 'u' (wrist roll)

PoseVector poseOf(std::string_view code) {
    Result<PoseVector> r = parseCode(code);
    EXPECT_TRUE(r.ok()) << code;
    return r.ok() ? r.value() : PoseVector{};
}

PoseVector single(int dof, int value) {
    PoseVector p{};
    p[dof] = value;
    return p;
}

Animation makeAnimation(std::initializer_list<std::pair<double, int>> keys, Interpolation mode,
                        int dof = kE) {
    std::vector<Keyframe> list;
    for (const auto& [frame, value] : keys)
        list.push_back({frame, single(dof, value)});
    Result<Animation> a = Animation::fromKeys(std::move(list), kDefaultFps, mode);
    EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().describe());
    return a.ok() ? a.value() : Animation{};
}

std::string errorOf(std::string_view text, const AslResolver* resolver = nullptr) {
    Result<Animation> a = parseAnimation(text, resolver);
    return a.ok() ? "(no error)" : a.error().describe();
}

// The paper's Ten: one code with the wrist roll at u4, then u6, then u2.
const std::string kTenBase = "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6T";
const std::string kTenText = "# fps=30 interpolation=flat\n"
                             "0:" +
                             kTenBase +
                             "u4w3\n"
                             "15:" +
                             kTenBase +
                             "u6w3\n"
                             "30:" +
                             kTenBase + "u2w3\n";

// ---- keys and settings -------------------------------------------------------------------

TEST(Animation, EmptyAnimationSamplesNeutral) {
    Animation a;
    EXPECT_TRUE(a.empty());
    EXPECT_EQ(a.sample(12.5, paperProfile()), JointAngles{});
    EXPECT_EQ(a.duration(), 0.0);
}

TEST(Animation, SingleKeyIsConstantEverywhere) {
    Animation a;
    ASSERT_TRUE(a.setKey(10, poseOf("e3u2")).ok());
    for (double f : {-5.0, 0.0, 10.0, 11.5, 1000.0}) {
        JointAngles j = a.sample(f, paperProfile());
        EXPECT_DOUBLE_EQ(j[kE], 30.0) << f;
        EXPECT_DOUBLE_EQ(j[kU], 40.0) << f;
    }
}

TEST(Animation, HoldsFirstPoseBeforeAndLastPoseAfterTheKeys) {
    for (Interpolation mode : {Interpolation::Flat, Interpolation::Linear, Interpolation::Stepped,
                               Interpolation::Smooth}) {
        Animation a = makeAnimation({{10, 2}, {20, 8}, {30, 5}}, mode);
        EXPECT_DOUBLE_EQ(a.sampleSteps(0)[kE], 2.0);
        EXPECT_DOUBLE_EQ(a.sampleSteps(-3)[kE], 2.0);
        EXPECT_DOUBLE_EQ(a.sampleSteps(30)[kE], 5.0);
        EXPECT_DOUBLE_EQ(a.sampleSteps(1e9)[kE], 5.0);
        EXPECT_DOUBLE_EQ(a.sampleSteps(std::numeric_limits<double>::infinity())[kE], 5.0);
        EXPECT_DOUBLE_EQ(a.sampleSteps(std::nan(""))[kE], 2.0);
    }
}

TEST(Animation, SetKeyKeepsKeysSortedAndReplacesAtTheSameFrame) {
    Animation a;
    ASSERT_TRUE(a.setKey(20, single(kE, 2)).ok());
    ASSERT_TRUE(a.setKey(0, single(kE, 1)).ok());
    ASSERT_TRUE(a.setKey(10, single(kE, 5)).ok());
    ASSERT_TRUE(a.setKey(10, single(kE, 7)).ok());
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a.keys()[0].frame, 0);
    EXPECT_EQ(a.keys()[1].frame, 10);
    EXPECT_EQ(a.keys()[1].pose[kE], 7);
    EXPECT_EQ(a.keys()[2].frame, 20);
}

TEST(Animation, RemovesKeysByFrameAndByIndex) {
    Animation a = makeAnimation({{0, 1}, {10, 2}, {20, 3}}, Interpolation::Linear);
    EXPECT_FALSE(a.removeKey(5));
    EXPECT_TRUE(a.removeKey(10));
    EXPECT_DOUBLE_EQ(a.sampleSteps(10)[kE], 2.0); // now halfway between 1 and 3
    EXPECT_FALSE(a.removeKeyAt(2));
    EXPECT_TRUE(a.removeKeyAt(0));
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a.keys()[0].frame, 20);
    a.clear();
    EXPECT_TRUE(a.empty());
}

TEST(Animation, SetKeyRejectsBadFramesAndPoses) {
    Animation a;
    EXPECT_EQ(a.setKey(-1, {}).error().message, "frames must be non-negative (-1)");
    EXPECT_FALSE(a.setKey(std::nan(""), {}).ok());
    EXPECT_FALSE(a.setKey(std::numeric_limits<double>::infinity(), {}).ok());
    EXPECT_FALSE(a.setKey(kMaxFrame + 1, {}).ok());
    EXPECT_EQ(a.setKey(0, single(kE, kMaxSteps + 1)).error().message,
              "DOF 'e' is beyond ±999 steps");
    EXPECT_TRUE(a.empty());
}

TEST(Animation, FromKeysRejectsUnorderedDuplicateAndNegativeFrames) {
    EXPECT_EQ(Animation::fromKeys({{0, {}}, {30, {}}, {12, {}}}).error().message,
              "key 3: frames must ascend (12 after 30)");
    EXPECT_EQ(Animation::fromKeys({{5, {}}, {5, {}}}).error().message,
              "key 2: frame 5 appears twice");
    EXPECT_EQ(Animation::fromKeys({{-2, {}}}).error().message,
              "key 1: frames must be non-negative (-2)");
    EXPECT_FALSE(Animation::fromKeys({}, 0.0).ok());
    EXPECT_TRUE(Animation::fromKeys({{0, {}}, {0.5, {}}}, 24).ok());
}

TEST(Animation, FpsMustBePositiveFiniteAndBounded) {
    Animation a;
    EXPECT_EQ(a.fps(), 30.0);
    EXPECT_FALSE(a.setFps(0).ok());
    EXPECT_FALSE(a.setFps(-24).ok());
    EXPECT_FALSE(a.setFps(std::nan("")).ok());
    EXPECT_FALSE(a.setFps(kMaxFps * 2).ok());
    EXPECT_EQ(a.fps(), 30.0);
    EXPECT_TRUE(a.setFps(24).ok());
    EXPECT_EQ(a.fps(), 24.0);
}

TEST(Animation, DurationRunsFromFrameZeroToTheLastKey) {
    Animation a = makeAnimation({{15, 0}, {45, 1}}, Interpolation::Flat);
    EXPECT_DOUBLE_EQ(a.duration(), 1.5);
    ASSERT_TRUE(a.setFps(15).ok());
    EXPECT_DOUBLE_EQ(a.duration(), 3.0);
}

TEST(AnimationInterpolation, NamesRoundTrip) {
    for (Interpolation mode : {Interpolation::Flat, Interpolation::Linear, Interpolation::Stepped,
                               Interpolation::Smooth})
        EXPECT_EQ(interpolationFromName(interpolationName(mode)), mode);
    EXPECT_FALSE(interpolationFromName("cubic").has_value());
    EXPECT_FALSE(interpolationFromName("Flat").has_value());
}

// ---- interpolation semantics -------------------------------------------------------------

TEST(AnimationFlat, EqualsTheKeysAtKeyFrames) {
    Animation a = makeAnimation({{0, 0}, {10, 9}, {25, -4}}, Interpolation::Flat);
    EXPECT_DOUBLE_EQ(a.sampleSteps(0)[kE], 0.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(10)[kE], 9.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(25)[kE], -4.0);
}

TEST(AnimationFlat, HasZeroSlopeAtEveryKey) {
    // A momentary stop at each key, even where the motion continues in the same direction.
    Animation a = makeAnimation({{0, 0}, {10, 5}, {20, 10}}, Interpolation::Flat);
    const double eps = 1e-4;
    for (double key : {0.0, 10.0, 20.0}) {
        const double y = a.sampleSteps(key)[kE];
        EXPECT_NEAR((a.sampleSteps(key + eps)[kE] - y) / eps, 0.0, 1e-2) << key;
        EXPECT_NEAR((y - a.sampleSteps(key - eps)[kE]) / eps, 0.0, 1e-2) << key;
    }
}

TEST(AnimationFlat, IsMonotoneBetweenKeysAndHitsTheMidpointHalfway) {
    Animation a = makeAnimation({{0, 0}, {12, 6}, {20, -2}}, Interpolation::Flat);
    double previous = a.sampleSteps(0)[kE];
    for (double f = 0.1; f <= 12.0; f += 0.1) {
        const double y = a.sampleSteps(f)[kE];
        EXPECT_GE(y, previous - 1e-12) << f;
        previous = y;
    }
    for (double f = 12.1; f <= 20.0; f += 0.1) {
        const double y = a.sampleSteps(f)[kE];
        EXPECT_LE(y, previous + 1e-12) << f;
        previous = y;
    }
    EXPECT_NEAR(a.sampleSteps(6)[kE], 3.0, 1e-12);
    EXPECT_NEAR(a.sampleSteps(16)[kE], 2.0, 1e-12);
    // Eases in: slower than linear near the start of a segment.
    EXPECT_LT(a.sampleSteps(1.2)[kE], 0.6);
}

// Keys of one DOF at frames, the ones marked `through` passed through.
Animation throughAnimation(std::initializer_list<std::tuple<double, int, bool>> keys,
                           Interpolation mode = Interpolation::Flat) {
    std::vector<Keyframe> list;
    for (const auto& [frame, value, through] : keys)
        list.push_back({frame, single(kE, value), through});
    Result<Animation> a = Animation::fromKeys(std::move(list), kDefaultFps, mode);
    EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().describe());
    return a.ok() ? a.value() : Animation{};
}

double smoothstep(double t) {
    return t * t * (3 - 2 * t);
}

// Speed (steps per frame) of one DOF just before and just after a frame.
std::pair<double, double> slopesAt(const Animation& a, double frame, int dof = kE) {
    const double eps = 1e-5;
    const double y = a.sampleSteps(frame)[dof];
    return {(y - a.sampleSteps(frame - eps)[dof]) / eps,
            (a.sampleSteps(frame + eps)[dof] - y) / eps};
}

TEST(AnimationFlat, ThroughKeysWhereOneEaseWouldPutThemGiveThatOneEase) {
    // 3t^2 - 2t^3 is 7/27 at t = 1/3 and 20/27 at t = 2/3: over 27 steps and 30 frames the
    // through keys 10:7 and 20:20 lie on the one ease from 0:0 to 30:27, which is what plays.
    const Animation a =
        throughAnimation({{0, 0, false}, {10, 7, true}, {20, 20, true}, {30, 27, false}});
    for (double f = 0; f <= 30; f += 0.25)
        EXPECT_NEAR(a.sampleSteps(f)[kE], 27 * smoothstep(f / 30), 1e-9) << f;
}

TEST(AnimationFlat, AThroughKeyIsPassedMovingWithoutAJumpInSpeed) {
    // given: a through key close to the start, so that the two segments differ
    const Animation a = throughAnimation({{0, 0, false}, {4, 1, true}, {20, 20, false}});
    // then: the key's pose at its frame, reached moving, the same speed on both sides
    EXPECT_DOUBLE_EQ(a.sampleSteps(4)[kE], 1.0);
    const auto [before, after] = slopesAt(a, 4);
    EXPECT_GT(before, 0.5);
    EXPECT_NEAR(before, after, 1e-3);
    // and still a rest at both ends, as at every resting key
    EXPECT_NEAR(slopesAt(a, 0).second, 0.0, 1e-3);
    EXPECT_NEAR(slopesAt(a, 20).first, 0.0, 1e-3);
}

TEST(AnimationFlat, AShortPieceBetweenThroughKeysIsCrossedWithoutStopping) {
    // given: 20 steps in 5 frames, 1 step in the next frame, 20 steps in 5 more (two vias a
    // frame apart and close together, between two long moves)
    const Animation a =
        throughAnimation({{0, 0, false}, {5, 20, true}, {6, 21, true}, {11, 41, false}});
    // then: the short piece goes at its own pace, 1 step a frame, never slower
    for (double f = 5; f <= 6; f += 0.05) {
        const auto [before, after] = slopesAt(a, f);
        EXPECT_GT(std::min(before, after), 0.99) << f;
    }
}

TEST(AnimationFlat, ThroughKeysKeepEveryFrameOnTheSegmentsBetweenThem) {
    // given: a corner path in two DOFs: e up, then u up, then e back down
    std::vector<Keyframe> keys = {{0, poseOf(""), false},
                                  {10, poseOf("e6"), true},
                                  {20, poseOf("e6u6"), true},
                                  {30, poseOf("u6"), false}};
    const Animation a = Animation::fromKeys(keys).value();
    // then: each frame on the straight segment between its two keys, never beyond them
    for (double f = 0; f <= 30; f += 0.1) {
        const StepValues v = a.sampleSteps(f);
        EXPECT_GE(v[kE], 0.0) << f;
        EXPECT_LE(v[kE], 6.0) << f;
        EXPECT_GE(v[kU], 0.0) << f;
        EXPECT_LE(v[kU], 6.0) << f;
        if (f < 10)
            EXPECT_EQ(v[kU], 0.0) << f;
        else if (f < 20)
            EXPECT_EQ(v[kE], 6.0) << f;
        else
            EXPECT_EQ(v[kU], 6.0) << f;
    }
    // and the corners are passed moving: e arrives at 10 moving, u leaves it moving
    EXPECT_GT(slopesAt(a, 10, kE).first, 0.1);
    EXPECT_GT(slopesAt(a, 10, kU).second, 0.1);
    EXPECT_GT(slopesAt(a, 20, kU).first, 0.1);
}

TEST(AnimationFlat, AThroughKeyWithNothingToPassRests) {
    // At either end of the animation, or beside a key with the same pose (a hold), a through
    // key is sampled exactly as a resting one.
    const Animation plain =
        throughAnimation({{0, 0, false}, {10, 5, false}, {20, 5, false}, {30, 9, false}});
    for (const Animation& a :
         {throughAnimation({{0, 0, true}, {10, 5, false}, {20, 5, false}, {30, 9, true}}),
          throughAnimation({{0, 0, false}, {10, 5, true}, {20, 5, true}, {30, 9, false}})}) {
        for (double f = 0; f <= 30; f += 0.25)
            EXPECT_EQ(a.sampleSteps(f)[kE], plain.sampleSteps(f)[kE]) << f;
    }
}

TEST(AnimationFlat, OnlyFlatInterpolationPassesThroughKeys) {
    for (Interpolation mode :
         {Interpolation::Linear, Interpolation::Stepped, Interpolation::Smooth}) {
        const Animation a =
            throughAnimation({{0, 0, false}, {10, 6, true}, {20, 6, true}, {30, 0, false}}, mode);
        const Animation b =
            throughAnimation({{0, 0, false}, {10, 6, false}, {20, 6, false}, {30, 0, false}}, mode);
        for (double f = 0; f <= 30; f += 0.25)
            EXPECT_EQ(a.sampleSteps(f)[kE], b.sampleSteps(f)[kE]) << f;
    }
}

TEST(AnimationFlat, ReplacingThePoseOfAThroughKeyKeepsItThrough) {
    Animation a = throughAnimation({{0, 0, false}, {10, 5, true}, {20, 10, false}});
    ASSERT_TRUE(a.setKey(10, single(kE, 4)).ok());
    ASSERT_TRUE(a.setKey(25, single(kE, 12)).ok());
    EXPECT_TRUE(a.keys()[1].through);
    EXPECT_FALSE(a.keys()[3].through);
    EXPECT_DOUBLE_EQ(a.sampleSteps(10)[kE], 4.0);
    EXPECT_GT(slopesAt(a, 10).first, 0.1);
    EXPECT_NEAR(slopesAt(a, 20).first, 0.0, 1e-3);
}

TEST(AnimationLinear, IsAStraightLineBetweenKeys) {
    Animation a = makeAnimation({{0, 0}, {10, 8}, {30, 0}}, Interpolation::Linear);
    EXPECT_DOUBLE_EQ(a.sampleSteps(5)[kE], 4.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(2.5)[kE], 2.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(20)[kE], 4.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(25)[kE], 2.0);
}

TEST(AnimationStepped, HoldsThePreviousKeyUntilTheNext) {
    Animation a = makeAnimation({{0, 1}, {10, 8}, {30, -3}}, Interpolation::Stepped);
    EXPECT_DOUBLE_EQ(a.sampleSteps(0)[kE], 1.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(9.999)[kE], 1.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(10)[kE], 8.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(29.5)[kE], 8.0);
    EXPECT_DOUBLE_EQ(a.sampleSteps(30)[kE], -3.0);
}

TEST(AnimationSmooth, KeepsMovingThroughKeysOfASteadyMotion) {
    // Unlike flat, smooth does not stop at a key in the middle of a monotone run.
    Animation a = makeAnimation({{0, 0}, {10, 10}, {20, 20}}, Interpolation::Smooth);
    const double eps = 1e-4;
    EXPECT_NEAR((a.sampleSteps(10 + eps)[kE] - a.sampleSteps(10 - eps)[kE]) / (2 * eps), 1.0, 1e-3);
    EXPECT_DOUBLE_EQ(a.sampleSteps(10)[kE], 10.0);
}

TEST(AnimationSmooth, DoesNotOvershootAPlateau) {
    // A classic cubic spline would bulge above 10 between frames 10 and 11.
    Animation a = makeAnimation({{0, 0}, {10, 10}, {11, 10}, {30, 0}}, Interpolation::Smooth);
    for (double f = 0; f <= 30; f += 0.05)
        EXPECT_LE(a.sampleSteps(f)[kE], 10.0) << f;
    EXPECT_DOUBLE_EQ(a.sampleSteps(10.5)[kE], 10.0);
}

TEST(AnimationSmooth, WithTwoKeysEqualsFlat) {
    Animation smooth = makeAnimation({{0, 0}, {10, 7}}, Interpolation::Smooth);
    Animation flat = makeAnimation({{0, 0}, {10, 7}}, Interpolation::Flat);
    for (double f = 0; f <= 10; f += 0.5)
        EXPECT_NEAR(smooth.sampleSteps(f)[kE], flat.sampleSteps(f)[kE], 1e-12) << f;
}

TEST(AnimationSmooth, SwitchingModesAfterEditingGivesTheSameCurve) {
    Animation built = makeAnimation({{0, 0}, {10, 10}, {20, 20}, {35, 5}}, Interpolation::Smooth);
    Animation edited = makeAnimation({{0, 0}, {20, 20}}, Interpolation::Flat);
    ASSERT_TRUE(edited.setKey(35, single(kE, 5)).ok());
    edited.setInterpolation(Interpolation::Smooth);
    ASSERT_TRUE(edited.setKey(10, single(kE, 10)).ok());
    for (double f = 0; f <= 35; f += 0.25)
        EXPECT_EQ(edited.sampleSteps(f), built.sampleSteps(f)) << f;
    EXPECT_TRUE(edited.removeKey(20));
    EXPECT_TRUE(built.removeKeyAt(2));
    for (double f = 0; f <= 35; f += 0.25)
        EXPECT_EQ(edited.sampleSteps(f), built.sampleSteps(f)) << f;
}

// Random keys on all 26 DOF with unequal spacing, from a fixed seed.
Animation randomAnimation(std::mt19937& rng, Interpolation mode, int keyCount) {
    std::uniform_int_distribution<int> gap(1, 20);
    std::uniform_int_distribution<int> value(-40, 40);
    std::vector<Keyframe> keys;
    double frame = gap(rng) - 1;
    for (int k = 0; k < keyCount; ++k) {
        Keyframe key{frame, {}, rng() % 3 == 0};
        for (int d = 0; d < kDofCount; ++d)
            key.pose[d] = value(rng);
        keys.push_back(key);
        frame += gap(rng);
    }
    Result<Animation> a = Animation::fromKeys(std::move(keys), kDefaultFps, mode);
    EXPECT_TRUE(a.ok());
    return a.ok() ? a.value() : Animation{};
}

TEST(AnimationSmooth, StaysWithinTheRangeOfEachPairOfKeys) {
    std::mt19937 rng(20040301);
    for (int trial = 0; trial < 20; ++trial) {
        Animation a = randomAnimation(rng, Interpolation::Smooth, 12);
        const auto& keys = a.keys();
        for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
            for (int s = 0; s <= 40; ++s) {
                const double f = keys[k].frame + (keys[k + 1].frame - keys[k].frame) * s / 40.0;
                const StepValues v = a.sampleSteps(f);
                for (int d = 0; d < kDofCount; ++d) {
                    const double lo = std::min(keys[k].pose[d], keys[k + 1].pose[d]);
                    const double hi = std::max(keys[k].pose[d], keys[k + 1].pose[d]);
                    ASSERT_GE(v[d], lo) << "trial " << trial << " frame " << f << " dof " << d;
                    ASSERT_LE(v[d], hi) << "trial " << trial << " frame " << f << " dof " << d;
                }
            }
        }
    }
}

TEST(AnimationSmooth, PassesThroughTheKeys) {
    std::mt19937 rng(7);
    Animation a = randomAnimation(rng, Interpolation::Smooth, 10);
    for (const Keyframe& k : a.keys()) {
        const StepValues v = a.sampleSteps(k.frame);
        for (int d = 0; d < kDofCount; ++d)
            EXPECT_DOUBLE_EQ(v[d], k.pose[d]);
    }
}

TEST(AnimationSmooth, IsC1AtEveryKey) {
    // One-sided difference quotients agree at each key (up to the O(eps) truncation error),
    // including the first and last keys, where the hand comes from and goes to rest.
    std::mt19937 rng(1234);
    const double eps = 1e-5;
    for (int trial = 0; trial < 10; ++trial) {
        Animation a = randomAnimation(rng, Interpolation::Smooth, 8);
        for (const Keyframe& k : a.keys()) {
            const StepValues left = a.sampleSteps(k.frame - eps);
            const StepValues mid = a.sampleSteps(k.frame);
            const StepValues right = a.sampleSteps(k.frame + eps);
            for (int d = 0; d < kDofCount; ++d) {
                const double dl = (mid[d] - left[d]) / eps;
                const double dr = (right[d] - mid[d]) / eps;
                ASSERT_NEAR(dl, dr, 1e-2) << "trial " << trial << " frame " << k.frame;
            }
        }
    }
}

TEST(AnimationLinear, IsNotC1AtACorner) {
    // Guards the C1 test above: the same check does see a kink.
    Animation a = makeAnimation({{0, 0}, {10, 10}, {20, 0}}, Interpolation::Linear);
    const double eps = 1e-5;
    const double dl = (a.sampleSteps(10)[kE] - a.sampleSteps(10 - eps)[kE]) / eps;
    const double dr = (a.sampleSteps(10 + eps)[kE] - a.sampleSteps(10)[kE]) / eps;
    EXPECT_GT(std::fabs(dl - dr), 1.0);
}

// ---- profiles, times and frame rates -----------------------------------------------------

TEST(Animation, SampleAppliesTheProfileSteps) {
    Animation a = makeAnimation({{0, 0}, {10, 4}}, Interpolation::Linear, kU);
    EXPECT_DOUBLE_EQ(a.sample(5, paperProfile())[kU], 40.0); // 2 steps of 20°
    EXPECT_DOUBLE_EQ(a.sample(5, fineProfile())[kU], 2 * fineProfile().step[kU]);
}

TEST(Animation, SampleAtTimeUsesTheFps) {
    Animation a = makeAnimation({{0, 0}, {30, 6}}, Interpolation::Linear);
    EXPECT_DOUBLE_EQ(a.sampleAtTime(0.5, paperProfile())[kE], 30.0);
    ASSERT_TRUE(a.setFps(60).ok());
    EXPECT_DOUBLE_EQ(a.sampleAtTime(0.25, paperProfile())[kE], 30.0);
}

TEST(Animation, SampleAllAtTheSameRateGivesTheFrames) {
    Animation a = makeAnimation({{0, 0}, {10, 9}, {30, 3}}, Interpolation::Flat);
    Result<std::vector<JointAngles>> s = a.sampleAll(30, paperProfile());
    ASSERT_TRUE(s.ok());
    ASSERT_EQ(s->size(), 31u);
    for (std::size_t i = 0; i < s->size(); ++i)
        EXPECT_EQ((*s)[i], a.sample(static_cast<double>(i), paperProfile())) << i;
}

TEST(Animation, SampleAllAtOtherRatesCoversTheWholeAnimation) {
    Animation a = makeAnimation({{0, 0}, {10, 9}, {30, 3}}, Interpolation::Smooth);
    Result<std::vector<JointAngles>> s60 = a.sampleAll(60, paperProfile());
    ASSERT_TRUE(s60.ok());
    ASSERT_EQ(s60->size(), 61u);
    for (std::size_t i = 0; i < s60->size(); ++i)
        EXPECT_EQ((*s60)[i], a.sample(i / 2.0, paperProfile())) << i;

    Result<std::vector<JointAngles>> s24 = a.sampleAll(24, paperProfile());
    ASSERT_TRUE(s24.ok());
    ASSERT_EQ(s24->size(), 25u);
    EXPECT_NEAR((*s24)[12][kE], a.sample(15, paperProfile())[kE], 1e-9);

    // 1 s at 7 fps does not divide evenly into 30 frames but still ends on the last key.
    Result<std::vector<JointAngles>> s7 = a.sampleAll(7, paperProfile());
    ASSERT_TRUE(s7.ok());
    ASSERT_EQ(s7->size(), 8u);
    EXPECT_DOUBLE_EQ(s7->back()[kE], 30.0);
}

TEST(Animation, SampleAllEndsOnTheLastKeyWhenTheRatesDoNotDivide) {
    Animation a = makeAnimation({{0, 0}, {10, 5}}, Interpolation::Linear); // 1/3 s
    Result<std::vector<JointAngles>> s = a.sampleAll(10, paperProfile());
    ASSERT_TRUE(s.ok());
    ASSERT_EQ(s->size(), 5u); // 0, 0.1, 0.2, 0.3, 0.4 s
    EXPECT_DOUBLE_EQ((*s)[3][kE], 45.0);
    EXPECT_DOUBLE_EQ(s->back()[kE], 50.0);
}

TEST(Animation, SampleAllOfAnEmptyAnimationIsOneNeutralFrame) {
    Result<std::vector<JointAngles>> s = Animation{}.sampleAll(30, paperProfile());
    ASSERT_TRUE(s.ok());
    ASSERT_EQ(s->size(), 1u);
    EXPECT_EQ(s->front(), JointAngles{});
}

TEST(Animation, SampleAllRejectsBadRatesAndHugeOutputs) {
    Animation a = makeAnimation({{0, 0}, {kMaxFrame, 1}}, Interpolation::Linear);
    EXPECT_FALSE(a.sampleAll(0, paperProfile()).ok());
    EXPECT_FALSE(a.sampleAll(-30, paperProfile()).ok());
    EXPECT_FALSE(a.sampleAll(std::nan(""), paperProfile()).ok());
    EXPECT_FALSE(a.sampleAll(kMaxFps + 1, paperProfile()).ok());
    Result<std::vector<JointAngles>> huge = a.sampleAll(kMaxFps, paperProfile());
    ASSERT_FALSE(huge.ok());
    EXPECT_NE(huge.error().message.find("at most"), std::string::npos);
}

// ---- text format -------------------------------------------------------------------------

TEST(AnimationText, ParsesThePapersTenAnimation) {
    Result<Animation> a = parseAnimation(kTenText);
    ASSERT_TRUE(a.ok()) << a.error().describe();
    ASSERT_EQ(a->size(), 3u);
    EXPECT_EQ(a->keys()[0].frame, 0);
    EXPECT_EQ(a->keys()[1].frame, 15);
    EXPECT_EQ(a->keys()[2].frame, 30);
    EXPECT_EQ(a->keys()[0].pose[kU], 4);
    EXPECT_EQ(a->keys()[1].pose[kU], 6);
    EXPECT_EQ(a->keys()[2].pose[kU], 2);
    EXPECT_EQ(a->keys()[1].pose, poseOf(kTenBase + "u6w3"));
    EXPECT_EQ(a->fps(), 30.0);
    EXPECT_EQ(a->interpolation(), Interpolation::Flat);
    // Only the wrist roll moves: halfway to the second key it is at u5.
    EXPECT_DOUBLE_EQ(a->sampleSteps(7.5)[kU], 5.0);
    EXPECT_DOUBLE_EQ(a->sampleSteps(7.5)[kE], 3.0);
}

TEST(AnimationText, TenRoundTripsExactly) {
    Result<Animation> a = parseAnimation(kTenText);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(formatAnimation(*a), kTenText);
}

TEST(AnimationText, FormatOfParseIsStable) {
    const std::string messy = "  # a comment, not a header\n"
                              "#fps=24   interpolation=smooth\n"
                              "\n"
                              "0:eeeE 007:cbaCBAq  \t 20:0X0u\r\n"
                              "# trailing comment\n"
                              "21:\n";
    const AslResolver resolver = [](std::string_view name) -> std::optional<PoseVector> {
        if (name == "X")
            return single(kE, 2);
        return std::nullopt;
    };
    Result<Animation> a = parseAnimation(messy, &resolver);
    ASSERT_TRUE(a.ok()) << a.error().describe();
    const std::string once = formatAnimation(*a);
    EXPECT_EQ(once, "# fps=24 interpolation=smooth\n0:e2\n7:q\n20:e2u\n21:\n");
    Result<Animation> again = parseAnimation(once);
    ASSERT_TRUE(again.ok()) << again.error().describe();
    EXPECT_EQ(*again, *a);
    EXPECT_EQ(formatAnimation(*again), once);
}

TEST(AnimationText, RandomAnimationsRoundTrip) {
    std::mt19937 rng(99);
    for (int trial = 0; trial < 50; ++trial) {
        Animation a = randomAnimation(rng, Interpolation::Linear, 1 + trial % 7);
        a.setInterpolation(static_cast<Interpolation>(trial % 4));
        ASSERT_TRUE(a.setFps(trial % 2 ? 29.97 : 12.5).ok());
        Result<Animation> back = parseAnimation(formatAnimation(a));
        ASSERT_TRUE(back.ok()) << back.error().describe();
        EXPECT_EQ(*back, a);
    }
}

TEST(AnimationText, NeutralKeysWriteAnEmptyCodeAndParseBack) {
    Animation a;
    ASSERT_TRUE(a.setKey(0, {}).ok());
    ASSERT_TRUE(a.setKey(12, single(kE, -2)).ok());
    const std::string text = formatAnimation(a);
    EXPECT_EQ(text, "# fps=30 interpolation=flat\n0:\n12:E2\n");
    Result<Animation> back = parseAnimation(text);
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(*back, a);
}

TEST(AnimationText, ThroughKeysAreMarkedAndReadBack) {
    Result<Animation> a = parseAnimation("0:e 10~:e5\n20:e9\n");
    ASSERT_TRUE(a.ok()) << a.error().describe();
    ASSERT_EQ(a->size(), 3u);
    EXPECT_FALSE(a->keys()[0].through);
    EXPECT_TRUE(a->keys()[1].through);
    EXPECT_FALSE(a->keys()[2].through);
    const std::string text = formatAnimation(*a);
    EXPECT_EQ(text, "# fps=30 interpolation=flat\n0:e\n10~:e5\n20:e9\n");
    Result<Animation> back = parseAnimation(text);
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(*back, *a);
    // The later of two keys that round to one frame is written, with its own mark.
    Result<Animation> close = Animation::fromKeys(
        {{0, single(kE, 1), false}, {9.8, single(kE, 2), true}, {10.2, single(kE, 3), false}});
    ASSERT_TRUE(close.ok());
    EXPECT_EQ(formatAnimation(*close), "# fps=30 interpolation=flat\n0:e\n10:e3\n");
}

TEST(AnimationText, ErrorsNameTheColumnOfABadThroughMark) {
    EXPECT_EQ(errorOf("12~"), "line 1, column 4: expected ':' after frame 12~");
    EXPECT_EQ(errorOf("12~~:a"),
              "line 1, column 4: expected ':' after the '~' of a through key, found '~'");
    EXPECT_EQ(errorOf("~12:a"), "line 1, column 1: expected a frame number, found '~'");
    EXPECT_EQ(errorOf("1.5~:a"), "line 1, column 2: frames must be whole numbers");
    EXPECT_EQ(errorOf("12:~a").substr(0, 18), "line 1, column 4: ");
    Result<Animation> bad = parseAnimation("0:a 10~:a!");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().column, 10);
}

TEST(AnimationText, EmptyTextIsAnEmptyAnimationWithDefaults) {
    for (std::string_view text : {"", "\n\n", "   \t ", "# just a comment\n"}) {
        Result<Animation> a = parseAnimation(text);
        ASSERT_TRUE(a.ok()) << text;
        EXPECT_TRUE(a->empty());
        EXPECT_EQ(a->fps(), kDefaultFps);
        EXPECT_EQ(a->interpolation(), Interpolation::Flat);
    }
    Result<Animation> back = parseAnimation(formatAnimation(Animation{}));
    ASSERT_TRUE(back.ok());
    EXPECT_TRUE(back->empty());
}

TEST(AnimationText, HeaderSetsFpsAndInterpolation) {
    Result<Animation> a = parseAnimation("# interpolation=stepped fps=29.97\n0:e 10:e5\n");
    ASSERT_TRUE(a.ok()) << a.error().describe();
    EXPECT_EQ(a->fps(), 29.97);
    EXPECT_EQ(a->interpolation(), Interpolation::Stepped);
    EXPECT_DOUBLE_EQ(a->sampleSteps(9)[kE], 1.0);
    EXPECT_EQ(formatAnimation(*a), "# fps=29.97 interpolation=stepped\n0:e\n10:e5\n");
}

TEST(AnimationText, CommentsWithWordsAreNotHeaders) {
    Result<Animation> a = parseAnimation("# note: speed=2 is too fast\n# fps = 12\n0:a\n");
    ASSERT_TRUE(a.ok()) << a.error().describe();
    EXPECT_EQ(a->fps(), kDefaultFps);
}

TEST(AnimationText, FormatRoundsFractionalFramesAndKeepsTheLaterOfACollision) {
    Result<Animation> a =
        Animation::fromKeys({{0.2, single(kE, 1)}, {0.4, single(kE, 2)}, {2.6, single(kE, 3)}});
    ASSERT_TRUE(a.ok());
    const std::string text = formatAnimation(*a);
    EXPECT_EQ(text, "# fps=30 interpolation=flat\n0:e2\n3:e3\n");
    EXPECT_TRUE(parseAnimation(text).ok());
}

TEST(AnimationText, ErrorsNameLineAndColumnOfBadFrames) {
    EXPECT_EQ(errorOf("0:a\n30:b 12:c\n"), "line 2, column 6: frames must ascend (12 after 30)");
    EXPECT_EQ(errorOf("5:a 5:b"), "line 1, column 5: frame 5 appears twice");
    EXPECT_EQ(errorOf("0:a\n  abc"), "line 2, column 3: expected a frame number, found 'a'");
    EXPECT_EQ(errorOf(":abc"), "line 1, column 1: expected a frame number before ':'");
    EXPECT_EQ(errorOf("0:a -5:b"), "line 1, column 5: frames must be non-negative");
    EXPECT_EQ(errorOf("1.5:a"), "line 1, column 2: frames must be whole numbers");
    EXPECT_EQ(errorOf("12"), "line 1, column 3: expected ':' after frame 12");
    EXPECT_EQ(errorOf("12a:b"), "line 1, column 3: expected ':' after the frame number, found 'a'");
    EXPECT_EQ(errorOf("1000001:a"),
              "line 1, column 1: frame 1000001 is beyond the last allowed frame 1000000");
    EXPECT_EQ(errorOf("99999999999999999999999999999:a"),
              "line 1, column 1: frame 99999999999999999999... is beyond the last allowed frame "
              "1000000");
    EXPECT_EQ(errorOf("0:a\n\xC3\xA9:b"),
              "line 2, column 1: expected a frame number, found '\\xC3'");
    EXPECT_TRUE(parseAnimation("1000000:a").ok());
}

// The wording of code errors belongs to parseCode; what this format adds is the position.
::testing::AssertionResult startsWith(const std::string& text, std::string_view prefix) {
    if (text.compare(0, prefix.size(), prefix) == 0)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << '"' << text << "\" does not start with \"" << prefix << '"';
}

TEST(AnimationText, CodeErrorsAreReportedAtTheirColumnInTheLine) {
    EXPECT_TRUE(startsWith(errorOf("12:9"), "line 1, column 4: unexpected '9'"));
    EXPECT_TRUE(startsWith(errorOf("0:a\n  10:ab%c"), "line 2, column 8: unexpected '%'"));
    EXPECT_TRUE(startsWith(errorOf("0:a 5:b\r\n\t7:a999a"), "line 2, column 8: 'a' exceeds"));
    EXPECT_TRUE(startsWith(errorOf("3:a01"), "line 1, column 4: count has a leading zero"));
    EXPECT_TRUE(startsWith(errorOf("3:a#"), "line 1, column 4: unexpected '#'"));
    const AslResolver none = [](std::string_view) -> std::optional<PoseVector> {
        return std::nullopt;
    };
    EXPECT_TRUE(startsWith(errorOf("0: 1:0QQ0", &none), "line 1, column 6: unknown ASL reference"));
}

TEST(AnimationText, HeaderErrorsNameLineAndColumn) {
    EXPECT_EQ(errorOf("# fps=0\n"),
              "line 1, column 7: bad fps '0' (expected a number above 0 and at most 1000)");
    EXPECT_EQ(errorOf("# fps=abc"),
              "line 1, column 7: bad fps 'abc' (expected a number above 0 and at most 1000)");
    EXPECT_EQ(errorOf("# fps=1e3"),
              "line 1, column 7: bad fps '1e3' (expected a number above 0 and at most 1000)");
    EXPECT_EQ(errorOf("# fps=2000"),
              "line 1, column 7: bad fps '2000' (expected a number above 0 and at most 1000)");
    EXPECT_EQ(errorOf("# fps=30 interpolation=cubic"),
              "line 1, column 24: unknown interpolation 'cubic' (expected flat, linear, stepped "
              "or smooth)");
    EXPECT_EQ(errorOf("\n  # speed=2"),
              "line 2, column 5: unknown header key 'speed' (expected fps or interpolation)");
    EXPECT_EQ(errorOf("# fps=30 fps=24"), "line 1, column 10: repeated header key 'fps'");
    EXPECT_EQ(errorOf("# fps=30\n# interpolation=linear"),
              "line 2, column 1: only one header line is allowed");
    EXPECT_EQ(errorOf("0:a\n# fps=30"),
              "line 2, column 1: the header must come before the first key");
}

TEST(AnimationText, ArbitraryInputNeverCrashes) {
    // Every input yields an animation or a positioned error.
    std::mt19937 rng(5);
    const std::string alphabet = "0123456789:#= \n\t\r.-~abcAByzfpsinterpolation\xC3\xA9";
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
    std::uniform_int_distribution<int> length(0, 60);
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text;
        for (int n = length(rng); n > 0; --n)
            text += alphabet[pick(rng)];
        Result<Animation> a = parseAnimation(text);
        if (!a.ok()) {
            EXPECT_GT(a.error().line, 0) << text;
            EXPECT_GT(a.error().column, 0) << text;
        } else {
            Result<Animation> back = parseAnimation(formatAnimation(*a));
            ASSERT_TRUE(back.ok()) << text;
            EXPECT_EQ(*back, *a) << text;
        }
    }
}

} // namespace
} // namespace hc

// The animation player's clock and sampling (driven by advance(), no real time, no OpenGL).
#include "gui_fixture.h"

#include "animationplayer.h"

#include "animation_text.h"
#include "code.h"

#include <cmath>

namespace hc {
namespace {

// The paper's Ten: three keys at frames 0, 10, 20 (30 fps), the wrist rolling u4, u6, u2.
constexpr const char* kTen = "0:A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu4w3 "
                             "10:A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu6w3 "
                             "20:A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu2w3";

Animation ten() {
    auto a = parseAnimation(kTen);
    EXPECT_TRUE(a) << a.error().describe();
    return a ? *a : Animation{};
}

void expectAnglesNear(const JointAngles& a, const JointAngles& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i], b[i], 1e-9) << "DOF " << i;
}

TEST(DesktopAnimationPlayer, SamplesTheExpectedPoseAtAGivenTime) {
    AnimationPlayer player;
    player.setAnimation(ten());
    EXPECT_DOUBLE_EQ(player.duration(), 20.0 / 30.0);
    // At a key: exactly that key's pose (the wrist roll u6 = 6 steps of 20 degrees).
    auto key = parseCode("A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu6w3");
    ASSERT_TRUE(key);
    expectAnglesNear(player.sampleAt(10.0 / 30.0), toAngles(*key, paperProfile()));
    EXPECT_NEAR(player.sampleAt(10.0 / 30.0)[dofIndex('u')], 120.0, 1e-9);
    // Between keys: the animation's own interpolation, not a rounded step.
    const Animation a = ten();
    expectAnglesNear(player.sampleAt(0.25), a.sampleAtTime(0.25, paperProfile()));
    const double u = player.sampleAt(0.25)[dofIndex('u')];
    EXPECT_GT(u, 80.0);
    EXPECT_LT(u, 120.0);
    // Outside: clamped to the ends.
    expectAnglesNear(player.sampleAt(-1), a.sampleAtTime(0, paperProfile()));
    expectAnglesNear(player.sampleAt(99), a.sampleAtTime(a.duration(), paperProfile()));
}

TEST(DesktopAnimationPlayer, AdvancesAtTheChosenSpeedAndEmitsTheFrame) {
    test::guiApp();
    AnimationPlayer player;
    player.setAnimation(ten());
    int frames = 0;
    JointAngles shown{};
    double shownTime = -1;
    QObject::connect(&player, &AnimationPlayer::frame, [&](const JointAngles& a, double t) {
        ++frames;
        shown = a;
        shownTime = t;
    });
    player.setSpeed(0.5);
    player.advance(0.2);
    EXPECT_NEAR(player.time(), 0.1, 1e-12);
    ASSERT_EQ(frames, 1);
    EXPECT_NEAR(shownTime, 0.1, 1e-12);
    expectAnglesNear(shown, player.sampleAt(0.1));
}

TEST(DesktopAnimationPlayer, ClampsTheSpeedToAQuarterUpToDouble) {
    AnimationPlayer player;
    player.setSpeed(5);
    EXPECT_EQ(player.speed(), AnimationPlayer::kMaxSpeed);
    player.setSpeed(0.01);
    EXPECT_EQ(player.speed(), AnimationPlayer::kMinSpeed);
    player.setSpeed(std::nan(""));
    EXPECT_EQ(player.speed(), AnimationPlayer::kMinSpeed);
}

TEST(DesktopAnimationPlayer, StopsAtTheEndWithoutLoop) {
    test::guiApp();
    AnimationPlayer player;
    player.setLooping(false);
    player.setAnimation(ten());
    int finished = 0;
    QObject::connect(&player, &AnimationPlayer::finished, [&] { ++finished; });
    player.play();
    EXPECT_TRUE(player.isPlaying());
    player.advance(5);
    EXPECT_FALSE(player.isPlaying());
    EXPECT_EQ(finished, 1);
    EXPECT_DOUBLE_EQ(player.time(), player.duration());
    player.play(); // from the start again
    EXPECT_EQ(player.time(), 0);
    player.pause();
}

TEST(DesktopAnimationPlayer, LoopsAfterHoldingTheLastPose) {
    AnimationPlayer player;
    player.setLooping(true);
    player.setAnimation(ten());
    player.advance(player.duration());
    EXPECT_DOUBLE_EQ(player.time(), player.duration());
    player.advance(AnimationPlayer::kLoopPause / 2); // still holding
    EXPECT_DOUBLE_EQ(player.time(), player.duration());
    player.advance(AnimationPlayer::kLoopPause / 2 + 0.1);
    EXPECT_NEAR(player.time(), 0.1, 1e-9);
}

TEST(DesktopAnimationPlayer, IgnoresNonsenseTimes) {
    AnimationPlayer player;
    player.advance(1); // no animation: nothing happens
    EXPECT_EQ(player.time(), 0);
    player.setAnimation(ten());
    player.advance(-1);
    player.advance(std::nan(""));
    EXPECT_EQ(player.time(), 0);
    player.seek(std::nan(""));
    EXPECT_EQ(player.time(), 0);
    player.seek(0.3);
    EXPECT_DOUBLE_EQ(player.time(), 0.3);
}

} // namespace
} // namespace hc

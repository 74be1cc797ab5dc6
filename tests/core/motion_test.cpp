// One decision about user text (core/notation/motion.h): a code is a pose, FRAME:CODE text an
// animation; errors keep their position; a still picture of an animation; and which letter of
// a fingerspelled word is being signed at a time (Spelling::letterAt).

#include "motion.h"

#include "animation_text.h"
#include "fingerspelling.h"

#include <gtest/gtest.h>

#include <string>

namespace hc {
namespace {

PoseVector poseOf(std::string_view code) {
    auto pose = parseCode(code);
    EXPECT_TRUE(pose.ok()) << code;
    return pose.ok() ? *pose : neutralPose();
}

Animation animationOf(std::string_view text) {
    auto a = parseAnimation(text);
    EXPECT_TRUE(a.ok()) << text;
    return a.ok() ? std::move(a).value() : Animation{};
}

TEST(ParseMotion, ACodeIsAPose) {
    auto m = parseMotion("a4b3c3DhLm4n9o6pq5r9s6T");
    ASSERT_TRUE(m.ok()) << m.error().describe();
    EXPECT_FALSE(m->isAnimation());
    EXPECT_EQ(m->pose(), poseOf("a4b3c3DhLm4n9o6pq5r9s6T"));
    EXPECT_EQ(m->still(), m->pose());
}

TEST(ParseMotion, UiTextIgnoresWhiteSpaceInACodeButFileTextDoesNot) {
    auto ui = parseMotion("a4 b3");
    ASSERT_TRUE(ui.ok());
    EXPECT_EQ(ui->pose(), poseOf("a4b3"));
    MotionOptions file;
    file.ignoreWhitespace = false;
    auto stored = parseMotion("a4 b3", file);
    ASSERT_FALSE(stored.ok());
    EXPECT_EQ(stored.error().column, 3);
}

TEST(ParseMotion, AnAslReferenceUsesTheBuiltInTable) {
    auto m = parseMotion("0B0");
    ASSERT_TRUE(m.ok()) << m.error().describe();
    EXPECT_NE(m->pose(), neutralPose());
}

TEST(ParseMotion, FrameCodeTextIsAnAnimation) {
    auto m = parseMotion("0:a 10:a5 20:A");
    ASSERT_TRUE(m.ok()) << m.error().describe();
    ASSERT_TRUE(m->isAnimation());
    ASSERT_EQ(m->animation().size(), 3u);
    EXPECT_EQ(m->animation().keys()[1].pose, poseOf("a5"));
    EXPECT_EQ(m->still(), poseOf("a5")); // the key furthest from the first
}

TEST(ParseMotion, EmptyTextIsTheNeutralPose) {
    auto m = parseMotion("");
    ASSERT_TRUE(m.ok());
    EXPECT_FALSE(m->isAnimation());
    EXPECT_EQ(m->pose(), neutralPose());
}

TEST(ParseMotion, OneLineErrorsHaveOnlyTheColumn) {
    auto code = parseMotion("a4!");
    ASSERT_FALSE(code.ok());
    EXPECT_EQ(code.error().line, 0);
    EXPECT_EQ(code.error().column, 3);
    EXPECT_EQ(code.error().describe(), "column 3: unexpected '!'");

    auto animation = parseMotion("0:a 10:b!");
    ASSERT_FALSE(animation.ok());
    EXPECT_EQ(animation.error().line, 0);
    EXPECT_EQ(animation.error().column, 9);
    EXPECT_EQ(animation.error().describe(), "column 9: unexpected '!'");
}

TEST(ParseMotion, MultiLineErrorsKeepTheLine) {
    auto m = parseMotion("# fps=30\n0:a\n10:b\n5:c");
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().line, 4);
    EXPECT_EQ(m.error().column, 1);
    EXPECT_EQ(m.error().describe(), "line 4, column 1: frames must ascend (5 after 10)");
}

TEST(IsAnimationText, IsDecidedByTheFrameColon) {
    EXPECT_TRUE(isAnimationText("0:a"));
    EXPECT_TRUE(isAnimationText("# fps=30\n0:a"));
    EXPECT_FALSE(isAnimationText("a4b3"));
    EXPECT_FALSE(isAnimationText("0B0"));
    EXPECT_FALSE(isAnimationText(""));
}

TEST(RepresentativePose, IsTheKeyFurthestFromTheFirst) {
    EXPECT_EQ(representativePose(animationOf("0:a 10:a3 20:a9 30:a2")), poseOf("a9"));
    // Distance counts every DOF: b2c2 (4 steps) beats a3 (3 steps).
    EXPECT_EQ(representativePose(animationOf("0: 10:a3 20:b2c2")), poseOf("b2c2"));
}

TEST(RepresentativePose, TakesTheFirstOfEqualDistances) {
    EXPECT_EQ(representativePose(animationOf("0:a 10:a4 20:A2 30:a4")), poseOf("a4"));
    EXPECT_EQ(representativePose(animationOf("0: 10:b3 20:c3")), poseOf("b3"));
}

TEST(RepresentativePose, IsTheOnlyKeyOfAStillAnimationAndNeutralForNone) {
    EXPECT_EQ(representativePose(animationOf("5:a7")), poseOf("a7"));
    EXPECT_EQ(representativePose(animationOf("0:a 10:a")), poseOf("a"));
    EXPECT_EQ(representativePose(Animation{}), neutralPose());
}

class LetterAt : public ::testing::Test {
protected:
    void SetUp() override {
        auto s = fingerspell("CAB", builtinLetterProvider());
        ASSERT_TRUE(s.ok()) << s.error().describe();
        spelling = std::move(s).value();
        ASSERT_EQ(spelling.letters.size(), 3u);
    }
    double seconds(double frame) const { return frame / spelling.animation.fps(); }
    Spelling spelling;
};

TEST_F(LetterAt, IsNoneBeforeTheFirstShapeIsReached) {
    EXPECT_EQ(spelling.letterAt(0), -1);
    EXPECT_EQ(spelling.letterAt(seconds(spelling.letters[0].firstFrame - 1)), -1);
    EXPECT_EQ(spelling.letterAt(-1), -1);
}

TEST_F(LetterAt, IsTheLetterThroughoutItsHoldAndTheFollowingTransition) {
    for (std::size_t i = 0; i < spelling.letters.size(); ++i) {
        const SpelledLetter& l = spelling.letters[i];
        EXPECT_EQ(spelling.letterAt(seconds(l.firstFrame)), int(i)) << l.name;
        EXPECT_EQ(spelling.letterAt(seconds((l.firstFrame + l.lastFrame) / 2.0)), int(i)) << l.name;
        EXPECT_EQ(spelling.letterAt(seconds(l.lastFrame)), int(i)) << l.name;
    }
    // Between B's hold and C's arrival the hand is still "on" the previous letter.
    EXPECT_EQ(spelling.letterAt(seconds(spelling.letters[1].firstFrame - 1)), 0);
    EXPECT_EQ(spelling.letters[2].name, "B");
}

TEST_F(LetterAt, IsTheLastLetterAtAndAfterTheEndOfTheWord) {
    const double end = spelling.animation.lastFrame();
    EXPECT_EQ(spelling.letterAt(seconds(end)), 2);
    EXPECT_EQ(spelling.letterAt(seconds(end) + 10), 2);
}

TEST(LetterAtEmpty, IsNoneForASpellingWithoutLetters) {
    EXPECT_EQ(Spelling{}.letterAt(1.0), -1);
}

} // namespace
} // namespace hc

// Keyboard authoring without a window (app/session/authoring.h, posecommands.h): hotkeys step
// the pose in the active profile, codes execute from neutral or add to the pose, the undo
// stack takes back every pose change whatever caused it, same-letter runs merge, and the fine
// profile keeps the code exact.
#include "gui_fixture.h"

#include "authoring.h"
#include "posecommands.h"
#include "session.h"

#include <QUndoStack>

namespace hc {
namespace {

constexpr const char* kVictoryRaw =
    "SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahL";
constexpr const char* kVictory = "a4b3c3DhLm4n9o6pq5r9s6T";

using test::poseOf;

class AuthoringTest : public ::testing::Test {
protected:
    AuthoringTest() {
        test::guiApp();
        m_session = std::make_unique<Session>();
        m_authoring = std::make_unique<Authoring>(m_session.get());
    }
    void type(const char* keys) {
        for (const char* k = keys; *k; ++k)
            ASSERT_TRUE(m_authoring->keystroke(*k)) << *k;
    }
    QUndoStack* stack() const { return m_authoring->undoStack(); }

    std::unique_ptr<Session> m_session;
    std::unique_ptr<Authoring> m_authoring;
};

TEST_F(AuthoringTest, VictoryKeystrokesCompactToThePapersCode) {
    type(kVictoryRaw);
    EXPECT_EQ(m_authoring->compactCode(), QString::fromLatin1(kVictory));
    EXPECT_EQ(m_session->pose(), poseOf(kVictory));
    EXPECT_EQ(m_authoring->rawText(), QString::fromLatin1(kVictoryRaw));
    const auto compacted = m_authoring->compactText(QString::fromLatin1(kVictoryRaw));
    ASSERT_TRUE(compacted);
    EXPECT_EQ(*compacted, QString::fromLatin1(kVictory));
}

TEST_F(AuthoringTest, CapitalTakesTheStepBack) {
    type("eee");
    type("EEE");
    EXPECT_EQ(m_session->pose(), neutralPose());
}

TEST_F(AuthoringTest, KeystrokeAtTheStepLimitIsRefusedWithAMessage) {
    PoseVector p{};
    p[0] = kMaxSteps;
    m_session->setPose(p);
    EXPECT_FALSE(m_authoring->keystroke('a'));
    EXPECT_EQ(m_session->pose(), p);
    EXPECT_TRUE(m_authoring->error().contains(QStringLiteral("limit")));
    EXPECT_FALSE(m_authoring->keystroke('1'));
    EXPECT_TRUE(m_authoring->keystroke('A'));
    EXPECT_TRUE(m_authoring->error().isEmpty());
}

TEST_F(AuthoringTest, KeystrokeDuringAnAnimationContinuesFromTheFrameShown) {
    ASSERT_TRUE(m_session->applyText(QStringLiteral("0:a2 1:a6")));
    ASSERT_TRUE(m_session->hasAnimation());
    m_session->pause();
    m_session->seek(1.0);
    ASSERT_TRUE(m_authoring->keystroke('b'));
    EXPECT_FALSE(m_session->hasAnimation());
    EXPECT_EQ(m_session->pose(), poseOf("a6b"));
}

TEST_F(AuthoringTest, RunOfOneLetterIsOneUndoStepNamedAfterIt) {
    type("eeee");
    EXPECT_EQ(stack()->count(), 1);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("'e' \u00d74"));
    type("f");
    EXPECT_EQ(stack()->count(), 2);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("'f'"));

    stack()->undo();
    EXPECT_EQ(m_session->pose(), poseOf("e4"));
    stack()->undo();
    EXPECT_EQ(m_session->pose(), neutralPose());
    stack()->redo();
    EXPECT_EQ(m_session->pose(), poseOf("e4"));
    stack()->redo();
    EXPECT_EQ(m_session->pose(), poseOf("e4f"));
}

TEST_F(AuthoringTest, LetterAndItsCapitalAreSeparateSteps) {
    type("eeE");
    EXPECT_EQ(stack()->count(), 2);
    stack()->undo();
    EXPECT_EQ(m_session->pose(), poseOf("e2"));
}

TEST_F(AuthoringTest, ExecuteStartsFromNeutralAndAddStartsFromThePose) {
    type("ee");
    ASSERT_TRUE(m_authoring->executeCode(QStringLiteral("a3 b")));
    EXPECT_EQ(m_session->pose(), poseOf("a3b"));
    EXPECT_EQ(stack()->undoText(), QStringLiteral("execute a3b"));
    ASSERT_TRUE(m_authoring->addCode(QStringLiteral("a2c")));
    EXPECT_EQ(m_session->pose(), poseOf("a5bc"));
    EXPECT_EQ(stack()->undoText(), QStringLiteral("add a2c"));

    stack()->undo();
    EXPECT_EQ(m_session->pose(), poseOf("a3b"));
    stack()->undo();
    EXPECT_EQ(m_session->pose(), poseOf("e2"));
}

TEST_F(AuthoringTest, ExecuteAslPosesTheNamedShape) {
    ASSERT_TRUE(m_authoring->executeAsl(QStringLiteral("B")));
    const auto b = builtinAslResolver()("B");
    ASSERT_TRUE(b);
    EXPECT_EQ(m_session->pose(), *b);
    EXPECT_FALSE(m_authoring->executeAsl(QStringLiteral("NoSuchShape")));
    EXPECT_EQ(m_session->pose(), *b);
    EXPECT_FALSE(m_authoring->error().isEmpty());
}

TEST_F(AuthoringTest, BadCodeKeepsThePoseAndNamesTheColumn) {
    type("ab");
    EXPECT_FALSE(m_authoring->executeCode(QStringLiteral("a3!b")));
    EXPECT_EQ(m_session->pose(), poseOf("ab"));
    EXPECT_TRUE(m_authoring->error().startsWith(QStringLiteral("column 3")))
        << m_authoring->error().toStdString();
    EXPECT_FALSE(m_authoring->addCode(QStringLiteral("a999")));
    EXPECT_EQ(m_session->pose(), poseOf("ab"));
}

TEST_F(AuthoringTest, ResetIsUndoableAndClearsTheKeystrokes) {
    type("abc");
    m_authoring->reset();
    EXPECT_EQ(m_session->pose(), neutralPose());
    EXPECT_TRUE(m_authoring->rawText().isEmpty());
    stack()->undo();
    EXPECT_EQ(m_session->pose(), poseOf("abc"));
}

TEST_F(AuthoringTest, EveryPoseChangeOfTheSessionIsRecorded) {
    // given: a change made elsewhere (the code field of the window)
    ASSERT_TRUE(m_session->applyText(QStringLiteral("a4b3")));
    type("c");
    EXPECT_EQ(stack()->count(), 2);
    stack()->undo();
    stack()->undo();
    EXPECT_EQ(m_session->pose(), neutralPose());
    // A change that changes nothing leaves no step.
    m_session->reset();
    EXPECT_EQ(stack()->index(), 0);
}

TEST_F(AuthoringTest, FineProfileKeepsTheCodeExactAndStepsFiner) {
    type("e"); // 10 degrees
    ASSERT_TRUE(m_authoring->toggleProfile());
    EXPECT_TRUE(m_authoring->isFine());
    EXPECT_EQ(m_authoring->compactCode(), QStringLiteral("e5")); // 5 x 2 degrees
    EXPECT_DOUBLE_EQ(m_session->angles()[4], 10.0);
    type("e"); // 12 degrees: between two paper steps
    EXPECT_DOUBLE_EQ(m_session->angles()[4], 12.0);
    type("eeee"); // 20 degrees
    ASSERT_TRUE(m_authoring->toggleProfile());
    EXPECT_FALSE(m_authoring->isFine());
    EXPECT_EQ(m_authoring->compactCode(), QStringLiteral("e2"));
    EXPECT_TRUE(m_authoring->notice().isEmpty());
    // Undo goes back to the fine profile, with its steps.
    stack()->undo();
    EXPECT_TRUE(m_authoring->isFine());
    EXPECT_EQ(m_authoring->compactCode(), QStringLiteral("e10"));
}

TEST_F(AuthoringTest, FineToPaperRoundsAndSaysWhich) {
    ASSERT_TRUE(m_authoring->toggleProfile());
    type("e"); // 2 degrees
    ASSERT_TRUE(m_authoring->toggleProfile());
    EXPECT_FALSE(m_authoring->notice().isEmpty());
}

TEST(ElideDescription, CutsLongCodesWithAnEllipsis) {
    EXPECT_EQ(elideDescription(QStringLiteral("execute a4b3c3DhLm4n9o6pq5r9s6T"), 16),
              QStringLiteral("execute a4b3c3D\u2026"));
    EXPECT_EQ(elideDescription(QStringLiteral("'e'")), QStringLiteral("'e'"));
}

} // namespace
} // namespace hc

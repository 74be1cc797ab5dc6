// The session model without a window: codes pose the hand, errors keep the pose and carry
// their column, animations play and stop (driven by AnimationPlayer::advance, no timers),
// spelling moves its caption with time, library entries pose or play, and every pose change
// goes through changePose (no OpenGL, no widgets).
#include "gui_fixture.h"

#include "session.h"

#include "animation_text.h"

#include <QFile>
#include <QTemporaryDir>

#include <memory>

namespace hc {
namespace {

PoseVector poseOf(const char* code) {
    auto p = parseCode(code);
    EXPECT_TRUE(p) << code;
    return p ? *p : PoseVector{};
}

void expectAnglesNear(const JointAngles& a, const JointAngles& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i], b[i], 1e-9) << "DOF " << i;
}

// The process's one application exists before the session (a QCoreApplication would do).
struct ApplicationFirst {
    ApplicationFirst() { test::guiApp(); }
};

class SessionTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("lib.sqlite")).toStdString();
    }
    // Writes a library file holding only `entries`, then opens it in the session.
    void openLibraryWith(const std::vector<db::Entry>& entries) {
        {
            db::OpenOptions empty;
            empty.seed = false;
            auto lib = db::Library::open(m_path, empty);
            ASSERT_TRUE(lib) << lib.error().describe();
            for (const db::Entry& e : entries)
                ASSERT_TRUE((*lib)->save(e)) << e.name;
        }
        const Status s = m_session.openLibrary(m_path);
        ASSERT_TRUE(s) << s.error().describe();
    }

    ApplicationFirst m_application;
    QTemporaryDir m_dir;
    std::string m_path;
    Session m_session;
};

TEST_F(SessionTest, TypedCodePosesTheHand) {
    ASSERT_TRUE(m_session.applyText(QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T")));
    EXPECT_EQ(m_session.pose(), poseOf("a4b3c3DhLm4n9o6pq5r9s6T"));
    expectAnglesNear(m_session.angles(), toAngles(m_session.pose(), paperProfile()));
    EXPECT_EQ(m_session.shownPose(), m_session.pose());
    EXPECT_FALSE(m_session.error());
    EXPECT_FALSE(m_session.hasAnimation());
    EXPECT_EQ(m_session.inputText(SessionInput::Code), QStringLiteral("a4b3c3DhLm4n9o6pq5r9s6T"));

    // White space typed in the field is ignored; ASL references use the built-in table.
    ASSERT_TRUE(m_session.applyText(QStringLiteral(" a3 b2 ")));
    EXPECT_EQ(m_session.pose(), poseOf("a3b2"));
    ASSERT_TRUE(m_session.applyText(QStringLiteral("0B0")));
    EXPECT_EQ(m_session.pose(), *builtinAslResolver()("B"));
}

TEST_F(SessionTest, BadCodeKeepsThePoseAndSetsTheErrorWithItsColumn) {
    ASSERT_TRUE(m_session.applyText(QStringLiteral("a3")));
    const PoseVector before = m_session.pose();
    int errorSignals = 0;
    QObject::connect(&m_session, &Session::errorChanged, [&] { ++errorSignals; });

    // when: a code with a bad character at column 3
    EXPECT_FALSE(m_session.applyText(QStringLiteral("a3!b")));
    // then: the pose stays, the error names the column and belongs to the code input
    EXPECT_EQ(m_session.pose(), before);
    ASSERT_TRUE(m_session.error());
    EXPECT_EQ(m_session.error()->column, 3);
    EXPECT_EQ(m_session.error()->line, 0);
    EXPECT_EQ(m_session.errorInput(), SessionInput::Code);
    EXPECT_EQ(m_session.errorIndex(), 2);
    EXPECT_TRUE(m_session.errorMessage(SessionInput::Code).startsWith(QStringLiteral("column 3: ")))
        << m_session.errorMessage(SessionInput::Code).toStdString();
    EXPECT_TRUE(m_session.errorMessage(SessionInput::Spell).isEmpty());
    EXPECT_EQ(m_session.inputText(SessionInput::Code), QStringLiteral("a3!b")); // kept to fix
    EXPECT_EQ(errorSignals, 1);

    // A bad key of one-line animation text: the column within the text, no line.
    EXPECT_FALSE(m_session.applyText(QStringLiteral("0:a3 10:a!")));
    EXPECT_EQ(m_session.pose(), before);
    EXPECT_FALSE(m_session.hasAnimation());
    ASSERT_TRUE(m_session.error());
    EXPECT_EQ(m_session.error()->column, 10);
    EXPECT_EQ(m_session.error()->line, 0);

    // The next success clears the error.
    ASSERT_TRUE(m_session.applyText(QStringLiteral("b")));
    EXPECT_FALSE(m_session.error());
    EXPECT_EQ(errorSignals, 3);
}

TEST_F(SessionTest, AnimationTextPlaysAndStopsAtTheEnd) {
    const QString text = QStringLiteral("0:a 30:a5");
    int animationSignals = 0;
    std::vector<bool> playing;
    QObject::connect(&m_session, &Session::animationChanged, [&] { ++animationSignals; });
    QObject::connect(&m_session, &Session::playingChanged, [&](bool on) { playing.push_back(on); });

    ASSERT_TRUE(m_session.applyText(text));
    EXPECT_TRUE(m_session.hasAnimation());
    EXPECT_TRUE(m_session.isPlaying());
    EXPECT_EQ(animationSignals, 1);
    EXPECT_EQ(playing, std::vector<bool>{true});
    const Animation expected = *parseAnimation("0:a 30:a5");
    EXPECT_DOUBLE_EQ(m_session.duration(), expected.duration());

    // when: half the animation has passed (no real time: the player is driven)
    m_session.setLooping(false);
    m_session.player()->advance(expected.duration() / 2);
    // then: the in-between angles are shown, unrounded, at that time
    EXPECT_DOUBLE_EQ(m_session.time(), expected.duration() / 2);
    expectAnglesNear(m_session.angles(),
                     expected.sampleAtTime(expected.duration() / 2, paperProfile()));
    EXPECT_EQ(m_session.pose(), neutralPose()); // an animation is not a pose change

    // when: past the end, not looping: it stops on the last key
    m_session.player()->advance(expected.duration());
    EXPECT_FALSE(m_session.isPlaying());
    EXPECT_EQ(playing, (std::vector<bool>{true, false}));
    EXPECT_EQ(m_session.shownPose(), poseOf("a5"));

    // A code afterwards drops the animation.
    ASSERT_TRUE(m_session.applyText(QStringLiteral("b2")));
    EXPECT_FALSE(m_session.hasAnimation());
    EXPECT_EQ(animationSignals, 2);
    EXPECT_EQ(m_session.shownPose(), poseOf("b2"));
}

TEST_F(SessionTest, SpellingAWordMovesTheCurrentLetterWithTime) {
    int captionSignals = 0;
    QObject::connect(&m_session, &Session::captionChanged, [&] { ++captionSignals; });
    ASSERT_TRUE(m_session.spell(QStringLiteral("Hi"), 2.0));
    ASSERT_TRUE(m_session.spelling());
    EXPECT_EQ(m_session.spelledWord(), QStringLiteral("Hi"));
    EXPECT_TRUE(m_session.isPlaying());
    const Spelling expected = *fingerspell("Hi", builtinLetterProvider());
    EXPECT_DOUBLE_EQ(m_session.duration(), expected.animation.duration());
    ASSERT_EQ(m_session.spelling()->letters.size(), 2u);

    // At the start the hand rests: no letter yet.
    EXPECT_EQ(m_session.currentLetter(), -1);
    EXPECT_EQ(m_session.caption().word, QStringLiteral("Hi"));
    EXPECT_EQ(m_session.caption().current, -1);

    const double fps = expected.animation.fps();
    m_session.pause();
    const int before = captionSignals;
    m_session.seek(expected.letters[0].firstFrame / fps);
    EXPECT_EQ(m_session.currentLetter(), 0);
    EXPECT_EQ(m_session.caption().current, 0); // the H
    m_session.seek(expected.letters[1].firstFrame / fps);
    EXPECT_EQ(m_session.currentLetter(), 1);
    EXPECT_EQ(m_session.caption().current, 1); // the i
    EXPECT_EQ(captionSignals, before + 2);

    // A code ends the spelling; the caption empties.
    ASSERT_TRUE(m_session.applyText(QStringLiteral("a")));
    EXPECT_FALSE(m_session.spelling());
    EXPECT_TRUE(m_session.caption().word.isEmpty());
}

TEST_F(SessionTest, BadSpellingIsAnErrorOfTheSpellInput) {
    ASSERT_TRUE(m_session.applyText(QStringLiteral("a2")));
    EXPECT_FALSE(m_session.spell(QStringLiteral("ab!")));
    ASSERT_TRUE(m_session.error());
    EXPECT_EQ(m_session.errorInput(), SessionInput::Spell);
    EXPECT_EQ(m_session.error()->column, 3);
    EXPECT_TRUE(m_session.errorMessage(SessionInput::Code).isEmpty());
    EXPECT_FALSE(m_session.hasAnimation());
    EXPECT_EQ(m_session.pose(), poseOf("a2"));

    m_session.clearError(SessionInput::Code); // not its error: stays
    EXPECT_TRUE(m_session.error());
    m_session.clearError(SessionInput::Spell);
    EXPECT_FALSE(m_session.error());
}

TEST_F(SessionTest, EntriesOfATemporaryLibraryPoseOrPlay) {
    db::Entry still;
    still.name = "Mine";
    still.code = "a7b2";
    db::Entry moving;
    moving.name = "Wave";
    moving.code = "0:u 15:U 30:u";
    openLibraryWith({still, moving});
    EXPECT_EQ(m_session.libraryPath(), QString::fromStdString(m_path));
    EXPECT_FALSE(m_session.libraryIsFallback());

    ASSERT_TRUE(m_session.showEntry(still));
    EXPECT_EQ(m_session.pose(), poseOf("a7b2"));
    EXPECT_EQ(m_session.inputText(SessionInput::Code), QStringLiteral("a7b2"));
    EXPECT_FALSE(m_session.hasAnimation());

    ASSERT_TRUE(m_session.showEntry(moving));
    EXPECT_TRUE(m_session.isPlaying());
    EXPECT_DOUBLE_EQ(m_session.duration(), parseAnimation(moving.code)->duration());
    EXPECT_EQ(m_session.pose(), poseOf("a7b2"));

    // Typed references resolve through the library.
    ASSERT_TRUE(m_session.applyText(QStringLiteral("0Mine0 c")));
    EXPECT_EQ(m_session.pose(), poseOf("a7b2c"));

    // A stored code that does not parse is an error, the pose stays.
    db::Entry broken;
    broken.name = "Broken";
    broken.code = "a!";
    EXPECT_FALSE(m_session.showEntry(broken));
    ASSERT_TRUE(m_session.error());
    EXPECT_EQ(m_session.error()->column, 2);
    EXPECT_EQ(m_session.pose(), poseOf("a7b2c"));
}

TEST_F(SessionTest, UnreadableLibraryFallsBackToTheBuiltinShapes) {
    {
        QFile f(QString::fromStdString(m_path));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(4096, 'x'));
    }
    EXPECT_FALSE(m_session.openLibrary(m_path));
    EXPECT_TRUE(m_session.libraryIsFallback());
    EXPECT_TRUE(m_session.libraryError());
    EXPECT_TRUE(m_session.libraryPath().isEmpty());
    ASSERT_TRUE(m_session.library());
    EXPECT_TRUE(m_session.applyText(QStringLiteral("0B0")));
}

TEST_F(SessionTest, ChangePoseIsThePathOfEveryPoseChange) {
    openLibraryWith({});
    db::Entry still;
    still.name = "Mine";
    still.code = "a7b2";
    std::vector<QString> steps;
    QObject::connect(&m_session, &Session::poseChanged,
                     [&](const PoseVector& pose, const QString& description) {
                         EXPECT_EQ(pose, m_session.pose());
                         steps.push_back(description);
                     });
    // Each operation: whether it changes the pose; the pose may change only with a signal.
    const std::vector<std::pair<const char*, std::function<void()>>> operations = {
        {"code", [&] { EXPECT_TRUE(m_session.applyText(QStringLiteral("a3"))); }},
        {"bad code", [&] { EXPECT_FALSE(m_session.applyText(QStringLiteral("a3!"))); }},
        {"animation", [&] { EXPECT_TRUE(m_session.applyText(QStringLiteral("0:a 10:b"))); }},
        {"spell", [&] { EXPECT_TRUE(m_session.spell(QStringLiteral("ab"))); }},
        {"entry", [&] { EXPECT_TRUE(m_session.showEntry(still)); }},
        {"setPose", [&] { m_session.setPose(poseOf("c4")); }},
        {"changePose", [&] { m_session.changePose(poseOf("d2"), QStringLiteral("Mine")); }},
        {"reset", [&] { m_session.reset(); }},
    };
    const std::vector<int> expectedSignals = {1, 0, 0, 0, 1, 1, 1, 1};
    for (std::size_t i = 0; i < operations.size(); ++i) {
        const std::size_t before = steps.size();
        const PoseVector pose = m_session.pose();
        operations[i].second();
        EXPECT_EQ(int(steps.size() - before), expectedSignals[i]) << operations[i].first;
        if (expectedSignals[i] == 0) {
            EXPECT_EQ(m_session.pose(), pose) << operations[i].first;
        }
    }
    EXPECT_EQ(m_session.pose(), neutralPose());
    for (const QString& d : steps)
        EXPECT_FALSE(d.isEmpty());
    ASSERT_EQ(steps.size(), 5u);
    EXPECT_EQ(steps[3], QStringLiteral("Mine"));
}

} // namespace
} // namespace hc

// The lesson API as a lesson author uses it: steps, questions and their grading, seeded
// picks, the header, and argument errors that name the function.
#include "lesson_harness.h"

#include "grading.h"
#include "lesson_files.h"
#include "lesson_run.h"

#include "code.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace hc::scripting {
namespace {

using testing::FakeHost;
using testing::runLesson;
using testing::said;

TEST(LessonApi, EveryDisplayCallIsOneStepInOrder) {
    FakeHost host;
    const testing::Outcome o =
        runLesson("view('side') hand('left') say('hi') show('A', 'the letter A') spell('cab', 3)\n"
                  "play('J', 0.5) wait(1.5)",
                  host);
    ASSERT_EQ(o.end.kind, StepKind::Finished) << o.end.error.message;
    ASSERT_EQ(o.steps.size(), 7u);
    EXPECT_EQ(o.steps[0].kind, StepKind::View);
    EXPECT_EQ(o.steps[0].text, "side");
    EXPECT_EQ(o.steps[1].text, "left");
    EXPECT_EQ(o.steps[3].kind, StepKind::Show);
    EXPECT_EQ(o.steps[3].subject, "A");
    EXPECT_EQ(o.steps[3].code, compact(*parseCode("0A0")));
    EXPECT_EQ(o.steps[3].text, "the letter A");
    EXPECT_EQ(o.steps[4].kind, StepKind::Spell);
    EXPECT_TRUE(o.steps[4].motion.isAnimation());
    EXPECT_DOUBLE_EQ(o.steps[4].lettersPerSecond, 3.0);
    // The spelling as a front end plays it: its letters' places, the hand relaxed at both
    // ends, the seconds of that very animation.
    ASSERT_EQ(o.steps[4].letters.size(), 3u);
    EXPECT_EQ(o.steps[4].letters[1].name, "A");
    EXPECT_EQ(o.steps[4].motion.animation().keys().front().pose, relaxedRestPose());
    EXPECT_EQ(o.steps[4].motion.animation().keys().back().pose, relaxedRestPose());
    EXPECT_DOUBLE_EQ(o.steps[4].seconds, o.steps[4].motion.animation().duration());
    EXPECT_EQ(o.steps[5].kind, StepKind::Play);
    EXPECT_DOUBLE_EQ(o.steps[5].seconds, 20.0 / 30.0 / 0.5);
    EXPECT_DOUBLE_EQ(o.steps[6].seconds, 1.5);
}

TEST(LessonApi, AskReturnsWhetherTheAnswerWasRightSoTheScriptBranches) {
    const std::string script = "local ok, given = ask('Which letter?', 'Thumbs Up')\n"
                               "say(ok and 'right' or ('wrong: ' .. given))";
    FakeHost host;
    EXPECT_EQ(said(runLesson(script, host, {"  thumbs UP "})), std::vector<std::string>{"right"});
    EXPECT_EQ(said(runLesson(script, host, {"thumbs down"})),
              std::vector<std::string>{"wrong: thumbs down"});
    const testing::Outcome skipped = runLesson(script, host);
    ASSERT_EQ(skipped.grades.size(), 1u);
    EXPECT_TRUE(skipped.grades[0].skipped);
    EXPECT_FALSE(skipped.grades[0].ok);
    EXPECT_EQ(skipped.grades[0].expected, "Thumbs Up");
}

TEST(LessonApi, AskAcceptsAnyOfAListOfAnswers) {
    FakeHost host;
    const testing::Outcome o = runLesson("ask('How many?', {'7', 'seven'})", host, {"Seven"});
    ASSERT_EQ(o.grades.size(), 1u);
    EXPECT_TRUE(o.grades[0].ok);
    EXPECT_EQ(o.grades[0].expected, "7");
}

TEST(LessonApi, ChooseAcceptsTheChoiceOrItsNumber) {
    const std::string script = "local ok, choice = choose('Which?', {'A', 'S', 'T'}, 'S')\n"
                               "say(tostring(ok) .. ' ' .. choice)";
    FakeHost host;
    EXPECT_EQ(said(runLesson(script, host, {"2"})), std::vector<std::string>{"true S"});
    EXPECT_EQ(said(runLesson(script, host, {"s"})), std::vector<std::string>{"true s"});
    EXPECT_EQ(said(runLesson(script, host, {"3"})), std::vector<std::string>{"false T"});
    const testing::Outcome o = runLesson(script, host);
    ASSERT_EQ(o.steps.front().choices, (std::vector<std::string>{"A", "S", "T"}));
    EXPECT_EQ(o.grades.at(0).expected, "S");
}

TEST(LessonApi, ReproduceGradesByJointDistanceAndNamesTheFurthestJoint) {
    const std::string script = "local ok, mm, hint = reproduce('e9f9', 'bend the index')\n"
                               "say(tostring(ok) .. ' ' .. hint)";
    FakeHost host;
    const testing::Outcome exact = runLesson(script, host, {"f9e9"});
    EXPECT_EQ(said(exact), std::vector<std::string>{"true "});
    EXPECT_DOUBLE_EQ(exact.grades.at(0).distanceMm, 0.0);
    const testing::Outcome flat = runLesson(script, host, {""});
    ASSERT_EQ(flat.grades.size(), 1u);
    EXPECT_FALSE(flat.grades[0].ok);
    EXPECT_EQ(flat.grades[0].expected, "e9f9");
    EXPECT_NE(flat.grades[0].hint.find("index tip is "), std::string::npos) << flat.grades[0].hint;
    EXPECT_GT(flat.grades[0].distanceMm, 30.0);
    const testing::Outcome notCode = runLesson(script, host, {"e9!"});
    EXPECT_NE(notCode.grades.at(0).hint.find("not a code"), std::string::npos);
}

TEST(LessonApi, ReproduceWithinToleranceIsRight) {
    FakeHost host;
    // one step of the index's last bend moves its tip less than the default 15 mm
    const testing::Outcome o = runLesson("reproduce('e9f9')", host, {"e9f9g"});
    EXPECT_TRUE(o.grades.at(0).ok);
    EXPECT_GT(o.grades[0].distanceMm, 0.0);
    const testing::Outcome strict = runLesson("reproduce('e9f9', '', 1)", host, {"e9f9g"});
    EXPECT_FALSE(strict.grades.at(0).ok);
}

TEST(LessonApi, FrontEndCanAnswerReproduceWithAPose) {
    FakeHost host;
    auto run = LessonRun::load("local ok = reproduce('B') say(tostring(ok))", "l.lua", host);
    ASSERT_TRUE(run);
    ASSERT_EQ((*run)->next().kind, StepKind::Reproduce);
    const std::optional<Grade> g = (*run)->reproduced(*parseCode("0B0"));
    ASSERT_TRUE(g);
    EXPECT_TRUE(g->ok);
    EXPECT_EQ((*run)->next().text, "true");
    EXPECT_EQ((*run)->questionsOk(), 1);
}

TEST(LessonApi, PickWithTheSameSeedRepeats) {
    const std::string script = "say(table.concat(pick('fingerspelling', 3), ','))\n"
                               "say(table.concat(shuffle({1, 2, 3, 4, 5, 6, 7, 8}), ','))\n"
                               "say(tostring(math.random(1000000)))";
    FakeHost host;
    RunOptions a;
    a.seed = 42;
    const auto first = said(runLesson(script, host, {}, a));
    EXPECT_EQ(said(runLesson(script, host, {}, a)), first);
    RunOptions b;
    b.seed = 43;
    EXPECT_NE(said(runLesson(script, host, {}, b)), first);
    ASSERT_EQ(first.size(), 3u);
    EXPECT_EQ(first[0].size(), 5u); // three different one-letter names
}

TEST(LessonApi, PickOfOneReturnsTheItemItself) {
    FakeHost host;
    const auto out = said(runLesson("say(pick({'only'}))", host));
    EXPECT_EQ(out, std::vector<std::string>{"only"});
}

TEST(LessonApi, RecordIsAStepForTheFrontEndToStore) {
    FakeHost host;
    const testing::Outcome o = runLesson("record('CAT', true, 2.5)", host);
    ASSERT_EQ(o.steps.size(), 1u);
    EXPECT_EQ(o.steps[0].kind, StepKind::Record);
    EXPECT_EQ(o.steps[0].subject, "CAT");
    EXPECT_TRUE(o.steps[0].ok);
    EXPECT_DOUBLE_EQ(o.steps[0].lettersPerSecond, 2.5);
}

TEST(LessonApi, HeaderIsReadWithoutRunningTheLesson) {
    const auto info = readLessonInfo(
        "lesson { title = 'Numbers', level = 2, description = 'd', prerequisites = {'x', 'y'} }\n"
        "error('the interactive part must not run')",
        "n.lua");
    ASSERT_TRUE(info) << info.error().message;
    EXPECT_EQ(info->title, "Numbers");
    EXPECT_EQ(info->level, 2);
    EXPECT_EQ(info->description, "d");
    EXPECT_EQ(info->prerequisites, (std::vector<std::string>{"x", "y"}));
}

TEST(LessonApi, AScriptWithoutAHeaderCannotBeListed) {
    const auto shown = readLessonInfo("say('hello')", "n.lua");
    ASSERT_FALSE(shown);
    EXPECT_EQ(shown.error().message.rfind("n.lua:1: say before lesson", 0), 0u)
        << shown.error().message;
    EXPECT_FALSE(readLessonInfo("local x = 1", "n.lua"));
}

TEST(LessonApi, BadArgumentsNameTheFunction) {
    FakeHost host;
    struct Case {
        const char* script;
        const char* message;
    } cases[] = {
        {"spell('cat', 100)", "bad argument #2 to 'spell' (letters per second must be from 0.5 to 6)"},
        {"spell('cat', 0.25)", "bad argument #2 to 'spell'"},
        {"record('cat', true, 7)", "bad argument #3 to 'record' (letters per second must be 0"},
        {"spell('c@t')", "bad argument #1 to 'spell'"},
        {"show('no such thing!')", "bad argument #1 to 'show'"},
        {"view('under')", "bad argument #1 to 'view'"},
        {"choose('q', {'a', 'b'}, 'c')", "bad argument #3 to 'choose'"},
        {"pick('colours')", "bad argument #1 to 'pick'"},
        {"wait(-1)", "bad argument #1 to 'wait'"},
        {"lesson { level = 1 }", "a title is required"},
    };
    for (const Case& c : cases) {
        const testing::Outcome o = runLesson(c.script, host);
        ASSERT_EQ(o.end.kind, StepKind::Failed) << c.script;
        EXPECT_EQ(o.end.error.message.rfind("lesson.lua:1: ", 0), 0u) << o.end.error.message;
        EXPECT_NE(o.end.error.message.find(c.message), std::string::npos) << o.end.error.message;
    }
}

TEST(LessonApi, StepsCannotBeShownFromAScriptsOwnCoroutine) {
    FakeHost host;
    const testing::Outcome o =
        runLesson("local co = coroutine.wrap(function() say('inside') end)\nco()", host);
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_NE(o.end.error.message.find("say can only be called by the lesson itself"),
              std::string::npos)
        << o.end.error.message;
}

TEST(LessonApi, StepsMayBeShownUnderPcall) {
    FakeHost host;
    const testing::Outcome o = runLesson("pcall(say, 'a')\nsay('b')", host);
    EXPECT_EQ(o.end.kind, StepKind::Finished) << o.end.error.message;
    EXPECT_EQ(said(o), (std::vector<std::string>{"a", "b"}));
}

TEST(LessonApi, AnUnansweredQuestionIsSkippedByNext) {
    FakeHost host;
    auto run = LessonRun::load("ask('q', 'a') ask('r', 'b')", "l.lua", host);
    ASSERT_TRUE(run);
    EXPECT_EQ((*run)->next().kind, StepKind::Ask);
    EXPECT_EQ((*run)->next().text, "r");
    EXPECT_TRUE((*run)->answer("b")->ok);
    EXPECT_EQ((*run)->next().kind, StepKind::Finished);
    EXPECT_EQ((*run)->questionsAsked(), 2);
    EXPECT_EQ((*run)->questionsOk(), 1);
}

TEST(Grading, TypedAnswersIgnoreCaseAndSpaces) {
    EXPECT_TRUE(sameAnswer(" Flattened  o", "flattenedO"));
    EXPECT_FALSE(sameAnswer("flattened", "Flattened O"));
}

} // namespace
} // namespace hc::scripting

TEST(NewFile, UserLessonsSitBesideTheLibrary) {
    const char* saved = std::getenv("XDG_DATA_HOME");
    std::string restore = saved ? saved : "";
    ::setenv("XDG_DATA_HOME", "/nonexistent/xdg-data", 1); // only composed, never created
    auto lessons = hc::scripting::userLessonsDir();
    ASSERT_TRUE(lessons.ok());
    EXPECT_EQ(*lessons, "/nonexistent/xdg-data/handcode/lessons");
    if (saved)
        ::setenv("XDG_DATA_HOME", restore.c_str(), 1);
    else
        ::unsetenv("XDG_DATA_HOME");
}

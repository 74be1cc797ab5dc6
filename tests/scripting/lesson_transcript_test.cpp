// The headless transcript (scripting/lesson_transcript.h) that `lesson run` and the lesson
// editor's Check share, and luaQuote() for generated lessons.
#include "lesson_harness.h"

#include "lesson_transcript.h"

#include <gtest/gtest.h>

namespace hc::scripting {
namespace {

using testing::FakeHost;
using testing::runLesson;
using testing::said;

TEST(LessonTranscript, PrintsHeaderStepsAnswersAndScore) {
    FakeHost host;
    RunOptions options;
    options.seed = 7;
    std::vector<std::string> lines;
    const Status s = runTranscript(R"(lesson { title = "T", level = 2 }
show("A", "this is A")
local ok = ask("Which letter?", "A")
choose("Which?", {"A", "B"}, "B"))",
                                   "t.lua", host, options, {"s"},
                                   [&](const std::string& l) { lines.push_back(l); });
    ASSERT_TRUE(s.ok()) << s.error().message;
    ASSERT_EQ(lines.size(), 8u);
    EXPECT_EQ(lines[2].rfind("show: A [", 0), 0u) << lines[2];
    EXPECT_TRUE(lines[2].ends_with("] - this is A")) << lines[2];
    lines[2] = "show";
    const std::vector<std::string> expected = {"lesson: T (level 2)",
                                               "seed: 7",
                                               "show",
                                               "ask: Which letter?",
                                               "answer: \"s\" wrong, expected \"A\"",
                                               "choose: Which? [1] A [2] B",
                                               "answer: (skipped) wrong, expected \"B\"",
                                               "score: 0/2"};
    EXPECT_EQ(lines, expected);
}

TEST(LessonTranscript, AFailingLessonReturnsItsLine) {
    FakeHost host;
    std::vector<std::string> lines;
    const Status s =
        runTranscript("lesson { title = \"T\" }\nsay(\"hi\")\nspell(\"AB\", 99)\n", "bad.lua", host,
                      {}, {}, [&](const std::string& l) { lines.push_back(l); });
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().line, 3);
    EXPECT_EQ(s.error().message.rfind("bad.lua:3: bad argument #2 to 'spell'", 0), 0u)
        << s.error().message;
    EXPECT_EQ(lines.back(), "say: hi");
    // A syntax error is found at load, with its line too.
    const Status syntax = runTranscript("lesson { title = \"T\" }\n\nif then\n", "syn.lua", host,
                                        {}, {}, [](const std::string&) {});
    ASSERT_FALSE(syntax.ok());
    EXPECT_EQ(syntax.error().line, 3) << syntax.error().message;
}

TEST(LessonTranscript, LuaQuoteReadsAsWrittenAndRoundTrips) {
    EXPECT_EQ(luaQuote("Which letter is this?"), "\"Which letter is this?\"");
    EXPECT_EQ(luaQuote("a\"b\\c\nd"), "\"a\\\"b\\\\c\\nd\"");
    FakeHost host;
    const std::string tricky = "caf\xc3\xa9 \"x\" \\ \n\t\x01"
                               "9";
    const auto out = runLesson("lesson { title = \"q\" }\nsay(" + luaQuote(tricky) + ")", host);
    ASSERT_EQ(said(out).size(), 1u) << out.end.error.message;
    EXPECT_EQ(said(out)[0], tricky);
}

} // namespace
} // namespace hc::scripting

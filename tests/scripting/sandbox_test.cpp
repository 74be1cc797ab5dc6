// The sandbox stops every runaway or forbidden script with "FILE:LINE: message", and the
// runtime runs the next lesson normally afterwards.
#include "lesson_harness.h"

#include <gtest/gtest.h>

namespace hc::scripting {
namespace {

using testing::FakeHost;
using testing::runLesson;

struct Bad {
    const char* name;
    std::string source;
    int line;
    const char* message; ///< part of the message
};

// Small limits keep each case fast; the defaults stop the same scripts too (see below).
RunOptions smallLimits() {
    RunOptions o;
    o.limits.instructions = 2'000'000;
    o.limits.memoryBytes = 8u << 20;
    return o;
}

class SandboxStops : public ::testing::TestWithParam<Bad> {};

TEST_P(SandboxStops, WithFileLineMessageAndRunsTheNextLesson) {
    const Bad& bad = GetParam();
    FakeHost host;
    // given a script that misbehaves on a known line
    const testing::Outcome o = runLesson(bad.source, host, {}, smallLimits());
    // then it fails with the file, the line and the reason
    ASSERT_EQ(o.end.kind, StepKind::Failed) << bad.name;
    const std::string prefix = "lesson.lua:" + std::to_string(bad.line) + ": ";
    EXPECT_EQ(o.end.error.message.rfind(prefix, 0), 0u) << o.end.error.message;
    EXPECT_EQ(o.end.error.line, bad.line);
    EXPECT_NE(o.end.error.message.find(bad.message), std::string::npos) << o.end.error.message;
    // and the runtime still runs a good lesson
    const testing::Outcome good = runLesson("say('still here')", host, {}, smallLimits());
    EXPECT_EQ(good.end.kind, StepKind::Finished) << good.end.error.message;
    EXPECT_EQ(testing::said(good), std::vector<std::string>{"still here"});
}

INSTANTIATE_TEST_SUITE_P(
    Scripts, SandboxStops,
    ::testing::Values(
        Bad{"InfiniteLoop", "say('go')\nwhile true do end", 2, "instruction limit"},
        Bad{"LoopUnderPcall",
            "say('go')\nwhile true do pcall(function() while true do end end) end", 2,
            "instruction limit"},
        Bad{"RunawayCoroutine",
            "local co = coroutine.create(function()\n  while true do end\nend)\n"
            "print_ok = coroutine.resume(co)\n",
            2, "instruction limit"},
        Bad{"MemoryBomb", "local t = {}\nfor i = 1, 1e9 do t[i] = {i, i, i} end", 2,
            "memory limit"},
        Bad{"DeepRecursion", "local function f(n) return f(n + 1) + 1 end\nf(1)", 1, ""},
        Bad{"OsExecute", "say('x')\nos.execute('true')", 2, "global 'os'"},
        Bad{"IoOpen", "io.open('/etc/passwd')", 1, "global 'io'"},
        Bad{"RequireOfALibrary", "\nrequire('os')", 2, "module 'os' not found"},
        Bad{"RequireOfAPath", "\nrequire('/etc/passwd')", 2, "a module name is"},
        Bad{"LoadIsGone", "load('return 1')", 1, "global 'load'"},
        Bad{"DofileIsGone", "dofile('/etc/passwd')", 1, "global 'dofile'"},
        Bad{"StringDumpIsGone", "string.dump(function() end)", 1, "field 'dump'"},
        Bad{"BytecodeChunk", std::string("\x1bLua\x54\x00\x19\x93\r\n\x1a\n", 12), 1,
            "binary chunk"},
        Bad{"StringRepOfATerabyte", "say('x')\nlocal s = ('x'):rep(1 << 40)", 2, "string.rep"},
        Bad{"DoublingGsub", "local s = 'x'\nfor i = 1, 64 do s = s:gsub('.', '%0%0') end", 2,
            "string.gsub"},
        Bad{"BacktrackingPattern", "local s = ('a'):rep(100000)\nlocal i = s:find('.-.-.-.-b')", 2,
            "too slow"},
        Bad{"SyntaxError", "say('a')\nlocal = 3", 2, "near '='"},
        Bad{"RuntimeError", "say('a')\nlocal t = nil\nprint(t.x)", 3, ""},
        Bad{"ErrorWithoutPosition", "say('a')\nerror({})", 2, "table value"},
        Bad{"GarbageCollectorStop", "collectgarbage('stop')", 1, "invalid option"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Sandbox, DefaultLimitsStopAnEndlessLoop) {
    FakeHost host;
    const testing::Outcome o = runLesson("local n = 0\nwhile true do n = n + 1 end", host);
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_EQ(o.end.error.line, 2);
}

TEST(Sandbox, ErrorsCarryATraceback) {
    FakeHost host;
    const testing::Outcome o =
        runLesson("local function inner() error('boom') end\nlocal function outer() inner() "
                  "end\nouter()",
                  host);
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_EQ(o.end.error.message.rfind("lesson.lua:1: boom", 0), 0u) << o.end.error.message;
    EXPECT_NE(o.end.error.message.find("stack traceback:"), std::string::npos);
    EXPECT_NE(o.end.error.message.find("lesson.lua:2:"), std::string::npos);
}

TEST(Sandbox, LongFileNamesAreKeptWhole) {
    FakeHost host;
    const std::string name(120, 'd');
    auto run = LessonRun::load("\n\nerror('x')", name + "/lesson.lua", host);
    ASSERT_TRUE(run);
    const Step s = (*run)->next();
    ASSERT_EQ(s.kind, StepKind::Failed);
    EXPECT_EQ(s.error.message.rfind(name + "/lesson.lua:3: x", 0), 0u) << s.error.message;
}

TEST(Sandbox, SafeLibrariesStillWork) {
    FakeHost host;
    const testing::Outcome o =
        runLesson("say(string.format('%d %s %s', math.max(1, 5), ('ab'):rep(2, '-'), "
                  "('xy'):gsub('x', 'z')))\n"
                  "say(table.concat({utf8.char(72, 105)}, ''))\n"
                  "say(tostring(collectgarbage('count') > 0))\n"
                  "say(('key=value'):match('(%w+)=(%w+)') .. ('a-b'):find('-', 1, true))",
                  host);
    ASSERT_EQ(o.end.kind, StepKind::Finished) << o.end.error.message;
    EXPECT_EQ(testing::said(o), (std::vector<std::string>{"5 ab-ab zy", "Hi", "true", "key2"}));
}

} // namespace
} // namespace hc::scripting

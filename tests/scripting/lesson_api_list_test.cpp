// The list of API functions (lesson_api_list.h) is the lesson API: every global a LessonRun
// defines beyond the sandbox's own Lua globals is listed, every listed one is defined, and the
// teachers' guide and the lint configuration name them all.
#include "lesson_api_list.h"
#include "lesson_harness.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace hc::scripting {
namespace {

// A script that says the names of the global functions, sorted, space-separated.
constexpr const char* kGlobals =
    "local names = {}\n"
    "for k, v in pairs(_G) do if type(v) == 'function' then names[#names + 1] = k end end\n"
    "table.sort(names)\n"
    "return table.concat(names, ' ')\n";

std::set<std::string> words(const std::string& text) {
    std::istringstream in(text);
    return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

// The bare sandbox's global functions: the script's list comes back as the message of the
// error it raises ("globals.lua:1: NAMES").
std::set<std::string> sandboxGlobals() {
    Sandbox box({}, "globals.lua");
    EXPECT_TRUE(box.setup());
    EXPECT_TRUE(
        box.load(box.state(), std::string("error((function() ") + kGlobals + " end)(), 0)"));
    const Status s = box.call(0, 0);
    EXPECT_FALSE(s);
    const std::string prefix = "globals.lua:1: ";
    return s ? std::set<std::string>{} : words(s.error().message.substr(prefix.size()));
}

std::set<std::string> lessonGlobals() {
    testing::FakeHost host;
    const testing::Outcome o =
        testing::runLesson(std::string("say((function() ") + kGlobals + " end)())", host);
    EXPECT_EQ(o.end.kind, StepKind::Finished) << o.end.error.message;
    return o.steps.empty() ? std::set<std::string>{} : words(o.steps.front().text);
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(LessonApiList, IsExactlyTheGlobalsTheLessonApiDefines) {
    const std::set<std::string> base = sandboxGlobals();
    std::set<std::string> api;
    for (const std::string& name : lessonGlobals())
        if (!base.count(name))
            api.insert(name);
    std::set<std::string> listed;
    for (const ApiFunction& f : lessonApiFunctions()) {
        EXPECT_TRUE(listed.insert(std::string(f.name)).second) << "listed twice: " << f.name;
        EXPECT_FALSE(base.count(std::string(f.name))) << f.name << " is Lua's own";
    }
    EXPECT_EQ(api, listed);
    EXPECT_GE(listed.size(), 17u);
}

TEST(LessonApiList, EveryFunctionHasASignatureAndOneLineOfHelp) {
    for (const ApiFunction& f : lessonApiFunctions()) {
        SCOPED_TRACE(std::string(f.name));
        EXPECT_EQ(f.signature.rfind(f.name, 0), 0u);
        EXPECT_FALSE(f.help.empty());
        EXPECT_EQ(f.help.find('\n'), std::string_view::npos);
        EXPECT_LE(f.help.size(), 100u);
        EXPECT_EQ(findApiFunction(f.name), &f);
    }
    EXPECT_EQ(findApiFunction("print"), nullptr);
}

TEST(LessonApiList, TheGuideAndTheLintConfigurationNameEveryFunction) {
    const std::string guide = readFile(HANDCODE_SOURCE_DIR "/lessons/README.md");
    const std::string luacheckrc = readFile(HANDCODE_SOURCE_DIR "/lessons/.luacheckrc");
    ASSERT_FALSE(guide.empty());
    ASSERT_FALSE(luacheckrc.empty());
    for (const ApiFunction& f : lessonApiFunctions()) {
        EXPECT_NE(guide.find("`" + std::string(f.name)), std::string::npos) << f.name;
        EXPECT_NE(luacheckrc.find("\"" + std::string(f.name) + "\""), std::string::npos) << f.name;
    }
}

TEST(LessonApi, MovesTellsAnAnimationFromAPose) {
    testing::FakeHost host;
    const testing::Outcome o =
        testing::runLesson("say(tostring(moves('J')) .. ' ' .. tostring(moves('A')) .. ' ' ..\n"
                           "    tostring(moves('a1b2')) .. ' ' .. tostring(moves('0:a 10:b')))\n"
                           "moves('nonsense!')\n",
                           host);
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_EQ(testing::said(o), std::vector<std::string>{"true false false true"});
    EXPECT_NE(o.end.error.message.find("lesson.lua:3: bad argument #1 to 'moves'"),
              std::string::npos)
        << o.end.error.message;
}

} // namespace
} // namespace hc::scripting

// require(): modules of the lesson's own folder or the shipped shared folder only, text chunks
// only, loaded once per run, in the lesson's own sandbox budgets; errors at the caller's line.
#include "lesson_files.h"
#include "lesson_harness.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace hc::scripting {
namespace {

namespace fs = std::filesystem;
using testing::FakeHost;

class RequireTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_root = fs::temp_directory_path() /
                 ("handcode_require_" + std::to_string(std::random_device{}()));
        fs::create_directories(m_root / "lessons");
        fs::create_directories(m_root / "outside");
    }
    void TearDown() override { fs::remove_all(m_root); }

    void write(const fs::path& relative, const std::string& text) {
        std::ofstream(m_root / relative, std::ios::binary) << text;
    }
    std::string lessonPath() const { return (m_root / "lessons" / "lesson.lua").string(); }

    // Runs `source` as lessons/lesson.lua, its modules found in lessons/ only.
    testing::Outcome run(const std::string& source, RunOptions options = {}) {
        options.moduleDirs = std::vector<std::string>{(m_root / "lessons").string()};
        testing::Outcome out;
        auto r = LessonRun::load(source, lessonPath(), m_host, options);
        if (!r) {
            out.end.kind = StepKind::Failed;
            out.end.error = r.error();
            return out;
        }
        for (Step s = (*r)->next();; s = (*r)->next()) {
            if (s.kind == StepKind::Finished || s.kind == StepKind::Failed) {
                out.end = s;
                return out;
            }
            out.steps.push_back(s);
        }
    }
    // The message must start with the lesson's path and `line`, and contain `part`.
    void expectFailure(const testing::Outcome& o, int line, const std::string& part) {
        ASSERT_EQ(o.end.kind, StepKind::Failed);
        const std::string prefix = lessonPath() + ":" + std::to_string(line) + ": ";
        EXPECT_EQ(o.end.error.message.rfind(prefix, 0), 0u) << o.end.error.message;
        EXPECT_NE(o.end.error.message.find(part), std::string::npos) << o.end.error.message;
    }

    fs::path m_root;
    FakeHost m_host;
};

TEST_F(RequireTest, AModuleOfTheLessonsFolderSharesItsFunctions) {
    // given a module beside the lesson
    write("lessons/greet.lua", "local m = {}\nfunction m.hello(n) say('hello ' .. n) end\n"
                               "return m\n");
    // when the lesson requires it and calls it
    const auto o = run("lesson{title='t'}\nlocal g = require('greet')\ng.hello('A')\n");
    // then the module's step is the lesson's
    ASSERT_EQ(o.end.kind, StepKind::Finished) << o.end.error.message;
    EXPECT_EQ(testing::said(o), std::vector<std::string>{"hello A"});
}

TEST_F(RequireTest, EachModuleIsLoadedOncePerRun) {
    write("lessons/counted.lua", "loads = (loads or 0) + 1\nreturn {n = loads}\n");
    const auto o = run("local a = require('counted')\nlocal b = require('counted')\n"
                       "say(tostring(loads) .. ' ' .. tostring(a == b))\n");
    ASSERT_EQ(o.end.kind, StepKind::Finished) << o.end.error.message;
    EXPECT_EQ(testing::said(o), std::vector<std::string>{"1 true"});
}

TEST_F(RequireTest, AModuleReturningNothingGivesTrue) {
    write("lessons/plain.lua", "shared_value = 7\n");
    const auto o = run("say(tostring(require('plain')) .. ' ' .. shared_value)\n");
    ASSERT_EQ(o.end.kind, StepKind::Finished) << o.end.error.message;
    EXPECT_EQ(testing::said(o), std::vector<std::string>{"true 7"});
}

TEST_F(RequireTest, NothingOutsideTheAllowedFoldersIsFound) {
    // given a module in a folder that is not the lesson's
    write("outside/secret.lua", "return 'secret'\n");
    // then neither its name nor a path to it reaches it
    expectFailure(run("say('x')\nrequire('secret')\n"), 2, "module 'secret' not found");
    for (const char* name : {"../outside/secret", "outside/secret", "/etc/passwd", "..",
                             "secret.lua", "", "a b", "a\\\\b"}) {
        SCOPED_TRACE(name);
        expectFailure(run(std::string("say('x')\n\nrequire('") + name + "')\n"), 3,
                      "a module name is");
    }
}

TEST_F(RequireTest, ASymbolicLinkOutOfTheFolderIsNotFollowed) {
    write("outside/secret.lua", "return 'secret'\n");
    fs::create_symlink(m_root / "outside" / "secret.lua", m_root / "lessons" / "secret.lua");
    expectFailure(run("require('secret')\n"), 1, "not found");
}

TEST_F(RequireTest, AMissingModuleIsAnErrorAtTheCallersLine) {
    const auto o = run("lesson{title='t'}\nsay('a')\nlocal m = require('missing')\n");
    expectFailure(o, 3, "module 'missing' not found");
    EXPECT_EQ(o.end.error.line, 3);
}

TEST_F(RequireTest, ARequireCycleIsAnErrorNamingTheCycle) {
    write("lessons/first.lua", "local s = require('second')\nreturn {}\n");
    write("lessons/second.lua", "\n\nlocal f = require('first')\nreturn {}\n");
    const auto o = run("say('a')\nrequire('first')\n");
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    // the cycle is reported where it closes, in second.lua, and names every module
    const std::string where = (m_root / "lessons" / "second.lua").string() + ":3: ";
    EXPECT_EQ(o.end.error.message.rfind(where, 0), 0u) << o.end.error.message;
    EXPECT_NE(o.end.error.message.find("require cycle: first -> second -> first"),
              std::string::npos)
        << o.end.error.message;
}

TEST_F(RequireTest, AModuleRequiringItselfIsACycle) {
    write("lessons/self.lua", "require('self')\n");
    const auto o = run("require('self')\n");
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_NE(o.end.error.message.find("require cycle: self -> self"), std::string::npos)
        << o.end.error.message;
}

TEST_F(RequireTest, ABinaryChunkIsRefused) {
    write("lessons/compiled.lua", std::string("\x1bLua\x54\x00\x19\x93\r\n\x1a\nrest", 16));
    expectFailure(run("say('a')\nrequire('compiled')\n"), 2, "binary chunk");
}

TEST_F(RequireTest, AnErrorInAModuleNamesTheModulesFileAndLine) {
    write("lessons/broken.lua", "local m = {}\nfunction m.f() error('inside f') end\nreturn m\n");
    const auto o = run("local b = require('broken')\nsay('a')\nb.f()\n");
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    const std::string where = (m_root / "lessons" / "broken.lua").string() + ":2: inside f";
    EXPECT_EQ(o.end.error.message.rfind(where, 0), 0u) << o.end.error.message;
    // a syntax error names both the caller's line and the module's
    write("lessons/syntax.lua", "local = 1\n");
    expectFailure(run("say('a')\nrequire('syntax')\n"), 2, "syntax.lua:1:");
}

TEST_F(RequireTest, TheInstructionBudgetIsTheLessonsNotANewOne) {
    // given a lesson and a module that each use about 60% of the instruction budget
    write("lessons/busy.lua", "local n = 0\nfor i = 1, 30000 do n = n + i end\nreturn n\n");
    const std::string spin = "local n = 0\nfor i = 1, 30000 do n = n + i end\n";
    RunOptions options;
    options.limits.instructions = 100'000;
    // each alone stays within it
    EXPECT_EQ(run(spin, options).end.kind, StepKind::Finished);
    const auto alone = run("require('busy')\n", options);
    EXPECT_EQ(alone.end.kind, StepKind::Finished) << alone.end.error.message;
    // together they break it, inside the module
    const auto o = run(spin + "require('busy')\n", options);
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_NE(o.end.error.message.find("instruction limit"), std::string::npos)
        << o.end.error.message;
}

TEST_F(RequireTest, TheMemoryBudgetIsTheLessons) {
    write("lessons/hog.lua", "local t = {}\nfor i = 1, 1e9 do t[i] = {i} end\nreturn t\n");
    RunOptions options;
    options.limits.memoryBytes = 4u << 20;
    const auto o = run("say('a')\nlocal ok = pcall(require, 'hog')\nsay('after')\n", options);
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_NE(o.end.error.message.find("memory limit"), std::string::npos) << o.end.error.message;
}

TEST_F(RequireTest, AModuleCannotShowAnythingWhileItLoads) {
    write("lessons/eager.lua", "say('too early')\nreturn {}\n");
    const auto o = run("require('eager')\n");
    ASSERT_EQ(o.end.kind, StepKind::Failed);
    EXPECT_NE(o.end.error.message.find("say cannot be called here"), std::string::npos)
        << o.end.error.message;
}

TEST_F(RequireTest, ListsLeaveModulesOut) {
    write("lessons/lesson.lua", "lesson{title='The lesson'}\nrequire('helper')\n");
    write("lessons/helper.lua", "return {}\n");
    write("lessons/headless.lua", "say('no header')\n");
    auto files = listLessons((m_root / "lessons").string());
    ASSERT_TRUE(files) << files.error().message;
    ASSERT_EQ(files->size(), 2u); // the lesson, and the broken lesson reported as one
    std::vector<std::string> names;
    for (const LessonFile& f : *files)
        names.push_back(fs::path(f.path).filename().string());
    EXPECT_EQ(names, (std::vector<std::string>{"lesson.lua", "headless.lua"}));
    EXPECT_FALSE(files->at(1).info);
}

TEST(RequireFolders, TheLessonsFolderThenTheShippedSharedFolder) {
    const std::vector<std::string> dirs = moduleFolders("/some/where/lesson.lua");
    ASSERT_EQ(dirs.size(), 2u);
    EXPECT_EQ(dirs[0], "/some/where");
    EXPECT_EQ(dirs[1], shippedModulesDir());
    EXPECT_TRUE(fs::exists(fs::path(shippedModulesDir()) / "teach_quiz.lua"));
    EXPECT_EQ(moduleFolders("lesson.lua").front(), ".");
}

} // namespace
} // namespace hc::scripting

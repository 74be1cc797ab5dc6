#pragma once
// One run of a lesson script, driven step by step by a front end.
//
//   auto run = LessonRun::load(source, "lessons/alphabet.lua", host, options);
//   for (Step s = run->next(); s.kind != StepKind::Finished; s = run->next()) {
//       if (s.kind == StepKind::Failed) { report(s.error); break; }
//       present(s);                          // show, play, wait...
//       if (s.kind == StepKind::Ask) run->answer(typed);   // before the next next()
//   }
//
// The script runs in a coroutine: every call that shows something or waits for the student
// yields, and next() resumes it. A Qt front end calls next() from its event loop when an
// animation has finished or an answer has arrived; a headless driver simply loops. A question
// left unanswered when next() is called is skipped (graded wrong).

#include "lesson_host.h"
#include "lesson_step.h"
#include "sandbox.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace hc::scripting {

/// The header of a lesson: lesson{ title = ..., level = ..., ... }.
struct LessonInfo {
    std::string title;
    int level = 0;
    std::string description;
    std::vector<std::string> prerequisites;
};

struct RunOptions {
    SandboxLimits limits;
    std::uint64_t seed = 1; ///< seeds pick(), shuffle() and math.random: a run repeats
    /// The folders require() looks in, in order; nullopt: moduleFolders() of the lesson's file.
    std::optional<std::vector<std::string>> moduleDirs;
};

/// Where require() finds the modules of the lesson at `lessonPath`: the lesson's own folder,
/// then the shipped lessons' shared folder (lesson_files.h), nowhere else.
std::vector<std::string> moduleFolders(const std::string& lessonPath);

class LessonRun {
public:
    /// Loads a lesson (the script does not start yet). `fileName` names it in errors.
    static Result<std::unique_ptr<LessonRun>> load(std::string_view source, std::string fileName,
                                                   LessonHost& host,
                                                   const RunOptions& options = {});
    ~LessonRun();

    /// Runs the script until it shows or asks something, finishes or fails.
    Step next();
    /// The first next(): starts the lesson.
    Step start() { return next(); }
    /// The header, once the script has called lesson{...}.
    const std::optional<LessonInfo>& info() const { return m_info; }

    /// True while an Ask, Choose or Reproduce step waits for an answer.
    bool awaitingAnswer() const { return m_question.has_value(); }
    /// Answers the current question (a code for Reproduce); nullopt when none is asked.
    std::optional<Grade> answer(std::string_view text);
    /// Answers a Reproduce step with the pose the student made.
    std::optional<Grade> reproduced(const PoseVector& pose);
    /// Gives up on the current question (graded wrong).
    std::optional<Grade> skip();

    int questionsAsked() const { return m_asked; }
    int questionsOk() const { return m_ok; }

    // For the lesson API (scripting/api_*.cpp). Its C functions keep no C++ object with a
    // destructor on their own stack, because a Lua error or a yield longjmps over it: what
    // they build lives here.
    struct Question {
        StepKind kind = StepKind::Ask;
        std::vector<std::string> accepted; ///< Ask: right answers; Choose: the right choice
        std::vector<std::string> choices;
        PoseVector target{};
        double toleranceMm = 0;
    };
    static LessonRun& of(lua_State* L);
    LessonHost& host() { return m_host; }
    /// True when L is the lesson's own coroutine (the only one that may yield a step).
    bool isLessonThread(lua_State* L) const { return L == m_thread; }
    /// Starts building the step the next yield hands to the front end.
    Step& beginStep(StepKind kind);
    /// Starts building the question of that step (Ask, Choose, Reproduce).
    Question& beginQuestion(StepKind kind);
    /// Yields the step built (and its question); call as `return run.yieldStep(L);`.
    int yieldStep(lua_State* L);
    /// The grade of the last question (what ask/choose/reproduce return).
    const Grade& lastGrade() const { return m_grade; }
    /// Resolves an entry name or a code into step.motion, .name and .code; false with the
    /// message in `scratch` when it is neither.
    bool resolveInto(Step& step, std::string_view what);
    /// Whether `what` (an entry name or a code) moves: an animation rather than one pose;
    /// nullopt with the message in `scratch` when it is neither.
    std::optional<bool> moves(std::string_view what);
    /// The folders require() reads modules from.
    const std::vector<std::string>& moduleDirs() const { return m_moduleDirs; }
    Sandbox& sandbox() { return *m_sandbox; }
    /// The module require() has just read: its file and its text.
    std::string modulePath;
    std::string moduleSource;
    /// The header lesson{...} is filling in, and its commit (false when already given).
    LessonInfo draft;
    bool commitInfo();
    /// When true, the run stops at lesson{...} (reading the header for `lesson list`).
    bool headerOnly = false;
    /// Message buffer for luaL_error.
    std::string scratch;
    /// The names of the category entries() or pick() is reading.
    std::vector<std::string> names;
    std::mt19937_64& random() { return m_random; }

private:
    LessonRun(LessonHost& host, const RunOptions& options, std::string fileName);
    Grade grade(std::string_view text, bool skipped, const PoseVector* pose);

    LessonHost& m_host;
    RunOptions m_options;
    std::unique_ptr<Sandbox> m_sandbox;
    lua_State* m_thread = nullptr;
    Step m_building;
    Question m_buildingQuestion;
    bool m_hasQuestion = false;
    bool m_stepReady = false;
    std::optional<Step> m_step;
    std::optional<Question> m_question;
    std::optional<LessonInfo> m_info;
    Grade m_grade;
    bool m_done = false;
    Step m_end;
    int m_asked = 0;
    int m_ok = 0;
    std::mt19937_64 m_random;
    std::vector<std::string> m_moduleDirs;
};

/// Reads the header of a lesson without running its interactive part: the script runs until
/// it calls lesson{...}. Errors are "FILE:LINE: message" (a script without a header too).
Result<LessonInfo> readLessonInfo(std::string_view source, const std::string& fileName,
                                  const SandboxLimits& limits = {});
/// readLessonInfo, with nullopt for a module: a script that runs to its end without calling
/// lesson{...} (what require() loads; lists leave it out).
Result<std::optional<LessonInfo>> readLessonHeader(std::string_view source,
                                                   const std::string& fileName,
                                                   const SandboxLimits& limits = {});

} // namespace hc::scripting

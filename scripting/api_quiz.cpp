// ask, choose, reproduce, record: questions the student answers, and results to keep.
// Like every API function they keep no C++ object on their stack (see lesson_run.h).

#include "grading.h"
#include "lesson_api.h"
#include "lesson_run.h"

#include <lua.hpp>

namespace hc::scripting {
namespace {

constexpr lua_Integer kMaxChoices = 12;
constexpr double kMinToleranceMm = 1.0;
constexpr double kMaxToleranceMm = 200.0;

// ask(question, answer): answer is a string or a list of accepted strings.
int ask(lua_State* L) {
    const char* question = luaL_checkstring(L, 1);
    const int type = lua_type(L, 2);
    luaL_argexpected(L, type == LUA_TSTRING || type == LUA_TNUMBER || type == LUA_TTABLE, 2,
                     "string or list of strings");
    LessonRun& run = LessonRun::of(L);
    run.beginStep(StepKind::Ask).text = question;
    LessonRun::Question& q = run.beginQuestion(StepKind::Ask);
    if (type == LUA_TTABLE) {
        const lua_Integer n = luaL_len(L, 2);
        luaL_argcheck(L, n >= 1 && n <= 100, 2, "the list of answers is empty or too long");
        for (lua_Integer i = 1; i <= n; ++i) {
            if (lua_geti(L, 2, i) != LUA_TSTRING && !lua_isnumber(L, -1))
                return luaL_argerror(L, 2, "every answer in the list must be a string");
            q.accepted.emplace_back(lua_tostring(L, -1));
            lua_pop(L, 1);
        }
    } else {
        q.accepted.emplace_back(lua_tostring(L, 2));
    }
    return run.yieldStep(L);
}

// choose(question, choices, right): right is one of the choices or its number.
int choose(lua_State* L) {
    const char* question = luaL_checkstring(L, 1);
    luaL_checktype(L, 2, LUA_TTABLE);
    const lua_Integer n = luaL_len(L, 2);
    luaL_argcheck(L, n >= 2 && n <= kMaxChoices, 2, "give from 2 to 12 choices");
    LessonRun& run = LessonRun::of(L);
    Step& step = run.beginStep(StepKind::Choose);
    step.text = question;
    for (lua_Integer i = 1; i <= n; ++i) {
        if (lua_geti(L, 2, i) != LUA_TSTRING && !lua_isnumber(L, -1))
            return luaL_argerror(L, 2, "every choice must be a string");
        step.choices.emplace_back(lua_tostring(L, -1));
        lua_pop(L, 1);
    }
    std::size_t right = 0;
    if (lua_type(L, 3) == LUA_TNUMBER) {
        const lua_Integer i = luaL_checkinteger(L, 3);
        luaL_argcheck(L, i >= 1 && i <= n, 3, "not the number of a choice");
        right = static_cast<std::size_t>(i);
    } else {
        const char* text = luaL_checkstring(L, 3);
        for (std::size_t i = 0; i < step.choices.size() && right == 0; ++i)
            if (sameAnswer(text, step.choices[i]))
                right = i + 1;
        luaL_argcheck(L, right != 0, 3, "the right answer is not one of the choices");
    }
    LessonRun::Question& q = run.beginQuestion(StepKind::Choose);
    q.choices = step.choices;
    q.accepted.push_back(step.choices[right - 1]);
    return run.yieldStep(L);
}

// reproduce(target, caption, tolerance_mm): make the shape of an entry or a code.
int reproduce(lua_State* L) {
    const char* target = luaL_checkstring(L, 1);
    const char* caption = luaL_optstring(L, 2, "");
    const lua_Number tolerance = luaL_optnumber(L, 3, kDefaultToleranceMm);
    luaL_argcheck(L, tolerance >= kMinToleranceMm && tolerance <= kMaxToleranceMm, 3,
                  "tolerance must be from 1 to 200 mm");
    LessonRun& run = LessonRun::of(L);
    Step& step = run.beginStep(StepKind::Reproduce);
    if (!run.resolveInto(step, target))
        return luaL_argerror(L, 1, run.scratch.c_str());
    step.text = caption;
    step.toleranceMm = tolerance;
    LessonRun::Question& q = run.beginQuestion(StepKind::Reproduce);
    q.target = step.motion.still();
    q.toleranceMm = tolerance;
    step.code = compact(q.target); // what to type: an animation is graded on its still
    return run.yieldStep(L);
}

// record(item, ok, letters_per_second): a result for the front end to store.
int record(lua_State* L) {
    const char* item = luaL_checkstring(L, 1);
    luaL_checktype(L, 2, LUA_TBOOLEAN);
    const bool ok = lua_toboolean(L, 2);
    const lua_Number lettersPerSecond = luaL_optnumber(L, 3, 0);
    if (!(lettersPerSecond == 0 || (lettersPerSecond >= kLessonMinLettersPerSecond &&
                                    lettersPerSecond <= kLessonMaxLettersPerSecond)))
        return luaL_argerror(L, 3, lettersPerSecondRangeMessage(true));
    LessonRun& run = LessonRun::of(L);
    Step& step = run.beginStep(StepKind::Record);
    step.subject = item;
    step.ok = ok;
    step.lettersPerSecond = lettersPerSecond;
    return run.yieldStep(L);
}

const luaL_Reg kQuizFunctions[] = {
    {"ask", ask},       {"choose", choose}, {"reproduce", reproduce},
    {"record", record}, {nullptr, nullptr},
};

} // namespace

int resumeStep(lua_State* L, int, long ctx) {
    const Grade& g = LessonRun::of(L).lastGrade();
    switch (static_cast<StepKind>(ctx)) {
    case StepKind::Ask:
    case StepKind::Choose:
        lua_pushboolean(L, g.ok);
        lua_pushlstring(L, g.given.data(), g.given.size());
        return 2;
    case StepKind::Reproduce:
        lua_pushboolean(L, g.ok);
        lua_pushnumber(L, g.distanceMm);
        lua_pushlstring(L, g.hint.data(), g.hint.size());
        return 3;
    default:
        return 0;
    }
}

int luaopenQuiz(lua_State* L) {
    lua_pushglobaltable(L);
    luaL_setfuncs(L, kQuizFunctions, 0);
    lua_pop(L, 1);
    return 0;
}

} // namespace hc::scripting

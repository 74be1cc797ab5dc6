// say, view, hand, show, spell, play, wait: the steps that show something to the student;
// moves, which tells a lesson whether to play or show an entry.
// Like every API function they keep no C++ object on their stack (see lesson_run.h).

#include "lesson_api.h"
#include "lesson_run.h"

#include "fingerspelling.h"

#include <lua.hpp>

#include <array>
#include <cstdio>
#include <string>

namespace hc::scripting {
namespace {

constexpr double kMinPlaySpeed = 0.25;
constexpr double kMaxPlaySpeed = 4.0;
constexpr double kMaxWaitSeconds = 600.0;

int say(lua_State* L) {
    const char* text = luaL_checkstring(L, 1);
    LessonRun& run = LessonRun::of(L);
    run.beginStep(StepKind::Say).text = text;
    return run.yieldStep(L);
}

int view(lua_State* L) {
    static const char* const kViews[] = {"front", "back", "side", "top", nullptr};
    const int which = luaL_checkoption(L, 1, nullptr, kViews);
    LessonRun& run = LessonRun::of(L);
    run.beginStep(StepKind::View).text = kViews[which];
    return run.yieldStep(L);
}

int hand(lua_State* L) {
    static const char* const kHands[] = {"right", "left", nullptr};
    const int which = luaL_checkoption(L, 1, nullptr, kHands);
    LessonRun& run = LessonRun::of(L);
    run.beginStep(StepKind::Hand).text = kHands[which];
    return run.yieldStep(L);
}

int show(lua_State* L) {
    const char* what = luaL_checkstring(L, 1);
    const char* caption = luaL_optstring(L, 2, "");
    LessonRun& run = LessonRun::of(L);
    Step& step = run.beginStep(StepKind::Show);
    if (!run.resolveInto(step, what))
        return luaL_argerror(L, 1, run.scratch.c_str());
    step.text = caption;
    return run.yieldStep(L);
}

// Builds the spelling into the step; false with the message in run.scratch.
bool buildSpelling(LessonRun& run, Step& step) {
    auto spelling = spellForLesson(step.subject, step.lettersPerSecond, run.host());
    if (!spelling) {
        run.scratch = spelling.error().describe();
        return false;
    }
    if (spelling->letters.empty()) {
        run.scratch = "nothing to spell";
        return false;
    }
    step.seconds = spelling->animation.duration();
    step.letters = std::move(spelling->letters);
    step.motion = Motion(std::move(spelling->animation));
    return true;
}

int spell(lua_State* L) {
    const char* word = luaL_checkstring(L, 1);
    const lua_Number lettersPerSecond = luaL_optnumber(L, 2, kDefaultLettersPerSecond);
    if (!(lettersPerSecond >= kLessonMinLettersPerSecond &&
          lettersPerSecond <= kLessonMaxLettersPerSecond))
        return luaL_argerror(L, 2, lettersPerSecondRangeMessage(false));
    const char* caption = luaL_optstring(L, 3, "");
    LessonRun& run = LessonRun::of(L);
    Step& step = run.beginStep(StepKind::Spell);
    step.subject = word;
    step.lettersPerSecond = lettersPerSecond;
    step.text = caption;
    if (!buildSpelling(run, step))
        return luaL_argerror(L, 1, run.scratch.c_str());
    return run.yieldStep(L);
}

int play(lua_State* L) {
    const char* what = luaL_checkstring(L, 1);
    const lua_Number speed = luaL_optnumber(L, 2, 1.0);
    luaL_argcheck(L, speed >= kMinPlaySpeed && speed <= kMaxPlaySpeed, 2,
                  "speed must be from 0.25 to 4");
    const char* caption = luaL_optstring(L, 3, "");
    LessonRun& run = LessonRun::of(L);
    Step& step = run.beginStep(StepKind::Play);
    if (!run.resolveInto(step, what))
        return luaL_argerror(L, 1, run.scratch.c_str());
    step.speed = speed;
    step.text = caption;
    if (step.motion.isAnimation())
        step.seconds = step.motion.animation().duration() / speed;
    return run.yieldStep(L);
}

int wait(lua_State* L) {
    const lua_Number seconds = luaL_checknumber(L, 1);
    luaL_argcheck(L, seconds >= 0 && seconds <= kMaxWaitSeconds, 1,
                  "seconds must be from 0 to 600");
    LessonRun& run = LessonRun::of(L);
    run.beginStep(StepKind::Wait).seconds = seconds;
    return run.yieldStep(L);
}

// moves(what): true for an animation (play it), false for one pose (show it).
int moves(lua_State* L) {
    const char* what = luaL_checkstring(L, 1);
    LessonRun& run = LessonRun::of(L);
    const std::optional<bool> animated = run.moves(what);
    if (!animated)
        return luaL_argerror(L, 1, run.scratch.c_str());
    lua_pushboolean(L, *animated);
    return 1;
}

const luaL_Reg kDisplayFunctions[] = {
    {"say", say},   {"view", view}, {"hand", hand},   {"show", show},   {"spell", spell},
    {"play", play}, {"wait", wait}, {"moves", moves}, {nullptr, nullptr},
};

} // namespace

const char* lettersPerSecondRangeMessage(bool orNone) {
    // Built once, so that an API function keeps no C++ object on its stack.
    static const std::array<std::string, 2> messages = [] {
        char range[64];
        std::snprintf(range, sizeof range, "from %g to %g", kLessonMinLettersPerSecond,
                      kLessonMaxLettersPerSecond);
        return std::array<std::string, 2>{std::string("letters per second must be ") + range,
                                          std::string("letters per second must be 0 (none) or ") +
                                              range};
    }();
    return messages[orNone ? 1 : 0].c_str();
}

// Seconds a spelled word's last letter stays before the hand relaxes: long enough to be read
// as the end of the word at any letters per second a lesson spells at.
constexpr double kLessonEndHoldSeconds = 0.6;

Result<Spelling> spellForLesson(std::string_view word, double lettersPerSecond,
                                LessonHost& host) {
    SpellOptions options;
    options.lettersPerSecond = lettersPerSecond;
    options.rest = relaxedRestPose();
    options.endHoldSeconds = kLessonEndHoldSeconds;
    if (const TransitionPlanner* planner = host.transitionPlanner())
        options.planner = *planner;
    return fingerspell(word, host.letters(), options);
}

int luaopenDisplay(lua_State* L) {
    lua_pushglobaltable(L);
    luaL_setfuncs(L, kDisplayFunctions, 0);
    lua_pop(L, 1);
    return 0;
}

} // namespace hc::scripting

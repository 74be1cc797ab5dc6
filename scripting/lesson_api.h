#pragma once
// The modules of the lesson API (lessons/README.md documents them for teachers). Each has one
// luaL_Reg table and one luaopen_ function, after Lua's linit.c; each puts its functions in
// the global table, where a lesson author expects them.

struct lua_State;

namespace hc::scripting {

int luaopenLesson(lua_State* L);  ///< lesson{...}: the header (api_lesson.cpp)
/// The message of a letters-per-second argument outside the lessons' range
/// (core/notation/fingerspelling.h); `orNone`: 0 is allowed too.
const char* lettersPerSecondRangeMessage(bool orNone);

/// say, view, hand, show, spell, play, wait, moves (api_display.cpp)
int luaopenDisplay(lua_State* L);
int luaopenQuiz(lua_State* L);    ///< ask, choose, reproduce, record (api_quiz.cpp)
int luaopenPick(lua_State* L);    ///< entries, pick, shuffle (api_pick.cpp)
int luaopenRequire(lua_State* L); ///< require (api_require.cpp)

/// The continuation of every step that yields: pushes what the call returns to the script.
int resumeStep(lua_State* L, int status, long ctx);

} // namespace hc::scripting

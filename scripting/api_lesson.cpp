// lesson{ title = ..., level = ..., description = ..., prerequisites = {...} }: the header.
// Like every API function it keeps no C++ object on its stack (see lesson_run.h).

#include "lesson_api.h"
#include "lesson_run.h"

#include <lua.hpp>

namespace hc::scripting {
namespace {

// The string field of the table at 1, or nullptr when absent; raises for another type.
const char* optionalField(lua_State* L, const char* field) {
    lua_getfield(L, 1, field);
    if (lua_isnil(L, -1)) {
        lua_pop(L, 1);
        return nullptr;
    }
    if (lua_type(L, -1) != LUA_TSTRING)
        luaL_error(L, "bad argument #1 to 'lesson' (field '%s' must be a string)", field);
    const char* s = lua_tostring(L, -1);
    lua_pop(L, 1); // the string stays alive: the table at 1 still holds it
    return s;
}

int lesson(lua_State* L) {
    luaL_checktype(L, 1, LUA_TTABLE);
    LessonRun& run = LessonRun::of(L);
    run.draft = LessonInfo{};
    const char* title = optionalField(L, "title");
    if (!title || !*title)
        return luaL_error(L, "bad argument #1 to 'lesson' (a title is required)");
    run.draft.title = title;
    if (const char* description = optionalField(L, "description"))
        run.draft.description = description;
    lua_getfield(L, 1, "level");
    if (lua_isnil(L, -1)) {
        run.draft.level = 1;
    } else {
        int isInteger = 0;
        const lua_Integer level = lua_tointegerx(L, -1, &isInteger);
        if (!isInteger || level < 0 || level > 99)
            return luaL_error(L, "bad argument #1 to 'lesson' (level must be a whole number "
                                 "from 0 to 99)");
        run.draft.level = static_cast<int>(level);
    }
    lua_pop(L, 1);
    lua_getfield(L, 1, "prerequisites");
    if (!lua_isnil(L, -1)) {
        if (!lua_istable(L, -1))
            return luaL_error(L, "bad argument #1 to 'lesson' (prerequisites must be a list)");
        const lua_Integer n = luaL_len(L, -1);
        for (lua_Integer i = 1; i <= n && i <= 100; ++i) {
            if (lua_geti(L, -1, i) != LUA_TSTRING)
                return luaL_error(L,
                                  "bad argument #1 to 'lesson' (prerequisite %d is not a "
                                  "string)",
                                  static_cast<int>(i));
            run.draft.prerequisites.emplace_back(lua_tostring(L, -1));
            lua_pop(L, 1);
        }
    }
    lua_pop(L, 1);
    if (!run.commitInfo())
        return luaL_error(L, "lesson{...} is given twice");
    if (run.headerOnly && run.isLessonThread(L) && lua_isyieldable(L)) {
        // Reading the header only: stop here, before anything is shown.
        run.beginStep(StepKind::Finished);
        return run.yieldStep(L);
    }
    return 0;
}

const luaL_Reg kLessonFunctions[] = {
    {"lesson", lesson},
    {nullptr, nullptr},
};

} // namespace

int luaopenLesson(lua_State* L) {
    lua_pushglobaltable(L);
    luaL_setfuncs(L, kLessonFunctions, 0);
    lua_pop(L, 1);
    return 0;
}

} // namespace hc::scripting

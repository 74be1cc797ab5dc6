// entries, pick, shuffle: what to practise, from the library or a list, repeatable by seed.
// Like every API function they keep no C++ object on their stack (see lesson_run.h).

#include "lesson_api.h"
#include "lesson_run.h"

#include <lua.hpp>

namespace hc::scripting {
namespace {

// A uniform integer in [0, n) from the run's generator (rejection sampling, so the same seed
// gives the same picks with every standard library).
lua_Integer below(LessonRun& run, lua_Integer n) {
    const auto range = static_cast<std::uint64_t>(n);
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
    std::uint64_t x = 0;
    do
        x = run.random()();
    while (x >= limit);
    return static_cast<lua_Integer>(x % range);
}

// Pushes a new list of the names of a category; raises for an unknown one.
void pushCategory(lua_State* L, int arg) {
    const char* category = luaL_checkstring(L, arg);
    LessonRun& run = LessonRun::of(L);
    bool known = false;
    if (auto names = run.host().namesIn(category)) {
        run.names = std::move(*names);
        known = true;
    }
    if (known) {
        lua_createtable(L, static_cast<int>(run.names.size()), 0);
        for (std::size_t i = 0; i < run.names.size(); ++i) {
            lua_pushlstring(L, run.names[i].data(), run.names[i].size());
            lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
        }
    }
    if (!known)
        luaL_argerror(L, arg,
                      "not a library category (fingerspelling, number, handshape, "
                      "manipulative, gesture, custom)");
}

// Pushes a copy of the list at `arg`, or the names of the category named there.
lua_Integer pushSource(lua_State* L, int arg) {
    if (lua_type(L, arg) == LUA_TSTRING) {
        pushCategory(L, arg);
    } else {
        luaL_argexpected(L, lua_type(L, arg) == LUA_TTABLE, arg, "list or category name");
        const lua_Integer n = luaL_len(L, arg);
        lua_createtable(L, static_cast<int>(n > 0 && n < 1'000'000 ? n : 0), 0);
        for (lua_Integer i = 1; i <= n; ++i) {
            lua_geti(L, arg, i);
            lua_rawseti(L, -2, i);
        }
    }
    return luaL_len(L, -1);
}

// Moves k random items to the front of the list on top (a partial Fisher-Yates shuffle).
void shuffleFront(lua_State* L, lua_Integer n, lua_Integer k) {
    LessonRun& run = LessonRun::of(L);
    for (lua_Integer i = 1; i <= k; ++i) {
        const lua_Integer j = i + below(run, n - i + 1);
        lua_rawgeti(L, -1, i);
        lua_rawgeti(L, -2, j);
        lua_rawseti(L, -3, i);
        lua_rawseti(L, -2, j);
    }
}

// entries(category): the entry names of a library category.
int entries(lua_State* L) {
    pushCategory(L, 1);
    return 1;
}

// pick(list_or_category): one random item; pick(list_or_category, n): a list of n different.
int pick(lua_State* L) {
    const bool single = lua_isnoneornil(L, 2);
    const lua_Integer k = luaL_optinteger(L, 2, 1);
    const lua_Integer n = pushSource(L, 1);
    luaL_argcheck(L, n >= 1, 1, "nothing to pick from");
    luaL_argcheck(L, k >= 1 && k <= n, 2, "cannot pick more items than there are");
    shuffleFront(L, n, k);
    if (single) {
        lua_rawgeti(L, -1, 1);
        return 1;
    }
    for (lua_Integer i = n; i > k; --i) {
        lua_pushnil(L);
        lua_rawseti(L, -2, i);
    }
    return 1;
}

// shuffle(list_or_category): a new list of the same items in random order.
int shuffle(lua_State* L) {
    const lua_Integer n = pushSource(L, 1);
    shuffleFront(L, n, n);
    return 1;
}

const luaL_Reg kPickFunctions[] = {
    {"entries", entries},
    {"pick", pick},
    {"shuffle", shuffle},
    {nullptr, nullptr},
};

} // namespace

int luaopenPick(lua_State* L) {
    lua_pushglobaltable(L);
    luaL_setfuncs(L, kPickFunctions, 0);
    lua_pop(L, 1);
    return 0;
}

} // namespace hc::scripting

// require(name): a module of the lesson's own folder or of the shipped lessons' shared folder
// (RunOptions::moduleDirs), nowhere else. A module is a text chunk run once per lesson run, in
// the lesson's sandbox (its instruction and memory budgets are the lesson's, not new ones);
// what it returns is what every require of it gets. Like every API function it keeps no C++
// object on its stack (see lesson_run.h): files are found and read by findModule, whose frame
// has ended before anything can raise.

#include "lesson_api.h"
#include "lesson_files.h"
#include "lesson_run.h"

#include <lua.hpp>

#include <filesystem>
#include <system_error>

namespace hc::scripting {
namespace {

constexpr const char* kModules = "handcode.modules";     // registry: name -> value
constexpr const char* kRequiring = "handcode.requiring"; // registry: names being loaded
constexpr std::size_t kMaxModuleName = 64;

bool validModuleName(const char* name, std::size_t len) {
    if (len == 0 || len > kMaxModuleName)
        return false;
    for (std::size_t i = 0; i < len; ++i) {
        const char c = name[i];
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_'))
            return false;
    }
    return true;
}

// Reads NAME.lua of the first module folder that has it into run.modulePath/moduleSource;
// false with the message in run.scratch. Only regular files count: a symbolic link could
// lead out of the folder.
bool findModule(LessonRun& run, const char* name) {
    const std::string file = std::string(name) + ".lua";
    std::string looked;
    for (const std::string& dir : run.moduleDirs()) {
        const std::filesystem::path path = std::filesystem::path(dir) / file;
        looked += (looked.empty() ? "" : ", ") + dir;
        std::error_code ec;
        const auto status = std::filesystem::symlink_status(path, ec);
        if (ec || !std::filesystem::is_regular_file(status))
            continue;
        auto text = readLessonSource(path.string());
        if (!text) {
            run.scratch = text.error().message;
            return false;
        }
        run.modulePath = path.string();
        run.moduleSource = std::move(*text);
        return true;
    }
    run.scratch = "module '" + std::string(name) + "' not found (looked for " + file + " in " +
                  (looked.empty() ? std::string("no folder") : looked) + ")";
    return false;
}

// Loads the module read by findModule onto L's stack; false with the message in run.scratch.
bool loadModule(LessonRun& run, lua_State* L) {
    const Status s = run.sandbox().load(L, run.moduleSource, run.modulePath);
    run.moduleSource.clear();
    if (!s)
        run.scratch = "cannot load module " + run.modulePath + ": " + s.error().message;
    return bool(s);
}

// Pushes the registry table `key`, creating it the first time.
void pushRegistryTable(lua_State* L, const char* key) {
    if (lua_getfield(L, LUA_REGISTRYINDEX, key) != LUA_TTABLE) {
        lua_pop(L, 1);
        lua_newtable(L);
        lua_pushvalue(L, -1);
        lua_setfield(L, LUA_REGISTRYINDEX, key);
    }
}

// Raises "require cycle: a -> b -> a" from the names being loaded (the table at `requiring`).
int cycleError(lua_State* L, int requiring, const char* name) {
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    luaL_addstring(&b, "require cycle: ");
    const lua_Integer n = luaL_len(L, requiring);
    for (lua_Integer i = 1; i <= n; ++i) {
        lua_geti(L, requiring, i);
        luaL_addvalue(&b);
        luaL_addstring(&b, " -> ");
    }
    luaL_addstring(&b, name);
    luaL_pushresult(&b);
    luaL_where(L, 1);
    lua_insert(L, -2);
    lua_concat(L, 2);
    return lua_error(L);
}

int require(lua_State* L) {
    std::size_t len = 0;
    const char* name = luaL_checklstring(L, 1, &len);
    if (!validModuleName(name, len))
        return luaL_argerror(L, 1,
                             "a module name is 1 to 64 letters, digits and '_' (no folders, "
                             "no '..', no '.lua')");
    lua_settop(L, 1);
    pushRegistryTable(L, kModules);   // 2
    pushRegistryTable(L, kRequiring); // 3
    if (lua_getfield(L, 2, name) != LUA_TNIL) {
        if (lua_islightuserdata(L, -1)) // being loaded
            return cycleError(L, 3, name);
        return 1;
    }
    lua_pop(L, 1);
    LessonRun& run = LessonRun::of(L);
    if (!findModule(run, name) || !loadModule(run, L)) // 4: the chunk
        return luaL_error(L, "%s", run.scratch.c_str());
    lua_pushlightuserdata(L, &run); // the mark of a module being loaded
    lua_setfield(L, 2, name);
    const lua_Integer depth = luaL_len(L, 3) + 1;
    lua_pushvalue(L, 1);
    lua_seti(L, 3, depth);
    const int status = lua_pcall(L, 0, 1, 0); // 4: the value or the error
    lua_pushnil(L);
    lua_seti(L, 3, depth);
    if (status != LUA_OK) {
        lua_pushnil(L);
        lua_setfield(L, 2, name);
        return lua_error(L);
    }
    if (lua_isnil(L, 4)) {
        lua_pop(L, 1);
        lua_pushboolean(L, 1);
    }
    lua_pushvalue(L, 4);
    lua_setfield(L, 2, name);
    return 1;
}

const luaL_Reg kRequireFunctions[] = {
    {"require", require},
    {nullptr, nullptr},
};

} // namespace

int luaopenRequire(lua_State* L) {
    lua_pushglobaltable(L);
    luaL_setfuncs(L, kRequireFunctions, 0);
    lua_pop(L, 1);
    return 0;
}

} // namespace hc::scripting

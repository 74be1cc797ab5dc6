#include "sandbox.h"

#include <lua.hpp>

#include <cstdlib>
#include <string>

namespace hc::scripting {
namespace {

// Every chunk is loaded under a short tag ("\x01lesson\x01" for the lesson, "\x01m1\x01",
// "\x01m2\x01"... for its modules) and the real name is put back into messages: Lua cuts
// source names longer than LUA_IDSIZE, so a long path would lose its start.
constexpr std::string_view kChunkShort = "\x01lesson\x01";
constexpr char kTagMark = '\x01';

// The length of the "TAG:" a message starts with when Lua gave it a position
// ("TAG:LINE: ..."), else 0.
std::size_t positionedTag(const std::string& message) {
    if (message.empty() || message[0] != kTagMark)
        return 0;
    const std::size_t end = message.find(kTagMark, 1);
    if (end == std::string::npos || end + 2 >= message.size() || message[end + 1] != ':' ||
        message[end + 2] < '0' || message[end + 2] > '9')
        return 0;
    return end + 2;
}

// How many instructions pass between two calls of the count hook.
constexpr int kHookEvery = 1000;

std::string mebibytes(std::size_t bytes) {
    return std::to_string(bytes >> 20) + " MiB";
}

void replaceAll(std::string& s, std::string_view from, std::string_view to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
}

// string.rep and string.gsub, wrapped: the originals are upvalue 1.
std::size_t stringLimit(lua_State* L) {
    return Sandbox::of(L)->limits().stringBytes;
}

int safeRep(lua_State* L) {
    std::size_t len = 0, sepLen = 0;
    luaL_checklstring(L, 1, &len);
    const lua_Integer n = luaL_checkinteger(L, 2);
    luaL_optlstring(L, 3, "", &sepLen);
    if (n > 0) {
        const std::size_t limit = stringLimit(L);
        // Compare by division so that a huge n cannot overflow the product.
        const std::size_t unit = len + sepLen;
        if (unit > 0 && static_cast<lua_Unsigned>(n) > (limit + sepLen) / unit)
            return luaL_error(L, "string.rep would make a string longer than the limit of %d bytes",
                              static_cast<int>(limit));
    }
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
    return lua_gettop(L);
}

// Lua's pattern matcher backtracks inside one C call, where no hook can stop it: a subject
// of n bytes and a pattern with k repetitions ('*', '+', '-', '?') can take about n^(k+1)
// steps. Calls whose bound exceeds kMaxMatchSteps are refused before they start.
constexpr double kMaxMatchSteps = 1e9;

void checkPatternCost(lua_State* L) {
    std::size_t len = 0, patternLen = 0;
    luaL_checklstring(L, 1, &len);
    const char* p = luaL_checklstring(L, 2, &patternLen);
    if (lua_toboolean(L, 4) && lua_type(L, 4) == LUA_TBOOLEAN)
        return; // string.find(s, p, init, true): a plain search
    int repetitions = 0;
    bool inSet = false;
    for (std::size_t i = 0; i < patternLen; ++i) {
        if (p[i] == '%') {
            ++i;
        } else if (inSet) {
            inSet = p[i] != ']';
        } else if (p[i] == '[') {
            inSet = true;
            if (i + 1 < patternLen && p[i + 1] == '^')
                ++i;
            if (i + 1 < patternLen && p[i + 1] == ']')
                ++i; // a ']' first in a set is a member
        } else if (p[i] == '*' || p[i] == '+' || p[i] == '-' || p[i] == '?') {
            ++repetitions;
        }
    }
    double steps = 1;
    for (int r = 0; r <= repetitions && steps <= kMaxMatchSteps; ++r)
        steps *= static_cast<double>(len) + 1;
    if (repetitions > 0 && steps > kMaxMatchSteps)
        luaL_error(L, "pattern with %d repetitions is too slow to match on %d bytes", repetitions,
                   static_cast<int>(len));
}

int safeMatch(lua_State* L) {
    checkPatternCost(L);
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
    return lua_gettop(L);
}

int safeGsub(lua_State* L) {
    checkPatternCost(L);
    const std::size_t limit = stringLimit(L);
    std::size_t len = 0;
    luaL_checklstring(L, 1, &len);
    if (lua_type(L, 3) == LUA_TSTRING) {
        // Every match (at most len + 1 of them) is replaced by at most the replacement with
        // each "%0".."%9" expanded to the whole subject: refuse what could not fit anyway
        // only when even the smallest result (no matches) would be too long.
        if (len > limit)
            return luaL_error(L, "string.gsub subject is longer than the limit of %d bytes",
                              static_cast<int>(limit));
    }
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
    std::size_t outLen = 0;
    lua_tolstring(L, 1, &outLen);
    if (outLen > limit)
        return luaL_error(L, "string.gsub made a string longer than the limit of %d bytes",
                          static_cast<int>(limit));
    return lua_gettop(L);
}

int safeCollectGarbage(lua_State* L) {
    // "stop", "incremental", "generational", "setpause"... change how the collector runs,
    // which a lesson has no reason to do; counting and collecting are harmless.
    static const char* const kAllowed[] = {"collect", "count", "step", "isrunning", nullptr};
    const int option = luaL_checkoption(L, 1, "collect", kAllowed);
    switch (option) {
    case 0:
        lua_gc(L, LUA_GCCOLLECT);
        lua_pushinteger(L, 0);
        return 1;
    case 1: {
        const int kb = lua_gc(L, LUA_GCCOUNT);
        const int rest = lua_gc(L, LUA_GCCOUNTB);
        lua_pushnumber(L, kb + rest / 1024.0);
        return 1;
    }
    case 2:
        lua_pushboolean(L, lua_gc(L, LUA_GCSTEP, static_cast<int>(luaL_optinteger(L, 2, 0))));
        return 1;
    default:
        lua_pushboolean(L, lua_gc(L, LUA_GCISRUNNING));
        return 1;
    }
}

void wrapStringFunction(lua_State* L, const char* name, lua_CFunction wrapper) {
    lua_getglobal(L, "string");
    lua_getfield(L, -1, name);
    lua_pushcclosure(L, wrapper, 1);
    lua_setfield(L, -2, name);
    lua_pop(L, 1);
}

} // namespace

Sandbox::Sandbox(const SandboxLimits& limits, std::string chunkName)
    : m_limits(limits), m_chunkName(std::move(chunkName)) {
    m_chunks.emplace_back(std::string(kChunkShort), m_chunkName);
    m_L = lua_newstate(&Sandbox::allocate, this);
    if (!m_L) {
        m_setup = Error{"not enough memory to start the Lua state"};
        return;
    }
    *static_cast<Sandbox**>(lua_getextraspace(m_L)) = this;
    lua_sethook(m_L, &Sandbox::hook, LUA_MASKCOUNT, kHookEvery);
    lua_pushcfunction(m_L, &Sandbox::open);
    m_setup = call(0, 0);
}

Sandbox::~Sandbox() {
    if (m_L)
        lua_close(m_L);
}

Sandbox* Sandbox::of(lua_State* L) {
    return *static_cast<Sandbox**>(lua_getextraspace(L));
}

void* Sandbox::allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
    auto* self = static_cast<Sandbox*>(ud);
    if (!ptr)
        osize = 0; // Lua passes the type of the new object here, not a size
    if (nsize == 0) {
        std::free(ptr);
        self->m_bytes -= osize;
        return nullptr;
    }
    if (nsize > osize && self->m_bytes - osize + nsize > self->m_limits.memoryBytes) {
        self->m_memoryExceeded = true;
        return nullptr;
    }
    void* p = std::realloc(ptr, nsize);
    if (p)
        self->m_bytes = self->m_bytes - osize + nsize;
    return p;
}

void Sandbox::hook(lua_State* L, lua_Debug* ar) {
    Sandbox* self = of(L);
    self->m_instructions += kHookEvery;
    if (self->m_broken.empty()) {
        if (self->m_memoryExceeded)
            self->m_broken =
                "memory limit of " + mebibytes(self->m_limits.memoryBytes) + " exceeded";
        else if (self->m_instructions > self->m_limits.instructions)
            self->m_broken = "instruction limit of " + std::to_string(self->m_limits.instructions) +
                             " exceeded (an endless loop?)";
        else if (std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                               self->m_sliceStart)
                     .count() > self->m_limits.secondsPerStep)
            self->m_broken = "time limit of " + std::to_string(self->m_limits.secondsPerStep) +
                             " s between two steps exceeded";
        else
            return;
    }
    // From now on every instruction of this thread fails, so no pcall can swallow the error.
    lua_sethook(L, &Sandbox::hook, LUA_MASKCOUNT, 1);
    lua_getinfo(L, "Sl", ar);
    if (ar->currentline > 0)
        lua_pushfstring(L, "%s:%d: %s", ar->short_src, ar->currentline, self->m_broken.c_str());
    else
        lua_pushfstring(L, "%s:1: %s", ar->short_src, self->m_broken.c_str());
    if (self->m_brokenAt.empty())
        self->m_brokenAt = lua_tostring(L, -1);
    lua_error(L);
}

int Sandbox::open(lua_State* L) {
    static const luaL_Reg kLibraries[] = {
        {LUA_GNAME, luaopen_base},       {LUA_STRLIBNAME, luaopen_string},
        {LUA_TABLIBNAME, luaopen_table}, {LUA_MATHLIBNAME, luaopen_math},
        {LUA_UTF8LIBNAME, luaopen_utf8}, {LUA_COLIBNAME, luaopen_coroutine},
    };
    for (const luaL_Reg& lib : kLibraries) {
        luaL_requiref(L, lib.name, lib.func, 1);
        lua_pop(L, 1);
    }
    for (const char* name : {"dofile", "loadfile", "load", "print"}) {
        lua_pushnil(L);
        lua_setglobal(L, name);
    }
    lua_pushcfunction(L, safeCollectGarbage);
    lua_setglobal(L, "collectgarbage");
    lua_getglobal(L, "string");
    lua_pushnil(L);
    lua_setfield(L, -2, "dump");
    lua_pop(L, 1);
    wrapStringFunction(L, "rep", safeRep);
    wrapStringFunction(L, "gsub", safeGsub);
    for (const char* name : {"find", "match", "gmatch"})
        wrapStringFunction(L, name, safeMatch);
    return 0;
}

int Sandbox::traceback(lua_State* L) {
    const char* message = lua_tostring(L, 1);
    if (!message)
        message = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    luaL_traceback(L, L, message, 1);
    return 1;
}

std::string Sandbox::tagFor(const std::string& name) {
    if (name.empty() || name == m_chunkName)
        return std::string(kChunkShort);
    for (const auto& [tag, known] : m_chunks)
        if (known == name)
            return tag;
    std::string tag = kTagMark + ("m" + std::to_string(m_chunks.size())) + kTagMark;
    m_chunks.emplace_back(tag, name);
    return tag;
}

Status Sandbox::load(lua_State* L, std::string_view source, const std::string& chunkName) {
    const std::string tag = "=" + tagFor(chunkName);
    const int status =
        luaL_loadbufferx(L, source.data(), source.size(), tag.c_str(), "t");
    if (status == LUA_OK)
        return Ok{};
    std::string message = lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot load the chunk";
    lua_pop(L, 1);
    return makeError(formatError(L, message, false));
}

Status Sandbox::call(int nargs, int nresults) {
    const int base = lua_gettop(m_L) - nargs;
    lua_pushcfunction(m_L, &Sandbox::traceback);
    lua_insert(m_L, base);
    startSlice();
    const int status = lua_pcall(m_L, nargs, nresults, base);
    lua_remove(m_L, base);
    if (status == LUA_OK)
        return Ok{};
    std::string text = lua_tostring(m_L, -1) ? lua_tostring(m_L, -1) : "not enough memory";
    lua_pop(m_L, 1);
    return makeError(formatError(m_L, text, false));
}

std::optional<Error> Sandbox::brokenLimit() {
    if (!m_brokenAt.empty())
        return makeError(m_brokenAt);
    if (m_memoryExceeded)
        return makeError(std::string(kChunkShort) + ":1: memory limit of " +
                         mebibytes(m_limits.memoryBytes) + " exceeded");
    return std::nullopt;
}

Error Sandbox::resumeError(lua_State* thread, int status) {
    std::string message;
    if (status == LUA_ERRMEM)
        message = "memory limit of " + mebibytes(m_limits.memoryBytes) + " exceeded";
    else if (const char* s = lua_tostring(thread, -1))
        message = s;
    else
        message = std::string("(error object is a ") + luaL_typename(thread, -1) + " value)";
    return makeError(formatError(thread, message, true));
}

std::string Sandbox::formatError(lua_State* thread, std::string message, bool withTraceback) {
    // A message from Lua itself starts with "CHUNK:LINE:"; one from error(x, 0), a memory
    // error or the loader may not: it is given the chunk and line of the innermost Lua frame
    // (the lesson's line 1 when there is none).
    if (positionedTag(message) == 0) {
        int line = 1;
        std::string chunk(kChunkShort);
        lua_Debug ar;
        for (int level = 0; lua_getstack(thread, level, &ar); ++level) {
            lua_getinfo(thread, "Sl", &ar);
            if (ar.currentline > 0) {
                line = ar.currentline;
                chunk = ar.short_src;
                break;
            }
        }
        for (const auto& known : m_chunks) {
            const std::string tagged = known.first + ":";
            if (message.rfind(tagged, 0) == 0) { // "CHUNK: message" from the loader
                message.erase(0, tagged.size() + (message.size() > tagged.size() ? 1 : 0));
                chunk = known.first;
            }
        }
        message = chunk + ":" + std::to_string(line) + ": " + message;
    }
    if (withTraceback && lua_checkstack(thread, 3)) {
        // luaL_traceback allocates; it is only tried when the stack has room and memory is
        // left, and a failure just leaves the traceback out (it would raise outside a pcall).
        if (!m_memoryExceeded) {
            lua_State* L = m_L;
            lua_pushcfunction(L, [](lua_State* S) -> int {
                auto* t = static_cast<lua_State*>(lua_touserdata(S, 1));
                luaL_traceback(S, t, nullptr, 0);
                return 1;
            });
            lua_pushlightuserdata(L, thread);
            if (lua_pcall(L, 1, 1, 0) == LUA_OK && lua_tostring(L, -1))
                message += std::string("\n") + lua_tostring(L, -1);
            lua_pop(L, 1);
        }
    }
    return message;
}

Error Sandbox::makeError(std::string text) {
    Error e;
    // The line is the number after the "TAG:" the message starts with.
    if (const std::size_t at = positionedTag(text))
        e.line = std::atoi(text.c_str() + at);
    for (const auto& [tag, name] : m_chunks)
        replaceAll(text, tag, name);
    e.message = std::move(text);
    return e;
}

} // namespace hc::scripting

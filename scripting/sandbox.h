#pragma once
// The Lua sandbox one lesson runs in (docs/style.md, "Lua embedding").
//
// * Only base, string, table, math, utf8 and coroutine are opened; dofile, loadfile, load,
//   string.dump and print are removed, collectgarbage keeps only its harmless options.
// * Chunks load as text only (mode "t"): a precompiled "\27Lua" chunk is an error. The lesson
//   and the modules it requires share the state, and so every limit below; each chunk's errors
//   name its own file.
// * A counting allocator refuses to grow past SandboxLimits::memoryBytes; string.rep and
//   string.gsub are wrapped so that no string they make exceeds stringBytes, and find, match,
//   gmatch and gsub refuse a pattern whose backtracking on that subject could run for long
//   inside one C call, where the hook cannot stop it.
// * A count hook bounds the instructions of a run and the time between two steps. New threads
//   inherit the hook of the thread that creates them, so coroutines a script makes are bound
//   too. Once a limit is broken it stays broken: the hook then fires on every instruction, so
//   a script cannot catch the error with pcall and carry on.
// * No Lua error escapes: set-up runs under lua_pcall, every failure comes back as an Error
//   whose message starts "FILE:LINE: " and ends with a traceback.

#include "result.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

struct lua_State;
struct lua_Debug;

namespace hc::scripting {

/// Bounds on everything a lesson script may consume.
struct SandboxLimits {
    std::int64_t instructions = 20'000'000; ///< Lua VM instructions over the whole run
    std::size_t memoryBytes = 32u << 20;    ///< bytes the Lua state may hold at once
    std::size_t stringBytes = 1u << 20;     ///< longest string string.rep / gsub may make
    double secondsPerStep = 2.0; ///< wall-clock seconds the script may run between two steps
};

/// One lua_State with the sandbox's libraries, allocator and hook.
class Sandbox {
public:
    /// `chunkName` is what error messages call the script (usually its file path).
    Sandbox(const SandboxLimits& limits, std::string chunkName);
    ~Sandbox();
    Sandbox(const Sandbox&) = delete;
    Sandbox& operator=(const Sandbox&) = delete;

    /// The main thread; nullptr when the state could not even be created.
    lua_State* state() const { return m_L; }
    /// The set-up error (allocation failure), or nullopt when the state is ready.
    const Status& setup() const { return m_setup; }
    const SandboxLimits& limits() const { return m_limits; }
    const std::string& chunkName() const { return m_chunkName; }

    /// Loads `source` as a text chunk onto the stack of thread `L`. `chunkName` names it in
    /// errors (a module's file); empty: the sandbox's own chunk name.
    Status load(lua_State* L, std::string_view source, const std::string& chunkName = {});
    /// Calls the function below `nargs` arguments on the main thread under lua_pcall with a
    /// traceback handler.
    Status call(int nargs, int nresults);
    /// The error of a failed lua_resume of `thread` (its stack is still there to inspect).
    Error resumeError(lua_State* thread, int status);
    /// The limit the script broke, as "FILE:LINE: ... limit ... exceeded", even when the script
    /// caught the error (a runaway coroutine); nullopt when every limit held.
    std::optional<Error> brokenLimit();
    /// Starts the clock of secondsPerStep (call before each resume).
    void startSlice() { m_sliceStart = std::chrono::steady_clock::now(); }

    /// Somewhere for the owner of the sandbox (the lesson run) to be found from a C function.
    void* owner = nullptr;
    /// The sandbox a thread of this state belongs to.
    static Sandbox* of(lua_State* L);

private:
    static void* allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize);
    static void hook(lua_State* L, lua_Debug* ar);
    static int open(lua_State* L);
    static int traceback(lua_State* L);
    /// "FILE:LINE: message\nstack traceback:..." from a raw message and the thread's stack.
    std::string formatError(lua_State* thread, std::string message, bool withTraceback);
    Error makeError(std::string text);
    /// The short tag a chunk is loaded under, registering `name` for it.
    std::string tagFor(const std::string& name);

    /// Every chunk's short tag ("\x01lesson\x01", "\x01m1\x01", ...) and the name it stands for.
    std::vector<std::pair<std::string, std::string>> m_chunks;
    SandboxLimits m_limits;
    std::string m_chunkName;
    lua_State* m_L = nullptr;
    Status m_setup = Ok{};
    std::size_t m_bytes = 0;
    std::int64_t m_instructions = 0;
    bool m_memoryExceeded = false;
    std::string m_broken;   ///< the limit broken, once one is
    std::string m_brokenAt; ///< its first message, with the position
    std::chrono::steady_clock::time_point m_sliceStart = std::chrono::steady_clock::now();
};

} // namespace hc::scripting

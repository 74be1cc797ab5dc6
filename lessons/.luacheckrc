-- luacheck configuration of the lessons: the globals a lesson's sandbox has (Lua's safe base
-- functions and libraries, then the lesson API of lessons/README.md), nothing else, so that
-- `luacheck lessons/` flags a misspelt API call or a library the sandbox does not open.
std = "none"
read_globals = {
  -- Lua's base library as the sandbox keeps it, and its libraries
  "assert", "collectgarbage", "error", "getmetatable", "ipairs", "next", "pairs", "pcall",
  "rawequal", "rawget", "rawlen", "rawset", "select", "setmetatable", "tonumber", "tostring",
  "type", "xpcall", "_G", "_VERSION", "warn",
  "string", "table", "math", "utf8", "coroutine",
  -- the lesson API (scripting/lesson_api_list.cpp)
  "lesson", "require", "say", "view", "hand", "show", "spell", "play", "moves", "wait",
  "ask", "choose", "reproduce", "record", "entries", "pick", "shuffle",
}
max_line_length = 100

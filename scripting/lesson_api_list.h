#pragma once
// Every global function the lesson API defines, with its signature and one line of help: for
// editors (completion, a help panel) and for checks that the documentation and the lint
// configuration (lessons/.luacheckrc) name them all. tests/scripting/lesson_api_list_test.cpp
// keeps it equal to the globals a LessonRun actually defines beyond Lua's own.

#include <span>
#include <string_view>

namespace hc::scripting {

struct ApiFunction {
    std::string_view name;      ///< the global: "show"
    std::string_view signature; ///< how it is called: "show(what [, caption])"
    std::string_view help;      ///< one line: what it does or returns
};

/// The lesson API, in the order lessons/README.md documents it.
std::span<const ApiFunction> lessonApiFunctions();

/// The API function of a name, or nullptr.
const ApiFunction* findApiFunction(std::string_view name);

} // namespace hc::scripting

#pragma once
// The lesson API as a table: every global function a lesson may call besides Lua's own, with
// its signature and one line of help (lessons/README.md, "Reference", says more). The lesson
// editor's list and its call templates come from here; a scripting test checks that the table
// names exactly the functions the sandbox defines.

#include <span>

namespace hc::scripting {

struct LessonApiFunction {
    const char* name;      ///< the global's name: "show"
    const char* signature; ///< "show(what [, caption])": optional arguments in brackets
    const char* help;      ///< one line for the author
};

/// Every function of the lesson API, in the order of lessons/README.md's reference.
std::span<const LessonApiFunction> lessonApiFunctions();

} // namespace hc::scripting

#include "lesson_api_list.h"

#include <array>

namespace hc::scripting {
namespace {

constexpr std::array kFunctions = {
    ApiFunction{"lesson", "lesson { title = T, level = N, description = D, prerequisites = {...} }",
                "the header: call it once, first"},
    ApiFunction{"require", "require(name)",
                "a module of the lesson's folder or the shipped shared folder, loaded once"},
    ApiFunction{"say", "say(text)", "shows a line of text on the lesson card"},
    ApiFunction{"view", "view(name)", "sets the camera: \"front\", \"back\", \"side\" or \"top\""},
    ApiFunction{"hand", "hand(name)", "shows a \"right\" or \"left\" hand"},
    ApiFunction{"show", "show(what [, caption])",
                "poses the hand: an entry name or a code; only the caption is shown as text"},
    ApiFunction{"spell", "spell(word [, lps [, caption]])",
                "fingerspells a word at 0.5 to 6 letters per second (default 2)"},
    ApiFunction{"play", "play(what [, speed [, caption]])",
                "plays an animation (an entry name or FRAME:CODE text), speed 0.25 to 4"},
    ApiFunction{"moves", "moves(what)",
                "true when an entry or code is an animation (play it), false for a pose (show it)"},
    ApiFunction{"wait", "wait(seconds)", "pauses, 0 to 600 seconds"},
    ApiFunction{"ask", "ask(question, answer)",
                "ok, typed: a typed answer, one string or a list of accepted ones"},
    ApiFunction{"choose", "choose(question, choices, right)",
                "ok, choice: multiple choice among 2 to 12 strings"},
    ApiFunction{"reproduce", "reproduce(target [, caption [, tolerance_mm]])",
                "ok, mm, hint: the student makes the shape with the letter keys"},
    ApiFunction{"record", "record(item, ok [, lps])", "keeps a result for the student's progress"},
    ApiFunction{"entries", "entries(category)", "the entry names of a library category"},
    ApiFunction{"pick", "pick(source [, n])",
                "one random item of a list or category, or a list of n different ones"},
    ApiFunction{"shuffle", "shuffle(source)", "a new list of all the items in random order"},
};

} // namespace

std::span<const ApiFunction> lessonApiFunctions() {
    return kFunctions;
}

const ApiFunction* findApiFunction(std::string_view name) {
    for (const ApiFunction& f : kFunctions)
        if (f.name == name)
            return &f;
    return nullptr;
}

} // namespace hc::scripting

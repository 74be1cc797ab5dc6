#include "lesson_api_list.h"

namespace hc::scripting {
namespace {

constexpr LessonApiFunction kFunctions[] = {
    {"lesson", "lesson{title = T, level = N, description = D, prerequisites = {T1}}",
     "the header: call it once, first; title is required, level 0-99"},
    {"say", "say(text)", "a line of text on the lesson card, held until read"},
    {"view", "view(name)", "the camera: \"front\", \"back\", \"side\" or \"top\""},
    {"hand", "hand(name)", "shows a \"right\" or \"left\" hand"},
    {"show", "show(what [, caption])",
     "poses the hand: an entry name or a code; only the caption is shown as text"},
    {"spell", "spell(word [, lps [, caption]])",
     "fingerspells a word at 0.5-6 letters per second (default 2); the word is not shown"},
    {"play", "play(what [, speed [, caption]])",
     "plays an animation: an entry name or FRAME:CODE text, 0.25-4 times its rate"},
    {"wait", "wait(seconds)", "pauses, 0 to 600 seconds"},
    {"ask", "ask(question, answer)",
     "a typed answer (a string or a list of accepted ones); returns ok, typed"},
    {"choose", "choose(question, choices, right)",
     "multiple choice among 2-12 strings, right by value or number; returns ok, choice"},
    {"reproduce", "reproduce(target [, caption [, tolerance_mm]])",
     "the student makes the shape with the letter keys; returns ok, mm, hint"},
    {"record", "record(item, ok [, lps])",
     "keeps a result for the student's progress, optionally at a speed"},
    {"entries", "entries(category)",
     "the entry names of a library category: \"fingerspelling\", \"number\", ..."},
    {"pick", "pick(source [, n])",
     "one random item of a list or category, or a list of n different ones"},
    {"shuffle", "shuffle(source)", "a new list of all the items in random order"},
};

} // namespace

std::span<const LessonApiFunction> lessonApiFunctions() {
    return kFunctions;
}

} // namespace hc::scripting

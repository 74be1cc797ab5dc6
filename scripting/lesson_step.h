#pragma once
// What a running lesson asks its front end to do next, and how an answer was graded.

#include "fingerspelling.h"
#include "motion.h"

#include <string>
#include <vector>

namespace hc::scripting {

enum class StepKind {
    Say,       ///< show `text` to the student
    View,      ///< set the camera: `text` is front, back, side or top
    Hand,      ///< show a right or left hand: `text`
    Show,      ///< pose the hand: `motion` (a still or an animation) from `subject`, with `text`
    Spell,     ///< play `motion`, the fingerspelled `subject`, at `lettersPerSecond`
    Play,      ///< play the animation `motion` of `subject` at `speed` times its rate
    Wait,      ///< pause for `seconds`
    Ask,       ///< typed question `text`: call answer()
    Choose,    ///< multiple choice `text` among `choices`: call answer() with one of them
    Reproduce, ///< make the hand shape `subject` with the keyboard: call reproduced() or answer()
    Record,    ///< store a result: `subject` right or not, optional `lettersPerSecond`
    Finished,  ///< the script ended
    Failed,    ///< the script failed or broke a limit: `error`
};

/// Lower-case name of a step kind ("say", "show", ...).
const char* stepName(StepKind kind);

struct Step {
    StepKind kind = StepKind::Finished;
    std::string text;                 ///< caption, question, message, view or hand name
    /// What the step is about, as the lesson wrote it (empty for the other kinds):
    /// Show, Play, Reproduce: the first argument, a library entry's name or else a code (what
    /// it resolved to is in `code`); Spell: the word to fingerspell; Record: the item the
    /// result is for (a letter, a word), stored as the attempt's item (db/progress.h).
    std::string subject;
    std::string code;                 ///< the code or animation text that was shown / expected
    Motion motion;                    ///< what to show (Show, Spell, Play)
    std::vector<SpelledLetter> letters; ///< Spell: where each letter sits in `motion`
    std::vector<std::string> choices; ///< Choose
    double lettersPerSecond = 0;      ///< Spell; Record (0 = none)
    double speed = 1;                 ///< Play: multiple of the animation's own rate
    double seconds = 0;               ///< Wait; the duration of Spell and Play
    double toleranceMm = 0;           ///< Reproduce
    bool ok = false;                  ///< Record
    Error error;                      ///< Failed: "FILE:LINE: message" and a traceback
};

/// How the student's answer to the current question was graded.
struct Grade {
    bool ok = false;
    bool skipped = false;
    std::string given;     ///< the answer as given ("" when skipped)
    std::string expected;  ///< the right answer as the student would type it
    std::string hint;      ///< reproduce: "index tip is 24 mm off"; a bad code's error
    double distanceMm = 0; ///< reproduce: distance of the joint furthest off
};

} // namespace hc::scripting

#pragma once
// What a lesson needs from the front end: the library. app/session/libraryhost.h implements
// it over db::Library for the desktop and the CLI; the runtime itself never sees the database.

#include "code.h"
#include "fingerspelling.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc::scripting {

class LessonHost {
public:
    virtual ~LessonHost() = default;
    /// The code or animation text of a library entry (names are case-insensitive), or nullopt.
    virtual std::optional<std::string> codeOf(std::string_view name) = 0;
    /// The entry names of a category ("fingerspelling", "number", ...) in library order;
    /// nullopt for a category that does not exist.
    virtual std::optional<std::vector<std::string>> namesIn(std::string_view category) = 0;
    /// The resolver of ASL references (`0B0`) in codes; nullptr: the built-in table.
    virtual const AslResolver* resolver() { return nullptr; }
    /// The letter shapes words are spelled with.
    virtual const LetterProvider& letters() { return builtinLetterProvider(); }
    /// Plans the transitions of spelled words (nullptr: straight interpolation). The front ends
    /// that show the hand pass core/hand's collision-aware planner, so that a spell step's
    /// motion and seconds are what the student sees.
    virtual const TransitionPlanner* transitionPlanner() { return nullptr; }
};

/// How a lesson spells `word` at `lettersPerSecond` (the lessons' range, fingerspelling.h):
/// the host's letters and planner, the hand relaxed at both ends with the last letter held a
/// moment. The spell() step and a front end's replay at other letters per second both use it,
/// so a replay is the same animation, only slower or faster.
Result<Spelling> spellForLesson(std::string_view word, double lettersPerSecond,
                                LessonHost& host);

/// A host with no library: no entries, no categories (metadata reading, tests).
class EmptyHost : public LessonHost {
public:
    std::optional<std::string> codeOf(std::string_view) override { return std::nullopt; }
    std::optional<std::vector<std::string>> namesIn(std::string_view) override {
        return std::nullopt;
    }
};

} // namespace hc::scripting

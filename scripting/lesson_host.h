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
};

/// A host with no library: no entries, no categories (metadata reading, tests).
class EmptyHost : public LessonHost {
public:
    std::optional<std::string> codeOf(std::string_view) override { return std::nullopt; }
    std::optional<std::vector<std::string>> namesIn(std::string_view) override {
        return std::nullopt;
    }
};

} // namespace hc::scripting

#pragma once
// A library entry: a named static code or keyframe animation with its metadata.

#include "result.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc::db {

enum class Category { Fingerspelling, Number, Handshape, Manipulative, Gesture, Custom };
constexpr int kCategoryCount = 6;

/// Lower-case name used in files and on the command line ("fingerspelling", ...).
std::string_view categoryName(Category c);
/// The category of a name (case-insensitive), or nullopt.
std::optional<Category> categoryFromName(std::string_view name);
/// "fingerspelling, number, ..." for error messages.
std::string categoryList();

struct Entry {
    std::string name; ///< unique, case-insensitive
    Category category = Category::Custom;
    std::string code;              ///< a static code, or an animation "FRAME:CODE FRAME:CODE ..."
    std::string profile = "paper"; ///< quantization profile the code was made in
    std::string notes;             ///< description a student can read
    std::vector<std::string> tags; ///< lower-case, sorted, unique
    std::string author;
    std::int64_t created = 0;  ///< Unix seconds, UTC
    std::int64_t modified = 0; ///< Unix seconds, UTC
    bool builtin = false;      ///< shipped content the user has not edited
    int contentVersion = 0;    ///< version of the seed content a built-in entry came from

    /// True when `code` holds a keyframe animation rather than one pose.
    bool isAnimation() const { return isAnimationText(code); }
    /// True for code text in the animation form (it contains a FRAME: prefix).
    static bool isAnimationText(std::string_view code);
};

/// Checks an entry name: 1..100 characters, no control characters,
/// no surrounding blanks, no leading '#'.
Status validateName(std::string_view name);
/// Splits "a, b c" into lower-case, sorted, unique tags (separators: comma, blank).
std::vector<std::string> parseTags(std::string_view text);
/// "a,b,c".
std::string joinTags(const std::vector<std::string>& tags);
/// Lower-cases ASCII letters (names compare case-insensitively in ASCII, like SQLite NOCASE).
std::string foldCase(std::string_view s);
/// The value of an English number name ("Zero".."Twenty", "Thirty".."Ninety"), else -1.
int numberValue(std::string_view name);

} // namespace hc::db

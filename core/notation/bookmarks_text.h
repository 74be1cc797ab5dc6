#pragma once
// The bookmarks text format (docs/spec.md §4.3), the paper's list of codes:
//
//   # thumb positions
//   a4b3c3DhLm4n9o6pq5r9s6T   0B0
//   Ah2PT3
//
// * Codes are separated by white space (blanks, tabs, line breaks); any number per line.
// * A line whose first non-blank character is '#' is a comment. A '#' elsewhere is an error.
// * Each code is one white-space-free token in any form the code grammar accepts (raw,
//   compact, ASL references); errors name the 1-based line and column (UTF-8 characters).
// * Saving writes one code per line. An empty (neutral) code cannot be written: white space
//   separates the codes, so it would vanish; formatBookmarks leaves it out.
// * A name: the comment line `#: NAME` names the first code of the next line that has codes
//   (a later `#: ` line before it replaces the name). To a reader of the paper's format it is
//   a comment like any other, so named files stay paper files; names are written the same way,
//   so a named file read and written again is the same bytes. A name is one line: line breaks
//   in it are written as spaces.

#include "code.h"
#include "result.h"

#include <string>
#include <string_view>
#include <vector>

namespace hc {

/// One code read from a bookmarks text, as written, with where it starts.
struct BookmarkToken {
    std::string code; ///< the token exactly as written
    std::string name; ///< from a `#: NAME` line before it ("" when unnamed)
    PoseVector pose{};
    int line = 0;   ///< 1-based
    int column = 0; ///< 1-based, in UTF-8 characters
};

/// Reads bookmarks text; ASL references resolve through `resolver` (nullptr: built-in).
/// The first bad token is the error, with its line and column.
Result<std::vector<BookmarkToken>> parseBookmarks(std::string_view text,
                                                  const AslResolver* resolver = nullptr);

/// One code per line, as given (blank codes are left out: white space separates codes, so an
/// empty one cannot be written), each followed by a line break.
std::string formatBookmarks(const std::vector<std::string>& codes);

/// A code to write and its name ("" for none).
struct NamedCode {
    std::string code;
    std::string name;
};
/// As above, each named code after its `#: NAME` line.
std::string formatBookmarks(const std::vector<NamedCode>& codes);

} // namespace hc

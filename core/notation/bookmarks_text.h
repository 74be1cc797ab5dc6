#pragma once
// The bookmarks text format (SPEC §4.3), the paper's list of codes:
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

#include "code.h"
#include "result.h"

#include <string>
#include <string_view>
#include <vector>

namespace hc {

/// One code read from a bookmarks text, as written, with where it starts.
struct BookmarkToken {
    std::string code; ///< the token exactly as written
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

} // namespace hc

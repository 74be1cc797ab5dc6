#pragma once
// Shared by the fuzz targets: how a broken invariant is reported, and where an error may point.

#include "result.h"
#include "text.h"

#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

namespace hc::fuzz {

/// Invariant broken: report and crash so that libFuzzer (or ctest) records the input.
[[noreturn]] inline void fail(const char* target, const char* what, std::string_view input) {
    std::fprintf(stderr, "%s: %s (input of %zu bytes)\n", target, what, input.size());
    std::abort();
}

/// The lines of a text as the readers number them (core/notation/text.h).
using text::splitLines;

/// True when `column` (1-based, in characters) is on `line` or just after its end; 0 passes
/// only when `unknownAllowed`.
inline bool columnWithin(int column, std::string_view line, bool unknownAllowed) {
    if (column == 0)
        return unknownAllowed;
    return column >= 1 && column <= text::columnOf(line, line.size());
}

/// True when an error names a line of `lines` and a column on it (or, when allowed, none).
inline bool positionWithin(const Error& e, const std::vector<std::string_view>& lines,
                           bool unknownColumnAllowed) {
    if (e.line < 1 || static_cast<std::size_t>(e.line) > lines.size())
        return false;
    return columnWithin(e.column, lines[static_cast<std::size_t>(e.line) - 1],
                        unknownColumnAllowed);
}

/// Byte offset of 1-based character column `column` of `line`, walking from a known point:
/// byte `offset` is at column `from` (from <= column). line.size() past its end.
inline std::size_t offsetOfColumnFrom(std::string_view line, std::size_t offset, int from,
                                      int column) {
    std::size_t i = offset;
    for (int c = from; c < column && i < line.size(); ++c) {
        ++i;
        while (i < line.size() && text::isContinuationByte(static_cast<unsigned char>(line[i])))
            ++i;
    }
    return i;
}

/// Byte offset of a 1-based character column of `line` (line.size() past its end).
inline std::size_t offsetOfColumn(std::string_view line, int column) {
    return offsetOfColumnFrom(line, 0, 1, column);
}

} // namespace hc::fuzz

#pragma once
// Small text helpers every reader shares: lines, UTF-8 columns and validation, ASCII case
// folding, number formatting, and moving an Error to where its text sits in a larger document.

#include "result.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hc::text {

/// The lines of `text` as the readers number them (line N is element N - 1), each without its
/// line end: split at every '\n', then one '\r' ending a line is dropped, so "\r\n" and "\n"
/// texts read alike. A final line without a newline is a line; a text ending in '\n' ends with
/// an empty line ("a\n" gives {"a", ""}), and "" gives {""}. The views point into `text`.
std::vector<std::string_view> splitLines(std::string_view text);
/// The tab-separated fields of `line`, empty ones kept ("a\t\tb" gives {"a", "", "b"}; ""
/// gives {""}). The views point into `line`.
std::vector<std::string_view> splitTabs(std::string_view line);

/// ASCII character classes of the text formats (no locale).
constexpr bool isAsciiLetter(unsigned char c) {
    return static_cast<unsigned>((c | 0x20) - 'a') < 26u;
}
constexpr bool isAsciiDigit(unsigned char c) {
    return static_cast<unsigned>(c - '0') < 10u;
}
/// True for a UTF-8 continuation byte (10xxxxxx).
constexpr bool isContinuationByte(unsigned char c) {
    return (c & 0xC0) == 0x80;
}
/// 1-based column of byte `offset` of `line`, counting UTF-8 characters (what an editor shows).
int columnOf(std::string_view line, std::size_t offset);
/// Length of the well-formed UTF-8 sequence at `offset` (1..4), or 0 for a byte that starts
/// none (stray continuation, overlong form, surrogate, beyond U+10FFFF, truncated).
std::size_t utf8SequenceLength(std::string_view text, std::size_t offset);
/// Byte offset of the first ill-formed UTF-8 sequence, or npos when `text` is valid UTF-8.
std::size_t findInvalidUtf8(std::string_view text);
/// How a message shows a control character.
enum class ControlEscapes {
    Hex,    ///< every control character as '\xNN'
    CStyle, ///< tab, line feed and carriage return as '\t', '\n', '\r'; others '\xNN'
};
/// The character at `offset` as a message quotes it: 'x' (a whole UTF-8 character), or
/// '\xNN' for a control character or a byte that starts no valid UTF-8 sequence.
std::string quoteCharacterAt(std::string_view text, std::size_t offset,
                             ControlEscapes escapes = ControlEscapes::Hex);
/// One byte as a message quotes it, whatever follows it: 'x' for printable ASCII, else '\xNN'.
std::string quoteByte(char c);

/// ASCII lower case (other bytes unchanged).
std::string toLowerAscii(std::string_view s);
/// Case-insensitive equality for ASCII letters (other bytes compare exactly).
bool equalsIgnoreCase(std::string_view a, std::string_view b);

/// A number as people write it: up to `significant` digits, no trailing zeros ("2", "0.25").
std::string formatNumber(double v, int significant = 6);
/// The shortest text that reads back as exactly `v`, never in exponent form ("1000000",
/// "29.97"): for numbers a file stores.
std::string formatExact(double v);

/// `e` as seen from an enclosing text: its line becomes `line` (when > 0) and its column, when
/// known, moves right by `columnOffset` characters.
Error relocate(Error e, int line, int columnOffset = 0);

} // namespace hc::text

// Fuzz target for the bookmarks reader (the headerless form of db/library_format.h): any
// bytes, also as a file name. Properties: entries are the input's white-space separated words
// outside comment lines, in order, each pointing at its own line and column and named
// "STEM k"; every file name gives valid entry names; the valid codes saved one per line
// (what saving bookmarks writes) read back as the same codes.

#include "code.h"
#include "fuzz_check.h"
#include "library_format.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace hc::db;

namespace {

[[noreturn]] void fail(const char* what, std::string_view input) {
    hc::fuzz::fail("fuzz_bookmarks", what, input);
}

bool isValidCode(std::string_view code) {
    hc::ParseOptions strict;
    strict.ignoreWhitespace = false;
    return hc::parseCode(code, strict).ok();
}

void checkEntries(const ParsedText& parsed, std::string_view input) {
    std::string_view text = input;
    if (text.substr(0, 3) == "\xef\xbb\xbf")
        text.remove_prefix(3);
    const auto lines = hc::fuzz::splitLines(text);
    for (const hc::Error& e : parsed.errors)
        if (e.message.empty() || !hc::fuzz::positionWithin(e, lines, true))
            fail("error without a message or outside the input", input);
    int lastLine = 0;
    std::size_t lastEnd = 0;
    // Where the last bookmark's code starts (byte, column): the next one on the same line is
    // found from there, so a line of many words is walked once, not once per word.
    std::size_t lastAt = 0;
    int lastColumn = 1;
    for (std::size_t k = 0; k < parsed.entries.size(); ++k) {
        const ParsedEntry& p = parsed.entries[k];
        const Entry& e = p.entry;
        if (e.name != "paper " + std::to_string(k + 1) || e.category != Category::Custom)
            fail("a bookmark is not named after the file and its place", input);
        if (e.code.empty() || e.code.find_first_of(" \t\r\f\v") != std::string::npos)
            fail("a bookmark code is empty or holds a blank", input);
        if (p.line < 1 || static_cast<std::size_t>(p.line) > lines.size() ||
            p.nameColumn != p.codeColumn)
            fail("a bookmark line is outside the input", input);
        const std::string_view line = lines[static_cast<std::size_t>(p.line) - 1];
        const bool onward = p.line == lastLine && p.codeColumn >= lastColumn;
        const std::size_t at =
            onward ? hc::fuzz::offsetOfColumnFrom(line, lastAt, lastColumn, p.codeColumn)
                   : hc::fuzz::offsetOfColumn(line, p.codeColumn);
        if (line.substr(at, e.code.size()) != e.code)
            fail("the column of a bookmark does not point at its code", input);
        if (p.line < lastLine || (p.line == lastLine && at < lastEnd))
            fail("bookmarks out of order or overlapping", input);
        lastLine = p.line;
        lastEnd = at + e.code.size();
        lastAt = at;
        lastColumn = p.codeColumn;
    }
}

void checkSaved(const ParsedText& parsed, std::string_view input) {
    std::vector<std::string> codes;
    std::string saved;
    for (const ParsedEntry& p : parsed.entries)
        if (isValidCode(p.entry.code)) {
            codes.push_back(p.entry.code);
            saved += p.entry.code + "\n";
        }
    const ParsedText again = parseLibraryText(saved, "paper.txt");
    if (again.format != TextFormat::Bookmarks || !again.errors.empty() ||
        again.entries.size() != codes.size())
        fail("saved bookmarks do not read back", input);
    for (std::size_t i = 0; i < codes.size(); ++i)
        if (again.entries[i].entry.code != codes[i] ||
            again.entries[i].line != static_cast<int>(i) + 1)
            fail("a saved bookmark reads back differently", input);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const ParsedText parsed = parseLibraryText(input, "some/folder/paper.txt");
    if (parsed.format == TextFormat::Bookmarks) {
        checkEntries(parsed, input);
        checkSaved(parsed, input);
    }
    // The input as a file name: whatever it is, the names made from it are valid.
    const ParsedText named = parseLibraryText("abc def", input);
    if (named.entries.size() != 2 || !named.errors.empty())
        fail("two codes under any file name are not two bookmarks", input);
    for (const ParsedEntry& p : named.entries)
        if (!validateName(p.entry.name))
            fail("a file name made an invalid bookmark name", input);
    return 0;
}

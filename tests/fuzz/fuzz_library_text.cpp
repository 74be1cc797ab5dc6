// Fuzz target for the library export reader (db/library_format.h): any bytes.
// Properties: every error and entry names a line (and column) inside the input; entries have
// valid, unique names and byName orders them; an entry with timing (version 2 only) stores
// the canonical header line "# fps=F interpolation=MODE" and its keys, which the code column
// points at; the entries written back with formatLibraryText (version 2 exactly when one has
// timing) read back the same, timing included, without errors, and writing them again
// changes nothing.

#include "animation_text.h"
#include "fuzz_check.h"
#include "library_format.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace hc::db;

namespace {

[[noreturn]] void fail(const char* what, std::string_view input) {
    hc::fuzz::fail("fuzz_library_text", what, input);
}

// Notes as they survive a write: line ends are normalised away (see escapeNotes).
std::string writtenNotes(std::string notes) {
    std::erase(notes, '\r');
    return notes;
}

bool sameEntry(const Entry& a, const Entry& b) {
    return a.name == b.name && a.category == b.category && a.code == b.code &&
           a.profile == b.profile && writtenNotes(a.notes) == writtenNotes(b.notes) &&
           a.tags == b.tags;
}

// The header line of an entry's code, or "" when it has no timing.
std::string_view timingLine(std::string_view code) {
    const std::size_t nl = code.find('\n');
    return nl == std::string_view::npos ? std::string_view() : code.substr(0, nl);
}

// The part of an entry's code the code column points at: the keys after the header line.
std::string_view keysOf(std::string_view code) {
    const std::size_t nl = code.find('\n');
    return nl == std::string_view::npos ? code : code.substr(nl + 1);
}

bool hasTiming(const Entry& e) {
    return !timingLine(e.code).empty();
}

void checkTiming(const Entry& e, int version, std::string_view input) {
    const std::string_view header = timingLine(e.code);
    if (header.empty())
        return;
    if (version < 2)
        fail("timing read from a version-1 file", input);
    const auto timing = hc::parseAnimation(header);
    if (!timing || !timing->empty())
        fail("the stored header line does not read as an animation header", input);
    const std::string canonical =
        "# fps=" + hc::text::formatExact(timing->fps()) +
        " interpolation=" + std::string(hc::interpolationName(timing->interpolation()));
    if (header != canonical)
        fail("the stored header line is not in its canonical form", input);
    const std::string_view keys = keysOf(e.code);
    if (keys.empty() || !hc::text::isAsciiDigit(static_cast<unsigned char>(keys[0])) ||
        keys.find_first_of("\n\t") != std::string_view::npos ||
        keys.find(':') == std::string_view::npos)
        fail("timing stored before something that is not a line of keys", input);
}

void checkStructure(const ParsedText& parsed, std::string_view input) {
    std::string_view text = input;
    if (text.substr(0, 3) == "\xef\xbb\xbf") // the reader skips a byte-order mark
        text.remove_prefix(3);
    const auto lines = hc::fuzz::splitLines(text);
    const int version = parsed.format == TextFormat::Library ? parsed.version : 0;
    for (const hc::Error& e : parsed.errors) {
        if (e.message.empty())
            fail("error without a message", input);
        if (!hc::fuzz::positionWithin(e, lines, true))
            fail("error position outside the input", input);
    }
    for (std::size_t i = 1; i < parsed.errors.size(); ++i)
        if (parsed.errors[i].line < parsed.errors[i - 1].line)
            fail("errors out of line order", input);
    for (const ParsedEntry& p : parsed.entries) {
        if (p.line < 1 || static_cast<std::size_t>(p.line) > lines.size())
            fail("entry line outside the input", input);
        const std::string_view line = lines[static_cast<std::size_t>(p.line) - 1];
        if (!hc::fuzz::columnWithin(p.codeColumn, line, false) ||
            !hc::fuzz::columnWithin(p.nameColumn, line, false))
            fail("entry column outside its line", input);
        const std::string_view keys = keysOf(p.entry.code);
        if (line.substr(hc::fuzz::offsetOfColumn(line, p.codeColumn), keys.size()) != keys)
            fail("the code column does not point at the code", input);
        checkTiming(p.entry, version, input);
        const std::string field = codeField(p.entry.code);
        if (field.find_first_of("\n\t") != std::string::npos)
            fail("codeField wrote more than one field", input);
        if (!validateName(p.entry.name))
            fail("accepted an invalid name", input);
    }
    if (parsed.byName.size() != parsed.entries.size())
        fail("byName does not list every entry once", input);
    std::vector<char> seen(parsed.entries.size(), 0);
    for (std::size_t k = 0; k < parsed.byName.size(); ++k) {
        const std::size_t i = parsed.byName[k];
        if (i >= seen.size() || seen[i]++)
            fail("byName is not a permutation", input);
        if (k > 0 && !(foldCase(parsed.entries[parsed.byName[k - 1]].entry.name) <
                       foldCase(parsed.entries[i].entry.name)))
            fail("names are not unique in byName order", input);
    }
}

void checkRoundTrip(const ParsedText& parsed, std::string_view input) {
    std::vector<Entry> entries;
    for (const ParsedEntry& p : parsed.entries)
        entries.push_back(p.entry);
    const std::string text = formatLibraryText(entries);
    const bool timed = std::any_of(entries.begin(), entries.end(), hasTiming);
    if (text.rfind(timed ? "# handcode-library 2 " : "# handcode-library 1 ", 0) != 0)
        fail("formatLibraryText wrote the wrong format version", input);
    const ParsedText again = parseLibraryText(text, "again.tsv");
    if (again.format != TextFormat::Library || !again.errors.empty())
        fail("formatLibraryText wrote text that does not read back", input);
    if (again.entries.size() != entries.size())
        fail("the entries read back are not the ones written", input);
    std::vector<Entry> back;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (!sameEntry(again.entries[i].entry, entries[i]))
            fail("an entry read back differs from the one written", input);
        back.push_back(again.entries[i].entry);
    }
    if (formatLibraryText(back) != text)
        fail("formatLibraryText is not idempotent", input);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const ParsedText parsed = parseLibraryText(input, "fuzz.tsv");
    checkStructure(parsed, input);
    if (parsed.format == TextFormat::Library)
        checkRoundTrip(parsed, input);
    return 0;
}

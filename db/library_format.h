#pragma once
// The text formats the library reads and writes (SPEC §4.3): "library export" and bookmarks.
//
// Library export, format version 1 (UTF-8, one entry per line):
//
//   # handcode-library 1 profile=paper
//   # name	category	code	notes	tags
//   Bent	handshape	a2bcD4g5Hk5o5ps5TU2	Fingers bent at the knuckles.	paper,table1
//   Ten	number	0:A2D4e3...u4w3 12:A2D4e3...u6w3 24:A2D4e3...u2w3	Thumb up, shaken.
//
// * The first non-blank line is the header: "# handcode-library VERSION key=value...".
//   Keys: profile (quantization profile of the entries, default paper) and content (the
//   content version of shipped seed files, default 0). Other keys are errors.
// * A line "# profile=NAME" switches the profile for the lines after it (export writes one
//   when entries of several profiles are exported). Any other line starting with '#' is a
//   comment; blank lines are ignored. Names therefore never start with '#'.
// * Fields are tab-separated: name, category, code or animation, notes, and an optional
//   fifth field of comma-separated tags. An animation is space-separated FRAME:CODE keys
//   at 30 fps. Notes escape a tab as \t, a line break as \n and a backslash as \\.
//
// Bookmarks (the paper's format): codes separated by white space, '#' comment lines. Entry
// k of file "dir/victory.txt" is named "victory k" (k counts codes from 1), category custom.
// A file is read as bookmarks when it has no header; a headerless line with three or more
// tabs is reported as a library export missing its header instead.

#include "entry.h"
#include "result.h"

#include <string>
#include <string_view>
#include <vector>

namespace hc::db {

/// The library export format version this program writes and reads.
constexpr int kLibraryFormatVersion = 1;

enum class TextFormat { Library, Bookmarks };

/// One entry read from text, with where it came from (for error positions).
struct ParsedEntry {
    Entry entry;
    int line = 0;       ///< 1-based line of the entry
    int nameColumn = 1; ///< 1-based column of what names it (a bookmark's own code)
    int codeColumn = 0; ///< 1-based column (characters) where the code field starts
};

struct ParsedText {
    TextFormat format = TextFormat::Library;
    int contentVersion = 0; ///< the header's content=N (seed files)
    std::vector<ParsedEntry> entries;
    std::vector<Error> errors;       ///< every problem found, in line order
    std::vector<std::size_t> byName; ///< indices of `entries` in case-insensitive name order
};

/// Reads library export or bookmark text; `sourceName` (a file name) names bookmark entries.
/// Checks structure, names, categories, profiles and duplicate names, not the codes.
ParsedText parseLibraryText(std::string_view text, std::string_view sourceName);

/// Writes entries, in the given order, in the library export format.
std::string formatLibraryText(const std::vector<Entry>& entries);

/// Notes with tab, line break and backslash escaped for one field.
std::string escapeNotes(std::string_view notes);
/// The inverse of escapeNotes; an unknown escape stays as written.
std::string unescapeNotes(std::string_view field);

} // namespace hc::db

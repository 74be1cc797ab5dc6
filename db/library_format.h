#pragma once
// The text formats the library reads and writes (docs/spec.md §4.3): library export, bookmarks.
//
// Library export, format version 2 (UTF-8, one entry per line):
//
//   # handcode-library 2 profile=paper
//   # name	category	code	notes	tags
//   Bent	handshape	a2bcD4g5Hk5o5ps5TU2	Fingers bent at the knuckles.	paper,table1
//   Ten	number	0:A2D4e3...u4w3 12:A2D4e3...u6w3 24:A2D4e3...u2w3	Thumb up, shaken.
//   Wave	gesture	fps=24 interpolation=smooth 0:e2 12:E2	Slow, smooth.
//
// * The first non-blank line is the header: "# handcode-library VERSION key=value...".
//   VERSION is 1 or 2. Keys: profile (quantization profile of the entries, default paper)
//   and content (the content version of shipped seed files, default 0). Other keys are errors.
// * A line "# profile=NAME" switches the profile for the lines after it (export writes one
//   when entries of several profiles are exported). Any other line starting with '#' is a
//   comment; blank lines are ignored. Names therefore never start with '#'.
// * Fields are tab-separated: name, category, code or animation, notes, and an optional
//   fifth field of comma-separated tags. An animation is space-separated FRAME:CODE keys.
//   Notes escape a tab as \t, a line break as \n and a backslash as \\.
// * Timing (version 2 only): an animation field may start with the words fps=N and/or
//   interpolation=flat|linear|stepped|smooth, the animation text header's settings
//   (core/notation/animation_text.h), followed by the keys; without them an animation plays
//   at 30 fps, flat. Each setting at most once, keys must follow, a pose takes none. The entry
//   stores such an animation as animation text: the header line "# fps=F interpolation=MODE"
//   (both settings, F as formatExact writes it), a line break, then the keys as written.
// * Version 1 is version 2 without timing: a version-1 field is taken as it is written
//   (so "fps=24 0:a" there is a bad code, not timing). Export writes version 1 when no entry
//   has timing, so older programs read the file, else version 2.
//
// Bookmarks (the paper's format): codes separated by white space, '#' comment lines. Entry
// k of file "dir/victory.txt" is named "victory k" (k counts codes from 1), category custom.
// A file is read as bookmarks when it has no header; a headerless line with three or more
// tabs is reported as a library export missing its header instead.

#include "animation.h"
#include "entry.h"
#include "result.h"

#include <string>
#include <string_view>
#include <vector>

namespace hc::db {

/// The newest library export format version: this program reads versions 1 to it.
constexpr int kLibraryFormatVersion = 2;

enum class TextFormat { Library, Bookmarks };

/// One entry read from text, with where it came from (for error positions).
struct ParsedEntry {
    Entry entry;
    int line = 0;       ///< 1-based line of the entry
    int nameColumn = 1; ///< 1-based column of what names it (a bookmark's own code)
    int codeColumn = 0; ///< 1-based column (characters) of the code field (after timing words)
};

struct ParsedText {
    TextFormat format = TextFormat::Library;
    int version = 1;        ///< the header's format version (1 unless it names a newer one)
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

/// The one-line code field export writes for a stored code: an animation's header line
/// becomes leading timing words, its keys are joined on one line, comment lines are dropped.
std::string codeField(std::string_view code);

/// The code a library entry stores for an animation: the keys (compact codes) on one line,
/// after the header line "# fps=F interpolation=MODE" unless the timing is 30 fps, flat.
std::string animationCode(const Animation& animation);

/// Notes with tab, line break and backslash escaped for one field.
std::string escapeNotes(std::string_view notes);
/// The inverse of escapeNotes; an unknown escape stays as written.
std::string unescapeNotes(std::string_view field);

} // namespace hc::db

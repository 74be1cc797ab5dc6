#pragma once
// The results CSV (docs/spec.md §4.3): what "Export student results as CSV…" writes on one
// machine and the Class view imports on another. A header line, then one line per answer:
//
//   date,student,lesson,item,answer,ok,speed
//   2026-12-20T09:15:02Z,Ann,The alphabet 1: A to I,B,B,yes,
//
// date UTC ISO 8601 to the second, ok `yes` or `no`, speed letters per second (empty for
// none). Fields are quoted as RFC 4180 says. A header saying `right` for `ok` (the word of
// files written by schema 4 and earlier) is read the same. Plain data, no SQLite.

#include "progress.h"
#include "result.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hc::db {

/// The largest results CSV read (a class's year of answers is a few MiB).
constexpr std::size_t kMaxResultsCsvBytes = 64u << 20;
/// The longest student, lesson or item field, in bytes.
constexpr std::size_t kMaxResultsCsvName = 200;

/// The header line the export writes (without its line break).
extern const char* const kResultsCsvHeader;

/// One answer read from a results CSV.
struct CsvAnswer {
    std::string student;
    Attempt attempt;
    int line = 0; ///< 1-based line where the record starts
};

/// A field quoted as RFC 4180 says when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s);
/// One CSV line of fields, comma-separated, ending in CRLF.
std::string csvLine(const std::vector<std::string>& fields);
/// Unix seconds as "YYYY-MM-DDTHH:MM:SSZ".
std::string isoDate(std::int64_t at);
/// A speed as the schema stores it: thousandths of a letter per second, 0 for none.
std::int64_t lettersPerSecondMilli(double lettersPerSecond);
/// A speed in letters per second as the export writes it ("" for 0).
std::string lettersPerSecondText(double lettersPerSecond);

/// Reads a whole results CSV. Any problem refuses the file: the error's line is the record's
/// (a quoted field may span lines) and its column the field's number (1 = date), the message
/// names the field: describe() gives "line 3, column 6: ok field: expected yes or no, found
/// 'maybe'".
Result<std::vector<CsvAnswer>> parseResultsCsv(std::string_view text);

} // namespace hc::db

#include "results_csv.h"

#include "text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace hc::db {
namespace {

constexpr int kFields = 7;
constexpr const char* kNames[kFields] = {"date",   "student", "lesson", "item",
                                         "answer", "ok",      "speed"};

struct Field {
    std::string text;
    int line = 0;
    bool quoted = false;
};

struct Record {
    std::vector<Field> fields;
    int line = 0;
};

// An error at a field: "line 4, column 6: ok field: expected yes or no, found 'maybe'".
Error at(int line, int column, const std::string& message) {
    const std::string field =
        column >= 1 && column <= kFields ? std::string(kNames[column - 1]) + " field: " : "";
    return Error{field + message, line, column};
}

// Splits the text into records of fields (RFC 4180: quoted fields may hold commas, doubled
// quotes and line breaks; a line ends with CRLF or LF). Blank lines are skipped.
Result<std::vector<Record>> splitRecords(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") // a spreadsheet's UTF-8 byte order mark
        text.remove_prefix(3);
    std::vector<Record> records;
    Record record;
    Field field;
    int line = 1;
    bool quoted = false; // inside a quoted field
    bool closed = false; // the quoted field's closing quote was read
    bool fieldStarted = false;
    auto endField = [&] {
        record.fields.push_back(std::move(field));
        field = Field{};
        fieldStarted = closed = false;
    };
    auto endRecord = [&] {
        const bool blank =
            record.fields.size() == 1 && record.fields[0].text.empty() && !record.fields[0].quoted;
        if (!blank)
            records.push_back(std::move(record));
        record = Record{};
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (!fieldStarted) {
            fieldStarted = true;
            field.line = line;
            if (record.fields.empty())
                record.line = line;
            if (c == '"') {
                quoted = field.quoted = true;
                continue;
            }
        }
        const int column = int(record.fields.size()) + 1;
        if (c == '\0') // refused in a quoted field too: the export would not quote it
            return at(line, column, "a NUL byte (is this a text file?)");
        if (quoted) {
            if (c == '"') {
                if (i + 1 < text.size() && text[i + 1] == '"') {
                    field.text += '"';
                    ++i;
                } else {
                    quoted = false;
                    closed = true;
                }
                continue;
            }
            if (c == '\n')
                ++line;
            field.text += c;
            continue;
        }
        if (c == ',') {
            endField();
            continue;
        }
        if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
            continue;
        if (c == '\n') {
            endField();
            endRecord();
            ++line;
            continue;
        }
        if (closed)
            return at(line, column, "text after a quoted field's closing quote");
        if (c == '"')
            return at(line, column, "a quote inside a field that does not start with one");
        field.text += c;
    }
    if (quoted)
        return at(field.line, int(record.fields.size()) + 1,
                  "a quoted field is not closed before the end of the file");
    if (fieldStarted || !record.fields.empty()) {
        endField();
        endRecord();
    }
    return records;
}

bool digits(std::string_view s, std::size_t from, std::size_t n, int& value) {
    value = 0;
    for (std::size_t i = from; i < from + n; ++i) {
        if (s[i] < '0' || s[i] > '9')
            return false;
        value = value * 10 + (s[i] - '0');
    }
    return true;
}

// "YYYY-MM-DDTHH:MM:SSZ", a real date from 1970 to 9999.
bool parseIsoDate(std::string_view s, std::int64_t& out) {
    if (s.size() != 20 || s[4] != '-' || s[7] != '-' || s[10] != 'T' || s[13] != ':' ||
        s[16] != ':' || s[19] != 'Z')
        return false;
    int y, mo, d, h, mi, se;
    if (!digits(s, 0, 4, y) || !digits(s, 5, 2, mo) || !digits(s, 8, 2, d) ||
        !digits(s, 11, 2, h) || !digits(s, 14, 2, mi) || !digits(s, 17, 2, se))
        return false;
    static const int kDays[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    if (y < 1970 || mo < 1 || mo > 12 || d < 1 || d > kDays[mo - 1] ||
        (mo == 2 && d == 29 && !leap) || h > 23 || mi > 59 || se > 59)
        return false;
    std::tm tm{};
    tm.tm_year = y - 1900;
    tm.tm_mon = mo - 1;
    tm.tm_mday = d;
    tm.tm_hour = h;
    tm.tm_min = mi;
    tm.tm_sec = se;
    out = static_cast<std::int64_t>(timegm(&tm));
    return true;
}

bool hasControl(const std::string& s) {
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f)
            return true;
    return false;
}

// A name field: 1 to kMaxResultsCsvName bytes, no control characters.
std::string nameProblem(const std::string& s, const char* what) {
    if (s.empty())
        return std::string("empty (every answer names its ") + what + ")";
    if (s.size() > kMaxResultsCsvName)
        return "longer than " + std::to_string(kMaxResultsCsvName) + " bytes";
    if (hasControl(s))
        return "holds a control character";
    return "";
}

Status checkHeader(const Record& header) {
    for (int i = 0; i < kFields; ++i) {
        const std::string got = i < int(header.fields.size())
                                    ? text::toLowerAscii(header.fields[i].text)
                                    : std::string();
        const bool same = got == kNames[i] || (i == 5 && got == "right");
        if (!same)
            return at(header.line, i + 1,
                      "expected the header " + std::string(kResultsCsvHeader) + ", found '" + got +
                          "' (is this a file of Export student results as CSV?)");
    }
    if (header.fields.size() != kFields)
        return at(header.line, kFields + 1,
                  "the header has " + std::to_string(header.fields.size()) + " fields, not 7");
    return Ok{};
}

Result<CsvAnswer> readAnswer(const Record& r) {
    if (r.fields.size() != kFields)
        return at(r.line, 0,
                  std::to_string(r.fields.size()) + " fields, expected 7 (" + kResultsCsvHeader +
                      ")");
    const auto field = [&](int column) -> const std::string& { return r.fields[column - 1].text; };
    const auto line = [&](int column) { return r.fields[column - 1].line; };
    CsvAnswer out;
    out.line = r.line;
    if (!parseIsoDate(field(1), out.attempt.at))
        return at(line(1), 1,
                  "expected a UTC date such as 2026-12-20T09:15:02Z, found '" + field(1) + "'");
    out.student = field(2);
    for (int column : {2, 3, 4})
        if (std::string p = nameProblem(field(column), kNames[column - 1]); !p.empty())
            return at(line(column), column, p);
    out.attempt.lesson = field(3);
    out.attempt.item = field(4);
    out.attempt.answer = field(5);
    const std::string ok = text::toLowerAscii(field(6));
    if (ok != "yes" && ok != "no")
        return at(line(6), 6, "expected yes or no, found '" + field(6) + "'");
    out.attempt.ok = ok == "yes";
    if (!field(7).empty()) {
        char* end = nullptr;
        const double v = std::strtod(field(7).c_str(), &end);
        if (end != field(7).c_str() + field(7).size() || !std::isfinite(v) || v <= 0 || v > 100)
            return at(line(7), 7,
                      "expected letters per second (a number above 0, at most 100) or nothing, "
                      "found '" +
                          field(7) + "'");
        out.attempt.lettersPerSecond = v;
    }
    return out;
}

} // namespace

const char* const kResultsCsvHeader = "date,student,lesson,item,answer,ok,speed";

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos)
        return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"')
            out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csvLine(const std::vector<std::string>& fields) {
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i)
        out += (i ? "," : "") + csvField(fields[i]);
    return out + "\r\n";
}

std::string isoDate(std::int64_t at) {
    const std::time_t t = static_cast<std::time_t>(at);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::int64_t lettersPerSecondMilli(double lettersPerSecond) {
    return lettersPerSecond > 0 ? std::llround(lettersPerSecond * 1000) : 0;
}

std::string lettersPerSecondText(double lettersPerSecond) {
    if (lettersPerSecond <= 0)
        return "";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", lettersPerSecond);
    return buf;
}

Result<std::vector<CsvAnswer>> parseResultsCsv(std::string_view text) {
    if (text.size() > kMaxResultsCsvBytes)
        return Error{"larger than " + std::to_string(kMaxResultsCsvBytes >> 20) +
                         " MiB: not a results CSV",
                     1, 0};
    auto records = splitRecords(text);
    if (!records)
        return records.error();
    if (records->empty())
        return Error{
            "the file is empty (expected the header " + std::string(kResultsCsvHeader) + ")", 1, 0};
    if (Status s = checkHeader(records->front()); !s)
        return s.error();
    std::vector<CsvAnswer> out;
    out.reserve(records->size() - 1);
    for (std::size_t i = 1; i < records->size(); ++i) {
        auto answer = readAnswer((*records)[i]);
        if (!answer)
            return answer.error();
        out.push_back(std::move(answer).value());
    }
    return out;
}

} // namespace hc::db

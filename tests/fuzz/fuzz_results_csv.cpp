// Fuzz target for the results CSV reader (db/results_csv.h): any bytes.
// Properties: an error names a line inside the input (counting a last line without its line
// break) and a column that is a field of it (0: the whole record; 8: a header's extra field);
// every answer read has its student, lesson and item, a line inside the input, in increasing
// order; the answers written back as the export writes them read back the same, and writing
// them again gives the same bytes.

#include "fuzz_check.h"
#include "results_csv.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

using namespace hc::db;

namespace {

[[noreturn]] void fail(const char* what, std::string_view input) {
    hc::fuzz::fail("fuzz_results_csv", what, input);
}

int lineCount(std::string_view input) {
    return int(std::count(input.begin(), input.end(), '\n')) + 1;
}

std::string written(const std::vector<CsvAnswer>& answers) {
    std::string out = std::string(kResultsCsvHeader) + "\r\n";
    for (const CsvAnswer& a : answers)
        out += csvLine({isoDate(a.attempt.at), a.student, a.attempt.lesson, a.attempt.item,
                        a.attempt.answer, a.attempt.ok ? "yes" : "no",
                        lettersPerSecondText(a.attempt.lettersPerSecond)});
    return out;
}

bool same(const CsvAnswer& a, const CsvAnswer& b) {
    return a.student == b.student && a.attempt.at == b.attempt.at &&
           a.attempt.lesson == b.attempt.lesson && a.attempt.item == b.attempt.item &&
           a.attempt.answer == b.attempt.answer && a.attempt.ok == b.attempt.ok &&
           lettersPerSecondText(a.attempt.lettersPerSecond) ==
               lettersPerSecondText(b.attempt.lettersPerSecond);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    auto parsed = parseResultsCsv(input);
    if (!parsed) {
        const hc::Error& e = parsed.error();
        if (e.line < 1 || e.line > lineCount(input))
            fail("an error names a line outside the input", input);
        const int fields = int(std::count(input.begin(), input.end(), ',')) + 1;
        if (e.column < 0 || e.column > std::max(fields, 8))
            fail("an error names a column that is no field", input);
        if (e.message.empty())
            fail("an error without a message", input);
        return 0;
    }
    int last = 1;
    for (const CsvAnswer& a : *parsed) {
        if (a.student.empty() || a.attempt.lesson.empty() || a.attempt.item.empty())
            fail("an answer without its student, lesson or item", input);
        if (a.line <= last || a.line > lineCount(input))
            fail("an answer's line is outside the input or out of order", input);
        last = a.line;
    }
    const std::string text = written(*parsed);
    auto again = parseResultsCsv(text);
    if (!again)
        fail("what the export writes does not read back", input);
    if (again->size() != parsed->size())
        fail("written back, the answers read back a different number", input);
    for (std::size_t i = 0; i < again->size(); ++i)
        if (!same((*again)[i], (*parsed)[i]) && written({(*parsed)[i]}) != written({(*again)[i]}))
            fail("written back, an answer reads back different", input);
    if (written(*again) != text)
        fail("writing the answers again changes the bytes", input);
    return 0;
}

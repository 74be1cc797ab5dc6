// The shared text helpers (core/notation/text.h): lines, columns, UTF-8 validation, quoting, case
// folding, numbers and moving an error into a larger document.

#include "text.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace hc {
namespace {

using Lines = std::vector<std::string_view>;

TEST(TextLines, SplitAtNewlinesDroppingACarriageReturnBeforeEach) {
    EXPECT_EQ(text::splitLines("a\nb"), (Lines{"a", "b"}));
    EXPECT_EQ(text::splitLines("a\r\nb\r"), (Lines{"a", "b"}));   // CR LF, and a final '\r'
    EXPECT_EQ(text::splitLines("a\r\r\nb"), (Lines{"a\r", "b"})); // only one '\r' dropped
    EXPECT_EQ(text::splitLines("a\rb"), (Lines{"a\rb"}));         // a lone '\r' splits nothing
}

TEST(TextLines, CountALastLineAfterTheFinalNewlineAndOneLineInEmptyText) {
    EXPECT_EQ(text::splitLines(""), (Lines{""}));
    EXPECT_EQ(text::splitLines("a\n"), (Lines{"a", ""}));
    EXPECT_EQ(text::splitLines("\n\n"), (Lines{"", "", ""}));
    const std::string_view text = "xy\nz";
    EXPECT_EQ(text::splitLines(text)[1].data(), text.data() + 3); // views into the text
}

TEST(TextFields, SplitAtEveryTabKeepingEmptyFields) {
    EXPECT_EQ(text::splitTabs("name\tcode"), (Lines{"name", "code"}));
    EXPECT_EQ(text::splitTabs("a\t\tb\t"), (Lines{"a", "", "b", ""}));
    EXPECT_EQ(text::splitTabs(""), (Lines{""}));
    EXPECT_EQ(text::splitTabs("no tab"), (Lines{"no tab"}));
}

TEST(TextColumns, CountUtf8CharactersNotBytes) {
    EXPECT_EQ(text::columnOf("abc", 0), 1);
    EXPECT_EQ(text::columnOf("abc", 2), 3);
    EXPECT_EQ(text::columnOf("\xC3\xA9x", 2), 2);                 // é is one column
    EXPECT_EQ(text::columnOf("\xE2\x82\xAC\xE2\x82\xAC!", 6), 3); // two euro signs
    EXPECT_EQ(text::columnOf("ab", 99), 3); // past the end: the column after the last character
}

TEST(TextColumns, CountsLongLinesOfAnyBytesAsOneCharacterPerNonContinuationByte) {
    // given seeded random lines of every length up to 70 bytes (so the eight-byte steps and
    // the byte tail both run), mixing ASCII, lead, continuation and invalid bytes
    std::mt19937 rng(7);
    const unsigned char bytes[] = {'a', ' ', '\t', 0x7F, 0x80, 0xBF, 0xC3, 0xE2, 0xF0, 0xFF};
    for (int round = 0; round < 2000; ++round) {
        std::string line(rng() % 71, '\0');
        for (char& c : line)
            c = static_cast<char>(bytes[rng() % std::size(bytes)]);
        const std::size_t offset = rng() % (line.size() + 3);
        // then the column is one plus the bytes before the offset that start a character
        int expected = 1;
        for (std::size_t i = 0; i < offset && i < line.size(); ++i)
            expected += (static_cast<unsigned char>(line[i]) & 0xC0) == 0x80 ? 0 : 1;
        ASSERT_EQ(text::columnOf(line, offset), expected) << "round " << round;
    }
}

TEST(TextUtf8, AcceptsWellFormedSequencesAndFindsTheFirstBadByte) {
    EXPECT_EQ(text::utf8SequenceLength("a", 0), 1u);
    EXPECT_EQ(text::utf8SequenceLength("\xC3\xA9", 0), 2u);
    EXPECT_EQ(text::utf8SequenceLength("\xE2\x82\xAC", 0), 3u);
    EXPECT_EQ(text::utf8SequenceLength("\xF0\x9F\x91\x8B", 0), 4u);
    EXPECT_EQ(text::findInvalidUtf8("plain \xC3\xA9 text"), std::string_view::npos);
    EXPECT_EQ(text::findInvalidUtf8("ab\xFF"), 2u);
}

TEST(TextUtf8, RejectsOverlongSurrogateTruncatedAndOutOfRangeForms) {
    EXPECT_EQ(text::utf8SequenceLength("\xC0\x80", 0), 0u);         // overlong NUL
    EXPECT_EQ(text::utf8SequenceLength("\xE0\x80\x80", 0), 0u);     // overlong
    EXPECT_EQ(text::utf8SequenceLength("\xED\xA0\x80", 0), 0u);     // UTF-16 surrogate
    EXPECT_EQ(text::utf8SequenceLength("\xF4\x90\x80\x80", 0), 0u); // beyond U+10FFFF
    EXPECT_EQ(text::utf8SequenceLength("\xE2\x82", 0), 0u);         // truncated
    EXPECT_EQ(text::utf8SequenceLength("\x80", 0), 0u);             // stray continuation
    EXPECT_EQ(text::utf8SequenceLength("a", 5), 0u);                // past the end
}

TEST(TextQuote, ShowsWholeCharactersAndEscapesTheRest) {
    EXPECT_EQ(text::quoteCharacterAt("a!", 1), "'!'");
    EXPECT_EQ(text::quoteCharacterAt("x\xC3\xA9", 1), "'\xC3\xA9'");
    EXPECT_EQ(text::quoteCharacterAt("\xC3", 0), "'\\xC3'");
    EXPECT_EQ(text::quoteCharacterAt(std::string_view("\0", 1), 0), "'\\x00'");
    EXPECT_EQ(text::quoteCharacterAt("\x7F", 0), "'\\x7F'");
    EXPECT_EQ(text::quoteCharacterAt("\t", 0), "'\\x09'");
}

TEST(TextQuote, CStyleEscapesNameTabNewlineAndReturn) {
    using text::ControlEscapes;
    EXPECT_EQ(text::quoteCharacterAt("\t", 0, ControlEscapes::CStyle), "'\\t'");
    EXPECT_EQ(text::quoteCharacterAt("\n", 0, ControlEscapes::CStyle), "'\\n'");
    EXPECT_EQ(text::quoteCharacterAt("\r", 0, ControlEscapes::CStyle), "'\\r'");
    EXPECT_EQ(text::quoteCharacterAt("\x01", 0, ControlEscapes::CStyle), "'\\x01'");
}

TEST(TextQuote, QuoteByteNeverTakesTheRestOfACharacter) {
    EXPECT_EQ(text::quoteByte('a'), "'a'");
    EXPECT_EQ(text::quoteByte('\xC3'), "'\\xC3'");
    EXPECT_EQ(text::quoteByte('\x05'), "'\\x05'");
}

TEST(TextCase, ComparesAsciiLettersIgnoringCaseOnly) {
    EXPECT_TRUE(text::equalsIgnoreCase("BentFive", "bentfive"));
    EXPECT_FALSE(text::equalsIgnoreCase("Bent", "Bent5"));
    EXPECT_FALSE(text::equalsIgnoreCase("@", "`")); // not letters: compared exactly
    EXPECT_FALSE(text::equalsIgnoreCase("\xC3\xA9", "\xC3\x89"));
    EXPECT_EQ(text::toLowerAscii("Zero-NINE \xC3\x89"), "zero-nine \xC3\x89");
}

TEST(TextCharacterClasses, AreAsciiOnly) {
    EXPECT_TRUE(text::isAsciiLetter('q'));
    EXPECT_TRUE(text::isAsciiLetter('Q'));
    EXPECT_FALSE(text::isAsciiLetter('@'));
    EXPECT_FALSE(text::isAsciiLetter('['));
    EXPECT_FALSE(text::isAsciiLetter(0xC3));
    EXPECT_TRUE(text::isAsciiDigit('0'));
    EXPECT_FALSE(text::isAsciiDigit('a'));
}

TEST(TextNumbers, FormatAsPeopleWriteThem) {
    EXPECT_EQ(text::formatNumber(2.0), "2");
    EXPECT_EQ(text::formatNumber(0.25), "0.25");
    EXPECT_EQ(text::formatNumber(0.1 + 0.2), "0.3");
    EXPECT_EQ(text::formatNumber(1.0 / 3.0, 3), "0.333");
}

TEST(TextNumbers, FormatExactReadsBackWithoutExponents) {
    EXPECT_EQ(text::formatExact(1000000), "1000000");
    EXPECT_EQ(text::formatExact(29.97), "29.97");
    EXPECT_EQ(text::formatExact(30), "30");
    EXPECT_EQ(std::stod(text::formatExact(0.1 + 0.2)), 0.1 + 0.2);
}

TEST(TextRelocate, MovesAnErrorIntoTheEnclosingText) {
    const Error e{"unexpected '!'", 0, 3};
    const Error moved = text::relocate(e, 4, 10);
    EXPECT_EQ(moved.line, 4);
    EXPECT_EQ(moved.column, 13);
    EXPECT_EQ(moved.describe(), "line 4, column 13: unexpected '!'");
    // No line given: the line stays; no column known: none is invented.
    EXPECT_EQ(text::relocate(Error{"x", 2, 5}, 0).line, 2);
    EXPECT_EQ(text::relocate(Error{"x", 0, 0}, 1, 7).column, 0);
}

} // namespace
} // namespace hc

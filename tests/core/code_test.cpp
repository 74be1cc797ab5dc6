// Hand codes: parsing every typed form, compaction, vector algebra, ASL references, errors.

#include "asl_builtin.h"
#include "code.h"
#include "paper_codes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace hc {
namespace {

constexpr std::string_view kVictoryRaw = kPaperVictoryRaw;

// docs/spec.md §3, every row of Tables 1 and 2 (Ten as its three keys).
const std::vector<std::string> kPaperCodeTexts = [] {
    std::vector<std::string> codes;
    for (const PaperCode& p : kPaperCodes)
        codes.emplace_back(p.code);
    codes.emplace_back("A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu6w3");
    codes.emplace_back("A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu2w3");
    return codes;
}();

PoseVector parsed(std::string_view text, const ParseOptions& options = {}) {
    auto r = parseCode(text, options);
    EXPECT_TRUE(r.ok()) << text << ": " << (r.ok() ? "" : r.error().describe());
    return r.ok() ? *r : PoseVector{};
}

Error parseError(std::string_view text, const ParseOptions& options = {}) {
    auto r = parseCode(text, options);
    EXPECT_FALSE(r.ok()) << text << " parsed as " << (r.ok() ? compact(*r) : "");
    return r.ok() ? Error{} : r.error();
}

PoseVector plus(const PoseVector& a, const PoseVector& b) {
    auto r = add(a, b);
    EXPECT_TRUE(r.ok());
    return r.ok() ? *r : PoseVector{};
}

// A random in-range pose: most DOFs zero, like real codes.
PoseVector randomPose(std::mt19937& rng, int limit = 40) {
    std::uniform_int_distribution<int> value(-limit, limit);
    std::bernoulli_distribution used(0.4);
    PoseVector v{};
    for (int& x : v)
        x = used(rng) ? value(rng) : 0;
    return v;
}

// Keystrokes that reach v, with extra cancelling pairs, in random order.
std::string randomKeystrokes(std::mt19937& rng, const PoseVector& v) {
    std::string keys;
    for (int d = 0; d < kDofCount; ++d) {
        const char up = static_cast<char>('a' + d), down = static_cast<char>('A' + d);
        keys.append(static_cast<std::size_t>(std::abs(v[d])), v[d] > 0 ? up : down);
        const int pairs = std::uniform_int_distribution<int>(0, 2)(rng);
        for (int k = 0; k < pairs; ++k) {
            keys += up;
            keys += down;
        }
    }
    std::shuffle(keys.begin(), keys.end(), rng);
    return keys;
}

// The items ("a4", "B", "0B0") of a code, for shuffling whole items.
std::vector<std::string> items(const std::string& code) {
    std::vector<std::string> out;
    for (char c : code) {
        if (std::isalpha(static_cast<unsigned char>(c)) || out.empty())
            out.emplace_back(1, c);
        else
            out.back() += c;
    }
    return out;
}

TEST(Compact, PaperVictoryKeystrokesGiveThePaperCompactCode) {
    EXPECT_EQ(compact(parsed(kVictoryRaw)), "a4b3c3DhLm4n9o6pq5r9s6T");
}

TEST(ParseCode, PaperVictoryKeystrokesGiveThePaperVector) {
    const PoseVector expected = {4, 3, 3, -1, 0, 0, 0,  1, 0, 0, 0, -1, 4,
                                 9, 6, 1, 5,  9, 6, -1, 0, 0, 0, 0, 0,  0};
    EXPECT_EQ(parsed(kVictoryRaw), expected);
    EXPECT_EQ(formatVector(parsed(kVictoryRaw)),
              "[4,3,3,-1,0,0,0,1,0,0,0,-1,4,9,6,1,5,9,6,-1,0,0,0,0,0,0]");
}

TEST(Compact, EveryPaperCodeIsAlreadyCompact) {
    for (const auto& code : kPaperCodeTexts)
        EXPECT_EQ(compact(parsed(code)), code);
}

TEST(ParseCode, ReadsMultiDigitCounts) {
    const PoseVector v = parsed("a3b5c3h2m3n11o3p");
    EXPECT_EQ(v[dofIndex('n')], 11);
    EXPECT_EQ(v[dofIndex('p')], 1);
    EXPECT_EQ(parsed("j10")[dofIndex('j')], 10);
    EXPECT_EQ(parsed("A999")[0], -999);
}

TEST(ParseCode, AcceptsUnsortedAndMixedForms) {
    EXPECT_EQ(compact(parsed("a4Bba2")), "a6");
    EXPECT_EQ(compact(parsed("ca2B3bb")), "a2Bc");
    EXPECT_EQ(parsed("T s6 r8"), parsed("r8s6T"));
    EXPECT_EQ(parsed("ssssssrrrrrrrrT"), parsed("r8s6T"));
}

TEST(ParseCode, EmptyCodeIsNeutral) {
    EXPECT_EQ(parsed(""), neutralPose());
    EXPECT_EQ(parsed("  \t"), neutralPose());
    EXPECT_EQ(compact(neutralPose()), "");
}

TEST(ParseCode, IgnoresWhiteSpaceBetweenItemsWhenAsked) {
    EXPECT_EQ(parsed(" a4 b3\tc3\r\n"), parsed("a4b3c3"));
    // White space ends a count, so a reference may follow it.
    EXPECT_EQ(parsed("a1 0B0"), plus(parsed("a"), *builtinAslPose("B")));
}

TEST(ParseCode, RejectsWhiteSpaceInFileTokens) {
    ParseOptions strict;
    strict.ignoreWhitespace = false;
    const Error e = parseError("a4 b3", strict);
    EXPECT_EQ(e.column, 3);
    EXPECT_EQ(e.message, "unexpected ' '");
    EXPECT_EQ(parseError("a4\t", strict).message, "unexpected '\\t'");
}

TEST(ParseCode, RejectsACountSeparatedFromItsLetter) {
    const Error e = parseError("a 4");
    EXPECT_EQ(e.column, 3);
    EXPECT_EQ(e.message, "unexpected '4'");
}

TEST(ParseCode, RejectsZeroAndLeadingZeroCounts) {
    Error e = parseError("a0");
    EXPECT_EQ(e.column, 2);
    EXPECT_NE(e.message.find("at least 1"), std::string::npos) << e.message;
    e = parseError("ba05");
    EXPECT_EQ(e.column, 3);
    EXPECT_EQ(e.message, "count has a leading zero (05)");
    EXPECT_EQ(parseError("a00").column, 2);
    EXPECT_EQ(parseError("a0 ").column, 2);
}

TEST(ParseCode, ZeroAfterALetterFollowedByALetterStartsAReference) {
    EXPECT_EQ(parsed("a0B0"), plus(parsed("a"), *builtinAslPose("B")));
    EXPECT_FALSE(parseCode("a10B0").ok()); // greedy: a10, then B with a zero count
}

TEST(ParseCode, CountsUpTo999StepsPerDof) {
    EXPECT_EQ(parsed("a999")[0], 999);
    EXPECT_EQ(parsed("Aa1000")[0], 999); // the net count is what is limited
    EXPECT_EQ(parsed("a999A999")[0], 0);
}

TEST(ParseCode, RejectsANetCountBeyond999) {
    Error e = parseError("a1000");
    EXPECT_EQ(e.column, 1);
    EXPECT_EQ(e.message, "'a' exceeds 999 steps");
    e = parseError("bcda500a500");
    EXPECT_EQ(e.column, 8);
    EXPECT_EQ(e.message, "'a' exceeds 999 steps");
    e = parseError("A999A");
    EXPECT_EQ(e.column, 5);
    EXPECT_EQ(e.message, "'A' exceeds 999 steps");
}

TEST(ParseCode, HugeCountsAreErrorsNotWrapArounds) {
    for (std::string text : {"a99999999999999999999", "a4294967297", "a2147483648",
                             "a18446744073709551617", "Z99999999999999999999999999999999"}) {
        const Error e = parseError(text);
        EXPECT_EQ(e.column, 1) << text;
        EXPECT_NE(e.message.find("exceeds 999 steps"), std::string::npos) << text;
    }
    EXPECT_EQ(parseError("b2" + std::string(100000, '9')).column, 1);
}

TEST(AslReference, AddsTheShapeOfTheLetter) {
    const PoseVector b = *builtinAslPose("B");
    EXPECT_EQ(parsed("0B0"), b);
    EXPECT_EQ(parsed("0b0"), b);
    EXPECT_EQ(parsed("a0B0"), plus(parsed("a"), b));
    EXPECT_EQ(parsed("0B0a"), plus(parsed("a"), b));
    EXPECT_EQ(parsed("0Nine0"), parsed("a5b2ce7f8g2PT3"));
    EXPECT_EQ(parsed("0nInE0"), parsed("a5b2ce7f8g2PT3"));
}

TEST(AslReference, CanBeUndoneByKeystrokes) {
    // given the code of B, its negation after 0B0 is neutral
    const std::string minusB = compact(negate(*builtinAslPose("B")));
    EXPECT_EQ(parsed("0B0" + minusB), neutralPose());
}

TEST(AslReference, UnknownNameIsAnError) {
    const Error e = parseError("a0QQ0");
    EXPECT_EQ(e.column, 2);
    EXPECT_EQ(e.message, "unknown ASL reference '0QQ0'");
    EXPECT_EQ(parseError("0QQ0").describe(), "column 1: unknown ASL reference '0QQ0'");
}

TEST(AslReference, UnterminatedIsAnError) {
    Error e = parseError("0B");
    EXPECT_EQ(e.column, 1);
    EXPECT_EQ(e.message, "unterminated ASL reference '0B'");
    e = parseError("ab0");
    EXPECT_EQ(e.column, 3);
    EXPECT_NE(e.message.find("'0'"), std::string::npos) << e.message;
}

TEST(AslReference, EmptyIsAnError) {
    const Error e = parseError("a2 00");
    EXPECT_EQ(e.column, 4);
    EXPECT_EQ(e.message, "empty ASL reference '00'");
}

TEST(AslReference, OnlyLettersMayStandBetweenTheZeros) {
    Error e = parseError("0B5");
    EXPECT_EQ(e.column, 3);
    EXPECT_NE(e.message.find("unexpected '5'"), std::string::npos) << e.message;
    e = parseError("0B 0");
    EXPECT_EQ(e.column, 3);
    EXPECT_NE(e.message.find("unexpected ' '"), std::string::npos) << e.message;
}

TEST(AslReference, UsesTheGivenResolver) {
    std::vector<std::string> asked;
    const AslResolver resolver = [&](std::string_view name) -> std::optional<PoseVector> {
        asked.emplace_back(name);
        if (name != "Wave")
            return std::nullopt;
        PoseVector v{};
        v[dofIndex('u')] = 3;
        return v;
    };
    ParseOptions options;
    options.resolver = &resolver;
    EXPECT_EQ(compact(parsed("a0Wave0", options)), "au3");
    EXPECT_FALSE(parseCode("0B0", options).ok()); // the built-in table is not consulted
    EXPECT_EQ(asked, (std::vector<std::string>{"Wave", "B"}));
}

TEST(AslReference, EmptyResolverKnowsNothing) {
    const AslResolver empty;
    ParseOptions options;
    options.resolver = &empty;
    EXPECT_EQ(parseError("0B0", options).message, "unknown ASL reference '0B0'");
}

TEST(AslReference, ResultBeyond999IsAnError) {
    const AslResolver big = [](std::string_view) -> std::optional<PoseVector> {
        PoseVector v{};
        v[dofIndex('g')] = 600;
        return v;
    };
    ParseOptions options;
    options.resolver = &big;
    const Error e = parseError("0X0 0X0", options);
    EXPECT_EQ(e.column, 5);
    EXPECT_EQ(e.message, "'0X0' makes 'g' exceed 999 steps");
}

TEST(AslReference, MisbehavingResolverCannotOverflowTheSum) {
    const AslResolver wild = [](std::string_view) -> std::optional<PoseVector> {
        PoseVector v{};
        v[0] = std::numeric_limits<int>::min();
        return v;
    };
    ParseOptions options;
    options.resolver = &wild;
    const Error e = parseError("A999 0X0", options);
    EXPECT_EQ(e.column, 6);
    EXPECT_EQ(e.message, "'0X0' makes 'a' exceed 999 steps");
}

TEST(ParseError, DescribesLineAndColumn) {
    ParseOptions options;
    options.line = 3;
    const Error e = parseError("a4 b3 9", options);
    EXPECT_EQ(e.describe(), "line 3, column 7: unexpected '9'");
}

TEST(ParseError, EveryErrorNamesAColumnAndTheOffendingCharacter) {
    struct Case {
        std::string text;
        int column;
        std::string shown;
    };
    const std::vector<Case> cases = {
        {"9", 1, "'9'"},
        {"a4!", 3, "'!'"},
        {"a4-b", 3, "'-'"},
        {"a0", 2, "'0'"},
        {"a05", 2, "(05)"},
        {"a1000", 1, "'a'"},
        {"cC1001", 2, "'C'"},
        {"0B", 1, "'0B'"},
        {"00", 1, "'00'"},
        {"0QQ0", 1, "'0QQ0'"},
        {"0B_0", 3, "'_'"},
        {"a\x01", 2, "'\\x01'"},
        {"a\xFF", 2, "'\\xFF'"},
        {"a\xC3", 2, "'\\xC3'"},
        {"a\xC3\xA9", 2, "'\xC3\xA9'"}, // é
        {"\xE2\x82\xAC!", 1, "'\xE2\x82\xAC'"},
        {"a\xE2\x82\xAC", 2, "'\xE2\x82\xAC'"}, // €
        {"a\xED\xA0\x80", 2, "'\\xED'"},        // a UTF-16 surrogate is not UTF-8
        {std::string("a\0", 2), 2, "'\\x00'"},
    };
    for (const auto& c : cases) {
        const Error e = parseError(c.text);
        EXPECT_EQ(e.column, c.column) << c.text;
        EXPECT_NE(e.message.find(c.shown), std::string::npos) << c.text << ": " << e.message;
    }
}

TEST(Compact, IsIndependentOfKeystrokeOrder) {
    std::mt19937 rng(20040301);
    for (int round = 0; round < 500; ++round) {
        std::string keys = randomKeystrokes(rng, randomPose(rng));
        const std::string expected = compact(parsed(keys));
        std::shuffle(keys.begin(), keys.end(), rng);
        EXPECT_EQ(compact(parsed(keys)), expected) << keys;
    }
}

TEST(Compact, IsIndependentOfItemOrder) {
    std::mt19937 rng(7);
    for (const auto& code : kPaperCodeTexts) {
        auto parts = items(code);
        for (int round = 0; round < 20; ++round) {
            std::shuffle(parts.begin(), parts.end(), rng);
            std::string shuffled;
            for (const auto& p : parts)
                shuffled += p;
            EXPECT_EQ(compact(parsed(shuffled)), code) << shuffled;
        }
    }
}

TEST(Compact, KeystrokesCompactToTheirNetCounts) {
    std::mt19937 rng(11);
    for (int round = 0; round < 500; ++round) {
        const PoseVector v = randomPose(rng);
        EXPECT_EQ(parsed(randomKeystrokes(rng, v)), v);
    }
}

TEST(Compact, SelfCancellingPairsVanish) {
    std::mt19937 rng(12);
    EXPECT_EQ(compact(parsed("Cc")), "");
    EXPECT_EQ(compact(parsed("a4cC")), "a4");
    for (int round = 0; round < 300; ++round) {
        const PoseVector v = randomPose(rng);
        std::string code = compact(v);
        const char letter = static_cast<char>('a' + rng() % 26);
        const std::string pair = {letter, static_cast<char>(letter - 'a' + 'A')};
        // Insert between items so that no count is split.
        const auto parts = items(code);
        const std::size_t at = parts.empty() ? 0 : rng() % (parts.size() + 1);
        std::string withPair;
        for (std::size_t k = 0; k <= parts.size(); ++k) {
            if (k == at)
                withPair += pair;
            if (k < parts.size())
                withPair += parts[k];
        }
        EXPECT_EQ(compact(parsed(withPair)), code) << withPair;
    }
}

TEST(Compact, IsIdempotent) {
    std::mt19937 rng(13);
    for (int round = 0; round < 500; ++round) {
        const std::string keys = randomKeystrokes(rng, randomPose(rng));
        const auto once = compactCode(keys);
        ASSERT_TRUE(once.ok());
        const auto twice = compactCode(*once);
        ASSERT_TRUE(twice.ok());
        EXPECT_EQ(*twice, *once);
    }
}

TEST(Compact, ParsesBackToTheSameVector) {
    std::mt19937 rng(14);
    for (int round = 0; round < 1000; ++round) {
        const PoseVector v = randomPose(rng, round % 2 ? 999 : 12);
        EXPECT_EQ(parsed(compact(v)), v) << compact(v);
    }
}

TEST(Compact, WritesNegativesUpperCaseAndOmitsOnesAndZeros) {
    PoseVector v{};
    v[dofIndex('a')] = 1;
    v[dofIndex('b')] = -1;
    v[dofIndex('c')] = 12;
    v[dofIndex('d')] = -999;
    v[dofIndex('z')] = 2;
    EXPECT_EQ(compact(v), "aBc12D999z2");
}

TEST(Compact, HandlesOutOfRangeVectorsWithoutCrashing) {
    PoseVector v{};
    v[0] = std::numeric_limits<int>::min();
    v[1] = std::numeric_limits<int>::max();
    EXPECT_EQ(compact(v), "A2147483648b2147483647");
    EXPECT_EQ(negate(v)[1], -std::numeric_limits<int>::max());
}

TEST(Compact, AppendCompactAddsToTheBuffer) {
    std::string out = "x:";
    appendCompact(out, parsed("a4b3"));
    EXPECT_EQ(out, "x:a4b3");
}

TEST(CompactCode, ReportsParseErrors) {
    const auto r = compactCode("a4?");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().column, 3);
}

TEST(FormatVector, WritesTwentySixIntegersWithoutSpaces) {
    EXPECT_EQ(formatVector(neutralPose()), "[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0]");
    EXPECT_EQ(formatVector(parsed("A999z11")),
              "[-999,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,11]");
}

TEST(VectorAlgebra, AddingCodesIsConcatenatingThem) {
    std::mt19937 rng(15);
    for (int round = 0; round < 300; ++round) {
        const PoseVector a = randomPose(rng), b = randomPose(rng);
        EXPECT_EQ(parsed(compact(a) + compact(b)), plus(a, b));
    }
}

TEST(VectorAlgebra, AddSubtractAndNegateObeyTheGroupLaws) {
    std::mt19937 rng(16);
    for (int round = 0; round < 300; ++round) {
        const PoseVector a = randomPose(rng), b = randomPose(rng), c = randomPose(rng);
        EXPECT_EQ(plus(a, b), plus(b, a));
        EXPECT_EQ(plus(plus(a, b), c), plus(a, plus(b, c)));
        EXPECT_EQ(plus(a, neutralPose()), a);
        EXPECT_EQ(plus(a, negate(a)), neutralPose());
        EXPECT_EQ(negate(negate(a)), a);
        const auto d = difference(a, b);
        ASSERT_TRUE(d.ok());
        EXPECT_EQ(*d, plus(b, negate(a)));
        EXPECT_EQ(plus(a, *d), b); // executing the difference from a reaches b
    }
}

TEST(VectorAlgebra, AddOutOfRangeIsAnError) {
    const auto r = add(parsed("a999"), parsed("a"));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("'a' exceeds 999 steps"), std::string::npos);
    EXPECT_FALSE(difference(parsed("A999"), parsed("a999")).ok());
    EXPECT_TRUE(difference(parsed("A500"), parsed("a499")).ok());
}

TEST(BuiltinAslTable, EveryEntryIsACompactCodeWithALetterOnlyName) {
    std::set<std::string> seen;
    for (const auto& [name, code] : builtinAslTable()) {
        ParseOptions strict;
        strict.ignoreWhitespace = false;
        const auto r = parseCode(code, strict);
        ASSERT_TRUE(r.ok()) << name << ": " << r.error().describe();
        EXPECT_EQ(compact(*r), code) << name;
        ASSERT_FALSE(name.empty());
        std::string lower;
        for (char c : name) {
            EXPECT_TRUE(std::isalpha(static_cast<unsigned char>(c))) << name;
            lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
        EXPECT_TRUE(seen.insert(lower).second) << "duplicate name " << name;
        EXPECT_EQ(builtinAslPose(name), *r) << name;
    }
}

TEST(BuiltinAslTable, HoldsThePaperShapesAndTheAlphabet) {
    const std::vector<std::pair<std::string, std::string>> paper = {
        {"Bent", kPaperCodeTexts[0]},       {"BentL", kPaperCodeTexts[1]},
        {"BentFive", kPaperCodeTexts[2]},   {"BentV", kPaperCodeTexts[3]},
        {"Curved", kPaperCodeTexts[4]},     {"CurvedThree", kPaperCodeTexts[5]},
        {"FlattenedO", kPaperCodeTexts[6]}, {"Open", kPaperCodeTexts[7]},
        {"Zero", kPaperCodeTexts[8]},       {"One", kPaperCodeTexts[9]},
        {"Two", kPaperCodeTexts[10]},       {"Three", kPaperCodeTexts[11]},
        {"Four", kPaperCodeTexts[12]},      {"Five", kPaperCodeTexts[13]},
        {"Six", kPaperCodeTexts[14]},       {"Seven", kPaperCodeTexts[15]},
        {"Eight", kPaperCodeTexts[16]},     {"Nine", kPaperCodeTexts[17]},
        {"Ten", kPaperCodeTexts[18]},
    };
    for (const auto& [name, code] : paper)
        EXPECT_EQ(builtinAslPose(name), parsed(code)) << name;
    for (char c = 'A'; c <= 'Z'; ++c)
        EXPECT_TRUE(builtinAslPose(std::string(1, c)).has_value()) << c;
}

TEST(BuiltinAslTable, LooksNamesUpIgnoringCase) {
    EXPECT_EQ(builtinAslPose("bentl"), builtinAslPose("BentL"));
    EXPECT_EQ(builtinAslPose("FLATTENEDO"), builtinAslPose("FlattenedO"));
    EXPECT_FALSE(builtinAslPose("Bent5").has_value());
    EXPECT_FALSE(builtinAslPose("").has_value());
    EXPECT_EQ(builtinAslResolver()("v"), builtinAslPose("V"));
}

} // namespace
} // namespace hc

// Animation timing (fps, interpolation) in library entries and in the library export text.
#include "animation_text.h"
#include "library_format.h"
#include "motion.h"
#include "test_util.h"

using namespace hc::db;
using namespace hc::db::test;

namespace {

// The paper's Ten, keyed at 0, 12, 24 with the given timing.
hc::Animation ten(double fps, hc::Interpolation mode) {
    auto a = hc::parseAnimation("0:A2u4 12:A2u6 24:A2u2");
    EXPECT_TRUE(a.ok());
    hc::Animation out = a.ok() ? *a : hc::Animation{};
    EXPECT_TRUE(out.setFps(fps).ok());
    out.setInterpolation(mode);
    return out;
}

hc::Animation parsed(const std::string& code) {
    hc::MotionOptions options;
    options.ignoreWhitespace = false;
    auto motion = hc::parseMotion(code, options);
    EXPECT_TRUE(motion.ok()) << code;
    EXPECT_TRUE(motion.ok() && motion->isAnimation()) << code;
    return motion.ok() && motion->isAnimation() ? motion->animation() : hc::Animation{};
}

Entry entryWith(const std::string& name, const std::string& code) {
    Entry e;
    e.name = name;
    e.category = Category::Gesture;
    e.code = code;
    e.notes = "Timed.";
    return e;
}

std::string firstError(const ParsedText& p) {
    return p.errors.empty() ? std::string() : p.errors.front().describe();
}

} // namespace

TEST(AnimationCode, HoldsTheTimingOnlyWhenItIsNotTheDefault) {
    EXPECT_EQ(animationCode(ten(30, hc::Interpolation::Flat)), "0:A2u4 12:A2u6 24:A2u2");
    EXPECT_EQ(animationCode(ten(24, hc::Interpolation::Smooth)),
              "# fps=24 interpolation=smooth\n0:A2u4 12:A2u6 24:A2u2");
    EXPECT_EQ(animationCode(ten(29.97, hc::Interpolation::Flat)),
              "# fps=29.97 interpolation=flat\n0:A2u4 12:A2u6 24:A2u2");
}

TEST(AnimationCode, ParsesBackToTheSameAnimation) {
    for (auto mode : {hc::Interpolation::Flat, hc::Interpolation::Linear,
                      hc::Interpolation::Stepped, hc::Interpolation::Smooth})
        for (double fps : {30.0, 12.0, 59.94}) {
            const hc::Animation a = ten(fps, mode);
            EXPECT_EQ(parsed(animationCode(a)), a) << animationCode(a);
        }
}

TEST(LibraryTiming, SavedEntryReloadsWithItsFpsAndInterpolation) {
    // given an animation at 12 fps, stepped, saved as an entry
    ScratchDir dir;
    const hc::Animation a = ten(12, hc::Interpolation::Stepped);
    {
        auto library = openOrFail(dir.file("lib.sqlite"), /*seed=*/false);
        ASSERT_TRUE(library);
        ASSERT_TRUE(library->save(entryWith("Slow Ten", animationCode(a))).ok());
    }
    // when the library file is opened again
    auto library = openOrFail(dir.file("lib.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    auto found = library->find("Slow Ten");
    ASSERT_TRUE(found.ok() && found->has_value());
    // then its animation has the same keys, fps and interpolation
    const hc::Animation back = parsed((*found)->code);
    EXPECT_EQ(back.fps(), 12);
    EXPECT_EQ(back.interpolation(), hc::Interpolation::Stepped);
    EXPECT_EQ(back, a);
    auto check = library->check();
    ASSERT_TRUE(check.ok());
    EXPECT_TRUE(check->ok());
}

TEST(LibraryTiming, ExportWritesVersion2WithTimingWordsAndImportRestoresThem) {
    // given a library with a timed and an untimed animation
    ScratchDir dir;
    auto library = openOrFail(dir.file("a.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    const hc::Animation timed = ten(24, hc::Interpolation::Linear);
    ASSERT_TRUE(library->save(entryWith("Timed", animationCode(timed))).ok());
    ASSERT_TRUE(library->save(entryWith("Plain", "0:a 10:b")).ok());
    // when it is exported
    auto text = library->exportText();
    ASSERT_TRUE(text.ok());
    // then the header says version 2 and the field holds the timing on one line
    EXPECT_EQ(text->rfind("# handcode-library 2 profile=paper\n", 0), 0u) << *text;
    EXPECT_NE(text->find("Timed\tgesture\tfps=24 interpolation=linear 0:A2u4 12:A2u6 24:A2u2\t"),
              std::string::npos)
        << *text;
    EXPECT_NE(text->find("Plain\tgesture\t0:a 10:b\t"), std::string::npos);
    // and imported into another library and exported again, everything is identical
    auto other = openOrFail(dir.file("b.sqlite"), /*seed=*/false);
    ASSERT_TRUE(other);
    auto report = other->importText(*text, "export.tsv");
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    auto found = other->find("Timed");
    ASSERT_TRUE(found.ok() && found->has_value());
    EXPECT_EQ((*found)->code, animationCode(timed));
    EXPECT_EQ(parsed((*found)->code), timed);
    auto again = other->exportText();
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, *text);
}

TEST(LibraryTiming, ThroughKeysSurviveSaveExportAndImport) {
    // given an animation with a key passed through (FRAME~:CODE), as a planned spelling has
    auto a = hc::parseAnimation("0:A2u4 12~:A2u6 24:A2u2");
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(animationCode(*a), "0:A2u4 12~:A2u6 24:A2u2");
    ScratchDir dir;
    auto library = openOrFail(dir.file("a.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    ASSERT_TRUE(library->save(entryWith("Passing", animationCode(*a))).ok());
    // when it is exported and imported into another library
    auto text = library->exportText();
    ASSERT_TRUE(text.ok());
    auto other = openOrFail(dir.file("b.sqlite"), /*seed=*/false);
    ASSERT_TRUE(other);
    auto report = other->importText(*text, "export.tsv");
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    // then the key is still passed through
    auto found = other->find("Passing");
    ASSERT_TRUE(found.ok() && found->has_value());
    const hc::Animation back = parsed((*found)->code);
    EXPECT_EQ(back, *a);
    ASSERT_EQ(back.size(), 3u);
    EXPECT_TRUE(back.keys()[1].through);
}

TEST(LibraryTiming, ExportWithoutTimingStaysVersion1) {
    const std::string text = formatLibraryText({entryWith("Plain", "0:a 10:b")});
    EXPECT_EQ(text.rfind("# handcode-library 1 profile=paper\n", 0), 0u);
}

TEST(LibraryTiming, Version2ReadsOneSettingAndFillsInTheOther) {
    const ParsedText p = parseLibraryText(
        "# handcode-library 2 profile=paper\nW\tgesture\tinterpolation=smooth 0:a 9:b\tx\n",
        "w.tsv");
    ASSERT_TRUE(p.errors.empty()) << firstError(p);
    ASSERT_EQ(p.entries.size(), 1u);
    EXPECT_EQ(p.entries[0].entry.code, "# fps=30 interpolation=smooth\n0:a 9:b");
    EXPECT_EQ(p.entries[0].codeColumn, 32); // the keys, where code errors are counted from
}

TEST(LibraryTiming, Version1FilesReadAsBefore) {
    // given version-1 text whose code field looks like timing, and a plain one
    const std::string v1 = "# handcode-library 1 profile=paper\n"
                           "Ten\tnumber\t0:A2u4 12:A2u6 24:A2u2\tShaken.\n"
                           "Odd\tcustom\tfps=24 0:a\tx\n";
    // when read
    const ParsedText p = parseLibraryText(v1, "old.tsv");
    // then the fields are taken as written: the second is not a code (timing words are
    // version 2's), refused where the word starts, so that no entry read from a version-1
    // file could be taken for timing when it is written again as version 2
    ASSERT_EQ(p.errors.size(), 1u);
    EXPECT_EQ(p.errors[0].line, 3);
    EXPECT_EQ(p.errors[0].column, 12);
    ASSERT_EQ(p.entries.size(), 1u);
    EXPECT_EQ(p.entries[0].entry.code, "0:A2u4 12:A2u6 24:A2u2");
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    auto report = library->importText(v1, "old.tsv");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 3);
    EXPECT_EQ(report.problems[0].column, 12);
    // and the plain entry alone imports, and plays at 30 fps, flat
    auto ok = library->importText("# handcode-library 1 profile=paper\n"
                                  "Ten\tnumber\t0:A2u4 12:A2u6 24:A2u2\tShaken.\n",
                                  "old.tsv");
    ASSERT_TRUE(ok.ok());
    auto found = library->find("Ten");
    ASSERT_TRUE(found.ok() && found->has_value());
    EXPECT_EQ((*found)->code, "0:A2u4 12:A2u6 24:A2u2");
    EXPECT_EQ(parsed((*found)->code).fps(), 30);
}

// Found by fuzz_library_text (tests/fuzz/corpus/library_text/crash-*): a first line with a
// broken header let a later comment become the header, so the file changed version halfway.
TEST(LibraryTiming, ABrokenHeaderLineIsStillTheHeader) {
    // given a header line that is not valid UTF-8, then a comment that reads like a header
    const std::string text = "# handcode-library \x87\n"
                             "# h 2\n"
                             "A\tcustom\tfps=5 0:a\tx\n";
    // when read
    const ParsedText p = parseLibraryText(text, "broken.tsv");
    // then the comment is only a comment: the file stays version 1 and the timing word is an
    // error, not timing
    ASSERT_EQ(p.errors.size(), 2u);
    EXPECT_EQ(p.errors[0].line, 1);
    EXPECT_EQ(p.errors[1].line, 3);
    EXPECT_TRUE(p.entries.empty());
}

TEST(LibraryTiming, BadTimingIsRefusedWithLineAndColumn) {
    struct Case {
        std::string field;
        std::string error;
    };
    // The code field starts at column 11 of "T\tgesture\t...".
    const Case cases[] = {
        {"fps=0 0:a", "line 2, column 15: bad fps '0'"},
        {"fps=abc 0:a", "line 2, column 15: bad fps 'abc'"},
        {"fps=1001 0:a", "line 2, column 15: bad fps '1001'"},
        {"fps= 0:a", "line 2, column 11: timing setting 'fps' has no value"},
        {"interpolation=cubic 0:a", "line 2, column 25: unknown interpolation 'cubic'"},
        {"speed=2 0:a", "line 2, column 11: unknown timing setting 'speed=2'"},
        {"fps=24 fps=25 0:a", "line 2, column 18: repeated timing setting 'fps'"},
        {"fps=24 a2b", "line 2, column 18: timing settings must be followed by"},
        {"fps=24", "line 2, column 11: timing settings must be followed by"},
        {"fps=24 #0:a", "line 2, column 18: timing settings must be followed by"},
    };
    for (const Case& c : cases) {
        const ParsedText p = parseLibraryText(
            "# handcode-library 2 profile=paper\nT\tgesture\t" + c.field + "\tx\n", "t.tsv");
        EXPECT_TRUE(p.entries.empty()) << c.field;
        EXPECT_EQ(firstError(p).rfind(c.error, 0), 0u) << c.field << " -> " << firstError(p);
    }
}

TEST(LibraryTiming, AKeyErrorAfterTimingPointsIntoTheFile) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    // "T\tgesture\tfps=24 0:a 5:a!" : the '!' is at column 25
    auto report = library->importText(
        "# handcode-library 2 profile=paper\nT\tgesture\tfps=24 0:a 5:a!\tx\n", "t.tsv");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 2);
    EXPECT_EQ(report.problems[0].column, 25) << report.problems[0].describe();
}

TEST(CodeField, WritesAnimationTextOnOneLine) {
    EXPECT_EQ(codeField("a2b"), "a2b");
    EXPECT_EQ(codeField("0:a 5:b"), "0:a 5:b");
    EXPECT_EQ(codeField("# fps=24 interpolation=flat\n0:a\n5:b\n"),
              "fps=24 interpolation=flat 0:a 5:b");
    EXPECT_EQ(codeField("# a comment\n0:a\t5:b"), "0:a 5:b");
    EXPECT_EQ(codeField("#fps=12\n0:a"), "fps=12 0:a");
}

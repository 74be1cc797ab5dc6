// Import (all-or-nothing) and export of the library text formats.
#include "library_format.h"
#include "test_util.h"

using namespace hc::db;
using namespace hc::db::test;

namespace {

class Import : public ::testing::Test {
protected:
    void SetUp() override {
        m_library = openOrFail(m_dir.file("lib.sqlite"));
        ASSERT_TRUE(m_library);
    }
    std::string exported() {
        auto text = m_library->exportText();
        EXPECT_TRUE(text.ok());
        return text.ok() ? *text : "";
    }
    ScratchDir m_dir;
    std::unique_ptr<Library> m_library;
};

bool mentions(const ImportReport& r, const std::string& text) {
    for (const auto& e : r.problems)
        if (e.describe().find(text) != std::string::npos)
            return true;
    return false;
}

} // namespace

TEST_F(Import, AddsEntriesOfALibraryFile) {
    auto report = m_library->importText(libraryText("Claw\tcustom\tf3g3\tA claw.\tanimal, hand\n"
                                                    "Wave\tgesture\t0:u 15:U 30:u\tHello.\n"),
                                        "mine.tsv");
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    EXPECT_EQ(report.added, 2);
    auto claw = m_library->find("CLAW");
    ASSERT_TRUE(claw.ok() && claw->has_value());
    EXPECT_EQ((*claw)->code, "f3g3");
    EXPECT_EQ((*claw)->tags, (std::vector<std::string>{"animal", "hand"}));
    EXPECT_FALSE((*claw)->builtin);
    auto wave = m_library->find("wave");
    ASSERT_TRUE(wave.ok() && wave->has_value());
    EXPECT_TRUE((*wave)->isAnimation());
}

TEST_F(Import, OneBadLineImportsNothingAndNamesTheLine) {
    // given a file whose fourth line has a bad code
    std::string before = exported();
    std::string bytesBefore = readBytes(m_dir.file("lib.sqlite"));
    std::string text = libraryText("Good One\tcustom\tabc\tfine\n"
                                   "Good Two\tcustom\tdef\tfine\n"
                                   "Bad\tcustom\tab?c\tbroken\n"
                                   "Good Three\tcustom\tghi\tfine\n");
    // when it is imported
    auto report = m_library->importText(text, "bad.tsv");
    // then the error names line 4 and the column of '?', and nothing changed
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 4);
    EXPECT_EQ(report.problems[0].column, 14); // "Bad\tcustom\t" is 11 characters, "ab" 2 more
    EXPECT_EQ(report.added, 0);
    EXPECT_EQ(exported(), before);
    EXPECT_EQ(readBytes(m_dir.file("lib.sqlite")), bytesBefore);
    auto good = m_library->find("Good One");
    ASSERT_TRUE(good.ok());
    EXPECT_FALSE(good->has_value());
}

TEST_F(Import, ReportsEveryBadLine) {
    auto report = m_library->importText(libraryText("A1\tnosuch\tabc\tx\n"
                                                    "only two\tfields\n"
                                                    "Fine\tcustom\ta\tok\n"
                                                    "Anim\tcustom\t5:a 3:b\tframes go back\n"),
                                        "bad.tsv");
    ASSERT_EQ(report.problems.size(), 3u);
    EXPECT_EQ(report.problems[0].line, 2);
    EXPECT_TRUE(mentions(report, "unknown category 'nosuch'"));
    EXPECT_EQ(report.problems[1].line, 3);
    EXPECT_EQ(report.problems[2].line, 5);
    auto fine = m_library->find("Fine");
    ASSERT_TRUE(fine.ok());
    EXPECT_FALSE(fine->has_value());
}

TEST_F(Import, ExistingNameIsAnErrorWithoutReplace) {
    std::string before = exported();
    auto report = m_library->importText(libraryText("New\tcustom\ta\tx\n"
                                                    "bent\tcustom\te9\tmine\n"),
                                        "dup.tsv");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 3);
    EXPECT_TRUE(mentions(report, "already exists"));
    EXPECT_TRUE(mentions(report, "--replace"));
    EXPECT_EQ(exported(), before); // "New" was rolled back
}

TEST_F(Import, ReplaceOverwritesAndMakesTheEntryTheUsers) {
    ImportOptions options;
    options.replace = true;
    auto report = m_library->importText(libraryText("New\tcustom\ta\tx\n"
                                                    "bent\tcustom\te9\tmine\n"),
                                        "dup.tsv", options);
    ASSERT_TRUE(report.ok());
    EXPECT_EQ(report.added, 1);
    EXPECT_EQ(report.replaced, 1);
    auto bent = m_library->find("Bent");
    ASSERT_TRUE(bent.ok() && bent->has_value());
    EXPECT_EQ((*bent)->name, "bent");
    EXPECT_EQ((*bent)->code, "e9");
    EXPECT_EQ((*bent)->category, Category::Custom);
    EXPECT_FALSE((*bent)->builtin);
}

TEST_F(Import, DuplicateNamesInsideOneFileAreReported) {
    auto report = m_library->importText(libraryText("Twin\tcustom\ta\tx\n"
                                                    "TWIN\tcustom\tb\ty\n"),
                                        "twins.tsv");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 3);
    EXPECT_TRUE(mentions(report, "first on line 2"));
}

TEST_F(Import, ReadsBookmarksNamedAfterTheFile) {
    auto report = m_library->importText("# my bookmarks\n"
                                        "a4b3c3DhLm4n9o6pq5r9s6T  abc\n"
                                        "\n"
                                        "SsssssrrssrrrrrrRrrqq\n",
                                        "/some/folder/victory.txt");
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    EXPECT_EQ(report.added, 3);
    auto second = m_library->find("victory 2");
    ASSERT_TRUE(second.ok() && second->has_value());
    EXPECT_EQ((*second)->code, "abc");
    EXPECT_EQ((*second)->category, Category::Custom);
    auto third = m_library->find("victory 3");
    ASSERT_TRUE(third.ok());
    EXPECT_TRUE(third->has_value());
}

TEST_F(Import, BadBookmarkNamesLineAndColumn) {
    auto report = m_library->importText("abc\nabc  a0X\n", "b.txt");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 2);
    EXPECT_EQ(report.problems[0].column, 7); // the reference starts at column 7
}

TEST_F(Import, HeaderlessTabSeparatedFileIsNotReadAsBookmarks) {
    auto report = m_library->importText("Bent\thandshape\tabc\tnotes\n", "x.tsv");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_TRUE(mentions(report, "without its header"));
}

TEST_F(Import, NewerFormatVersionIsRefused) {
    auto report = m_library->importText("# handcode-library 3 profile=paper\nA\tcustom\ta\tx\n",
                                        "future.tsv");
    ASSERT_FALSE(report.ok());
    EXPECT_TRUE(mentions(report, "line 1"));
    EXPECT_TRUE(mentions(report, "version 3"));
}

TEST_F(Import, UnknownProfileIsRefused) {
    auto report =
        m_library->importText("# handcode-library 1 profile=nosuch\nA1\tcustom\ta\tx\n", "p.tsv");
    ASSERT_FALSE(report.ok());
    EXPECT_TRUE(mentions(report, "unknown quantization profile 'nosuch'"));
}

TEST_F(Import, ReferencesMayNameEntriesOfTheSameFile) {
    auto report = m_library->importText(libraryText("Late\tcustom\t0Early0b\tuses Early\n"
                                                    "Early\tcustom\ta3\tbase\n"),
                                        "refs.tsv");
    EXPECT_TRUE(report.ok());
}

TEST_F(Import, ReferenceCycleIsAnError) {
    auto report = m_library->importText(libraryText("Ping\tcustom\t0Pong0\tx\n"
                                                    "Pong\tcustom\t0Ping0\ty\n"),
                                        "cycle.tsv");
    ASSERT_EQ(report.problems.size(), 2u);
    EXPECT_TRUE(mentions(report, "unknown ASL reference"));
}

TEST_F(Import, InvalidUtf8IsReportedWithItsLine) {
    auto report = m_library->importText(libraryText("Caf\xc3\tcustom\ta\tx\n"), "u.tsv");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 2);
    EXPECT_TRUE(mentions(report, "UTF-8"));
}

TEST(Export, ImportIntoEmptyLibraryReproducesTheExportByteForByte) {
    // given the seeded library plus entries that exercise escaping, tags, profiles and UTF-8
    ScratchDir dir;
    auto seeded = openOrFail(dir.file("seeded.sqlite"));
    ASSERT_TRUE(seeded);
    auto extra = seeded->importText(
        "# handcode-library 1 profile=paper\n"
        "Café ñ\tcustom\tabc\tLine one\\nline two\\twith tab and \\\\ backslash\tüml,b\n"
        "# profile=fine\n"
        "Fine Curl\tcustom\te10f10\tIn the fine profile.\n",
        "extra.tsv");
    ASSERT_TRUE(extra.ok()) << extra.problems.front().describe();
    auto first = seeded->exportText();
    ASSERT_TRUE(first.ok());
    // when it is imported into an empty library and exported again
    auto empty = openOrFail(dir.file("empty.sqlite"), /*seed=*/false);
    ASSERT_TRUE(empty);
    auto report = empty->importText(*first, "export.tsv");
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    auto second = empty->exportText();
    ASSERT_TRUE(second.ok());
    // then the two exports are identical
    EXPECT_EQ(*first, *second);
    EXPECT_NE(first->find("# profile=fine\nFine Curl"), std::string::npos);
    auto cafe = empty->find("café ñ");
    ASSERT_TRUE(cafe.ok() && cafe->has_value());
    EXPECT_EQ((*cafe)->notes, "Line one\nline two\twith tab and \\ backslash");
    auto fine = empty->find("Fine Curl");
    ASSERT_TRUE(fine.ok() && fine->has_value());
    EXPECT_EQ((*fine)->profile, "fine");
}

TEST(Export, CategoryFilterAndHeader) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"));
    ASSERT_TRUE(library);
    auto text = library->exportText(Category::Number);
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(text->rfind("# handcode-library 1 profile=paper\n", 0), 0u);
    ParsedText parsed = parseLibraryText(*text, "n.tsv");
    EXPECT_TRUE(parsed.errors.empty());
    EXPECT_EQ(parsed.entries.size(), 21u);
    for (const auto& p : parsed.entries)
        EXPECT_EQ(p.entry.category, Category::Number);
}

TEST(Export, NotesEscapingRoundTrips) {
    for (std::string notes :
         {"plain", "tab\there", "new\nline", "back\\slash", "\\n literal", "trailing\\"}) {
        EXPECT_EQ(unescapeNotes(escapeNotes(notes)), notes) << notes;
    }
}

namespace {

std::string manyEntries(int n, const std::string& stem) {
    std::string lines;
    for (int i = 0; i < n; ++i)
        lines += stem + " " + std::to_string(i) + "\tcustom\tabc\tbulk notes " + stem + "\n";
    return lines;
}

bool searchFinds(Library& library, const std::string& text, const std::string& name) {
    auto found = library.search(text);
    if (!found.ok())
        return false;
    for (const auto& e : *found)
        if (e.name == name)
            return true;
    return false;
}

} // namespace

TEST_F(Import, BulkImportIsSearchableAndSearchStaysInStep) {
    auto report = m_library->importText(libraryText(manyEntries(300, "Quokka")), "bulk.tsv");
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    EXPECT_EQ(report.added, 300);
    EXPECT_TRUE(searchFinds(*m_library, "quok 299", "Quokka 299"));
    // a small import afterwards is indexed by the (re-created) trigger
    ASSERT_TRUE(m_library->importText(libraryText("Wombat\tcustom\ta\tx\n"), "one.tsv").ok());
    EXPECT_TRUE(searchFinds(*m_library, "wom", "Wombat"));
    auto check = m_library->check();
    ASSERT_TRUE(check.ok());
    EXPECT_TRUE(check->ok());
}

TEST_F(Import, FailedBulkImportChangesNothingAndSearchStillWorks) {
    std::string before = exported();
    auto report = m_library->importText(
        libraryText(manyEntries(300, "Quokka") + "Open\tcustom\ta\tclashes with a seed\n"),
        "bulk.tsv");
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].line, 302);
    EXPECT_EQ(exported(), before);
    EXPECT_FALSE(searchFinds(*m_library, "quokka", "Quokka 1"));
    ASSERT_TRUE(m_library->importText(libraryText("Wombat\tcustom\ta\tx\n"), "one.tsv").ok());
    EXPECT_TRUE(searchFinds(*m_library, "wom", "Wombat"));
}

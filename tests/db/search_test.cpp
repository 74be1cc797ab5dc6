// Full-text prefix search over names, tags and notes.
#include "test_util.h"

#include <algorithm>
#include <cstdio>

using namespace hc::db;
using namespace hc::db::test;

namespace {

std::vector<std::string> names(const hc::Result<std::vector<Entry>>& r) {
    std::vector<std::string> out;
    if (r.ok())
        for (const auto& e : *r)
            out.push_back(e.name);
    return out;
}

class Search : public ::testing::Test {
protected:
    void SetUp() override {
        m_library = openOrFail(m_dir.file("lib.sqlite"));
        ASSERT_TRUE(m_library);
    }
    ScratchDir m_dir;
    std::unique_ptr<Library> m_library;
};

} // namespace

TEST_F(Search, PrefixOfANameWordFindsTheEntryFirst) {
    auto found = names(m_library->search("fla"));
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front(), "Flattened O");
}

TEST_F(Search, IsCaseInsensitive) {
    auto found = names(m_library->search("FLATT"));
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front(), "Flattened O");
}

TEST_F(Search, EveryWordMustMatchAsAPrefix) {
    auto found = names(m_library->search("bent v"));
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front(), "Bent V");
    for (const auto& n : found)
        EXPECT_NE(n, "Open");
}

TEST_F(Search, FindsTagsAndNotes) {
    auto table2 = names(m_library->search("table2"));
    EXPECT_EQ(table2.size(), 11u); // Zero..Ten
    auto notes = names(m_library->search("bowling"));
    ASSERT_FALSE(notes.empty());
    EXPECT_EQ(notes.front(), "Bowling Ball Grip");
}

TEST_F(Search, ExactNameComesFirst) {
    auto found = names(m_library->search("O"));
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front(), "O");
}

TEST_F(Search, PunctuationAndQuotesAreNotQuerySyntax) {
    EXPECT_TRUE(m_library->search("\"fla").ok());
    EXPECT_TRUE(m_library->search("fla* OR NOT (").ok());
    auto none = m_library->search("!!! ***");
    ASSERT_TRUE(none.ok());
    EXPECT_TRUE(none->empty());
}

TEST_F(Search, FollowsEditsOfNotesAndNames) {
    auto nine = m_library->find("Nine");
    ASSERT_TRUE(nine.ok() && nine->has_value());
    Entry e = **nine;
    e.notes = "zebracrossing";
    ASSERT_TRUE(m_library->save(e).ok());
    EXPECT_EQ(names(m_library->search("zebra")), std::vector<std::string>{"Nine"});
    e.notes = "something else";
    ASSERT_TRUE(m_library->save(e).ok());
    EXPECT_TRUE(names(m_library->search("zebra")).empty());
}

TEST_F(Search, ResultsRespectTheLimit) {
    auto found = m_library->search("a", {}, 3);
    ASSERT_TRUE(found.ok());
    EXPECT_LE(found->size(), 3u);
}

namespace {

// Library text of `count` custom entries named "<prefix> 0000".. with `notes`.
std::string manyEntries(const std::string& prefix, int count, const std::string& notes) {
    std::string lines;
    for (int i = 0; i < count; ++i) {
        char number[8];
        std::snprintf(number, sizeof number, "%04d", i);
        lines += prefix + " " + number + "\tcustom\tabc\t" + notes + "\t\n";
    }
    return libraryText(lines);
}

class CategorySearch : public ::testing::Test {
protected:
    void SetUp() override {
        m_library = openOrFail(m_dir.file("lib.sqlite"), false);
        ASSERT_TRUE(m_library);
        // More name-prefix matches and more full-text matches than either query's limit
        // (100 results, 500 full-text candidates) in another category, all sorting first...
        auto many = m_library->importText(manyEntries("Alpha", 600, "widget"), "many.tsv");
        ASSERT_TRUE(many.ok()) << many.problems.front().describe();
        // ...then the few entries of the category wanted.
        auto few = m_library->importText(libraryText("Alpha zz\tgesture\tdef\tA widget.\t\n"
                                                     "Omega\tgesture\tghi\tA widget too.\t\n"),
                                         "few.tsv");
        ASSERT_TRUE(few.ok()) << few.problems.front().describe();
    }
    ScratchDir m_dir;
    std::unique_ptr<Library> m_library;
};

} // namespace

TEST_F(CategorySearch, FindsNameMatchesOfTheCategoryBehindMoreThanLimitOthers) {
    // without a category the gesture is beyond the limit
    auto all = names(m_library->search("alpha"));
    EXPECT_EQ(all.size(), 100u);
    EXPECT_EQ(std::count(all.begin(), all.end(), "Alpha zz"), 0);
    // with one it is found
    EXPECT_EQ(names(m_library->search("alpha", Category::Gesture)),
              std::vector<std::string>{"Alpha zz"});
}

TEST_F(CategorySearch, FindsFullTextMatchesOfTheCategoryBehindMoreThanTheCandidateBound) {
    EXPECT_EQ(names(m_library->search("widget", Category::Gesture)),
              (std::vector<std::string>{"Alpha zz", "Omega"}));
}

TEST_F(CategorySearch, KeepsTheLimitWithinTheCategory) {
    auto found = names(m_library->search("alpha", Category::Custom, 7));
    ASSERT_EQ(found.size(), 7u);
    EXPECT_EQ(found.front(), "Alpha 0000");
    EXPECT_EQ(found.back(), "Alpha 0006");
}

TEST_F(CategorySearch, EmptyTextWithACategoryListsTheCategory) {
    EXPECT_EQ(names(m_library->search("", Category::Gesture)),
              (std::vector<std::string>{"Alpha zz", "Omega"}));
    EXPECT_EQ(names(m_library->search("  ", Category::Custom, 3)).size(), 3u);
    EXPECT_TRUE(names(m_library->search("")).empty());
}

TEST_F(Search, EmptyTextListsACategoryInCountingOrder) {
    auto numbers = names(m_library->search("", Category::Number));
    auto listed = m_library->list(Category::Number);
    ASSERT_TRUE(listed.ok());
    EXPECT_EQ(numbers, names(listed));
    ASSERT_GE(numbers.size(), 3u);
    EXPECT_EQ(numbers[0], "Zero");
    EXPECT_EQ(numbers[1], "One");
}

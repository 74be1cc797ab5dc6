// Full-text prefix search over names, tags and notes.
#include "test_util.h"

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
    auto found = m_library->search("a", 3);
    ASSERT_TRUE(found.ok());
    EXPECT_LE(found->size(), 3u);
}

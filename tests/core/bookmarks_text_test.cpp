// The bookmarks text format's names (core/notation/bookmarks_text.h): a `#: NAME` comment line
// names the next code; a named file reads and writes back byte for byte, and a file without
// names reads as before.
#include "bookmarks_text.h"

#include <gtest/gtest.h>

namespace hc {
namespace {

std::vector<BookmarkToken> read(std::string_view text) {
    auto r = parseBookmarks(text);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
    return r.ok() ? r.value() : std::vector<BookmarkToken>{};
}

std::string rewrite(std::string_view text) {
    std::vector<NamedCode> codes;
    for (const BookmarkToken& t : read(text))
        codes.push_back({t.code, t.name});
    return formatBookmarks(codes);
}

TEST(BookmarksText, ANameLineNamesTheNextCode) {
    const auto tokens = read("#: Victory\na4b3c3DhLm4n9o6pq5r9s6T\nAh2PT3\n#: the B\n0B0\n");
    ASSERT_EQ(tokens.size(), 3u);
    EXPECT_EQ(tokens[0].name, "Victory");
    EXPECT_EQ(tokens[0].line, 2);
    EXPECT_EQ(tokens[1].name, "");
    EXPECT_EQ(tokens[2].name, "the B");
}

TEST(BookmarksText, ANamedFileWritesBackByteForByte) {
    const std::string file = "#: Victory\na4b3c3DhLm4n9o6pq5r9s6T\nAh2PT3\n#: Two words\n0B0\n";
    EXPECT_EQ(rewrite(file), file);
    EXPECT_EQ(rewrite(rewrite(file)), file);
}

TEST(BookmarksText, FilesWithoutNamesReadAsBefore) {
    const auto tokens = read("# thumb positions\na4b3c3DhLm4n9o6pq5r9s6T   0B0\n#:no space\nAh2PT3\n");
    ASSERT_EQ(tokens.size(), 3u);
    for (const BookmarkToken& t : tokens)
        EXPECT_EQ(t.name, "") << t.code;
    EXPECT_EQ(formatBookmarks(std::vector<std::string>{"a1", "b2"}), "a1\nb2\n");
    EXPECT_EQ(formatBookmarks(std::vector<NamedCode>{{"a1", ""}, {"b2", ""}}), "a1\nb2\n");
}

TEST(BookmarksText, ANameIsOneLineAndNamesOnlyTheFirstCodeOfItsLine) {
    EXPECT_EQ(formatBookmarks(std::vector<NamedCode>{{"a1", "two\nlines  "}}), "#: two lines\na1\n");
    const auto tokens = read("#: first\na1 b2\n#: replaced\n#: kept\n\nc3\n#: dangling\n");
    ASSERT_EQ(tokens.size(), 3u);
    EXPECT_EQ(tokens[0].name, "first");
    EXPECT_EQ(tokens[1].name, "");
    EXPECT_EQ(tokens[2].name, "kept");
    EXPECT_EQ(formatBookmarks(std::vector<NamedCode>{{"", "no code"}}), "");
}

} // namespace
} // namespace hc

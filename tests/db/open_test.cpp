// What `--db FILE` means: a missing file (and its folders) is created and seeded.
#include "test_util.h"

#include <filesystem>

namespace hc::db::test {
namespace {

TEST(OpenLibrary, CreatesAndSeedsAMissingFileInMissingFolders) {
    // given
    ScratchDir dir;
    const std::string path = dir.file("new/folders/library.sqlite");
    ASSERT_FALSE(std::filesystem::exists(path));
    // when
    auto library = openLibrary(path);
    // then
    ASSERT_TRUE(library.ok()) << library.error().describe();
    EXPECT_TRUE(std::filesystem::exists(path));
    auto b = (*library)->find("B");
    ASSERT_TRUE(b.ok());
    EXPECT_TRUE(b->has_value());
}

TEST(OpenLibrary, ReportsAFolderGivenAsTheFile) {
    ScratchDir dir;
    auto library = openLibrary(dir.file(""));
    EXPECT_FALSE(library.ok());
}

} // namespace
} // namespace hc::db::test

namespace hc::db::test {
namespace {

TEST(ListLibrary, NumbersComeInCountingOrder) {
    ScratchDir dir;
    auto library = openLibrary(dir.file("library.sqlite"));
    ASSERT_TRUE(library.ok()) << library.error().describe();
    auto numbers = (*library)->list(Category::Number);
    ASSERT_TRUE(numbers.ok());
    ASSERT_GE(numbers->size(), 21u);
    for (std::size_t i = 0; i < 21; ++i)
        EXPECT_EQ(numberValue((*numbers)[i].name), static_cast<int>(i)) << (*numbers)[i].name;
}

} // namespace
} // namespace hc::db::test

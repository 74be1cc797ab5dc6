// ASL references resolved through the library.
#include "code.h"
#include "library_resolver.h"
#include "test_util.h"

#include <map>

using namespace hc::db;
using namespace hc::db::test;

namespace {

hc::Result<hc::PoseVector> parseWith(const hc::AslResolver& resolver, std::string_view code) {
    hc::ParseOptions options;
    options.resolver = &resolver;
    return hc::parseCode(code, options);
}

} // namespace

TEST(LibraryResolver, ResolvesLettersThroughTheLibrary) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"));
    ASSERT_TRUE(library);
    auto b = library->find("B");
    ASSERT_TRUE(b.ok() && b->has_value());
    Entry edited = **b;
    edited.code = "a9";
    ASSERT_TRUE(library->save(edited).ok());
    auto pose = parseWith(library->resolver(), "0b0");
    ASSERT_TRUE(pose.ok());
    EXPECT_EQ(hc::compact(*pose), "a9");
}

TEST(LibraryResolver, FindsNamesWrittenWithoutBlanks) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"));
    ASSERT_TRUE(library);
    auto pose = parseWith(library->resolver(), "0FlattenedO0");
    ASSERT_TRUE(pose.ok());
    EXPECT_EQ(hc::compact(*pose), "a4bc2d2e4f5g3Hi2j6k3m2n4o4pqr4s4u2");
}

TEST(LibraryResolver, ReferencesInsideStoredCodesResolve) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    auto report = library->importText(libraryText("Base\tcustom\ta2\tx\n"
                                                  "Derived\tcustom\t0Base0b\ty\n"),
                                      "refs.tsv");
    ASSERT_TRUE(report.ok());
    auto pose = parseWith(library->resolver(), "0Derived0c");
    ASSERT_TRUE(pose.ok());
    EXPECT_EQ(hc::compact(*pose), "a2bc");
}

TEST(LibraryResolver, FallsBackToTheBuiltinTable) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    EXPECT_TRUE(parseWith(library->resolver(), "0Five0").ok());
    EXPECT_FALSE(parseWith(library->resolver(), "0Nonsense0").ok());
}

TEST(LibraryResolver, ReportsACycleAsUnknown) {
    std::map<std::string, std::string> codes = {{"x", "0Y0"}, {"y", "0X0a"}};
    hc::AslResolver resolver =
        makeResolver([&](std::string_view name) -> std::optional<std::string> {
            auto it = codes.find(foldCase(name));
            if (it == codes.end())
                return std::nullopt;
            return it->second;
        });
    EXPECT_FALSE(resolver("x").has_value());
    auto pose = parseWith(resolver, "0X0");
    ASSERT_FALSE(pose.ok());
    EXPECT_NE(pose.error().message.find("unknown ASL reference"), std::string::npos);
}

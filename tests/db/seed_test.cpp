// The shipped seed content and the rule for updating built-in entries.
#include "code.h"
#include "library_format.h"
#include "library_resolver.h"
#include "seeds.h"
#include "test_util.h"

#include <map>
#include <set>

using namespace hc::db;
using namespace hc::db::test;

namespace {

std::map<std::string, Entry> allSeedEntries() {
    std::map<std::string, Entry> out;
    for (const SeedFile& f : seedFiles())
        for (const auto& p : parseLibraryText(f.text, f.name).entries)
            out.emplace(p.entry.name, p.entry);
    return out;
}

void setSeedSignature(Connection& db, const char* value) {
    auto& st = db.cached("UPDATE meta SET value = ?1 WHERE key = 'seed_signature'");
    ASSERT_TRUE(st.bind(1, std::string_view(value)).run().ok());
}

} // namespace

TEST(Seeds, EveryFileParsesWithoutProblemsAndEveryCodeIsValid) {
    ASSERT_FALSE(seedFiles().empty());
    hc::AslResolver none = makeResolver([](std::string_view) { return std::nullopt; });
    for (const SeedFile& f : seedFiles()) {
        ParsedText parsed = parseLibraryText(f.text, f.name);
        EXPECT_EQ(parsed.format, TextFormat::Library) << f.name;
        EXPECT_GE(parsed.contentVersion, 1) << f.name;
        for (const auto& e : parsed.errors)
            ADD_FAILURE() << f.name << ": " << e.describe();
        for (const auto& p : parsed.entries) {
            auto s = validateCodeText(p.entry.code, none);
            EXPECT_TRUE(s.ok()) << f.name << " line " << p.line << ": "
                                << (s.ok() ? "" : s.error().describe());
            EXPECT_FALSE(p.entry.notes.empty()) << p.entry.name << " needs a description";
        }
    }
}

TEST(Seeds, StaticCodesAreStoredCompact) {
    for (const auto& [name, e] : allSeedEntries()) {
        if (e.isAnimation())
            continue;
        auto compacted = hc::compactCode(e.code);
        ASSERT_TRUE(compacted.ok()) << name;
        EXPECT_EQ(*compacted, e.code) << name;
    }
}

TEST(Seeds, NamesAreUniqueAcrossFiles) {
    std::set<std::string> seen;
    for (const SeedFile& f : seedFiles())
        for (const auto& p : parseLibraryText(f.text, f.name).entries)
            EXPECT_TRUE(seen.insert(foldCase(p.entry.name)).second) << p.entry.name;
}

TEST(Seeds, HoldThePaperCodesExactly) {
    const std::map<std::string, std::string> paper = {
        {"Bent (paper)", "a2bcD4g5Hk5o5ps5TU2"},
        {"Bent L (paper)", "ABe5f3i4j9k5m6n8o6pq7r8s6T2U2"},
        {"Bent 5 (paper)", "ad2e6f2g3hi5j3k2lm4n3o3pq2r5s4u"},
        {"Bent V (paper)", "a4b4c3de4f4gi4j5km4n9o6q4r9s6T2u2"},
        {"Curved (paper)", "b2cD3g4Hk4o4ps4u2"},
        {"Curved 3 (paper)", "a4de5f3gi5j4km5n9o5q5r9s5Tu2vw"},
        {"Flattened O (paper)", "a4bc2d2e4f5g3Hi2j6k3m2n4o4pqr4s4u2"},
        {"Open (paper)", "abcD4Hpt2"},
        {"Zero (paper)", "ac2e2f4g3i4j5k2lm3n4o2p2q2r2s2t2U4"},
        {"One (paper)", "a3b2c2D2i4j10k5m6n9o6pq6r8s6"},
        {"Two (paper)", "a3b3c3DhLm6n9o6pq6r8s6T"},
        {"Three (paper)", "hLm6n9o6pq6r8s6T"},
        {"Four (paper)", "a3b4c2D2eT"},
        {"Five (paper)", "Ah2PT3"},
        {"Six (paper)", "a3b5c3hq4r9s4t3"},
        {"Seven (paper)", "a3b5c3h2m3n11o3p"},
        {"Eight (paper)", "a5b4c2dh2i4j10k4T2"},
        {"Nine (paper)", "a5b2ce7f8g2PT3"},
        {"Victory", "a4b3c3DhLm4n9o6pq5r9s6T"}};
    auto seeds = allSeedEntries();
    for (const auto& [name, code] : paper) {
        ASSERT_TRUE(seeds.count(name)) << name;
        EXPECT_EQ(seeds[name].code, code) << name;
    }
    EXPECT_EQ(seeds["Bent (paper)"].category, Category::Handshape);
    EXPECT_EQ(seeds["Nine (paper)"].category, Category::Handshape);
    EXPECT_EQ(seeds["Bent"].category, Category::Handshape); // the taught shapes
    EXPECT_EQ(seeds["Nine"].category, Category::Number);
    EXPECT_EQ(seeds["Victory"].category, Category::Gesture);
}

TEST(Seeds, TenIsThreeKeysRollingTheWrist) {
    auto seeds = allSeedEntries();
    const std::string base = "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6T";
    EXPECT_EQ(seeds["Ten (paper)"].code, "0:" + base + "u4w3 10:" + base + "u6w3 20:" + base + "u2w3");
}

TEST(Seeds, InfantCprIsFiveKeysTranslatingThenPitching) {
    auto seeds = allSeedEntries();
    const Entry& cpr = seeds["Infant CPR Compression"];
    EXPECT_EQ(cpr.category, Category::Manipulative);
    ASSERT_TRUE(cpr.isAnimation());
    EXPECT_EQ(std::count(cpr.code.begin(), cpr.code.end(), ':'), 5);
}

TEST(Seeds, HaveGripAndGestureEntries) {
    auto seeds = allSeedEntries();
    for (const char* name : {"Tool Grip", "Pen Grip", "Screwdriver Grip", "Precision Grip",
                             "Bowling Ball Grip", "Thumbs Up", "OK"})
        EXPECT_TRUE(seeds.count(name)) << name;
}

TEST(Seeds, FreshLibraryHasTheShippedContentEachWithADescription) {
    // What the shipped library must hold: 26 letters, 11+ numbers, the Table 1 shapes, 10+
    // manipulative tasks and gestures, every entry described for a student.
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"));
    ASSERT_TRUE(library);
    auto entries = library->list();
    ASSERT_TRUE(entries.ok());
    std::map<Category, int> perCategory;
    for (const Entry& e : *entries) {
        ++perCategory[e.category];
        EXPECT_GE(e.notes.size(), 20u) << e.name << " needs a description";
    }
    EXPECT_EQ(perCategory[Category::Fingerspelling], 26);
    EXPECT_GE(perCategory[Category::Number], 11);
    EXPECT_GE(perCategory[Category::Handshape], 8);
    EXPECT_GE(perCategory[Category::Manipulative] + perCategory[Category::Gesture], 10);
    for (const char* name : {"Bent", "Bent L", "Bent 5", "Bent V", "Curved", "Curved 3",
                             "Flattened O", "Open"}) {
        auto e = library->find(name);
        ASSERT_TRUE(e.ok());
        EXPECT_TRUE(e->has_value()) << name;
    }
}

TEST(Seeds, FingerspellingFileHasTheAlphabet) {
    int letters = 0;
    for (const auto& [name, e] : allSeedEntries())
        if (e.category == Category::Fingerspelling) {
            ++letters;
            EXPECT_EQ(name.size(), 1u);
        }
    EXPECT_EQ(letters, 26);
}

TEST(Seeds, NewLibraryHoldsEverySeedEntryAsBuiltin) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"));
    ASSERT_TRUE(library);
    auto seeds = allSeedEntries();
    auto count = library->count();
    ASSERT_TRUE(count.ok());
    EXPECT_EQ(static_cast<std::size_t>(*count), seeds.size());
    auto bent = library->find("bent v");
    ASSERT_TRUE(bent.ok() && bent->has_value());
    EXPECT_TRUE((*bent)->builtin);
    EXPECT_EQ((*bent)->contentVersion, 3); // handshapes.tsv content=3
    EXPECT_EQ((*bent)->author, "handcode");
}

TEST(Seeds, NewerShippedContentUpdatesUneditedBuiltinEntries) {
    // given a library whose built-in "Open" came from older seed content
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("UPDATE entry SET code = 'e', content_version = 0 "
                             "WHERE name = 'Open'")
                        .ok());
        setSeedSignature(*db, "older");
    }
    // when it is opened by this program
    auto library = openOrFail(path);
    // then the shipped code replaces the old one
    auto open = library->find("Open");
    ASSERT_TRUE(open.ok() && open->has_value());
    EXPECT_EQ((*open)->code, "abcD4Hpt2");
    EXPECT_EQ((*open)->contentVersion, 3);
}

TEST(Seeds, EntriesTheUserEditedAreNeverOverwritten) {
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    {
        auto library = openOrFail(path);
        ASSERT_TRUE(library);
        auto five = library->find("Five");
        ASSERT_TRUE(five.ok() && five->has_value());
        Entry edited = **five;
        edited.code = "Ah3PT4";
        ASSERT_TRUE(library->save(edited).ok());
    }
    {
        auto db = rawConnection(path);
        setSeedSignature(*db, "older"); // pretend new content shipped
    }
    auto library = openOrFail(path);
    auto five = library->find("five");
    ASSERT_TRUE(five.ok() && five->has_value());
    EXPECT_EQ((*five)->code, "Ah3PT4");
    EXPECT_FALSE((*five)->builtin);
}

TEST(Seeds, ContentFromANewerProgramIsNotDowngraded) {
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("UPDATE entry SET code = 'abcD5', content_version = 99 "
                             "WHERE name = 'Open'")
                        .ok());
        setSeedSignature(*db, "newer");
    }
    auto library = openOrFail(path);
    auto open = library->find("Open");
    ASSERT_TRUE(open.ok() && open->has_value());
    EXPECT_EQ((*open)->code, "abcD5");
}

TEST(Seeds, MissingShippedEntriesAreAddedWhenContentChanges) {
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("DELETE FROM entry WHERE name = 'Nine'").ok());
        setSeedSignature(*db, "older");
    }
    auto library = openOrFail(path);
    auto nine = library->find("Nine");
    ASSERT_TRUE(nine.ok());
    EXPECT_TRUE(nine->has_value());
}

TEST(Seeds, UnseededLibraryStartsEmpty) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("empty.sqlite"), /*seed=*/false);
    ASSERT_TRUE(library);
    auto count = library->count();
    ASSERT_TRUE(count.ok());
    EXPECT_EQ(*count, 0);
}

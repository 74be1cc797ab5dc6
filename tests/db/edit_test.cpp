// Deleting and renaming entries; shipped entries the user removed stay removed.
#include "schema.h"
#include "test_util.h"

using namespace hc::db;
using namespace hc::db::test;

namespace {

// Makes the next open apply the seed content again, as if a newer program shipped it.
void pretendNewerSeeds(const std::string& path) {
    auto db = rawConnection(path);
    ASSERT_TRUE(db);
    ASSERT_TRUE(db->exec("UPDATE meta SET value = 'older' WHERE key = 'seed_signature'").ok());
    ASSERT_TRUE(db->exec("UPDATE entry SET content_version = 0 WHERE builtin = 1").ok());
}

bool has(Library& library, std::string_view name) {
    auto e = library.find(name);
    EXPECT_TRUE(e.ok());
    return e.ok() && e->has_value();
}

class Edit : public ::testing::Test {
protected:
    void SetUp() override { reopen(); }
    void reopen() {
        m_library.reset();
        m_library = openOrFail(m_path);
        ASSERT_TRUE(m_library);
    }
    void reopenWithNewerSeeds() {
        m_library.reset();
        pretendNewerSeeds(m_path);
        reopen();
    }
    Entry userEntry(const std::string& name) {
        Entry e;
        e.name = name;
        e.code = "f3g3";
        return e;
    }
    ScratchDir m_dir;
    std::string m_path = m_dir.file("lib.sqlite");
    std::unique_ptr<Library> m_library;
};

} // namespace

TEST_F(Edit, RemovedBuiltinStaysRemovedWhenNewerSeedsShip) {
    // given a shipped entry the user deleted (by another case of its name)
    ASSERT_TRUE(m_library->remove("bent v").ok());
    EXPECT_FALSE(has(*m_library, "Bent V"));
    auto shipped = m_library->find("Open");
    ASSERT_TRUE(shipped.ok() && shipped->has_value());
    const int shippedVersion = (*shipped)->contentVersion;
    // when newer seed content is applied
    reopenWithNewerSeeds();
    // then it is still gone, and the other shipped entries were updated as usual
    EXPECT_FALSE(has(*m_library, "Bent V"));
    auto open = m_library->find("Open");
    ASSERT_TRUE(open.ok() && open->has_value());
    EXPECT_EQ((*open)->contentVersion, shippedVersion);
}

TEST_F(Edit, RemovedEditedBuiltinStaysRemovedToo) {
    auto five = m_library->find("Five");
    ASSERT_TRUE(five.ok() && five->has_value());
    Entry edited = **five;
    edited.code = "Ah3PT4";
    ASSERT_TRUE(m_library->save(edited).ok());
    ASSERT_TRUE(m_library->remove("Five").ok());
    reopenWithNewerSeeds();
    EXPECT_FALSE(has(*m_library, "Five"));
}

TEST_F(Edit, SavingAnEntryOfARemovedNameBringsTheNameBack) {
    ASSERT_TRUE(m_library->remove("Open").ok());
    ASSERT_TRUE(m_library->save(userEntry("OPEN")).ok());
    ASSERT_TRUE(m_library->remove("open").ok()); // the user's, deleted again...
    reopenWithNewerSeeds();
    EXPECT_FALSE(has(*m_library, "Open")); // ...is a removal of the shipped name as well
    ASSERT_TRUE(m_library->save(userEntry("Open")).ok());
    reopenWithNewerSeeds();
    auto open = m_library->find("Open");
    ASSERT_TRUE(open.ok() && open->has_value());
    EXPECT_EQ((*open)->code, "f3g3"); // the user's entry, not overwritten by the seed
    EXPECT_FALSE((*open)->builtin);
}

TEST_F(Edit, ImportingAnEntryOfARemovedNameKeepsIt) {
    ASSERT_TRUE(m_library->remove("Open").ok());
    auto report = m_library->importText(libraryText("Open\tcustom\te2\tmine\t\n"), "mine.tsv");
    ASSERT_TRUE(report.ok()) << report.problems.front().describe();
    reopenWithNewerSeeds();
    auto open = m_library->find("Open");
    ASSERT_TRUE(open.ok() && open->has_value());
    EXPECT_EQ((*open)->code, "e2");
}

TEST_F(Edit, RemovesAUserEntry) {
    ASSERT_TRUE(m_library->save(userEntry("My Claw")).ok());
    auto before = m_library->count();
    ASSERT_TRUE(before.ok());
    ASSERT_TRUE(m_library->remove("MY CLAW").ok());
    EXPECT_FALSE(has(*m_library, "My Claw"));
    auto after = m_library->count();
    ASSERT_TRUE(after.ok());
    EXPECT_EQ(*after, *before - 1);
    auto found = m_library->search("claw");
    ASSERT_TRUE(found.ok());
    for (const Entry& e : *found) // the search index followed
        EXPECT_NE(e.name, "My Claw");
}

TEST_F(Edit, RemovingAnUnknownNameIsAnErrorAndChangesNothing) {
    auto before = m_library->count();
    auto s = m_library->remove("No Such Shape");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("No Such Shape"), std::string::npos);
    EXPECT_EQ(*m_library->count(), *before);
    EXPECT_FALSE(m_library->rename("No Such Shape", "Other").ok());
}

TEST_F(Edit, RenamedBuiltinBecomesTheUsersAndItsOldNameStaysRemoved) {
    ASSERT_TRUE(m_library->rename("victory", "Peace").ok());
    auto peace = m_library->find("peace");
    ASSERT_TRUE(peace.ok() && peace->has_value());
    EXPECT_EQ((*peace)->name, "Peace");
    EXPECT_EQ((*peace)->code, "a4b3c3DhLm4n9o6pq5r9s6T");
    EXPECT_FALSE((*peace)->builtin);
    EXPECT_FALSE(has(*m_library, "Victory"));
    reopenWithNewerSeeds();
    EXPECT_FALSE(has(*m_library, "Victory"));
    EXPECT_TRUE(has(*m_library, "Peace"));
    auto found = m_library->search("peace");
    ASSERT_TRUE(found.ok());
    ASSERT_FALSE(found->empty());
    EXPECT_EQ(found->front().name, "Peace");
}

TEST_F(Edit, RenamingToTheOldNameRestoresIt) {
    ASSERT_TRUE(m_library->rename("Victory", "Peace").ok());
    ASSERT_TRUE(m_library->rename("Peace", "Victory").ok());
    reopenWithNewerSeeds();
    auto victory = m_library->find("Victory");
    ASSERT_TRUE(victory.ok() && victory->has_value());
    EXPECT_FALSE((*victory)->builtin); // the user's, kept as the user left it
}

TEST_F(Edit, RenameChangesTheCaseOfAName) {
    ASSERT_TRUE(m_library->rename("Bent V", "BENT V").ok());
    auto bent = m_library->find("bent v");
    ASSERT_TRUE(bent.ok() && bent->has_value());
    EXPECT_EQ((*bent)->name, "BENT V");
    ASSERT_TRUE(m_library->remove("Bent V").ok());
    reopenWithNewerSeeds();
    EXPECT_FALSE(has(*m_library, "Bent V"));
}

TEST_F(Edit, RenameRefusesATakenOrInvalidName) {
    EXPECT_FALSE(m_library->rename("Victory", "open").ok());
    EXPECT_FALSE(m_library->rename("Victory", " Peace").ok());
    EXPECT_FALSE(m_library->rename("Victory", "").ok());
    EXPECT_FALSE(m_library->rename("Victory", "#peace").ok());
    auto victory = m_library->find("Victory");
    ASSERT_TRUE(victory.ok() && victory->has_value());
    EXPECT_TRUE((*victory)->builtin);
}

// Files that are not (healthy) handcode libraries are refused and never modified.
#include "schema.h"
#include "test_util.h"

#include <functional>

using namespace hc::db;
using namespace hc::db::test;

namespace {

std::size_t hashOf(const std::string& path) {
    return std::hash<std::string>{}(readBytes(path));
}

// Opens the file, expecting a refusal that mentions `words`, and checks the bytes are intact.
void expectRefusedUnchanged(const std::string& path, const std::string& words) {
    std::size_t before = hashOf(path);
    auto size = std::filesystem::file_size(path);
    auto library = Library::open(path);
    ASSERT_FALSE(library.ok());
    EXPECT_NE(library.error().message.find(words), std::string::npos) << library.error().message;
    EXPECT_NE(library.error().message.find(path), std::string::npos) << library.error().message;
    EXPECT_EQ(std::filesystem::file_size(path), size);
    EXPECT_EQ(hashOf(path), before);
}

} // namespace

TEST(CorruptFile, TextFileIsRefusedAndUnchanged) {
    ScratchDir dir;
    std::string path = dir.file("notes.txt");
    writeBytes(path, "These are my notes, not a database.\n");
    expectRefusedUnchanged(path, "not a SQLite database");
}

TEST(CorruptFile, TruncatedLibraryIsRefusedAndUnchanged) {
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    ASSERT_TRUE(openOrFail(path));
    std::string bytes = readBytes(path);
    ASSERT_GT(bytes.size(), 8192u);
    writeBytes(path, bytes.substr(0, bytes.size() / 2 + 100));
    expectRefusedUnchanged(path, "damaged");
}

TEST(CorruptFile, LibraryWithGarbledPagesIsRefusedOrReportedByCheck) {
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    ASSERT_TRUE(openOrFail(path));
    std::string bytes = readBytes(path);
    for (std::size_t i = 4096; i < bytes.size(); i += 7)
        bytes[i] = static_cast<char>(bytes[i] ^ 0x5a);
    writeBytes(path, bytes);
    std::size_t before = hashOf(path);
    auto library = Library::open(path);
    if (library.ok()) {
        auto report = (*library)->check();
        EXPECT_TRUE(!report.ok() || !report->ok());
    }
    library = hc::Error{"closed"};
    EXPECT_EQ(hashOf(path), before);
}

TEST(ForeignFile, SqliteDatabaseOfAnotherProgramIsRefusedAndUnchanged) {
    ScratchDir dir;
    std::string path = dir.file("other.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("CREATE TABLE contacts(name TEXT, phone TEXT);"
                             "INSERT INTO contacts VALUES ('Ann', '123');")
                        .ok());
    }
    expectRefusedUnchanged(path, "not a handcode library");
}

TEST(ForeignFile, OtherApplicationIdIsRefusedEvenWithOurTables) {
    ScratchDir dir;
    std::string path = dir.file("lookalike.sqlite");
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(migrate(*db).ok());
        ASSERT_TRUE(db->exec("PRAGMA application_id = 1234").ok());
    }
    expectRefusedUnchanged(path, "not a handcode library");
}

TEST(ForeignFile, LibraryOfANewerSchemaIsRefusedAndUnchanged) {
    ScratchDir dir;
    std::string path = dir.file("future.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("PRAGMA user_version = 99").ok());
    }
    expectRefusedUnchanged(path, "newer handcode");
}

TEST(ForeignFile, LibraryMissingItsTablesIsRefused) {
    ScratchDir dir;
    std::string path = dir.file("broken.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("DROP TABLE entry_fts").ok());
    }
    expectRefusedUnchanged(path, "damaged");
}

TEST(NewFile, MissingFileIsCreatedAndSeeded) {
    ScratchDir dir;
    std::string path = dir.file("fresh.sqlite");
    auto library = openOrFail(path);
    ASSERT_TRUE(library);
    EXPECT_TRUE(std::filesystem::exists(path));
    auto count = library->count();
    ASSERT_TRUE(count.ok());
    EXPECT_GT(*count, 40);
}

TEST(NewFile, EmptyFileBecomesALibrary) {
    ScratchDir dir;
    std::string path = dir.file("empty.sqlite");
    writeBytes(path, "");
    auto library = openOrFail(path);
    ASSERT_TRUE(library);
    auto count = library->count();
    ASSERT_TRUE(count.ok());
    EXPECT_GT(*count, 40);
}

TEST(NewFile, FolderIsRefused) {
    ScratchDir dir;
    auto library = Library::open(dir.file(""));
    ASSERT_FALSE(library.ok());
    EXPECT_NE(library.error().message.find("folder"), std::string::npos);
}

TEST(NewFile, DefaultPathFollowsXdgDataHome) {
    const char* saved = std::getenv("XDG_DATA_HOME");
    std::string restore = saved ? saved : "";
    ::setenv("XDG_DATA_HOME", "/nonexistent/xdg-data", 1); // only composed, never created
    auto path = defaultLibraryPath();
    ASSERT_TRUE(path.ok());
    EXPECT_EQ(*path, "/nonexistent/xdg-data/handcode/library.sqlite");
    ::setenv("XDG_DATA_HOME", "relative/ignored", 1);
    auto home = defaultLibraryPath();
    ASSERT_TRUE(home.ok());
    EXPECT_NE(home->find("/.local/share/handcode/library.sqlite"), std::string::npos);
    if (saved)
        ::setenv("XDG_DATA_HOME", restore.c_str(), 1);
    else
        ::unsetenv("XDG_DATA_HOME");
}

TEST(Check, HealthyLibraryHasNoProblems) {
    ScratchDir dir;
    auto library = openOrFail(dir.file("lib.sqlite"));
    ASSERT_TRUE(library);
    auto report = library->check();
    ASSERT_TRUE(report.ok());
    EXPECT_TRUE(report->ok()) << report->problems.front();
    EXPECT_GT(report->entries, 40);
}

TEST(Check, ReportsStoredCodesThatDoNotParse) {
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("UPDATE entry SET code = 'ab!' WHERE name = 'Open';"
                             "UPDATE entry SET code = '9:a 2:b' WHERE name = 'Ten';"
                             "UPDATE entry SET profile = 'odd' WHERE name = 'Nine'")
                        .ok());
    }
    auto library = openOrFail(path);
    ASSERT_TRUE(library);
    auto report = library->check();
    ASSERT_TRUE(report.ok());
    ASSERT_EQ(report->problems.size(), 3u);
    std::string all;
    for (const auto& p : report->problems)
        all += p + "\n";
    EXPECT_NE(all.find("entry 'Open': column 3"), std::string::npos) << all;
    EXPECT_NE(all.find("entry 'Ten'"), std::string::npos) << all;
    EXPECT_NE(all.find("entry 'Nine': unknown quantization profile"), std::string::npos) << all;
}

TEST(Check, ReportsASearchIndexOutOfStep) {
    ScratchDir dir;
    std::string path = dir.file("lib.sqlite");
    ASSERT_TRUE(openOrFail(path));
    {
        auto db = rawConnection(path);
        ASSERT_TRUE(db->exec("DROP TRIGGER entry_fts_update;"
                             "UPDATE entry SET notes = 'zzz' WHERE name = 'Open'")
                        .ok());
    }
    auto library = openOrFail(path);
    ASSERT_TRUE(library);
    auto report = library->check();
    ASSERT_TRUE(report.ok());
    EXPECT_FALSE(report->ok());
}

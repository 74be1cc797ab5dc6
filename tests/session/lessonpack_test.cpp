// Lesson packs: made from lessons, their modules and the user's own entries; installed all or
// nothing; every hostile or broken pack refused with a message and nothing installed.
#include "lessonpack.h"

#include "lesson_files.h"
#include "library.h"

#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

namespace hc {
namespace {

namespace fs = std::filesystem;

// One entry of a zip built by a test, hostile or not.
struct ZipItem {
    ZipItem(std::string p, std::string d, unsigned t = AE_IFREG, std::string l = {})
        : path(std::move(p)), data(std::move(d)), type(t), link(std::move(l)) {}
    std::string path;
    std::string data;
    unsigned type;
    std::string link; ///< a symbolic link's target, or a hard link's
};

std::string textOf(const fs::path& path) {
    auto text = scripting::readLessonSource(path.string());
    return text ? *text : "(unreadable)";
}

std::string makeArchive(const std::vector<ZipItem>& items, bool tar = false) {
    std::string out;
    archive* a = archive_write_new();
    tar ? archive_write_set_format_pax_restricted(a) : archive_write_set_format_zip(a);
    archive_write_set_bytes_in_last_block(a, 1);
    archive_write_open(
        a, &out, nullptr,
        [](archive*, void* d, const void* b, std::size_t n) -> la_ssize_t {
            static_cast<std::string*>(d)->append(static_cast<const char*>(b), n);
            return static_cast<la_ssize_t>(n);
        },
        nullptr);
    archive_entry* e = archive_entry_new();
    for (const ZipItem& item : items) {
        archive_entry_clear(e);
        archive_entry_set_pathname(e, item.path.c_str());
        archive_entry_set_filetype(e, item.type);
        archive_entry_set_perm(e, 0644);
        if (item.type == AE_IFLNK)
            archive_entry_set_symlink(e, item.link.c_str());
        if (!item.link.empty() && item.type == AE_IFREG)
            archive_entry_set_hardlink(e, item.link.c_str());
        archive_entry_set_size(e, static_cast<la_int64_t>(item.data.size()));
        EXPECT_EQ(archive_write_header(a, e), ARCHIVE_OK) << archive_error_string(a);
        if (!item.data.empty())
            archive_write_data(a, item.data.data(), item.data.size());
    }
    archive_entry_free(e);
    archive_write_close(a);
    archive_write_free(a);
    return out;
}

const std::string kLesson = "lesson{title='Waves', level=2}\nshow('My Wave')\n";

class LessonPackTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_root =
            fs::temp_directory_path() / ("handcode_pack_" + std::to_string(std::random_device{}()));
        fs::create_directories(m_root / "src");
        m_lessons = (m_root / "installed").string();
        auto lib = db::Library::open((m_root / "library.sqlite").string());
        ASSERT_TRUE(lib) << lib.error().message;
        m_library = std::move(lib).value();
    }
    void TearDown() override { fs::remove_all(m_root); }

    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = m_root / "src" / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    void save(const std::string& name, const std::string& code, db::Category c) {
        db::Entry e;
        e.name = name;
        e.code = code;
        e.category = c;
        const Status s = m_library->save(e);
        ASSERT_TRUE(s) << s.error().describe();
    }
    int entryCount() {
        auto n = m_library->count();
        return n ? *n : -1;
    }
    // Reads, prepares and runs an install with the CLI's choices; the first error, or Ok.
    Result<PackReport> install(const std::string& zip, bool replace = false,
                               const PackLimits& limits = {}) {
        auto pack = readLessonPack(zip, "class.zip", limits);
        if (!pack)
            return pack.error();
        auto prepared =
            PackInstall::prepare(std::move(pack).value(), "class.zip", m_lessons, m_library.get());
        if (!prepared)
            return prepared.error();
        PackInstall run = std::move(prepared).value();
        std::string why;
        auto decisions = run.defaultDecisions(replace, &why);
        if (!decisions)
            return Error{why};
        return run.run(*decisions, replace);
    }
    std::vector<std::string> installedFiles() const {
        std::vector<std::string> out;
        std::error_code ec;
        if (fs::exists(m_lessons, ec))
            for (const auto& f : fs::directory_iterator(m_lessons))
                out.push_back(f.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
    // The pack is refused with `part` in the message, and nothing is installed.
    void expectRefused(const std::string& zip, const std::string& part,
                       const PackLimits& limits = {}) {
        const int before = entryCount();
        auto r = install(zip, false, limits);
        ASSERT_FALSE(r) << "installed: " << part;
        EXPECT_EQ(r.error().message.rfind("class.zip: ", 0), 0u) << r.error().message;
        EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
        EXPECT_EQ(installedFiles(), std::vector<std::string>{});
        EXPECT_EQ(entryCount(), before);
    }

    fs::path m_root;
    std::string m_lessons;
    std::unique_ptr<db::Library> m_library;
};

TEST_F(LessonPackTest, APackHoldsTheLessonsTheirModulesAndTheUsersOwnEntriesTheyName) {
    // given the user's own entries, one named by the lesson, one of a category it names
    save("My Wave", "0:e2 12:E2", db::Category::Gesture);
    save("Unused Shape", "a3b3", db::Category::Handshape);
    save("My Base", "a2b2", db::Category::Handshape); // only referred to by Custom Grip
    save("Custom Grip", "0MyBase0c4", db::Category::Custom);
    write("helpers.lua", "local h = {}\nfunction h.all() return pick('custom', 1) end\n"
                         "return h\n");
    const std::string lesson = write("waves.lua", kLesson + "local h = require ( 'helpers' )\n"
                                                            "show('A') -- 'Unused Shape'\n");
    const std::string shipped = scripting::shippedLessonsDir() + "/03_alphabet_j_to_r.lua";
    // when they are packed with a shipped lesson
    auto pack = collectLessonPack({lesson, shipped}, m_library.get());
    ASSERT_TRUE(pack) << pack.error().message;
    // then the pack has both lessons, both modules, and only the named user entries
    ASSERT_EQ(pack->lessons.size(), 2u);
    EXPECT_EQ(pack->lessons[0].name, "waves.lua");
    ASSERT_EQ(pack->modules.size(), 2u);
    EXPECT_EQ(pack->modules[0].name, "helpers.lua");
    EXPECT_EQ(pack->modules[1].name, "teach_quiz.lua");
    EXPECT_NE(pack->library.find("My Wave\tgesture"), std::string::npos) << pack->library;
    EXPECT_NE(pack->library.find("Custom Grip\tcustom"), std::string::npos) << pack->library;
    EXPECT_NE(pack->library.find("My Base\thandshape"), std::string::npos) << pack->library;
    EXPECT_EQ(pack->library.find("Unused Shape"), std::string::npos) << "a comment is no use";
    EXPECT_EQ(pack->library.find("\nJ\t"), std::string::npos) << "shipped entries stay out";
    // and the zip reads back the same
    auto zip = writeLessonPack(*pack);
    ASSERT_TRUE(zip);
    auto back = readLessonPack(*zip, "class.zip");
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->lessons[1].text, pack->lessons[1].text);
    EXPECT_EQ(back->modules[1].text, pack->modules[1].text);
    EXPECT_EQ(back->library, pack->library);
    EXPECT_EQ(*writeLessonPack(*back), *zip) << "the same pack, the same bytes";
}

TEST_F(LessonPackTest, PackingRefusesAMissingModuleAndAFileThatIsNoLesson) {
    const std::string lesson = write("a.lua", "lesson{title='A'}\nrequire('nowhere')\n");
    auto pack = collectLessonPack({lesson}, m_library.get());
    ASSERT_FALSE(pack);
    EXPECT_NE(pack.error().message.find("module 'nowhere' not found"), std::string::npos);
    const std::string module = write("m.lua", "return {}\n");
    auto notLesson = collectLessonPack({module}, m_library.get());
    ASSERT_FALSE(notLesson);
    EXPECT_NE(notLesson.error().message.find("not a lesson"), std::string::npos);
}

TEST_F(LessonPackTest, InstallingTwiceChangesNothingAndReplacingNeedsConsent) {
    save("My Wave", "0:e2 12:E2", db::Category::Gesture);
    auto pack = collectLessonPack({write("waves.lua", kLesson)}, m_library.get());
    ASSERT_TRUE(pack);
    const std::string zip = *writeLessonPack(*pack);
    ASSERT_TRUE(m_library->remove("My Wave"));
    const int before = entryCount();
    // when installed
    auto first = install(zip);
    ASSERT_TRUE(first) << first.error().message;
    EXPECT_EQ(first->lessons, 1);
    EXPECT_EQ(first->added, 1);
    EXPECT_EQ(installedFiles(), std::vector<std::string>{"waves.lua"});
    EXPECT_EQ(entryCount(), before + 1);
    // then again: nothing new, nothing lost
    auto second = install(zip);
    ASSERT_TRUE(second) << second.error().message;
    EXPECT_EQ(second->unchanged, 1);
    EXPECT_EQ(second->skipped, 1);
    EXPECT_EQ(second->added + second->replaced + second->lessons, 0);
    EXPECT_EQ(entryCount(), before + 1);
    // an entry the user changed is not overwritten without --replace
    save("My Wave", "0:a 10:b", db::Category::Gesture);
    auto refused = install(zip);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("'My Wave'"), std::string::npos);
    EXPECT_EQ(m_library->codeOf("My Wave").value_or(""), "0:a 10:b");
    // nor a lesson the user changed
    std::ofstream(fs::path(m_lessons) / "waves.lua") << "lesson{title='Mine'}\n";
    save("My Wave", "0:e2 12:E2", db::Category::Gesture);
    auto changed = install(zip);
    ASSERT_FALSE(changed);
    EXPECT_NE(changed.error().message.find("waves.lua"), std::string::npos);
    // with --replace both are
    auto replaced = install(zip, true);
    ASSERT_TRUE(replaced) << replaced.error().message;
    EXPECT_EQ(replaced->lessons, 1);
    EXPECT_EQ(textOf(fs::path(m_lessons) / "waves.lua"), kLesson);
}

TEST_F(LessonPackTest, ALibraryProblemFoundLateLeavesTheFolderAsItWas) {
    // given a lesson the user has, and a pack with another version of it and an entry whose
    // code only the import itself finds wrong
    fs::create_directories(m_lessons);
    std::ofstream(fs::path(m_lessons) / "waves.lua") << "lesson{title='Mine'}\n";
    LessonPack pack;
    pack.lessons.push_back({"waves.lua", kLesson});
    pack.lessons.push_back({"other.lua", "lesson{title='Other'}\n"});
    pack.library = "# handcode-library 2\nMy Wave\tgesture\t0:e2 12:Q!\t\n";
    const int before = entryCount();
    auto r = install(*writeLessonPack(pack), true);
    // then it is refused and the user's lesson is back, the other one never arrived
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("nothing was installed"), std::string::npos)
        << r.error().message;
    EXPECT_EQ(installedFiles(), std::vector<std::string>{"waves.lua"});
    EXPECT_EQ(textOf(fs::path(m_lessons) / "waves.lua"), "lesson{title='Mine'}\n");
    EXPECT_EQ(entryCount(), before);
}

TEST_F(LessonPackTest, PathsThatLeaveTheFolderAreRefused) {
    for (const char* path : {"../evil.lua", "/etc/evil.lua", "lessons/../../evil.lua",
                             "lessons/..\\evil.lua", "lessons/sub/evil.lua", "C:/evil.lua"}) {
        SCOPED_TRACE(path);
        expectRefused(makeArchive({{"lessons/ok.lua", kLesson}, {path, kLesson}}), "entry 2");
    }
    expectRefused(makeArchive({{"../evil.lua", kLesson}}), "leaves the pack");
    expectRefused(makeArchive({{"install.sh", "rm -rf ~"}}), "not a lesson");
    expectRefused(makeArchive({{"lessons/.hidden.lua", kLesson}}), "not a lesson");
    expectRefused(makeArchive({{"modules/a-b.lua", "return 1"}, {"lessons/l.lua", kLesson}}),
                  "modules/NAME.lua");
}

TEST_F(LessonPackTest, LinksAreRefused) {
    expectRefused(makeArchive({{"lessons/link.lua", "", AE_IFLNK, "/etc/passwd"}}), "a link");
    // zip cannot hold a hard link; an archive that can (tar) is not a pack at all
    expectRefused(
        makeArchive({{"lessons/a.lua", kLesson}, {"lessons/b.lua", "", AE_IFREG, "lessons/a.lua"}},
                    true),
        "not a zip file");
}

TEST_F(LessonPackTest, ZipBombsAreRefused) {
    // one file over a lesson's 1 MiB (random letters: they do not compress)
    std::mt19937 random(7);
    std::string noise = kLesson + "--";
    for (int i = 0; i < (2 << 20); ++i)
        noise += static_cast<char>('a' + random() % 26);
    expectRefused(makeArchive({{"lessons/big.lua", noise}}), "larger than 1024 KiB");
    // under every size limit, but 900 KiB from a zip of a few KiB
    const std::string spaces = kLesson + "--" + std::string(900u << 10, ' ');
    expectRefused(makeArchive({{"lessons/wide.lua", spaces}}), "100 times the pack's size");
    // many files, each fine, together over the total
    PackLimits limits;
    limits.maxRatio = 1'000'000;
    std::vector<ZipItem> many;
    for (int i = 0; i < 40; ++i)
        many.push_back({"lessons/l" + std::to_string(i) + ".lua", spaces});
    expectRefused(makeArchive(many), "unpacks to more than 32 MiB", limits);
}

TEST_F(LessonPackTest, ThousandsOfEntriesAreRefused) {
    std::vector<ZipItem> items;
    for (int i = 0; i < 3000; ++i)
        items.push_back({"lessons/l" + std::to_string(i) + ".lua", kLesson});
    expectRefused(makeArchive(items), "more than 500 entries");
}

TEST_F(LessonPackTest, BrokenArchivesAreRefused) {
    const std::string good = makeArchive({{"lessons/a.lua", kLesson}, {"lessons/b.lua", kLesson}});
    expectRefused("", "not a zip file");
    expectRefused("this is not a zip file at all", "not a zip file");
    expectRefused(good.substr(0, good.size() / 2), "class.zip: ");
    std::string flipped = good;
    for (std::size_t i = 40; i < 60 && i < flipped.size(); ++i)
        flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
    expectRefused(flipped, "class.zip: ");
    expectRefused(makeArchive({{"library.tsv", "# handcode-library 2\n"}}), "no lessons");
}

TEST_F(LessonPackTest, ALessonThatDoesNotLoadIsRefused) {
    expectRefused(makeArchive({{"lessons/a.lua", kLesson}, {"lessons/b.lua", "lesson{\n"}}),
                  "lessons/b.lua does not load");
    expectRefused(makeArchive({{"lessons/a.lua", "say('no header')\n"}}), "lessons/a.lua");
    expectRefused(makeArchive({{"lessons/a.lua", "return {}\n"}}), "not a lesson");
    expectRefused(makeArchive({{"lessons/a.lua", std::string("\x1bLua\x54\x00", 6)}}),
                  "binary chunk");
}

TEST_F(LessonPackTest, ALibraryFileThatDoesNotParseIsRefused) {
    expectRefused(
        makeArchive({{"lessons/a.lua", kLesson},
                     {"library.tsv", "# handcode-library 2\nBad\tnot-a-category\ta\t\n"}}),
        "library.tsv: line 2");
    expectRefused(makeArchive({{"lessons/a.lua", kLesson}, {"library.tsv", "a1 b2\n"}}),
                  "not a library export");
}

} // namespace
} // namespace hc

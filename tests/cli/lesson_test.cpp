// handcode-cli lesson run|list|pack|install as a process: every shipped lesson runs headless,
// scores full marks with the right answers and none with wrong ones; broken lessons exit 2 with
// FILE:LINE; a pack installs once, changes nothing the second time, and a hostile one is refused.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int status = -1;
    std::string out;
    std::string err;
};

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string testName() {
    return ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// A file in the temporary folder that belongs to this test process alone (tests run in
// parallel, and a file left by an earlier run must not change what this one sees).
std::string tempFile(const std::string& what) {
    return ::testing::TempDir() + "lesson_" + std::to_string(getpid()) + "_" + testName() + "_" +
           what;
}

// Runs handcode-cli with `args`; `dataHome`, when given, is its XDG_DATA_HOME.
CliRun cli(const std::vector<std::string>& args, const std::string& dataHome = {}) {
    std::string cmd = (dataHome.empty() ? "" : "XDG_DATA_HOME=" + shellQuote(dataHome) + " ") +
                      shellQuote(HANDCODE_CLI);
    for (const std::string& a : args)
        cmd += " " + shellQuote(a);
    const std::string errFile = tempFile("stderr.txt");
    cmd += " 2>" + shellQuote(errFile) + " </dev/null";
    CliRun r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p)
        return r;
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;)
        r.out.append(buf, n);
    const int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    std::ifstream f(errFile);
    r.err.assign(std::istreambuf_iterator<char>(f), {});
    return r;
}

std::vector<std::string> shippedLessons() {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(fs::path(HANDCODE_SOURCE_DIR) / "lessons"))
        if (e.path().extension() == ".lua")
            files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::string joined(const std::vector<std::string>& answers) {
    std::string s;
    for (std::size_t i = 0; i < answers.size(); ++i)
        s += (i ? "," : "") + answers[i];
    return s;
}

CliRun runLesson(const std::string& file, const std::vector<std::string>& answers) {
    return cli({"lesson", "run", file, "--seed", "11", "--db", tempFile("library.sqlite"),
                "--answers", joined(answers)});
}

// The expected answer of the first skipped question of a transcript, or nullopt.
std::optional<std::string> firstSkippedExpected(const std::string& transcript) {
    const std::string mark = "answer: (skipped) wrong, expected \"";
    const std::size_t at = transcript.find(mark);
    if (at == std::string::npos)
        return std::nullopt;
    const std::size_t start = at + mark.size();
    return transcript.substr(start, transcript.find('"', start) - start);
}

// "score: R/N" of a transcript as {R, N}; {-1, -1} when missing.
std::pair<int, int> score(const std::string& transcript) {
    const std::size_t at = transcript.rfind("score: ");
    int right = -1, asked = -1;
    if (at != std::string::npos)
        std::sscanf(transcript.c_str() + at, "score: %d/%d", &right, &asked);
    return {right, asked};
}

TEST(LessonCli, ShipsAtLeastEightLessons) {
    EXPECT_GE(shippedLessons().size(), 8u);
}

TEST(LessonCli, EveryShippedLessonRunsToTheEndWithNoAnswers) {
    for (const std::string& file : shippedLessons()) {
        const CliRun r = runLesson(file, {});
        EXPECT_EQ(r.status, 0) << file << "\n" << r.err;
        EXPECT_EQ(r.out.rfind("lesson: ", 0), 0u) << file;
        const auto [right, asked] = score(r.out);
        EXPECT_EQ(right, 0) << file;
        EXPECT_GT(asked, 0) << file;
        EXPECT_TRUE(firstSkippedExpected(r.out)) << file;
    }
}

TEST(LessonCli, EveryShippedLessonScoresFullMarksWithTheExpectedAnswers) {
    for (const std::string& file : shippedLessons()) {
        // given the answers read off the transcripts, one question at a time (a right answer
        // can change what the lesson asks next)
        std::vector<std::string> answers;
        CliRun r = runLesson(file, answers);
        for (int guard = 0; guard < 100 && r.status == 0; ++guard) {
            const std::optional<std::string> expected = firstSkippedExpected(r.out);
            if (!expected)
                break;
            answers.push_back(*expected);
            r = runLesson(file, answers);
        }
        // then every question is answered right
        ASSERT_EQ(r.status, 0) << file << "\n" << r.err;
        const auto [right, asked] = score(r.out);
        EXPECT_GT(asked, 0) << file;
        EXPECT_EQ(right, asked) << file << "\n" << r.out;
        EXPECT_EQ(r.out.find(" wrong"), std::string::npos) << file << "\n" << r.out;
    }
}

TEST(LessonCli, EveryShippedLessonScoresNothingWithWrongAnswers) {
    const std::vector<std::string> wrong(60, "zzz");
    for (const std::string& file : shippedLessons()) {
        const CliRun r = runLesson(file, wrong);
        ASSERT_EQ(r.status, 0) << file << "\n" << r.err;
        const auto [right, asked] = score(r.out);
        EXPECT_EQ(right, 0) << file;
        EXPECT_GT(asked, 0) << file;
        EXPECT_NE(r.out.find("answer: \"zzz\" wrong, expected"), std::string::npos) << file;
    }
}

TEST(LessonCli, TheSameSeedGivesTheSameTranscript) {
    const std::string file = shippedLessons().front();
    EXPECT_EQ(runLesson(file, {}).out, runLesson(file, {}).out);
}

TEST(LessonCli, ListShowsEveryShippedLesson) {
    const CliRun r = cli({"lesson", "list"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> files = shippedLessons();
    EXPECT_EQ(static_cast<std::size_t>(std::count(r.out.begin(), r.out.end(), '\n')), files.size());
    for (const std::string& file : files)
        EXPECT_NE(r.out.find("/" + fs::path(file).filename().string() + "\n"), std::string::npos)
            << file;
    EXPECT_NE(r.out.find("Numbers 0 to 10\tlevel 1\t"), std::string::npos) << r.out;
}

TEST(LessonCli, ListOfAFolderShowsTitleLevelAndFileByLevel) {
    const fs::path dir = tempFile("dir");
    fs::create_directories(dir);
    std::ofstream(dir / "b.lua") << "lesson { title = 'Second', level = 2 }\nsay('x')\n";
    std::ofstream(dir / "a.lua") << "lesson { title = 'First', level = 1 }\n";
    std::ofstream(dir / "notes.txt") << "not a lesson\n";
    const CliRun r = cli({"lesson", "list", dir.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "First\tlevel 1\t" + (dir / "a.lua").string() + "\nSecond\tlevel 2\t" +
                         (dir / "b.lua").string() + "\n");
}

TEST(LessonCli, ABrokenLessonExitsTwoWithFileAndLine) {
    const std::string file = tempFile("broken.lua");
    std::ofstream(file) << "lesson { title = 'Broken' }\nsay('one')\nshow(\n";
    const CliRun r = cli({"lesson", "run", file, "--seed", "1"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind(file + ":4: ", 0), 0u) << r.err;
}

TEST(LessonCli, ALessonBreakingALimitExitsTwoWithFileAndLine) {
    const std::string file = tempFile("loop.lua");
    std::ofstream(file) << "lesson { title = 'Loop' }\nsay('one')\nwhile true do end\n";
    const CliRun r = cli({"lesson", "run", file, "--seed", "1"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind(file + ":3: instruction limit", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("stack traceback:"), std::string::npos);
    EXPECT_NE(r.out.find("say: one\n"), std::string::npos);
}

TEST(LessonCli, AMissingFileOrBadOptionExitsTwo) {
    EXPECT_EQ(cli({"lesson", "run", tempFile("missing.lua")}).status, 2);
    EXPECT_EQ(cli({"lesson", "run", "x.lua", "--seed", "many"}).status, 2);
    EXPECT_EQ(cli({"lesson", "dance"}).status, 2);
    EXPECT_EQ(cli({"lesson", "--help"}).status, 0);
}

TEST(LessonCli, APackOfShippedLessonsInstallsOnceAndRunsTheSame) {
    const std::string home = tempFile("home");
    const std::string db = tempFile("library.sqlite");
    const std::string pack = tempFile("alphabet.zip");
    const fs::path shipped = fs::path(HANDCODE_SOURCE_DIR) / "lessons";
    fs::remove_all(home);
    const CliRun made = cli({"lesson", "pack", (shipped / "02_alphabet_a_to_i.lua").string(),
                             (shipped / "04_alphabet_s_to_z.lua").string(), "-o", pack, "--db",
                             db});
    ASSERT_EQ(made.status, 0) << made.err;
    EXPECT_NE(made.out.find("2 lessons, 1 modules"), std::string::npos) << made.out;
    // installed, the lessons and their module are in the user's lessons folder
    const CliRun first = cli({"lesson", "install", pack, "--db", db}, home);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_NE(first.out.find("2 lessons, 1 modules (0 files unchanged)"), std::string::npos)
        << first.out;
    const fs::path installed = fs::path(home) / "handcode" / "lessons";
    EXPECT_TRUE(fs::exists(installed / "02_alphabet_a_to_i.lua"));
    EXPECT_TRUE(fs::exists(installed / "teach_quiz.lua"));
    // the list shows the lessons, not the module
    const CliRun list = cli({"lesson", "list", installed.string()});
    ASSERT_EQ(list.status, 0) << list.err;
    EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'), 2) << list.out;
    // an installed lesson's transcript is the shipped one's
    const CliRun a = cli({"lesson", "run", (shipped / "04_alphabet_s_to_z.lua").string(),
                          "--seed", "11", "--db", db});
    const CliRun b = cli({"lesson", "run", (installed / "04_alphabet_s_to_z.lua").string(),
                          "--seed", "11", "--db", db});
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(a.out, b.out);
    // a second install changes nothing
    const CliRun second = cli({"lesson", "install", pack, "--db", db}, home);
    ASSERT_EQ(second.status, 0) << second.err;
    EXPECT_NE(second.out.find("0 lessons, 0 modules (3 files unchanged)"), std::string::npos)
        << second.out;
}

TEST(LessonCli, AHostilePackExitsTwoAndInstallsNothing) {
    const std::string home = tempFile("home");
    fs::remove_all(home);
    const fs::path corpus = fs::path(HANDCODE_SOURCE_DIR) / "tests/fuzz/corpus/lesson_pack";
    for (const char* name : {"error_traversal.zip", "error_symlink.zip", "error_bomb.zip",
                             "error_truncated.zip", "error_not_zip.txt"}) {
        SCOPED_TRACE(name);
        const std::string pack = (corpus / name).string();
        const CliRun r = cli({"lesson", "install", pack, "--db", tempFile("library.sqlite")},
                             home);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err.rfind("handcode-cli lesson install: " + pack + ": ", 0), 0u) << r.err;
        EXPECT_FALSE(fs::exists(fs::path(home) / "handcode" / "lessons" / "a.lua"));
    }
    EXPECT_EQ(cli({"lesson", "pack", "x.lua"}).status, 2); // no -o
}

} // namespace

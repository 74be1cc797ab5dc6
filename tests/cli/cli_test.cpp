// handcode-cli as a process: exit statuses, output contracts, and no crash on any input.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

struct CliRun {
    int status = -1; ///< exit status, or 128 + signal
    std::string out;
};

// A library file in a folder of its own, made new for this run: a file left by an earlier run
// (or by another checkout, with another schema) must not change what a test sees.
std::string freshLibrary(const std::string& folder) {
    const std::filesystem::path dir =
        std::filesystem::path(testing::TempDir()) / (folder + "_" + std::to_string(getpid()));
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    return (dir / "library.sqlite").string();
}

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs handcode-cli with arguments, optional stdin file; stdout captured, stderr to a file.
CliRun cli(const std::vector<std::string>& args, const std::string& stdinFile = "",
           std::string* err = nullptr) {
    std::string cmd = quote(HANDCODE_CLI);
    for (const auto& a : args)
        cmd += " " + quote(a);
    // One file per test: ctest runs the tests of this binary in parallel processes.
    const std::string errFile = testing::TempDir() + "cli_stderr_" +
                                testing::UnitTest::GetInstance()->current_test_info()->name() +
                                ".txt";
    cmd += " 2>" + quote(errFile);
    cmd += stdinFile.empty() ? " </dev/null" : " <" + quote(stdinFile);
    CliRun r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p)
        return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0)
        r.out.append(buf, n);
    const int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    if (err) {
        std::ifstream f(errFile);
        err->assign(std::istreambuf_iterator<char>(f), {});
    }
    return r;
}

TEST(Cli, CompactsThePapersVictoryKeystrokes) {
    CliRun r =
        cli({"compact", "SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahL"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "a4b3c3DhLm4n9o6pq5r9s6T\n");
}

TEST(Cli, VectorPrintsTwentySixIntegers) {
    CliRun r = cli({"vector", "a4b3c3DhLm4n9o6pq5r9s6T"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "[4,3,3,-1,0,0,0,1,0,0,0,-1,4,9,6,1,5,9,6,-1,0,0,0,0,0,0]\n");
}

TEST(Cli, PoseJsonHasCodeVectorAnglesAndAllTwentyOneJoints) {
    CliRun r = cli({"pose", "a3b5c3hq4r9s4t3"});
    ASSERT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("\"code\": \"a3b5c3hq4r9s4t3\""), std::string::npos);
    EXPECT_NE(r.out.find("\"vector\": [3,5,3,0,0,0,0,1,"), std::string::npos);
    EXPECT_NE(r.out.find("\"q\": 40"), std::string::npos);
    EXPECT_NE(r.out.find("\"wrist\": [0,0,0]"), std::string::npos);
    for (const char* digit : {"thumb", "index", "middle", "ring", "pinky"})
        for (const char* point : {"base", "mid", "end", "tip"})
            EXPECT_NE(r.out.find("\"" + std::string(digit) + "_" + point + "\": ["),
                      std::string::npos)
                << digit << "_" << point;
}

TEST(Cli, BadCodeExitsTwoWithLineAndColumn) {
    std::string err;
    CliRun r = cli({"vector", "a4b3#"}, "", &err);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(err.find("line 1, column 5"), std::string::npos) << err;
}

TEST(Cli, EverySubcommandHasHelp) {
    for (const char* sub : {"compact", "vector", "pose", "spell", "render", "sheet"}) {
        CliRun r = cli({sub, "--help"});
        EXPECT_EQ(r.status, 0) << sub;
        EXPECT_NE(r.out.find("usage: handcode-cli"), std::string::npos) << sub;
    }
}

TEST(Cli, LibraryHelpListsEveryActionAndEachActionHasHelp) {
    CliRun r = cli({"library", "--help"});
    EXPECT_EQ(r.status, 0);
    for (const char* action :
         {"list", "show", "search", "import", "export", "check", "delete", "rename"}) {
        EXPECT_NE(r.out.find("\n  " + std::string(action) + " "), std::string::npos) << action;
        CliRun a = cli({"library", action, "--help"});
        EXPECT_EQ(a.status, 0) << action;
        EXPECT_EQ(a.out.rfind("usage: handcode-cli library " + std::string(action), 0), 0u)
            << a.out;
    }
}

TEST(Cli, TopLevelHelpListsEveryCommand) {
    CliRun r = cli({"--help"});
    EXPECT_EQ(r.status, 0);
    for (const char* sub : {"compact", "vector", "pose", "render", "sheet", "library", "spell"})
        EXPECT_NE(r.out.find("\n  " + std::string(sub) + " "), std::string::npos) << sub;
}

TEST(Cli, VersionPrintsTheProjectVersion) {
    CliRun r = cli({"--version"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.rfind("handcode-cli ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find_first_of("0123456789"), std::string::npos) << r.out;
}

TEST(Cli, LibraryActionsTakeOptionsBeforeTheActionAndCheckTheirOperands) {
    const std::string db = freshLibrary("cli_actions");
    CliRun r = cli({"library", "--db", db, "list", "--category", "number"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.rfind("Zero\tnumber\t", 0), 0u) << r.out;
    EXPECT_EQ(cli({"library", "show", "--db", db}).status, 2);
    EXPECT_EQ(cli({"library", "frobnicate", "--db", db}).status, 2);
    EXPECT_EQ(cli({"library"}).status, 2);
}

TEST(Cli, LibraryDeleteAndRenameChangeWhatListShows) {
    const std::string db = freshLibrary("cli_edit");
    std::remove(db.c_str());
    // given a fresh library; when Zero is renamed and One deleted
    EXPECT_EQ(cli({"library", "rename", "Zero", "Nought", "--db", db}).status, 0);
    EXPECT_EQ(cli({"library", "delete", "one", "--db", db}).status, 0);
    // then the list shows the new name and neither old one
    const std::string list = cli({"library", "list", "--category", "number", "--db", db}).out;
    EXPECT_NE(list.find("Nought\tnumber\t"), std::string::npos) << list;
    EXPECT_EQ(list.find("Zero\t"), std::string::npos) << list;
    EXPECT_EQ(list.find("One\t"), std::string::npos) << list;
    // and unknown names or a taken name are bad input
    std::string err;
    EXPECT_EQ(cli({"library", "delete", "one", "--db", db}, "", &err).status, 2);
    EXPECT_NE(err.find("no entry named"), std::string::npos) << err;
    EXPECT_EQ(cli({"library", "rename", "Two", "Nought", "--db", db}).status, 2);
    EXPECT_EQ(cli({"library", "rename", "Two", "--db", db}).status, 2);
}

TEST(Cli, VerboseIsAcceptedByEveryCommand) {
    EXPECT_EQ(cli({"compact", "--verbose", "aab"}).out, "a2b\n");
    EXPECT_EQ(cli({"--verbose", "vector", "a"}).status, 0);
    EXPECT_EQ(cli({"spell", "A", "--verbose"}).status, 0);
}

TEST(Cli, RenderWritesNothingToStderrUnlessVerbose) {
    if (!std::getenv("DISPLAY"))
        GTEST_SKIP() << "render needs an OpenGL display (run under xvfb-run)";
    const std::string png = testing::TempDir() + "cli_quiet_render.png";
    std::string err;
    CliRun r = cli({"render", "a4b3c3DhLm4n9o6pq5r9s6T", "-o", png, "--size", "64"}, "", &err);
    EXPECT_EQ(r.status, 0) << err;
    EXPECT_EQ(err, "");
    // --verbose lets Qt talk (what it says depends on the machine), and still renders.
    r = cli({"render", "--verbose", "a4b3c3DhLm4n9o6pq5r9s6T", "-o", png, "--size", "64"}, "",
            &err);
    EXPECT_EQ(r.status, 0) << err;
}

TEST(Cli, SpellPrintsAnAnimationAndRejectsWhatCannotBeSpelled) {
    CliRun r = cli({"spell", "HELLO", "--lps", "2"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.rfind("# fps=30 interpolation=flat\n", 0), 0u) << r.out;
    std::string err;
    EXPECT_EQ(cli({"spell", "HE!LO"}, "", &err).status, 2);
    EXPECT_NE(err.find("column 3"), std::string::npos) << err;
}

TEST(Cli, SheetRendersALibraryCategoryToAPng) {
    if (!std::getenv("DISPLAY"))
        GTEST_SKIP() << "sheet needs an OpenGL display (run under xvfb-run)";
    const std::string db = freshLibrary("cli_sheet");
    const std::string png = testing::TempDir() + "cli_sheet_numbers.png";
    std::remove(png.c_str());
    std::string err;
    CliRun r = cli({"sheet", "--category", "number", "--db", db, "-o", png, "--columns", "7",
                    "--size", "96x96"},
                   "", &err);
    ASSERT_EQ(r.status, 0) << err;
    std::ifstream f(png, std::ios::binary);
    char magic[8] = {};
    f.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
    EXPECT_EQ(cli({"sheet", "--category", "nosuch", "--db", db, "-o", png}).status, 2);
}

TEST(Cli, UnknownCommandOrOptionExitsTwo) {
    EXPECT_EQ(cli({"frobnicate"}).status, 2);
    EXPECT_EQ(cli({"pose", "--frobnicate", "a"}).status, 2);
    EXPECT_EQ(cli({}).status, 2);
}

TEST(Cli, NeverCrashesOnArbitraryBytes) {
    // given: random byte strings as arguments and as stdin
    std::mt19937 rng(20261213);
    std::uniform_int_distribution<int> byte(1, 255), len(0, 40);
    const std::string input = testing::TempDir() + "cli_random_input.bin"; // this test only
    for (int round = 0; round < 40; ++round) {
        std::string arg;
        for (int i = len(rng); i > 0; --i)
            arg += static_cast<char>(byte(rng));
        {
            std::ofstream f(input, std::ios::binary);
            for (int i = 0; i < 2000; ++i)
                f.put(static_cast<char>(byte(rng) % 256));
        }
        // when / then: any status but a signal (>= 128)
        for (const char* sub : {"compact", "vector", "pose", "spell"}) {
            EXPECT_LT(cli({sub, arg}).status, 128) << sub;
        }
        EXPECT_LT(cli({"compact"}, input).status, 128);
    }
}

} // namespace

namespace {

// The fuzz corpus's tiny Mixamo-named rig (written by tests/rig, RigSeeds).
const std::string kRig = HANDCODE_SOURCE_DIR "/tests/fuzz/corpus/rig_loader/mixamo_right.glb";

// The x of a joint in `pose` JSON.
double jointX(const std::string& json, const std::string& joint) {
    const std::size_t at = json.find("\"" + joint + "\": [");
    return at == std::string::npos ? 0 : std::stod(json.substr(at + joint.size() + 5));
}

TEST(Cli, PoseWithAHandGivesThatHandsJoints) {
    CliRun plain = cli({"pose", "0V0"});
    CliRun rig = cli({"pose", "0V0", "--hand", kRig});
    ASSERT_EQ(rig.status, 0);
    EXPECT_NE(rig.out.find("\"hand\": \"right\""), std::string::npos) << rig.out;
    EXPECT_NE(rig.out.find("\"index_tip\": ["), std::string::npos);
    // The rig is our own hand rigged, in metres and in a frame of its own: retargeted, it is
    // our hand again.
    EXPECT_NEAR(jointX(rig.out, "index_tip"), jointX(plain.out, "index_tip"), 0.01);
    EXPECT_NEAR(jointX(rig.out, "thumb_tip"), jointX(plain.out, "thumb_tip"), 0.01);
    CliRun left = cli({"pose", "0V0", "--hand", kRig, "--left"});
    ASSERT_EQ(left.status, 0);
    EXPECT_NE(left.out.find("\"hand\": \"left\""), std::string::npos);
    EXPECT_NEAR(jointX(left.out, "index_tip"), -jointX(rig.out, "index_tip"), 1e-3);
    EXPECT_GT(jointX(rig.out, "index_tip"), 1.0);
}

TEST(Cli, ABadHandFileExitsTwoNamingTheProblem) {
    std::string err;
    CliRun r = cli({"pose", "0B0", "--hand", "/nonexistent/hand.glb"}, "", &err);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(err.find("cannot open '/nonexistent/hand.glb'"), std::string::npos) << err;
    const std::string bad = HANDCODE_SOURCE_DIR "/tests/fuzz/corpus/rig_loader/error_truncated.glb";
    r = cli({"pose", "0B0", "--hand", bad}, "", &err);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(err.find("truncated .glb file"), std::string::npos) << err;
}

TEST(Cli, RenderDrawsAHandFile) {
    if (!std::getenv("DISPLAY"))
        GTEST_SKIP() << "render needs an OpenGL display (run under xvfb-run)";
    const std::string png = testing::TempDir() + "cli_rig_render.png";
    std::filesystem::remove(png);
    std::string err;
    CliRun r = cli({"render", "0B0", "--hand", kRig, "-o", png, "--size", "64"}, "", &err);
    EXPECT_EQ(r.status, 0) << err;
    EXPECT_GT(std::filesystem::file_size(png), 100u);
}

} // namespace

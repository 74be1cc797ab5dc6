// The drill builder's lessons (app/session/drillbuilder.h), run headless through the same run
// as `handcode-cli lesson run` (scripting::runTranscript): every question type, with right and
// with wrong answers, to the end.
#include "drillbuilder.h"
#include "libraryhost.h"

#include "lesson_transcript.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <regex>

namespace hc {
namespace {

struct DrillRun {
    Status status = Ok{};
    std::vector<std::string> lines;
    std::string score;
    std::vector<std::string> expected; ///< the expected answer of every question
};

DrillRun runDrill(const std::string& lua, LibraryHost& host,
                  const std::vector<std::string>& answers, std::uint64_t seed = 5) {
    DrillRun r;
    scripting::RunOptions options;
    options.seed = seed;
    r.status = scripting::runTranscript(lua, "drill.lua", host, options, answers,
                                        [&](const std::string& l) { r.lines.push_back(l); });
    static const std::regex answer(R"re(^answer: .* expected "(.*)"(, .*)?$)re");
    for (const std::string& l : r.lines) {
        std::smatch m;
        if (std::regex_match(l, m, answer))
            r.expected.push_back(m[1]);
        if (l.rfind("score: ", 0) == 0)
            r.score = l.substr(7);
    }
    return r;
}

// Runs the drill skipped (to learn the right answers), then right, then wrong; returns the
// three transcripts.
std::vector<DrillRun> rightAndWrong(const std::string& lua, LibraryHost& host, int questions) {
    DrillRun skipped = runDrill(lua, host, {});
    EXPECT_TRUE(skipped.status.ok()) << skipped.status.error().message << "\n" << lua;
    EXPECT_EQ(int(skipped.expected.size()), questions) << lua;
    DrillRun right = runDrill(lua, host, skipped.expected);
    EXPECT_TRUE(right.status.ok()) << lua;
    EXPECT_EQ(right.score, std::to_string(questions) + "/" + std::to_string(questions));
    DrillRun wrong = runDrill(lua, host, std::vector<std::string>(questions, "q9"));
    EXPECT_TRUE(wrong.status.ok()) << lua;
    EXPECT_EQ(wrong.score, "0/" + std::to_string(questions));
    return {skipped, right, wrong};
}

int count(const DrillRun& r, const std::string& prefix) {
    return int(std::count_if(r.lines.begin(), r.lines.end(),
                             [&](const std::string& l) { return l.rfind(prefix, 0) == 0; }));
}

TEST(DrillBuilder, TypedLettersAtTwoSpeedsRunWithRightAndWrongAnswers) {
    DrillSpec spec;
    spec.items = parseDrillItems("a s t");
    spec.lettersPerSecond = {1.5, 3};
    spec.rounds = 2;
    auto lua = drillLesson(spec);
    ASSERT_TRUE(lua.ok()) << lua.error().message;
    EXPECT_NE(lua->find("local speeds = {1.5, 3}"), std::string::npos) << *lua;
    EXPECT_NE(lua->find("ask(\"Which letter is this?\", item)"), std::string::npos) << *lua;
    LibraryHost host;
    auto runs = rightAndWrong(*lua, host, 12); // 3 letters, 2 speeds, 2 rounds
    EXPECT_EQ(count(runs[1], "spell: "), 12);
    EXPECT_EQ(count(runs[1], "record: "), 12);
    EXPECT_EQ(count(runs[1], "spell: S at 3 letters/s"), 2);
    EXPECT_EQ(count(runs[1], "spell: S at 1.5 letters/s"), 2);
    EXPECT_EQ(runs[0].lines[0], "lesson: Drill: A S T (level 1)");
}

TEST(DrillBuilder, MultipleChoiceOffersTheLookAlikes) {
    DrillSpec spec;
    spec.items = parseDrillItems("S, U");
    spec.question = DrillQuestion::Choose;
    auto lua = drillLesson(spec);
    ASSERT_TRUE(lua.ok()) << lua.error().message;
    EXPECT_NE(lua->find("[\"S\"] = {\"S\", \"A\", \"T\", \"M\", \"N\"}"), std::string::npos)
        << *lua;
    LibraryHost host;
    auto runs = rightAndWrong(*lua, host, 2);
    for (const std::string& l : runs[1].lines) {
        if (l.rfind("choose: ", 0) == 0) { // S among A T M N; U among V R K
            EXPECT_TRUE(l.find("[5]") != std::string::npos || l.find("[4] ") != std::string::npos)
                << l;
        }
    }
}

TEST(DrillBuilder, ReproduceFromTheLibraryReplaysAMissSlowly) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    LibraryHost host;
    host.openOnFirstUse(dir.filePath("library.sqlite").toStdString());
    ASSERT_TRUE(host.open().ok());
    DrillSpec spec;
    spec.items = {{"B", DrillDisplay::Spell}, {"Seven", DrillDisplay::Show}};
    spec.question = DrillQuestion::Reproduce;
    spec.rounds = 1;
    auto lua = drillLesson(spec);
    ASSERT_TRUE(lua.ok()) << lua.error().message;
    auto runs = rightAndWrong(*lua, host, 2);
    EXPECT_EQ(count(runs[1], "reproduce: "), 2);
    // After a miss: the hint, then the shape again, named.
    EXPECT_EQ(count(runs[2], "show: Seven [") + count(runs[2], "spell: B at 1 letters/s"), 2)
        << *lua;
    EXPECT_EQ(count(runs[1], "show: Seven ["), 0); // nothing replayed when right
}

TEST(DrillBuilder, WordsWithLibraryAnimationsTypedAndSlowReplay) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    LibraryHost host;
    host.openOnFirstUse(dir.filePath("library.sqlite").toStdString());
    DrillSpec spec;
    spec.items = parseDrillItems("cat, ice cream");
    spec.items.push_back({"Ten", DrillDisplay::Play});
    auto lua = drillLesson(spec);
    ASSERT_TRUE(lua.ok()) << lua.error().message;
    auto runs = rightAndWrong(*lua, host, 3);
    EXPECT_EQ(count(runs[2], "play: Ten at 0.5x"), 1) << *lua; // the miss, slowly
    EXPECT_EQ(count(runs[1], "play: Ten at 0.5x"), 0);
}

TEST(DrillBuilder, AsksInTheItemsOwnTerms) {
    DrillSpec spec;
    spec.items = parseDrillItems("7 8");
    EXPECT_NE(drillLesson(spec)->find("\"Which number is this?\""), std::string::npos);
    spec.items = {{"Seven", DrillDisplay::Show}, {"Ten", DrillDisplay::Play}};
    EXPECT_NE(drillLesson(spec)->find("\"Which number is this?\""), std::string::npos);
    spec.items = parseDrillItems("CAT, DOG");
    EXPECT_NE(drillLesson(spec)->find("\"Which word is this?\""), std::string::npos);
    spec.items = {{"Claw 5", DrillDisplay::Show}, {"A", DrillDisplay::Spell}};
    EXPECT_NE(drillLesson(spec)->find("\"What is this?\""), std::string::npos);
}

TEST(DrillBuilder, RefusesWhatCannotBeDrilledWithAMessage) {
    DrillSpec spec;
    EXPECT_NE(drillLesson(spec).error().message.find("no items"), std::string::npos);
    spec.items = parseDrillItems("CAT");
    spec.question = DrillQuestion::Reproduce;
    EXPECT_NE(drillLesson(spec).error().message.find("'CAT' is not one shape"), std::string::npos);
    spec.question = DrillQuestion::Choose;
    EXPECT_NE(drillLesson(spec).error().message.find("no look-alikes"), std::string::npos);
    spec.question = DrillQuestion::Type;
    spec.lettersPerSecond = {9};
    EXPECT_NE(drillLesson(spec).error().message.find("speed 9"), std::string::npos);
    spec.lettersPerSecond = {2};
    spec.items = {{std::string(500, 'A'), DrillDisplay::Spell}};
    EXPECT_NE(drillLesson(spec).error().message.find("longer than 40"), std::string::npos);
    spec.items = {{"caf\xc3\xa9", DrillDisplay::Spell}};
    EXPECT_NE(drillLesson(spec).error().message.find("cannot be spelled"), std::string::npos);
}

TEST(DrillBuilder, ParsesTypedItemsAndQuotesTitles) {
    const auto items = parseDrillItems(" a  b\tA ");
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].name, "A");
    EXPECT_EQ(items[1].name, "B");
    EXPECT_EQ(parseDrillItems("ice cream, dog,,").size(), 2u);
    DrillSpec spec;
    spec.title = "Quote \" and \\ in a title";
    spec.items = items;
    auto lua = drillLesson(spec);
    ASSERT_TRUE(lua.ok());
    LibraryHost host;
    DrillRun r = runDrill(*lua, host, {});
    ASSERT_TRUE(r.status.ok()) << r.status.error().message;
    EXPECT_EQ(r.lines[0], "lesson: Quote \" and \\ in a title (level 1)");
}

} // namespace
} // namespace hc

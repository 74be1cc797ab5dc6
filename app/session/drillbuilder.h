#pragma once
// The drill builder's lesson writer (File > New drill...; the dialog is
// app/desktop/drillbuilderdialog.h): a drill described by its items, speeds, rounds and
// question type becomes a readable, commented lesson that uses the lesson API as a teacher
// would write it (lessons/README.md). Qt-free, so that its output is tested headless through
// the same run as `handcode-cli lesson run`.

#include "result.h"

#include <string>
#include <string_view>
#include <vector>

namespace hc {

/// What the student does after seeing an item.
enum class DrillQuestion {
    Type,      ///< types what was shown: ask()
    Choose,    ///< picks it among look-alikes: choose()
    Reproduce, ///< makes the shape with the letter keys: reproduce()
};

/// How an item is put on the hand.
enum class DrillDisplay {
    Spell, ///< fingerspelled at the round's speed (letters, digits, words)
    Show,  ///< a library entry's still shape
    Play,  ///< a library entry's animation
};

struct DrillItem {
    std::string name; ///< what is spelled, or the entry's name
    DrillDisplay display = DrillDisplay::Spell;
};

struct DrillSpec {
    std::string title;
    int level = 1;
    std::vector<DrillItem> items;
    /// Display speeds of spelled items, letters per second: every round runs once at each.
    std::vector<double> lettersPerSecond = {2};
    int rounds = 1;
    DrillQuestion question = DrillQuestion::Type;
    /// After a miss, the item again, slowly and named (a spelled item that was asked about is
    /// replayed by the player itself at half speed, so the lesson adds nothing for it).
    bool slowReplay = true;
};

/// Limits of a drill (what the dialog offers).
constexpr int kMaxDrillItems = 60;
constexpr int kMaxDrillRounds = 20;
constexpr int kMaxDrillLettersPerSecondValues = 6;
/// The longest item, in characters (a word or a short phrase to read, not a text).
constexpr int kMaxDrillItemLength = 40;
/// At most this many choices in a multiple-choice question (the item and its look-alikes).
constexpr int kMaxDrillChoices = 5;

/// True when spell() accepts `text`: letters A-Z (any case), digits and spaces.
bool isSpellable(std::string_view text);

/// Items typed by the instructor: separated by commas, or by spaces when there is no comma
/// ("A S T", "CAT, ICE CREAM"); blanks dropped, spelled items upper-cased, repeats dropped.
std::vector<DrillItem> parseDrillItems(std::string_view text);

/// The look-alikes of `item` that students confuse it with, itself first ("S": S A T M N E);
/// just the item when it belongs to no known set.
std::vector<std::string> lookAlikes(std::string_view item);

/// The lesson's Lua source; an error naming the item or setting that cannot be drilled.
Result<std::string> drillLesson(const DrillSpec& spec);

} // namespace hc

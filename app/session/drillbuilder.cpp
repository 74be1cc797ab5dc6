#include "drillbuilder.h"

#include "entry.h"
#include "fingerspelling.h"
#include "lesson_transcript.h"
#include "text.h"

#include <algorithm>
#include <cctype>

namespace hc {
namespace {

using scripting::luaQuote;

// Shapes students mix up (lessons/05_confusable_letters.lua teaches the letter sets): the
// thumb of the closed fists, two fingers up, the same shape turned, the digits that are
// letters, and the numbers that touch the thumb.
const std::vector<std::vector<std::string>> kLookAlikeSets = {
    {"A", "S", "T", "M", "N", "E"},
    {"U", "V", "R", "K"},
    {"K", "P"},
    {"G", "H"},
    {"I", "J", "Y"},
    {"D", "1", "X"},
    {"O", "C", "0"},
    {"F", "9"},
    {"V", "2"},
    {"W", "6"},
    {"6", "7", "8", "9"},
    {"Six", "Seven", "Eight", "Nine"},
    {"One", "Two", "Three"},
    {"Four", "Five", "B"},
};

bool isDigits(std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = char(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

bool sameName(std::string_view a, std::string_view b) {
    return text::equalsIgnoreCase(a, b);
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

std::string joined(const std::vector<std::string>& parts, const std::string& separator) {
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i)
        out += (i ? separator : "") + parts[i];
    return out;
}

std::string flags(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : ", ") + std::string("[") + luaQuote(n) + "] = true";
    return "{" + out + "}";
}

bool contains(const std::vector<std::string>& list, std::string_view s) {
    return std::any_of(list.begin(), list.end(),
                       [&](const std::string& x) { return sameName(x, s); });
}

std::string list(const std::vector<std::string>& items) {
    std::string out = "{";
    for (std::size_t i = 0; i < items.size(); ++i)
        out += (i ? ", " : "") + luaQuote(items[i]);
    return out + "}";
}

std::string number(double v) {
    return text::formatNumber(v, 3);
}

// The question, in the items' own terms.
std::string questionText(const std::vector<DrillItem>& items) {
    const auto all = [&](auto pred) { return std::all_of(items.begin(), items.end(), pred); };
    if (all([](const DrillItem& i) {
            return isDigits(i.name) || db::numberValue(i.name) >= 0;
        }))
        return "Which number is this?";
    if (all([](const DrillItem& i) {
            return i.display == DrillDisplay::Spell && i.name.size() == 1 &&
                   std::isalpha(static_cast<unsigned char>(i.name[0]));
        }))
        return "Which letter is this?";
    if (all([](const DrillItem& i) {
            return i.display == DrillDisplay::Spell && i.name.size() > 1;
        }))
        return "Which word is this?";
    return "What is this?";
}

Status check(const DrillSpec& spec) {
    if (spec.items.empty())
        return Error{"the drill has no items: type some, or pick them from the library"};
    if (int(spec.items.size()) > kMaxDrillItems)
        return Error{"a drill has at most " + std::to_string(kMaxDrillItems) + " items, not " +
                     std::to_string(spec.items.size())};
    if (spec.rounds < 1 || spec.rounds > kMaxDrillRounds)
        return Error{"rounds must be from 1 to " + std::to_string(kMaxDrillRounds)};
    if (spec.level < 0 || spec.level > 99)
        return Error{"the level must be from 0 to 99"};
    const int values = int(spec.lettersPerSecond.size());
    if (values < 1 || values > kMaxDrillLettersPerSecondValues)
        return Error{"give 1 to " + std::to_string(kMaxDrillLettersPerSecondValues) + " speeds"};
    for (double value : spec.lettersPerSecond)
        if (!(value >= kLessonMinLettersPerSecond && value <= kLessonMaxLettersPerSecond))
            return Error{"speed " + number(value) + ": letters per second must be from " +
                         number(kLessonMinLettersPerSecond) + " to " +
                         number(kLessonMaxLettersPerSecond)};
    for (const DrillItem& item : spec.items) {
        if (int(item.name.size()) > kMaxDrillItemLength)
            return Error{"'" + item.name.substr(0, 20) + "...' is longer than " +
                         std::to_string(kMaxDrillItemLength) + " characters"};
        if (item.display == DrillDisplay::Spell && !isSpellable(item.name))
            return Error{"'" + item.name +
                         "' cannot be spelled: use letters A-Z, digits and spaces"};
        if (item.display != DrillDisplay::Spell && item.name.empty())
            return Error{"an item has no name"};
        if (spec.question == DrillQuestion::Reproduce && item.display == DrillDisplay::Spell &&
            item.name.size() != 1)
            return Error{"'" + item.name +
                         "' is not one shape: reproduce asks for a letter, a digit or an entry"};
    }
    return Ok{};
}

// The choices of each item: its look-alikes, then other items of the drill up to three.
Result<std::vector<std::vector<std::string>>> choicesOf(const std::vector<DrillItem>& items) {
    std::vector<std::vector<std::string>> out;
    for (const DrillItem& item : items) {
        std::vector<std::string> choices = lookAlikes(item.name);
        if (int(choices.size()) > kMaxDrillChoices)
            choices.resize(kMaxDrillChoices);
        for (const DrillItem& other : items)
            if (choices.size() < 3 && !contains(choices, other.name))
                choices.push_back(other.name);
        if (choices.size() < 2)
            return Error{"'" + item.name +
                         "' has no look-alikes to choose among: add more items, or ask to type it"};
        out.push_back(std::move(choices));
    }
    return out;
}

struct Writer {
    std::string lua;
    void line(const std::string& s = {}) { lua += s + "\n"; }
    // The body of a function that puts `item` on the hand: played, shown or spelled as the
    // drill's tables say (only the branches the drill needs).
    void dispatch(bool played, bool shown, bool spelled, const std::string& play,
                  const std::string& show, const std::string& spell) {
        std::vector<std::pair<std::string, std::string>> branches;
        if (played)
            branches.push_back({"played[item]", play});
        if (shown)
            branches.push_back({"shown[item]", show});
        if (spelled)
            branches.push_back({"", spell});
        if (branches.size() == 1) { // the last branch needs no test
            line("  " + branches[0].second);
            return;
        }
        for (std::size_t i = 0; i + 1 < branches.size(); ++i)
            line(std::string(i ? "  elseif " : "  if ") + branches[i].first + " then " +
                 branches[i].second);
        line("  else " + branches.back().second + " end");
    }
};

} // namespace

bool isSpellable(std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(),
                                     [](unsigned char c) { return std::isalnum(c) || c == ' '; });
}

std::vector<DrillItem> parseDrillItems(std::string_view text) {
    const char separator = text.find(',') != std::string_view::npos ? ',' : ' ';
    std::vector<DrillItem> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find_first_of(
            separator == ',' ? std::string_view(",") : std::string_view(" \t\n"), start);
        if (end == std::string_view::npos)
            end = text.size();
        std::string item(trimmed(text.substr(start, end - start)));
        start = end + 1;
        if (item.empty())
            continue;
        item = upper(item);
        if (std::none_of(out.begin(), out.end(),
                         [&](const DrillItem& i) { return i.name == item; }))
            out.push_back({item, DrillDisplay::Spell});
    }
    return out;
}

std::vector<std::string> lookAlikes(std::string_view item) {
    std::vector<std::string> out = {std::string(item)};
    for (const auto& set : kLookAlikeSets)
        if (contains(set, item))
            for (const std::string& other : set)
                if (!contains(out, other))
                    out.push_back(other);
    return out;
}

Result<std::string> drillLesson(const DrillSpec& spec) {
    if (Status s = check(spec); !s)
        return s.error();
    std::vector<std::string> names;
    std::vector<std::string> shown, played;
    bool spelled = false;
    for (const DrillItem& item : spec.items) {
        names.push_back(item.name);
        if (item.display == DrillDisplay::Show)
            shown.push_back(item.name);
        else if (item.display == DrillDisplay::Play)
            played.push_back(item.name);
        else
            spelled = true;
    }
    const bool reproduce = spec.question == DrillQuestion::Reproduce;
    const bool speeds = spelled && !reproduce;
    const std::string title = spec.title.empty() ? "Drill: " + joined(names, " ") : spec.title;
    const char* verb = spec.question == DrillQuestion::Type     ? "types what the hand showed"
                       : spec.question == DrillQuestion::Choose ? "picks it among look-alikes"
                                                                : "makes it with the letter keys";
    Writer w;
    w.line("-- " + title + ": a drill written by the drill builder (File > New drill...).");
    w.line("-- Every round takes each item once, in a new order" +
           std::string(speeds ? ", at each speed" : "") + ";");
    w.line("-- the student " + std::string(verb) + ".");
    w.line("-- Edit it like any lesson (lessons/README.md).");
    w.line("lesson {");
    w.line("  title = " + luaQuote(title) + ",");
    w.line("  level = " + std::to_string(spec.level) + ",");
    w.line("  description = " + luaQuote("A drill of " + joined(names, ", ") + ".") + ",");
    w.line("}");
    w.line();
    w.line("local items = " + list(names));
    if (speeds) {
        std::vector<std::string> values;
        for (double value : spec.lettersPerSecond)
            values.push_back(number(value));
        w.line("-- Letters per second: each round runs once at every speed.");
        w.line("local speeds = {" + joined(values, ", ") + "}");
    }
    w.line("local rounds = " + std::to_string(spec.rounds));
    if (!shown.empty())
        w.line("local shown = " + flags(shown) + " -- library shapes, shown still");
    if (!played.empty())
        w.line("local played = " + flags(played) + " -- library animations");
    if (spec.question == DrillQuestion::Choose) {
        auto choices = choicesOf(spec.items);
        if (!choices)
            return choices.error();
        w.line();
        w.line("-- The choices offered with each item: the shapes it is mistaken for.");
        w.line("local lookalikes = {");
        for (std::size_t i = 0; i < names.size(); ++i)
            w.line("  [" + luaQuote(names[i]) + "] = " + list((*choices)[i]) + ",");
        w.line("}");
    }
    w.line();
    w.line("-- Puts an item on the hand" +
           std::string(spelled ? ", spelled at `lps` letters per second" : "") + ".");
    w.line("local function present(item, lps, caption)");
    w.dispatch(!played.empty(), !shown.empty(), spelled, "play(item, 1, caption)",
               "show(item, caption)", "spell(item, lps, caption)");
    w.line("end");
    w.line();
    const std::string question = luaQuote(questionText(spec.items));
    const std::string recordSpeed = spelled && speeds ? ", lps" : "";
    // Replays after a miss that the player does not make itself: a spelled item asked about
    // is replayed at half speed by the player (lessons/README.md, "What the student sees").
    const bool replayMiss = spec.slowReplay && (reproduce || !shown.empty() || !played.empty());
    if (replayMiss) {
        w.line("-- After a miss: the item again, slowly, with its name.");
        w.line("local function replaySlowly(item, lps)");
        w.dispatch(!played.empty(), !shown.empty(), spelled,
                   "play(item, 0.5, \"this is \" .. item)", "show(item, \"this is \" .. item)",
                   "spell(item, math.max(0.5, lps / 2), \"this is \" .. item)");
        w.line("end");
        w.line();
    }
    w.line("view(\"front\")");
    w.line("for round = 1, rounds do");
    std::string indent = "  ";
    if (speeds) {
        w.line("  for _, lps in ipairs(speeds) do");
        indent = "    ";
        w.line(indent + "say(\"Round \" .. round .. \", \" .. lps .. \" letters per second.\")");
    } else {
        w.line(indent + "local lps = " + number(spec.lettersPerSecond.front()) +
               " -- letters per second of a spelled replay");
        w.line(indent + "say(\"Round \" .. round .. \" of \" .. rounds .. \".\")");
    }
    w.line(indent + "for _, item in ipairs(shuffle(items)) do");
    const std::string in = indent + "  ";
    switch (spec.question) {
    case DrillQuestion::Type:
        w.line(in + "present(item, lps)");
        w.line(in + "local ok = ask(" + question + ", item)");
        break;
    case DrillQuestion::Choose:
        w.line(in + "present(item, lps)");
        w.line(in + "local ok = choose(" + question + ", shuffle(lookalikes[item]), item)");
        break;
    case DrillQuestion::Reproduce:
        w.line(in + "local ok, mm, hint = reproduce(item, \"Make \" .. item .. \" with the letter "
                    "keys.\")");
        break;
    }
    w.line(in + "record(item, ok" + recordSpeed + ")");
    if (reproduce) {
        w.line(in + "if not ok then");
        w.line(in + "  say(hint)");
        if (replayMiss)
            w.line(in + "  replaySlowly(item, lps)");
        w.line(in + "end");
    } else if (replayMiss) {
        std::string missed = "not ok";
        if (spelled) // a spelled item the player replays itself
            missed += !shown.empty() && !played.empty() ? " and (shown[item] or played[item])"
                      : !shown.empty()                  ? " and shown[item]"
                                                        : " and played[item]";
        w.line(in + "if " + missed + " then replaySlowly(item, lps) end");
    }
    if (spelled && !reproduce)
        w.line(in + "-- After a miss the player replays a spelled item at half speed itself.");
    w.line(indent + "end");
    if (speeds)
        w.line("  end");
    w.line("end");
    w.line("say(\"That was the drill.\")");
    return w.lua;
}

} // namespace hc

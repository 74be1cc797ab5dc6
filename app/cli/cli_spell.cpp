// handcode-cli spell WORD: the keyframe animation that fingerspells a word (docs/spec.md §4.2).

#include "cli_common.h"
#include "commands.h"

#include "animation_text.h"
#include "fingerspelling.h"
#include "spelling_path.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace hc::cli {

const char kSpellUsage[] =
    "usage: handcode-cli spell WORD... [--lps N] [--fps N] [--db FILE]\n"
    "\n"
    "Prints the keyframe animation that fingerspells WORD in the animation text format:\n"
    "a header line such as '# fps=30 interpolation=flat', then one FRAME:CODE key per line;\n"
    "a via pose of a transition, which the hand passes without stopping, is FRAME~:CODE.\n"
    "Several WORD arguments are joined with spaces. Letters A-Z (any case) and digits 0-9 are\n"
    "spelled; a space or hyphen between words holds the last letter for one more letter's\n"
    "time; a repeated letter slides sideways. The hand starts and ends at the neutral pose.\n"
    "\n"
    "  --lps N     letters per second, 0.25 to 10 (default 2)\n"
    "  --fps N     frames per second of the animation (default 30)\n"
    "  --db FILE   library that supplies the letter shapes\n"
    "  --help      show this help\n"
    "\n"
    "Exit status: 0 ok, 2 for a character that cannot be spelled (reported with its column)\n"
    "or a bad option.\n";

namespace {

// A finite decimal number such as 2, 0.5 or 29.97 (no exponent); nullopt for anything else.
std::optional<double> parseNumber(const std::string& text) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::fixed);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

} // namespace

int runSpell(const Invocation& inv) {
    const Args& args = inv.args;
    SpellOptions options;
    for (const char* name : {"lps", "fps"}) {
        const std::optional<std::string> text = args.get(name);
        if (!text)
            continue;
        const std::optional<double> value = parseNumber(*text);
        if (!value)
            return inv.usageError("--" + std::string(name) + " expects a number, not '" + *text +
                                  "'");
        (name == std::string("lps") ? options.lettersPerSecond : options.fps) = *value;
    }
    if (Status s = checkSpellOptions(options); !s)
        return inv.fail(s.error(), kExitBadInput);
    options.planner = builtinTransitionPlanner(); // transitions around finger collisions

    std::string word;
    for (std::size_t i = 0; i < args.positional.size(); ++i)
        word += (i > 0 ? " " : "") + args.positional[i];

    auto resolver = openResolver(args);
    if (!resolver)
        return inv.fail(resolver.error(), kExitBadInput);
    const LetterProvider provider = letterProviderFrom(std::move(resolver).value());
    auto spelling = fingerspell(word, provider, options);
    if (!spelling)
        return inv.fail(spelling.error(), kExitBadInput);

    const std::string text = formatAnimation(spelling->animation);
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
        return inv.fail("cannot write stdout", kExitFailure);
    return kExitOk;
}

} // namespace hc::cli

// handcode-cli spell WORD: the keyframe animation that fingerspells a word (docs/spec.md §4.2).

#include "cli_common.h"
#include "commands.h"

#include "animation_text.h"
#include "fingerspelling.h"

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

int runSpell(const Invocation& inv) {
    const Args& args = inv.args;
    SpellOptions options;
    if (const std::optional<int> failed = readSpellOptions(inv, options))
        return *failed;

    std::string word;
    for (std::size_t i = 0; i < args.positional.size(); ++i)
        word += (i > 0 ? " " : "") + args.positional[i];

    auto spelling = spellWord(args, word, options);
    if (!spelling)
        return inv.fail(spelling.error(), kExitBadInput);

    const std::string text = formatAnimation(spelling->animation);
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
        return inv.fail("cannot write stdout", kExitFailure);
    return kExitOk;
}

} // namespace hc::cli

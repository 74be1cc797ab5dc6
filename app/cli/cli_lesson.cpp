// `lesson run|list` (docs/spec.md §4.2): a lesson script run headless, with a transcript.

#include "args.h"
#include "commands.h"
#include "dispatch.h"

#include "lesson_files.h"
#include "lesson_run.h"

#include "libraryhost.h"

#include "text.h"

#include <charconv>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace hc::cli {

const char kLessonUsage[] =
    "Exit status: 0 when the script finishes; 2 when it fails to load or run or breaks a\n"
    "sandbox limit (FILE:LINE: message and a traceback on stderr), or for a bad option.\n";

const char kLessonRunUsage[] =
    "usage: handcode-cli lesson run FILE [--answers A,B,...] [--seed N] [--db FILE]\n"
    "\n"
    "Runs a lesson script headless and prints a transcript: one line per thing shown,\n"
    "asked, answered or scored, then 'score: RIGHT/ASKED'. Answers are taken in order\n"
    "from --answers (comma-separated; a reproduce step takes a code such as a4b3); with\n"
    "none left a question is skipped (scored wrong) and the lesson goes on. The\n"
    "transcript of every answer shows the expected one.\n"
    "\n"
    "options:\n"
    "  --answers A,B,...  the student's answers, in order\n"
    "  --seed N           seed of the lesson's random picks (default: a new one, printed)\n"
    "  --db FILE          the library the lesson's entry names come from\n"
    "  --help             show this help\n"
    "\n"
    "Exit status: 0 when the script finishes; 2 when it fails to load or run or breaks a\n"
    "sandbox limit (FILE:LINE: message and a traceback on stderr), or for a bad option.\n";

const char kLessonListUsage[] =
    "usage: handcode-cli lesson list [DIR]\n"
    "\n"
    "Lists the lessons of DIR (default: the shipped lessons): title, level and file,\n"
    "tab-separated, by level.\n";

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "%s\n", message.c_str());
    return kExitBadInput;
}

std::vector<std::string> splitAnswers(const std::string& text) {
    std::vector<std::string> out;
    if (text.empty())
        return out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        out.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos)
            return out;
        start = comma + 1;
    }
}

std::string quoted(const std::string& s) {
    return "\"" + s + "\"";
}

std::string withCaption(std::string line, const std::string& caption) {
    return caption.empty() ? line : line + " - " + caption;
}

std::string seconds(double s) {
    return text::formatNumber(s, 3) + " s";
}

// The transcript line of a step (without the answer).
std::string describe(const scripting::Step& s) {
    using scripting::StepKind;
    switch (s.kind) {
    case StepKind::Say:
        return "say: " + s.text;
    case StepKind::View:
        return "view: " + s.text;
    case StepKind::Hand:
        return "hand: " + s.text;
    case StepKind::Show:
        return withCaption("show: " + (s.subject == s.code ? "" : s.subject + " ") +
                               (s.motion.isAnimation() ? "(animation)" : "[" + s.code + "]"),
                           s.text);
    case StepKind::Spell:
        return withCaption("spell: " + s.subject + " at " + text::formatNumber(s.lettersPerSecond) +
                               " letters/s (" + seconds(s.seconds) + ")",
                           s.text);
    case StepKind::Play:
        return withCaption("play: " + s.subject + " at " + text::formatNumber(s.speed) + "x (" +
                               seconds(s.seconds) + ")",
                           s.text);
    case StepKind::Wait:
        return "wait: " + seconds(s.seconds);
    case StepKind::Ask:
        return "ask: " + s.text;
    case StepKind::Choose: {
        std::string line = "choose: " + s.text;
        for (std::size_t i = 0; i < s.choices.size(); ++i)
            line += " [" + std::to_string(i + 1) + "] " + s.choices[i];
        return line;
    }
    case StepKind::Reproduce:
        return withCaption("reproduce: " + s.subject + " (within " +
                               text::formatNumber(s.toleranceMm) + " mm)",
                           s.text);
    case StepKind::Record:
        return "record: " + s.subject + (s.ok ? " right" : " wrong") +
               (s.lettersPerSecond > 0
                    ? " (" + text::formatNumber(s.lettersPerSecond) + " letters/s)"
                    : "");
    case StepKind::Finished:
    case StepKind::Failed:
        break;
    }
    return "";
}

std::string describe(const scripting::Grade& g) {
    std::string line = "answer: " + (g.skipped ? std::string("(skipped)") : quoted(g.given));
    line += g.ok ? " right" : " wrong, expected " + quoted(g.expected);
    if (!g.hint.empty())
        line += ", " + g.hint;
    return line;
}

int runLessonFile(const Args& args) {
    const std::string& file = args.positional[0];
    scripting::RunOptions options;
    if (auto seed = args.get("seed")) {
        const char* end = seed->data() + seed->size();
        auto [ptr, ec] = std::from_chars(seed->data(), end, options.seed);
        if (seed->empty() || ec != std::errc() || ptr != end)
            return fail("handcode-cli lesson run: --seed expects a whole number, not '" + *seed +
                        "'");
    } else {
        options.seed = (std::uint64_t(std::random_device{}()) << 32) | std::random_device{}();
    }
    const std::vector<std::string> answers = splitAnswers(args.get("answers").value_or(""));

    auto source = scripting::readLessonSource(file);
    if (!source)
        return fail(file + ":1: " + source.error().message.substr(file.size() + 2));
    // The user's library is opened (and seeded) only when the lesson asks for an entry.
    LibraryHost host;
    host.openOnFirstUse(args.get("db"), [](const Error& e) {
        std::fprintf(stderr, "handcode-cli lesson: %s (no library entries)\n",
                     e.describe().c_str());
    });
    if (args.has("db"))
        if (Status s = host.open(); !s)
            return fail("handcode-cli lesson run: " + s.error().describe());
    auto run = scripting::LessonRun::load(*source, file, host, options);
    if (!run)
        return fail(run.error().message);

    std::size_t nextAnswer = 0;
    bool headerShown = false;
    for (;;) {
        const scripting::Step step = (*run)->next();
        if (!headerShown && (*run)->info()) {
            headerShown = true;
            std::printf("lesson: %s (level %d)\nseed: %llu\n", (*run)->info()->title.c_str(),
                        (*run)->info()->level, static_cast<unsigned long long>(options.seed));
        }
        if (step.kind == scripting::StepKind::Failed) {
            std::fflush(stdout);
            return fail(step.error.message);
        }
        if (step.kind == scripting::StepKind::Finished)
            break;
        std::printf("%s\n", describe(step).c_str());
        if ((*run)->awaitingAnswer()) {
            const std::optional<scripting::Grade> g = nextAnswer < answers.size()
                                                          ? (*run)->answer(answers[nextAnswer++])
                                                          : (*run)->skip();
            std::printf("%s\n", describe(*g).c_str());
        }
    }
    std::printf("score: %d/%d\n", (*run)->questionsOk(), (*run)->questionsAsked());
    return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

int listLessons(const Args& args) {
    const std::string dir =
        args.positional.size() == 1 ? args.positional[0] : scripting::shippedLessonsDir();
    if (dir.empty())
        return fail("handcode-cli lesson list: no shipped lessons found");
    auto files = scripting::listLessons(dir);
    if (!files)
        return fail("handcode-cli lesson list: " + files.error().message);
    int status = kExitOk;
    for (const scripting::LessonFile& f : *files) {
        if (!f.info) {
            std::fprintf(stderr, "%s\n", f.info.error().message.c_str());
            status = kExitBadInput;
            continue;
        }
        std::printf("%s\tlevel %d\t%s\n", f.info->title.c_str(), f.info->level, f.path.c_str());
    }
    return status;
}

} // namespace

int runLessonRun(const Invocation& inv) {
    return runLessonFile(inv.args);
}

int runLessonList(const Invocation& inv) {
    return listLessons(inv.args);
}

} // namespace hc::cli

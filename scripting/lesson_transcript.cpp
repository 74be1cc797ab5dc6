#include "lesson_transcript.h"

#include "text.h"

#include <cstdio>

namespace hc::scripting {
namespace {

std::string quoted(const std::string& s) {
    return "\"" + s + "\"";
}

std::string withCaption(std::string line, const std::string& caption) {
    return caption.empty() ? line : line + " - " + caption;
}

std::string seconds(double s) {
    return text::formatNumber(s, 3) + " s";
}

} // namespace

std::string describeStep(const Step& s) {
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

std::string describeGrade(const Grade& g) {
    std::string line = "answer: " + (g.skipped ? std::string("(skipped)") : quoted(g.given));
    line += g.ok ? " right" : " wrong, expected " + quoted(g.expected);
    if (!g.hint.empty())
        line += ", " + g.hint;
    return line;
}

Status runTranscript(LessonRun& run, std::uint64_t seed, const std::vector<std::string>& answers,
                     const std::function<void(const std::string&)>& line) {
    std::size_t nextAnswer = 0;
    bool headerShown = false;
    for (;;) {
        const Step step = run.next();
        if (!headerShown && run.info()) {
            headerShown = true;
            line("lesson: " + run.info()->title + " (level " + std::to_string(run.info()->level) +
                 ")");
            line("seed: " + std::to_string(seed));
        }
        if (step.kind == StepKind::Failed)
            return step.error;
        if (step.kind == StepKind::Finished)
            break;
        line(describeStep(step));
        if (run.awaitingAnswer()) {
            const std::optional<Grade> g =
                nextAnswer < answers.size() ? run.answer(answers[nextAnswer++]) : run.skip();
            line(describeGrade(*g));
        }
    }
    line("score: " + std::to_string(run.questionsOk()) + "/" +
         std::to_string(run.questionsAsked()));
    return Ok{};
}

Status runTranscript(std::string_view source, const std::string& fileName, LessonHost& host,
                     const RunOptions& options, const std::vector<std::string>& answers,
                     const std::function<void(const std::string&)>& line) {
    auto run = LessonRun::load(source, fileName, host, options);
    if (!run)
        return run.error();
    return runTranscript(**run, options.seed, answers, line);
}

std::string luaQuote(std::string_view text) {
    std::string out = "\"";
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (c < 0x20 || c == 0x7f) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\%03u", unsigned(c));
                out += buf;
            } else {
                out += ch;
            }
        }
    }
    return out + "\"";
}

} // namespace hc::scripting

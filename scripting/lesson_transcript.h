#pragma once
// A lesson run headless with a transcript: what `handcode-cli lesson run` prints and the
// lesson editor's Check shows (docs/spec.md §4.2). One line per thing shown, asked, answered
// or scored; every answer line names the expected answer, so a run with no answers lists the
// right ones.

#include "lesson_run.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hc::scripting {

/// The transcript line of a step ("show: A [0A0] - this is A"; "" for Finished and Failed).
std::string describeStep(const Step& step);
/// The transcript line of an answer ("answer: \"S\" wrong, expected \"A\"").
std::string describeGrade(const Grade& grade);

/// Runs `run` to its end, answering its questions from `answers` in order (a question after
/// the last answer is skipped). Every transcript line goes to `line` as it happens: the
/// header ("lesson: T (level N)", "seed: S") once lesson{...} has run, the steps and answers,
/// and "score: RIGHT/ASKED" at the end. A lesson that fails returns its error
/// ("FILE:LINE: message" and a traceback; Error::line is the line) and prints no score.
Status runTranscript(LessonRun& run, std::uint64_t seed, const std::vector<std::string>& answers,
                     const std::function<void(const std::string&)>& line);

/// Loads `source` (named `fileName` in errors) over `host` and runs it as above: what
/// `handcode-cli lesson run` and the lesson editor's Check both call.
Status runTranscript(std::string_view source, const std::string& fileName, LessonHost& host,
                     const RunOptions& options, const std::vector<std::string>& answers,
                     const std::function<void(const std::string&)>& line);

/// A Lua string literal of `text` that reads as written: quotes, backslashes and control
/// characters escaped, every other byte (UTF-8 included) as it is. For generated lessons.
std::string luaQuote(std::string_view text);

} // namespace hc::scripting

#pragma once
// Runs a lesson script to its end for the scripting tests, answering questions from a list.

#include "lesson_run.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace hc::scripting::testing {

/// A library of a few entries: the letters A, B, V and the animation J.
class FakeHost : public LessonHost {
public:
    std::map<std::string, std::string> codes = {
        {"A", "0A0"}, {"B", "0B0"}, {"V", "0V0"}, {"J", "0:0I0 10:0I0u2 20:0I0u3y"}};
    std::optional<std::string> codeOf(std::string_view name) override {
        auto it = codes.find(std::string(name));
        return it == codes.end() ? std::nullopt : std::optional(it->second);
    }
    std::optional<std::vector<std::string>> namesIn(std::string_view category) override {
        if (category != "fingerspelling")
            return std::nullopt;
        return std::vector<std::string>{"A", "B", "V", "J"};
    }
};

struct Outcome {
    std::vector<Step> steps;   ///< every step up to (not including) the end
    std::vector<Grade> grades; ///< the grade of every question
    Step end;                  ///< Finished or Failed
};

inline Outcome runLesson(const std::string& source, LessonHost& host,
                         std::vector<std::string> answers = {}, const RunOptions& options = {}) {
    Outcome out;
    auto run = LessonRun::load(source, "lesson.lua", host, options);
    if (!run) {
        out.end.kind = StepKind::Failed;
        out.end.error = run.error();
        return out;
    }
    std::size_t next = 0;
    for (Step s = (*run)->next();; s = (*run)->next()) {
        if (s.kind == StepKind::Finished || s.kind == StepKind::Failed) {
            out.end = s;
            return out;
        }
        out.steps.push_back(s);
        if ((*run)->awaitingAnswer())
            out.grades.push_back(next < answers.size() ? *(*run)->answer(answers[next++])
                                                       : *(*run)->skip());
    }
}

/// The texts of the Say steps.
inline std::vector<std::string> said(const Outcome& o) {
    std::vector<std::string> out;
    for (const Step& s : o.steps)
        if (s.kind == StepKind::Say)
            out.push_back(s.text);
    return out;
}

} // namespace hc::scripting::testing

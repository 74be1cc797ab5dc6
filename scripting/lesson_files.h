#pragma once
// Where lessons are found: a folder of *.lua files, and the shipped lessons.

#include "lesson_run.h"

#include <string>
#include <vector>

namespace hc::scripting {

/// The folder of the shipped lessons: share/handcode/lessons beside an installed program's
/// bin/, else the source tree's lessons/ (a build run in place), else the configured install
/// folder; "" when none exists.
std::string shippedLessonsDir();

/// The shipped lessons' shared folder of modules (`shared` in shippedLessonsDir()), or "".
std::string shippedModulesDir();

/// The user's own lessons: `lessons` in the user's data folder (userDataFolder(), beside the
/// library), where saved and installed lessons go; only composed, nothing is created.
Result<std::string> userLessonsDir();

/// One lesson file of a folder and its header, or the error that kept it from being read.
struct LessonFile {
    std::string path;
    Result<LessonInfo> info = Error{};
};

/// The lessons among the *.lua files of `dir`, sorted by level, then file name (unreadable
/// headers last), modules left out (readLessonHeader()); an error when `dir` is not a
/// readable folder.
Result<std::vector<LessonFile>> listLessons(const std::string& dir,
                                            const SandboxLimits& limits = {});

/// Reads a whole file (lessons are small: at most 1 MiB); errors name the file.
Result<std::string> readLessonSource(const std::string& path);

} // namespace hc::scripting

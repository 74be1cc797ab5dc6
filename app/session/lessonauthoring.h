#pragma once
// What the lesson editor writes for the instructor (app/desktop/lessoneditor.h): the show(...)
// or play(...) line of the workbench's pose or timeline (Insert into lesson), and the file name
// a saved lesson gets in the user's lessons folder. Qt-free.

#include "animation.h"
#include "result.h"

#include <string>
#include <string_view>

namespace hc {

namespace db {
class Library;
} // namespace db

/// `show("Name")` when the pose is a library entry's shape (the same compact code), else
/// `show("a4b3...")` with its compact code; `library` may be null.
std::string showLine(const PoseVector& pose, db::Library* library);

/// `play("Name")` for an unchanged animation opened from the entry `entryName`, else
/// `play("0:... 10:...")` with its text as the API reads it (fps and interpolation kept);
/// an error for a timeline of fewer than two keys.
Result<std::string> playLine(const Animation& animation, std::string_view entryName, bool modified);

/// The file name of a lesson titled `title`: lower case, words joined by '_', ".lua"
/// ("Drill: A S T" gives "drill_a_s_t.lua"; "lesson.lua" when nothing is left).
std::string lessonFileName(std::string_view title);

} // namespace hc

#include "lessonauthoring.h"

#include "animationauthoring.h"

#include "lesson_transcript.h"

#include "code.h"
#include "library.h"

#include <cctype>

namespace hc {

std::string showLine(const PoseVector& pose, db::Library* library) {
    const std::string code = compact(pose);
    if (library) {
        const AslResolver resolver = library->resolver();
        ParseOptions options;
        options.resolver = &resolver;
        if (auto entries = library->list()) {
            for (const db::Entry& e : *entries) {
                if (e.isAnimation())
                    continue;
                auto p = parseCode(e.code, options);
                if (p && compact(*p) == code)
                    return "show(" + scripting::luaQuote(e.name) + ")";
            }
        }
    }
    return "show(" + scripting::luaQuote(code) + ")";
}

Result<std::string> playLine(const Animation& animation, std::string_view entryName,
                             bool modified) {
    if (animation.keys().size() < 2)
        return Error{"the timeline has fewer than two keys: key the poses of the animation first, "
                     "or insert the pose"};
    if (!entryName.empty() && !modified)
        return "play(" + scripting::luaQuote(entryName) + ")";
    return "play(" + scripting::luaQuote(AnimationAuthoring::libraryCode(animation)) + ")";
}

std::string lessonFileName(std::string_view title) {
    std::string out;
    bool gap = false;
    for (const char ch : title) {
        const auto c = static_cast<unsigned char>(ch);
        if (std::isalnum(c)) {
            if (gap && !out.empty())
                out += '_';
            out += char(std::tolower(c));
            gap = false;
        } else {
            gap = true;
        }
        if (out.size() >= 60)
            break;
    }
    return (out.empty() ? "lesson" : out) + ".lua";
}

} // namespace hc

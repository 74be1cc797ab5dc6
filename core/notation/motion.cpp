#include "motion.h"

#include "animation_text.h"

#include <cstdlib>

namespace hc {

PoseVector Motion::still() const {
    return isAnimation() ? representativePose(animation()) : pose();
}

bool isAnimationText(std::string_view text) {
    return text.find(':') != std::string_view::npos;
}

Result<Motion> parseMotion(std::string_view text, const MotionOptions& options) {
    if (isAnimationText(text)) {
        auto animation = parseAnimation(text, options.resolver);
        if (!animation) {
            Error e = animation.error();
            if (text.find('\n') == std::string_view::npos)
                e.line = 0; // one line: the column says it all
            return e;
        }
        return Motion(std::move(animation).value());
    }
    ParseOptions parse;
    parse.ignoreWhitespace = options.ignoreWhitespace;
    parse.resolver = options.resolver;
    auto pose = parseCode(text, parse);
    if (!pose)
        return pose.error();
    return Motion(*pose);
}

PoseVector representativePose(const Animation& animation) {
    const auto& keys = animation.keys();
    if (keys.empty())
        return neutralPose();
    std::size_t best = 0;
    long bestDistance = -1;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        long distance = 0;
        for (int d = 0; d < kDofCount; ++d)
            distance += std::abs(keys[i].pose[std::size_t(d)] - keys[0].pose[std::size_t(d)]);
        if (distance > bestDistance) {
            bestDistance = distance;
            best = i;
        }
    }
    return keys[best].pose;
}

} // namespace hc

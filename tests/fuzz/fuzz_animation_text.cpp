// Fuzz target for the animation text reader (core/notation/animation_text.h): any bytes.
// Properties: an error names a line and a column inside the input; accepted text formats to
// text that parses back to the same animation, and formatting that again changes nothing.

#include "animation_text.h"
#include "fuzz_check.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what, std::string_view input) {
    hc::fuzz::fail("fuzz_animation_text", what, input);
}

bool sameAnimation(const hc::Animation& a, const hc::Animation& b) {
    return a.keys() == b.keys() && a.fps() == b.fps() && a.interpolation() == b.interpolation();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const auto parsed = hc::parseAnimation(input);
    if (!parsed.ok()) {
        const hc::Error& e = parsed.error();
        if (e.message.empty())
            fail("error without a message", input);
        if (!hc::fuzz::positionWithin(e, hc::fuzz::splitLines(input), false))
            fail("error position outside the input", input);
        return 0;
    }
    const hc::Animation& animation = *parsed;
    for (const hc::Keyframe& k : animation.keys()) {
        if (!(k.frame >= 0 && k.frame <= hc::kMaxFrame) || k.frame != static_cast<long>(k.frame))
            fail("accepted a frame that is not a whole number in range", input);
        for (int x : k.pose)
            if (x < -hc::kMaxSteps || x > hc::kMaxSteps)
                fail("accepted a DOF beyond the step limit", input);
    }
    const std::string text = hc::formatAnimation(animation);
    const auto again = hc::parseAnimation(text);
    if (!again.ok())
        fail("formatAnimation wrote text that does not parse", input);
    if (!sameAnimation(*again, animation))
        fail("parse(format(a)) != a", input);
    if (hc::formatAnimation(*again) != text)
        fail("formatAnimation is not idempotent", input);
    return 0;
}

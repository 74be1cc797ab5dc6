// Fuzz target for the code parser: any bytes, both white-space modes. Built with libFuzzer
// (fuzz_code_parser) and as a plain program replaying the saved corpus (..._replay).

#include "code.h"
#include "fuzz_check.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what, std::string_view input) {
    hc::fuzz::fail("fuzz_code_parser", what, input);
}

void check(std::string_view input, bool ignoreWhitespace) {
    hc::ParseOptions options;
    options.ignoreWhitespace = ignoreWhitespace;
    const auto parsed = hc::parseCode(input, options);
    if (!parsed.ok()) {
        const hc::Error& e = parsed.error();
        if (e.column < 1 || static_cast<std::size_t>(e.column) > input.size() + 1)
            fail("error column out of range", input);
        if (e.message.empty() || e.line != 0)
            fail("error without a message or with a made-up line", input);
        return;
    }
    const hc::PoseVector& v = *parsed;
    for (int x : v)
        if (x < -hc::kMaxSteps || x > hc::kMaxSteps)
            fail("accepted a DOF beyond the step limit", input);
    const std::string code = hc::compact(v);
    hc::ParseOptions strict;
    strict.ignoreWhitespace = false;
    const auto again = hc::parseCode(code, strict);
    if (!again.ok() || *again != v)
        fail("parse(compact(v)) != v", input);
    if (hc::compact(*again) != code)
        fail("compact is not idempotent", input);
    if (ignoreWhitespace) {
        // Strict mode may only differ by rejecting white space.
        const auto strictResult = hc::parseCode(input, strict);
        if (strictResult.ok() && *strictResult != v)
            fail("white-space modes disagree", input);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    check(input, true);
    check(input, false);
    return 0;
}

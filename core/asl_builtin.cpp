#include "asl_builtin.h"

#include "code.h"

#include <string>

namespace hc {
namespace {

// Names are letters only (so `0BentFive0` can be typed); numbers are spelled out.
const std::vector<std::pair<std::string_view, std::string_view>> kTable = {
    // The paper, Table 1: basic ASL handshapes.
    {"Bent", "a2bcD4g5Hk5o5ps5TU2"},
    {"BentL", "ABe5f3i4j9k5m6n8o6pq7r8s6T2U2"},
    {"BentFive", "ad2e6f2g3hi5j3k2lm4n3o3pq2r5s4u"},
    {"BentV", "a4b4c3de4f4gi4j5km4n9o6q4r9s6T2u2"},
    {"Curved", "b2cD3g4Hk4o4ps4u2"},
    {"CurvedThree", "a4de5f3gi5j4km5n9o5q5r9s5Tu2vw"},
    {"FlattenedO", "a4bc2d2e4f5g3Hi2j6k3m2n4o4pqr4s4u2"},
    {"Open", "abcD4Hpt2"},
    // The paper, Table 2: ASL numbers.
    {"Zero", "ac2e2f4g3i4j5k2lm3n4o2p2q2r2s2t2U4"},
    {"One", "a3b2c2D2i4j10k5m6n9o6pq6r8s6"},
    {"Two", "a3b3c3DhLm6n9o6pq6r8s6T"},
    {"Three", "hLm6n9o6pq6r8s6T"},
    {"Four", "a3b4c2D2eT"},
    {"Five", "Ah2PT3"},
    {"Six", "a3b5c3hq4r9s4t3"},
    {"Seven", "a3b5c3h2m3n11o3p"},
    {"Eight", "a5b4c2dh2i4j10k4T2"},
    {"Nine", "a5b2ce7f8g2PT3"},
    // Ten is animated (wrist roll u4, u6, u2); this is its first key.
    {"Ten", "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu4w3"},

    // The manual alphabet A..Z, generated from db/seed/fingerspelling.tsv (the library's
    // seed content, tuned by rendering); J and Z contribute the first key of their motion.
#include "builtin_letters.inc"
};

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if ((a[i] | 0x20) != (b[i] | 0x20)) // names are ASCII letters only
            return false;
    return true;
}

struct ParsedEntry {
    std::string_view name;
    PoseVector pose;
};

// Parsed on first use. Entries may not themselves use references (a resolver that knows
// nothing keeps this from recursing into its own initialisation); a bad entry is left out
// here and caught by the tests.
const std::vector<ParsedEntry>& parsedTable() {
    static const std::vector<ParsedEntry> table = [] {
        const AslResolver none = [](std::string_view) { return std::optional<PoseVector>(); };
        ParseOptions options;
        options.ignoreWhitespace = false;
        options.resolver = &none;
        std::vector<ParsedEntry> out;
        out.reserve(kTable.size());
        for (const auto& [name, code] : kTable)
            if (auto pose = parseCode(code, options))
                out.push_back({name, *pose});
        return out;
    }();
    return table;
}

} // namespace

const std::vector<std::pair<std::string_view, std::string_view>>& builtinAslTable() {
    return kTable;
}

std::optional<PoseVector> builtinAslPose(std::string_view name) {
    for (const auto& entry : parsedTable())
        if (equalsIgnoringCase(entry.name, name))
            return entry.pose;
    return std::nullopt;
}

const AslResolver& builtinAslResolver() {
    static const AslResolver resolver = [](std::string_view name) { return builtinAslPose(name); };
    return resolver;
}

} // namespace hc

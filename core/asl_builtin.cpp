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

    // PROVISIONAL: first guesses for the manual alphabet, written from the binding table
    // and the paper's shapes without visual checking. The lead tunes them by rendering and
    // will overwrite every entry below. J and Z are motion letters: their start shape only.
    {"A", "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6T"},       // fist, thumb beside: Ten without the wrist
    {"B", "a5b2c2D4Hpt2"},                          // Open, thumb folded across the palm
    {"C", "a2bcD2e3f3g3Hi3j3k3m3n3o3pq3r3s3tu2"},   // Curved, bent further
    {"D", "a3b3c2Di4j8k5m4n8o5pq4r8s5T"},           // index up, others meet the thumb
    {"E", "a5b3c3D4e2f9g7Hi2j9k7m2n9o7pq2r9s7T"},   // fingertips folded onto the thumb
    {"F", "a5b2ce7f8g2PT3"},                        // as Nine
    {"G", "a2b2Di6j9k6m6n9o6pq6r8s6Tu4v2"},         // index sideways, thumb parallel
    {"H", "a3b3c3DHlm6n9o6pq6r8s6Tu4"},             // U turned sideways
    {"I", "a4b3c2D3e5f9g6Hi5j9k6m5n9o6"},           // little finger up
    {"J", "a4b3c2D3e5f9g6Hi5j9k6m5n9o6u3"},         // I, start of the hook
    {"K", "a3b2Dhi3Lm6n9o6pq6r8s6T"},               // index up, middle out, thumb between
    {"L", "d4i6j9k6m6n9o6pq6r8s6T"},                // thumb and index at a right angle
    {"M", "a5b2c2D4e5f6g3i5j6k3m5n6o3q6r8s6T"},     // three fingers over the thumb
    {"N", "a5b2c2D4e5f6g3i5j6k3m6n9o6pq6r8s6T"},    // two fingers over the thumb
    {"O", "a4b2c2d2e4f6g4Hi4j6k4m4n6o4pq4r6s4tu2"}, // rounder Flattened O
    {"P", "a3b2Dhi3Lm6n9o6pq6r8s6Tv4"},             // K pointing down
    {"Q", "a2b2Di6j9k6m6n9o6pq6r8s6Tu4v6"},         // G pointing down
    {"R", "a3b3c3DH2l2m6n9o6pq6r8s6T"},             // index and middle crossed
    {"S", "a5b2c2D4e5f9g6Hi5j9k6m5n9o6pq5r9s6T"},   // fist, thumb across the fingers
    {"T", "a4b3c2D3e6f7g5Hi5j9k6m5n9o6pq5r9s6T"},   // thumb between index and middle
    {"U", "a3b3c3DHlm6n9o6pq6r8s6T"},               // index and middle up together
    {"V", "a3b3c3DhLm6n9o6pq6r8s6T"},               // as Two
    {"W", "a3b5c3hq4r9s4t3"},                       // as Six
    {"X", "a3b3c2D2f6g6i5j9k6m5n9o6pq5r9s6T"},      // index hooked
    {"Y", "d4e6f9g6Hi6j9k6m6n9o6pT2"},              // thumb and little finger out
    {"Z", "a3b2c2D2i4j10k5m6n9o6pq6r8s6"},          // as One, start of the stroke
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

#pragma once
// The codes published in the paper (docs/spec.md §3): Table 1 handshapes, Table 2 numbers and the
// victory example, exactly as printed. Shared by the built-in ASL table, tests and benchmarks.

#include <array>
#include <string_view>

namespace hc {

struct PaperCode {
    std::string_view name;      ///< as the paper and the library name it ("Bent L")
    std::string_view reference; ///< letters only, for an ASL reference (`0BentL0`)
    std::string_view code;
};

/// Table 1 (8 handshapes), Table 2 (Zero..Ten; Ten as its first key), in the paper's order.
inline constexpr std::array<PaperCode, 19> kPaperCodes = {{
    {"Bent", "Bent", "a2bcD4g5Hk5o5ps5TU2"},
    {"Bent L", "BentL", "ABe5f3i4j9k5m6n8o6pq7r8s6T2U2"},
    {"Bent 5", "BentFive", "ad2e6f2g3hi5j3k2lm4n3o3pq2r5s4u"},
    {"Bent V", "BentV", "a4b4c3de4f4gi4j5km4n9o6q4r9s6T2u2"},
    {"Curved", "Curved", "b2cD3g4Hk4o4ps4u2"},
    {"Curved 3", "CurvedThree", "a4de5f3gi5j4km5n9o5q5r9s5Tu2vw"},
    {"Flattened O", "FlattenedO", "a4bc2d2e4f5g3Hi2j6k3m2n4o4pqr4s4u2"},
    {"Open", "Open", "abcD4Hpt2"},
    {"Zero", "Zero", "ac2e2f4g3i4j5k2lm3n4o2p2q2r2s2t2U4"},
    {"One", "One", "a3b2c2D2i4j10k5m6n9o6pq6r8s6"},
    {"Two", "Two", "a3b3c3DhLm6n9o6pq6r8s6T"},
    {"Three", "Three", "hLm6n9o6pq6r8s6T"},
    {"Four", "Four", "a3b4c2D2eT"},
    {"Five", "Five", "Ah2PT3"},
    {"Six", "Six", "a3b5c3hq4r9s4t3"},
    {"Seven", "Seven", "a3b5c3h2m3n11o3p"},
    {"Eight", "Eight", "a5b4c2dh2i4j10k4T2"},
    {"Nine", "Nine", "a5b2ce7f8g2PT3"},
    // Ten is animated (wrist roll u4, then u6, then u2); this is its first key.
    {"Ten", "Ten", "A2D4e3f9g6Hi5j9k6m4n9o6pq5r9s6Tu4w3"},
}};

/// The paper's raw keystrokes of the victory sign, and their compact code.
inline constexpr std::string_view kPaperVictoryRaw =
    "SsssssrrssrrrrrrRrrqqQqqqqToNNnnnooooonnnnnnpnnmmccmmcDDdbbaabaahL";
inline constexpr std::string_view kPaperVictory = "a4b3c3DhLm4n9o6pq5r9s6T";

} // namespace hc

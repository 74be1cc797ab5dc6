#pragma once
// The handshape tests' view of a posed hand (core/hand/posed_hand.h) and their shared
// extended/curled assertions.

#include "posed_hand.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <ostream>

namespace hc {

// Failure messages name the digit ("digit ring") rather than its number.
inline std::ostream& operator<<(std::ostream& out, Digit d) {
    return out << digitName(d);
}

namespace test {

// Short names for the digits in the shape tests.
constexpr Digit Thumb = Digit::Thumb;
constexpr Digit Index = Digit::Index;
constexpr Digit Middle = Digit::Middle;
constexpr Digit Ring = Digit::Ring;
constexpr Digit Pinky = Digit::Pinky;

// The finger on the ulnar side of finger d (index -> middle -> ring -> pinky).
constexpr Digit nextFinger(Digit d) {
    for (int i = 0; i + 1 < kDigitCount - 1; ++i)
        if (kFingers[i] == d)
            return kFingers[i + 1];
    return d;
}

// Every digit listed is at least `threshold` straight (see PosedHand::straightness).
inline void expectStraighterThan(const PosedHand& h, std::initializer_list<Digit> digits,
                                 float threshold) {
    for (Digit d : digits)
        EXPECT_GT(h.straightness(d), threshold) << "digit " << d;
}
// Every digit listed is curled to below `threshold` straightness.
inline void expectMoreCurledThan(const PosedHand& h, std::initializer_list<Digit> digits,
                                 float threshold) {
    for (Digit d : digits)
        EXPECT_LT(h.straightness(d), threshold) << "digit " << d;
}

} // namespace test
} // namespace hc

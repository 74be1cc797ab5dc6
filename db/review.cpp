#include "review.h"

#include <algorithm>

namespace hc::db {

std::int64_t leitnerInterval(int box) {
    constexpr std::int64_t kDay = 24 * 60 * 60;
    constexpr std::int64_t kIntervals[kLeitnerBoxes] = {0, kDay, 3 * kDay, 7 * kDay, 21 * kDay};
    return kIntervals[std::clamp(box, 1, kLeitnerBoxes) - 1];
}

ReviewItem nextReview(std::string item, int box, bool ok, std::int64_t now) {
    ReviewItem next;
    next.item = std::move(item);
    // A new item answered right skips box 1: it was known at first sight.
    next.box = ok ? std::clamp(box + 1, 2, kLeitnerBoxes) : 1;
    next.due = now + leitnerInterval(next.box);
    return next;
}

} // namespace hc::db

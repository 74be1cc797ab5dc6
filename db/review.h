#pragma once
// The review queue's spaced repetition: Leitner boxes. Every item a student has answered sits
// in one of five boxes; the box sets how long until it is asked again:
//
//   box 1   at once (the next review)      an item answered wrong always goes back here
//   box 2   1 day                          a new item answered right starts here
//   box 3   3 days
//   box 4   7 days
//   box 5   21 days                        right again in box 5 stays in box 5
//
// A right answer moves an item up one box, a wrong one back to box 1, so what the student
// gets wrong comes back sooner than what they get right. Plain data, no SQLite: the store is
// db/progress.h.

#include <cstdint>
#include <string>

namespace hc::db {

constexpr int kLeitnerBoxes = 5;

/// Seconds from an answer until an item in `box` (1..kLeitnerBoxes, clamped) is due.
std::int64_t leitnerInterval(int box);

/// One item of a student's review queue.
struct ReviewItem {
    std::string item;     ///< a letter, a word, an entry name
    int box = 1;          ///< 1..kLeitnerBoxes
    std::int64_t due = 0; ///< Unix seconds
};

/// The item after an answer at `now`: `box` 0 for an item never answered before.
ReviewItem nextReview(std::string item, int box, bool ok, std::int64_t now);

} // namespace hc::db

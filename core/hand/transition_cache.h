#pragma once
// A bounded, thread-safe memory of a TransitionPlanner's answers (core/notation/fingerspelling.h).
//
// A planner is a pure function of (from, to, maxVias, share), so an answer given once can be
// given again without planning: a word typed or replayed, and every letter pair met before at
// the same speed, start at once. The key is exact (the poses, maxVias and the share's bits), so
// the answers are the planner's own. Bounded: at most `capacity` answers are kept, and when it is
// full the oldest one goes (first in, first out); a few thousand hold every letter pair at a
// couple of speeds in a megabyte or two.
//
// Thread-safe: the lock is held only to look up and to store, never while planning, so a slow
// plan does not hold up other threads; two threads asking the same new question may both plan
// it (the answers are equal).

#include "fingerspelling.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace hc {

struct TransitionCacheStats {
    std::size_t hits = 0;   ///< answers given from memory
    std::size_t misses = 0; ///< answers planned
    std::size_t size = 0;   ///< answers kept now
};

class TransitionCache {
public:
    static constexpr std::size_t kDefaultCapacity = 4096;

    /// `planner` behind the cache. `mostVias`: the planner answers the same for every maxVias of
    /// at least that many (its answers are kept under min(maxVias, mostVias), so that the free
    /// frames of a transition, which vary with the rounding of its frames, share one answer).
    explicit TransitionCache(TransitionPlanner planner, std::size_t capacity = kDefaultCapacity,
                             int mostVias = std::numeric_limits<int>::max());
    TransitionCache(const TransitionCache&) = delete;
    TransitionCache& operator=(const TransitionCache&) = delete;

    /// The planner's answer, from memory when asked before.
    std::vector<PoseVector> viaPoses(const PoseVector& from, const PoseVector& to, int maxVias,
                                     double share);
    /// This cache as SpellOptions::planner; valid as long as the cache is.
    TransitionPlanner callback();
    /// Forgets every answer (and resets the counts).
    void clear();
    TransitionCacheStats stats() const;
    std::size_t capacity() const { return m_capacity; }

private:
    struct Key {
        PoseVector from, to;
        int maxVias;
        std::uint64_t share; ///< the double's bits
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };

    TransitionPlanner m_planner;
    std::size_t m_capacity;
    int m_mostVias;
    mutable std::mutex m_mutex;
    std::unordered_map<Key, std::vector<PoseVector>, KeyHash> m_answers;
    // The keys in the order they came (pointers into m_answers, whose elements stay put): the
    // next to go is at m_oldest once the ring is full.
    std::vector<const Key*> m_order;
    std::size_t m_oldest = 0;
    std::size_t m_hits = 0, m_misses = 0;
};

} // namespace hc

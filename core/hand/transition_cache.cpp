#include "transition_cache.h"

#include <algorithm>
#include <bit>
#include <utility>

namespace hc {

std::size_t TransitionCache::KeyHash::operator()(const Key& k) const {
    // FNV-1a over the key's numbers.
    std::uint64_t h = 1469598103934665603ull;
    const auto add = [&h](std::uint64_t v) {
        h ^= v;
        h *= 1099511628211ull;
    };
    for (int v : k.from)
        add(static_cast<std::uint32_t>(v));
    for (int v : k.to)
        add(static_cast<std::uint32_t>(v));
    add(static_cast<std::uint32_t>(k.maxVias));
    add(k.share);
    return static_cast<std::size_t>(h ^ (h >> 32));
}

TransitionCache::TransitionCache(TransitionPlanner planner, std::size_t capacity, int mostVias)
    : m_planner(std::move(planner)), m_capacity(std::max<std::size_t>(1, capacity)),
      m_mostVias(mostVias) {
    m_answers.reserve(m_capacity);
    m_order.reserve(m_capacity);
}

std::vector<PoseVector> TransitionCache::viaPoses(const PoseVector& from, const PoseVector& to,
                                                  int maxVias, double share) {
    const Key key{from, to, std::min(maxVias, m_mostVias), std::bit_cast<std::uint64_t>(share)};
    {
        const std::lock_guard lock(m_mutex);
        const auto it = m_answers.find(key);
        if (it != m_answers.end()) {
            ++m_hits;
            return it->second;
        }
        ++m_misses;
    }
    std::vector<PoseVector> vias =
        m_planner ? m_planner(from, to, maxVias, share) : std::vector<PoseVector>{};
    const std::lock_guard lock(m_mutex);
    const auto [it, inserted] = m_answers.emplace(key, vias);
    if (inserted) {
        if (m_order.size() < m_capacity) {
            m_order.push_back(&it->first);
        } else {
            m_answers.erase(m_answers.find(*m_order[m_oldest]));
            m_order[m_oldest] = &it->first;
            m_oldest = (m_oldest + 1) % m_capacity;
        }
    }
    return vias;
}

TransitionPlanner TransitionCache::callback() {
    return [this](const PoseVector& from, const PoseVector& to, int maxVias, double share) {
        return viaPoses(from, to, maxVias, share);
    };
}

void TransitionCache::clear() {
    const std::lock_guard lock(m_mutex);
    m_answers.clear();
    m_order.clear();
    m_oldest = 0;
    m_hits = m_misses = 0;
}

TransitionCacheStats TransitionCache::stats() const {
    const std::lock_guard lock(m_mutex);
    return {m_hits, m_misses, m_answers.size()};
}

} // namespace hc

#pragma once
// Every shipped pose as the skin tests measure them: each entry of db/seed/*.tsv, and each key
// of each animation ("Ten @10"), parsed as stored (whitespace kept).

#include "motion.h"
#include "seed_codes.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hc::test {

struct Shape {
    std::string name; // "S", "Ten @10"
    PoseVector pose;
};

inline std::vector<Shape> shippedShapes() {
    std::vector<Shape> out;
    MotionOptions stored;
    stored.ignoreWhitespace = false;
    for (const std::string& file : seedFiles())
        for (const SeedEntry& e : readSeedEntries(file)) {
            const Result<Motion> m = parseMotion(e.code, stored);
            EXPECT_TRUE(m.ok()) << file << ": " << e.name << ": " << m.error().describe();
            if (!m.ok())
                continue;
            if (!m->isAnimation()) {
                out.push_back({e.name, m->pose()});
                continue;
            }
            for (const Keyframe& k : m->animation().keys())
                out.push_back({e.name + " @" + std::to_string(int(k.frame)), k.pose});
        }
    return out;
}

/// The shipped pose named `name` (an entry, or "Ten @10" for a key); a test failure, and
/// neutral, if there is none.
inline PoseVector shippedPose(const std::string& name) {
    for (const Shape& s : shippedShapes())
        if (s.name == name)
            return s.pose;
    ADD_FAILURE() << "no shipped pose " << name;
    return PoseVector{};
}

} // namespace hc::test

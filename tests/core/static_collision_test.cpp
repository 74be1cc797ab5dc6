// No shipped handshape drives one bone through another, nor into the drawn forearm
// (core/hand/collision.h): every entry of every db/seed/*.tsv, each key of an animation, stays
// within kSoftTissue of the neutral overlap of each capsule pair. paper.tsv is the paper's
// reference data, kept verbatim, and not judged: `build/tools/handcollisions db/seed/paper.tsv`
// prints its figures.

#include "collision.h"
#include "motion.h"
#include "seed_codes.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hc {
namespace {

// The capsules are the skin's outer envelope (radii are the phalanges' half-widths at the
// skin), so digits pressed together overlap by the soft tissue they squeeze. In a tight fist
// neighbouring fingers press side by side and each flattens by about 2 mm (the default fist,
// e7f10g9i7j10k9m7n10o9q7r10s9, measures 3.8 mm between adjacent fingers); a pulp pressed on a
// finger flattens by 2-3 mm. A bone through another shows as 8 mm or more (half a finger's
// width), as the fists did before the flexion axes were retuned (11.4 mm). So 4 mm: two
// squeezed sides, nothing through.
constexpr float kSoftTissue = 4.0f;

using Entry = test::SeedEntry;

// Every entry of the seed files but the paper's.
std::vector<Entry> seedEntries() {
    std::vector<Entry> out;
    for (const std::string& file : test::seedFiles())
        if (file != "paper.tsv")
            for (Entry& e : test::readSeedEntries(file))
                out.push_back(std::move(e));
    return out;
}

// Every pose an entry shows: its code, or each key of its animation.
std::vector<PoseVector> poses(const Entry& e) {
    auto motion = parseMotion(e.code);
    EXPECT_TRUE(motion.ok()) << e.file << ": " << e.name;
    if (!motion.ok())
        return {};
    if (!motion.value().isAnimation())
        return {motion.value().pose()};
    std::vector<PoseVector> out;
    for (const Keyframe& k : motion.value().animation().keys())
        out.push_back(k.pose);
    return out;
}

TEST(StaticCollision, NoShippedShapeGoesDeeperThanSoftTissue) {
    const CollisionMeasure measure(HandModel::standard());
    const std::vector<Entry> entries = seedEntries();
    ASSERT_GT(entries.size(), 60u);
    for (const Entry& e : entries) {
        int key = 0;
        for (const PoseVector& p : poses(e)) {
            const Interpenetration r = measure.worst(forwardKinematics(measure.model(), p));
            EXPECT_LE(r.depth, kSoftTissue)
                << e.file << ": " << e.name << " key " << key << ": " << r.describe();
            // The drawn forearm (core/hand/forearm.h) too: no digit reaches it.
            const Interpenetration f = measure.forearm(forwardKinematics(measure.model(), p));
            EXPECT_LE(f.depth, kSoftTissue)
                << e.file << ": " << e.name << " key " << key << ": " << f.describe();
            ++key;
        }
    }
}

} // namespace
} // namespace hc

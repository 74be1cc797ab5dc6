// Hashes of the skin's raw float bits, to check that a change to the skinning (core/mesh/
// skinning.cpp, untangle.cpp and their internals) or to how it is compiled gives the same
// floats. Usage:
//   skinhash                 the default skin of five poses (docs/skinning.md, "The same
//                            floats on every path")
//   skinhash FILE.tsv...     every entry of seed/export files, each key of each animation:
//                            the still skin (the default: the correctives, the untangling and
//                            the crease stage) and the skin of a view in motion (the
//                            correctives alone), positions and normals
// Two builds agree when they print the same lines.
#include "code.h"
#include "handmesh.h"
#include "kinematics.h"
#include "profile.h"
#include "seed_entries.h"
#include "skinning.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace hc;

namespace {

// FNV-1a over the bytes of the floats.
void mix(unsigned long long& h, const std::vector<glm::vec3>& values) {
    for (const glm::vec3& v : values) {
        unsigned char b[sizeof(glm::vec3)];
        std::memcpy(b, &v, sizeof b);
        for (const unsigned char x : b) {
            h ^= x;
            h *= 1099511628211ull;
        }
    }
}

constexpr unsigned long long kStart = 1469598103934665603ull;

} // namespace

int main(int argc, char** argv) {
    const HandModel model = HandModel::standard();
    const HandMesh mesh = buildHandMesh(model);
    const Skinner skinner(model, mesh);
    std::vector<glm::vec3> pos, nor;
    if (argc < 2) {
        unsigned long long h = kStart;
        const char* codes[] = {"a4b3c3DhLm4n9o6pq5r9s6T", "a6C2D6e7f10g9i7j10k9m7n10o9q7r10s9",
                               "e9f9g9i9j9k9m9n9o9q9r9s9", "Ah2PT3", "ab4D6hk5Lm7n10o9q7r10s9v4"};
        for (const char* c : codes) {
            const auto p = parseCode(c);
            if (!p.ok())
                return 1;
            skinner.skin(forwardKinematics(model, *p), pos, nor);
            mix(h, pos);
            mix(h, nor);
        }
        std::printf("%016llx\n", h);
        return 0;
    }
    unsigned long long still = kStart, moving = kStart;
    std::size_t poses = 0;
    MotionOptions stored;
    stored.ignoreWhitespace = false;
    for (int i = 1; i < argc; ++i) {
        std::vector<tools::SeedEntry> entries;
        if (!tools::readSeedEntries(argv[i], entries, stored)) {
            std::fprintf(stderr, "skinhash: cannot read %s\n", argv[i]);
            return 2;
        }
        for (const tools::SeedEntry& e : entries)
            for (const PoseVector& p : e.poses) {
                const JointTransforms pose = forwardKinematics(model, toAngles(p, paperProfile()));
                skinner.skin(pose, pos, nor);
                mix(still, pos);
                mix(still, nor);
                skinner.skin(pose, pos, nor, SkinCorrection::Corrected);
                mix(moving, pos);
                mix(moving, nor);
                ++poses;
            }
    }
    std::printf("%zu poses: still %016llx, in motion %016llx\n", poses, still, moving);
    return 0;
}

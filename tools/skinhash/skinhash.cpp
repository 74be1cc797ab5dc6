// A hash of the skinned positions and normals of five poses, to check that two builds of
// core/mesh/skinning.cpp (e.g. -O2 and -O3) give the same floats. Built by hand, see
// docs/rendering.md ("Skinning cost").
#include "code.h"
#include "handmesh.h"
#include "kinematics.h"
#include "skinning.h"
#include <cstdio>
#include <cstring>
using namespace hc;
int main() {
    const HandModel model = HandModel::standard();
    const HandMesh mesh = buildHandMesh(model);
    Skinner s(model, mesh);
    unsigned long long h = 1469598103934665603ull;
    const char* codes[] = {"a4b3c3DhLm4n9o6pq5r9s6T", "a6C2D6e7f10g9i7j10k9m7n10o9q7r10s9",
                           "e9f9g9i9j9k9m9n9o9q9r9s9", "Ah2PT3", "ab4D6hk5Lm7n10o9q7r10s9v4"};
    for (const char* c : codes) {
        auto p = parseCode(c);
        std::vector<glm::vec3> pos, nor;
        s.skin(forwardKinematics(model, *p), pos, nor);
        for (const std::vector<glm::vec3>* vs : {&pos, &nor})
            for (const glm::vec3& v : *vs) {
                unsigned char b[12];
                std::memcpy(b, &v, 12);
                for (unsigned char x : b) {
                    h ^= x;
                    h *= 1099511628211ull;
                }
            }
    }
    std::printf("%016llx\n", h);
}

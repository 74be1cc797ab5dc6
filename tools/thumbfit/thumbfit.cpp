// thumbfit: the nearest poses to a code whose thumb-index web keeps its shape. Where the
// thumb crosses the palm with its metacarpal pressed flat against it (the CMC flexed, no
// palmar abduction: U's "a6Bc4"), the skin between the metacarpal and the palm has nowhere to
// go and the web folds past 150 degrees (docs/handmodel.md, "Thumbs round in front of the
// palm"). A real thumb reaches across the palm by opposition: its metacarpal
// turns out of the palm (d, palmar abduction) as it flexes. This tool varies the thumb's four
// DOF (a, b, c, d) around the code, keeps the candidates whose thumb tip and IP joint stay
// within --move mm of the code's (so the handshape reads the same) and whose bone capsules go
// no deeper into each other than the code's or 4 mm (core/hand/collision.h), skins each with
// the shipped skinning and prints them: those with the web within --web degrees first,
// nearest first, then the rest by web. Built with -DHANDCODE_TOOLS=ON.
//   build/tools/thumbfit CODE [--move MM] [--web DEG] [--top N]
#include "code.h"
#include "collision.h"
#include "kinematics.h"
#include "posed_hand.h"
#include "profile.h"
#include "skin_quality.h"
#include "skinning.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

// The search box around the code, in steps of each DOF: CMC flexion, MCP, IP, CMC sideways
// (d: + turns the metacarpal out of the palm).
constexpr int kBox[4][2] = {{-2, 3}, {-1, 3}, {-3, 3}, {-2, 9}};

int usage() {
    std::fprintf(stderr, "usage: thumbfit CODE [--move MM] [--web DEG] [--top N]\n");
    return 2;
}

struct Candidate {
    hc::PoseVector pose;
    float move = 0;  // mm: the farther of the thumb tip and IP from the code's
    float depth = 0; // mm: deepest capsule overlap beyond rest
    hc::SkinQuality quality;
};

} // namespace

int main(int argc, char** argv) {
    if (argc < 2)
        return usage();
    const std::string code = argv[1];
    float maxMove = 8.0f, maxWeb = 50.0f;
    long top = 8;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--move" && i + 1 < argc)
            maxMove = std::strtof(argv[++i], nullptr);
        else if (a == "--web" && i + 1 < argc)
            maxWeb = std::strtof(argv[++i], nullptr);
        else if (a == "--top" && i + 1 < argc)
            top = std::max(1L, std::strtol(argv[++i], nullptr, 10));
        else
            return usage();
    }
    const hc::Result<hc::PoseVector> parsed = hc::parseCode(code);
    if (!parsed.ok()) {
        std::fprintf(stderr, "thumbfit: %s\n", parsed.error().describe().c_str());
        return 2;
    }
    const hc::HandModel model = hc::HandModel::standard();
    const hc::HandMesh mesh = hc::buildHandMesh(model);
    const hc::Skinner skinner(model, mesh);
    const hc::SkinMeasure measure(model, mesh);
    const hc::CollisionMeasure collisions(model);
    auto qualityOf = [&](const hc::PoseVector& v) {
        const hc::JointTransforms pose =
            hc::forwardKinematics(model, hc::toAngles(v, hc::paperProfile()));
        std::vector<glm::vec3> positions, normals;
        skinner.skin(pose, positions, normals);
        return measure.measure(pose, positions);
    };
    const hc::PoseVector start = parsed.value();
    const hc::PosedHand hand(start);
    const glm::vec3 tip = hand.tip(hc::Digit::Thumb), ip = hand.at(hc::JointId::ThumbIp);
    const float startDepth = collisions.worst(hc::toAngles(start, hc::paperProfile())).depth;
    const hc::SkinQuality startQuality = qualityOf(start);
    std::printf("%s: web %.1f deg, collision %.1f mm\n", hc::compact(start).c_str(),
                double(startQuality.webDihedralChange), double(startDepth));

    std::vector<Candidate> found;
    for (int a = kBox[0][0]; a <= kBox[0][1]; ++a)
        for (int b = kBox[1][0]; b <= kBox[1][1]; ++b)
            for (int c = kBox[2][0]; c <= kBox[2][1]; ++c)
                for (int d = kBox[3][0]; d <= kBox[3][1]; ++d) {
                    Candidate k;
                    k.pose = start;
                    k.pose[0] += a;
                    k.pose[1] += b;
                    k.pose[2] += c;
                    k.pose[3] += d;
                    const hc::PosedHand h(k.pose);
                    k.move = std::max(glm::length(h.tip(hc::Digit::Thumb) - tip),
                                      glm::length(h.at(hc::JointId::ThumbIp) - ip));
                    if (k.move > maxMove)
                        continue;
                    k.depth = collisions.worst(hc::toAngles(k.pose, hc::paperProfile())).depth;
                    if (k.depth > std::max(startDepth, 4.0f))
                        continue;
                    found.push_back(k);
                }
    for (Candidate& k : found)
        k.quality = qualityOf(k.pose);
    std::sort(found.begin(), found.end(), [&](const Candidate& x, const Candidate& y) {
        const bool gx = x.quality.webDihedralChange <= maxWeb,
                   gy = y.quality.webDihedralChange <= maxWeb;
        if (gx != gy)
            return gx;
        return gx ? x.move < y.move : x.quality.webDihedralChange < y.quality.webDihedralChange;
    });
    for (std::size_t i = 0; i < found.size() && long(i) < top; ++i) {
        const Candidate& k = found[i];
        std::printf("%-44s thumb moved %4.1f mm  web %5.1f deg  collision %.1f mm  flipped %d  "
                    "stretch %.2f  radius %.1f %%\n",
                    hc::compact(k.pose).c_str(), double(k.move),
                    double(k.quality.webDihedralChange), double(k.depth),
                    k.quality.flippedTriangles, double(k.quality.edgeStretch),
                    100.0 * double(k.quality.segmentRadiusChange));
    }
    std::printf("%zu candidates within %.1f mm\n", found.size(), double(maxMove));
    return 0;
}

// defaultSkinCorrectives(): the correctives core/mesh/generator/correctivegen.cpp fitted at
// build time for the default mesh, embedded here and unpacked once.

#include "correctives.h"

namespace hc {
namespace {

#include "default_correctives.inc" // kDefaultCorrectivesFingerprint, kDefaultCorrectivesWords

} // namespace

const SkinCorrectives* defaultSkinCorrectives(const HandMesh& mesh) {
    static const SkinCorrectives embedded =
        SkinCorrectives::unpack(kDefaultCorrectivesWords, std::size(kDefaultCorrectivesWords));
    if (embedded.empty() || embedded.meshVertices() != mesh.positions.size() ||
        skinFingerprint(mesh) != kDefaultCorrectivesFingerprint)
        return nullptr;
    return &embedded;
}

} // namespace hc

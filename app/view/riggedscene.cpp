#include "riggedscene.h"

namespace hc::scene {

void fillRiggedVertices(const rig::RiggedHand& hand, const JointAngles& angles,
                        const SkinColors& colors, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>& normals, std::vector<ShadedVertex>& out,
                        std::size_t* untangled) {
    hand.skin(angles, positions, normals);
    if (untangled)
        *untangled = 0;
    out.resize(positions.size());
    // A rig has no palm or nail regions of ours: one skin colour, a little gloss.
    const glm::vec4 color(colors.skin, 0.15f);
    for (std::size_t v = 0; v < positions.size(); ++v)
        out[v] = {positions[v], normals[v], color};
}

} // namespace hc::scene

// Fuzz target: the glTF rig loader (core/rig/rig_file.h) and the retargeting on what it accepts.
// Properties: a refusal has a message; an accepted rig's indices, joints and weights are in
// range, its node order puts parents first; a hand made of it poses and skins every vertex.

#include "fuzz_check.h"
#include "rigged_hand.h"

#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace {

constexpr const char* kTarget = "fuzz_rig_loader";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hc;
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    auto rig = rig::parseRig(data, size, "");
    if (!rig) {
        if (rig.error().message.empty())
            fuzz::fail(kTarget, "a refusal without a message", input);
        return 0;
    }
    const rig::RigFile& f = *rig;
    const rig::RigMesh& m = f.mesh;
    if (m.indices.empty() || m.indices.size() % 3 || m.normals.size() != m.positions.size() ||
        m.joints.size() != m.positions.size() || m.weights.size() != m.positions.size())
        fuzz::fail(kTarget, "mesh arrays of different sizes", input);
    for (std::uint32_t i : m.indices)
        if (i >= m.positions.size())
            fuzz::fail(kTarget, "an index past the vertices", input);
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const glm::vec4 w = m.weights[v];
        if (std::abs(w.x + w.y + w.z + w.w - 1) > 1e-3f)
            fuzz::fail(kTarget, "weights that do not sum to 1", input);
        for (std::uint16_t j : m.joints[v])
            if (j >= f.skinJoints.size())
                fuzz::fail(kTarget, "a joint past the skin", input);
    }
    if (f.inverseBind.size() != f.skinJoints.size() || f.order.size() != f.nodes.size())
        fuzz::fail(kTarget, "a skin or node order of the wrong size", input);
    std::vector<char> seen(f.nodes.size(), 0);
    for (int n : f.order) {
        const int parent = f.nodes[std::size_t(n)].parent;
        if (parent >= 0 && !seen[std::size_t(parent)])
            fuzz::fail(kTarget, "a node ordered before its parent", input);
        seen[std::size_t(n)] = 1;
    }
    auto hand = rig::RiggedHand::create(std::move(rig.value()));
    if (!hand) {
        if (hand.error().message.empty())
            fuzz::fail(kTarget, "a mapping refusal without a message", input);
        return 0;
    }
    JointAngles fist{};
    for (Digit d : kDigits)
        for (int level = 0; level < kBendLevels; ++level)
            fist[std::size_t(bendDof(d, level))] = 80;
    std::vector<glm::vec3> positions, normals;
    hand->skin(fist, positions, normals);
    if (positions.size() != hand->vertexCount() || normals.size() != positions.size())
        fuzz::fail(kTarget, "a skin of the wrong size", input);
    (void)hand->joints(fist);
    return 0;
}

// handMeshKey(): the parameters of a HandModel that its mesh depends on, hashed (FNV-1a over
// the float bits), so an embedded mesh is used only for the model it was generated for.

#include "handmesh.h"

#include <cstring>

namespace hc {
namespace {

class KeyHash {
public:
    void add(float v) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, 4);
        for (int i = 0; i < 4; ++i) {
            m_h ^= (bits >> (8 * i)) & 0xffu;
            m_h *= 0x100000001b3ull; // FNV-1a
        }
    }
    void add(const glm::vec3& v) { add(v.x), add(v.y), add(v.z); }
    std::uint64_t value() const { return m_h; }

private:
    std::uint64_t m_h = 0xcbf29ce484222325ull;
};

} // namespace

std::uint64_t handMeshKey(const HandModel& model) {
    KeyHash h;
    for (int j = 0; j < kJointCount; ++j) {
        h.add(model.boneLength(j));
        h.add(model.boneRadius(j));
        h.add(model.restDirection(j));
        const glm::quat r = model.restRotation(j);
        h.add(r.w), h.add(r.x), h.add(r.y), h.add(r.z);
        h.add(model.flexionAxis(j));
    }
    h.add(model.thumbSpreadAxis());
    h.add(model.overallScale());
    return h.value();
}

} // namespace hc

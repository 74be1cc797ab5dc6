#pragma once
// The default hand model: one smooth, closed, skinned triangle mesh generated in code.

#include "skeleton.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace hc {

constexpr int kMaxInfluences = 4;

/// A skinned mesh in the neutral (bind) pose, millimetres, counter-clockwise front faces.
struct HandMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::u16vec4> joints;  ///< up to 4 joint indices (JointId), largest weight first
    std::vector<glm::vec4> weights;    ///< matching weights, summing to 1
    std::vector<float> nail;           ///< 0 skin .. 1 nail, for shading
    std::vector<std::uint32_t> indices; ///< triangles
};

/// Builds the default hand mesh around the model's neutral pose (left hands mirrored).
HandMesh buildHandMesh(const HandModel& model);

} // namespace hc

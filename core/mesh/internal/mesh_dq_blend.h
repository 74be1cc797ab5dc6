#pragma once
// The per-vertex loops of the dual-quaternion skinning (core/mesh/skinning.cpp): a vertex with
// one influence takes its joint's rigid matrix; one with 2, 3 or 4 blends their unit dual
// quaternions in the hemisphere of the first, normalises the blend and applies its rotation and
// translation. With SSE2 four vertices go through at a time; the results are the same floats as
// the scalar reference bit for bit (the same IEEE operations in the same order per lane, nothing
// contracted), since the build fits the pose-space correctives to this skin
// (core/mesh/generator/correctivegen.cpp). tests/core/dq_blend_test.cpp checks it; the cost is
// BM_DqBlendLoops in bench/core/skin_bench.cpp (the blends at 2.2 to 2.5 times the reference's
// speed, the rigid vertices at 1.2 times).

#include "handmesh.h"
#include "skeleton.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace hc::mesh {

/// A unit dual quaternion as 8 floats: real part (x, y, z, w), then dual part (x, y, z, w).
struct DualQuat {
    glm::vec4 real, dual;
};

/// A vertex with its relaxation slot (-1 for none), its non-zero influences first to last
/// (unused ones 0) and their weights.
struct Influenced {
    std::uint32_t vertex;
    std::int32_t slot;
    glm::u16vec4 joints;
    glm::vec4 weights;
};

/// A mesh's vertices by influence count: one, then two, three and four (Skinner's lists).
struct BlendLists {
    std::vector<Influenced> single;
    std::array<std::vector<Influenced>, 3> blended;
};

/// The vertices of `mesh` by influence count, each with its non-zero influences first to last
/// (a vertex without any keeps the first joint's) and its relaxation slot `slot[v]` (-1 for none;
/// `slot` is sized to the mesh).
BlendLists blendLists(const HandMesh& mesh, const std::vector<int>& slot);

/// A rigid bind -> pose matrix as its unit dual quaternion.
DualQuat toDualQuat(const glm::mat4& m);

/// One pose's tables for the loops: each joint's bind -> pose motion as a dual quaternion and as
/// a matrix, and the sign each joint's quaternion takes in the hemisphere of another's.
struct PoseMotions {
    std::array<DualQuat, kJointCount> motion;
    std::array<glm::mat4x3, kJointCount> rigid;
    std::array<float, kJointCount * kJointCount> hemisphere;
};
/// `motion[j]`: joint j's bind -> pose matrix (rigid: mirrored hands included).
PoseMotions poseMotions(const std::array<glm::mat4, kJointCount>& motion);

/// What the loops read and write (none owned). Vertices index src, srcNormal, positions and
/// normals; slots index restDetail and detail.
struct BlendTargets {
    const glm::vec3* src;        ///< bind positions
    const glm::vec3* srcNormal;  ///< bind normals
    const glm::vec3* restDetail; ///< per slot: the rest detail to turn
    glm::vec3* positions;
    glm::vec3* normals;
    glm::vec3* detail;        ///< per slot: the rest detail turned by the vertex's rotation
    const DualQuat* motion;   ///< per joint: bind -> pose
    const float* hemisphere;  ///< kJointCount x kJointCount signs (row: the first joint)
    const glm::mat4x3* rigid; ///< per joint: the same motion as a matrix
};

/// One influence each: the rigid matrix of joints.x on position, normal and (slot >= 0) detail.
void blendSingle(const Influenced* from, const Influenced* to, const BlendTargets& t);
/// `count` (2, 3 or 4; others do nothing) influences each: the normalised dual-quaternion
/// blend; a blend shorter than 1e-12 leaves the vertex its bind position, normal and detail.
void blendDualQuaternions(int count, const Influenced* from, const Influenced* to,
                          const BlendTargets& t);

/// The scalar code both are bit-identical to (and the fallback without SSE2).
void blendSingleReference(const Influenced* from, const Influenced* to, const BlendTargets& t);
void blendDualQuaternionsReference(int count, const Influenced* from, const Influenced* to,
                                   const BlendTargets& t);

} // namespace hc::mesh

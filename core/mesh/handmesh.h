#pragma once
// The default hand model: one smooth, closed, skinned triangle mesh generated in code.

#include "skeleton.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace hc {

constexpr int kMaxInfluences = 4;

/// A skinned mesh in the neutral (bind) pose, millimetres, counter-clockwise front faces.
struct HandMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::u16vec4> joints;   ///< up to 4 joint indices (JointId), largest weight first
    std::vector<glm::vec4> weights;     ///< matching weights, summing to 1
    std::vector<float> nail;            ///< 0 skin .. 1 nail, for shading
    std::vector<std::uint32_t> indices; ///< triangles
};

/// The default hand mesh around the model's neutral pose (left hands mirrored): the copy
/// embedded at build time when the model has the parameters it was generated for (any
/// handedness or bend order), else generateHandMesh(model). Costs a copy, not a build.
HandMesh buildHandMesh(const HandModel& model);
/// Generates the mesh procedurally (about 0.4 s): surface, remeshing, weights, nails.
HandMesh generateHandMesh(const HandModel& model);
/// Key of the parameters the mesh depends on (lengths, radii, rest frames, axes; not the
/// handedness or the bend order): equal keys give the same mesh.
std::uint64_t handMeshKey(const HandModel& model);
/// The mesh mirrored in x with its winding reversed (a right hand's mesh to a left one's).
void mirrorHandMesh(HandMesh& mesh);
/// Vertex v's weight per joint, each fixed joint's share given to its nearest movable
/// ancestor (a fixed finger CMC moves exactly as the wrist).
std::array<float, kJointCount> movingWeights(const HandMesh& mesh, std::size_t v);
/// Vertex v's weight on joint j (0 if j does not move it).
float weightOf(const HandMesh& mesh, std::size_t v, JointId j);
/// Triangle t's dominant bone: the joint with the most weight over its three corners (a tie
/// goes to the lower joint index). The skin's flip measure and its untangling both turn a
/// triangle's bind normal by this bone.
int dominantBone(const HandMesh& mesh, std::size_t t);

} // namespace hc

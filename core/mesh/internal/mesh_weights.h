#pragma once
// Skin weights and nail marking of the default hand mesh. Internal to handmesh.cpp.

#include "handmesh.h"
#include "kinematics.h"

#include <array>
#include <vector>

namespace hc::mesh {

/// Up to kMaxInfluences joints per vertex, blended across each joint along its digit; a vertex
/// is weighted only to one digit and its ancestors, except in the webs between digits.
/// `frames` is the pose the positions are given in (a right hand).
void computeSkinWeights(const HandModel& model, const JointTransforms& frames,
                        const std::vector<glm::vec3>& positions, std::vector<glm::u16vec4>& joints,
                        std::vector<glm::vec4>& weights);

/// Spreads the thumb's base transition over `rings` more rings of the palm (the thumb-index
/// web) by averaging the weights over mesh neighbours, `iterations` times, so that the web
/// stretches evenly when the thumb crosses the palm instead of along one sharp band.
void smoothThumbWeb(const std::vector<glm::uvec3>& triangles, int rings, int iterations,
                    std::vector<glm::u16vec4>& joints, std::vector<glm::vec4>& weights);

/// 0 (skin) .. 1 (nail) for each vertex: the back of each distal phalanx, softly edged.
std::vector<float> computeNail(const HandModel& model, const JointTransforms& frames,
                               const std::vector<glm::vec3>& positions,
                               const std::vector<glm::vec3>& normals);

/// The joints of digit d (0 thumb .. 4 pinky): the palm joint it hangs from, its three
/// movable joints and its tip.
std::array<int, 5> digitChain(int digit);

} // namespace hc::mesh

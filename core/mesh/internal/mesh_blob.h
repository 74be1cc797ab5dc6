#pragma once
// The flat form of a HandMesh that the build embeds (core/mesh/generator/meshgen.cpp writes
// it, core/mesh/mesh_cache.cpp reads it): 32-bit words, raw float bits, so a round trip is
// exact. Layout: positions, normals (3 floats each), joints (4 x u16 = 2 words), weights
// (4 floats), nail (1 float) per vertex, then the triangle indices. Internal to the target.

#include "handmesh.h"

#include <cstdint>
#include <vector>

namespace hc::mesh {

/// The words of `mesh` in the layout above.
std::vector<std::uint32_t> packMesh(const HandMesh& mesh);
/// The mesh of `words` with `vertices` vertices and `indices` indices, or an empty mesh when
/// the sizes do not match.
HandMesh unpackMesh(const std::uint32_t* words, std::size_t count, std::size_t vertices,
                    std::size_t indices);
/// Words a mesh of that size takes.
constexpr std::size_t packedWords(std::size_t vertices, std::size_t indices) {
    return vertices * (3 + 3 + 2 + 4 + 1) + indices;
}

} // namespace hc::mesh

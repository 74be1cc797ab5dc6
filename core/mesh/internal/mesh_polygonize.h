#pragma once
// Polygonisation of an implicit surface and clean-up of the resulting triangle mesh.
// Internal to handmesh.cpp.

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace hc::mesh {

/// An indexed triangle mesh, counter-clockwise seen from outside.
struct TriMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
};

/// A field: negative inside, zero on the surface (mm).
using Field = std::function<float(const glm::vec3&)>;

/// The polygoniser passes over space in blocks of this many cells a side.
constexpr int kPolygonizeBlock = 4;

/// Closed, consistently oriented surface of {f < 0} inside the box, sampled every `cell` mm
/// (marching tetrahedra on a Kuhn-subdivided grid: watertight by construction). The box
/// reaches `blocksBelow` blocks of cells further down in y than `lo`, on the same lattice: the
/// grid points from `lo` up are the same floats whatever it is.
TriMesh polygonize(const Field& f, glm::vec3 lo, glm::vec3 hi, float cell, int blocksBelow = 0);

/// True when every edge is shared by exactly two triangles of opposite orientation.
bool isClosedManifold(const TriMesh& mesh);

} // namespace hc::mesh

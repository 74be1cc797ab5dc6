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

/// Closed, consistently oriented surface of {f < 0} inside the box, sampled every `cell` mm
/// (marching tetrahedra on a Kuhn-subdivided grid: watertight by construction).
TriMesh polygonize(const Field& f, glm::vec3 lo, glm::vec3 hi, float cell);

/// True when every edge is shared by exactly two triangles of opposite orientation.
bool isClosedManifold(const TriMesh& mesh);

} // namespace hc::mesh

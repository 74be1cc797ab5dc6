#pragma once
// Turns a raw polygonised mesh into an even, well-shaped one lying on the implicit surface.
// Internal to handmesh.cpp.

#include "mesh_polygonize.h"

namespace hc::mesh {

/// Moves p onto the zero set of f by a few Newton steps along the gradient.
glm::vec3 projectToSurface(const Field& f, glm::vec3 p, float maxStep);

/// Collapses short edges (keeping the mesh a closed manifold), flips edges toward valence 6
/// and relaxes vertices tangentially, reprojecting them onto f = 0. `edge` is the target
/// edge length in mm.
void remesh(TriMesh& mesh, const Field& f, float edge, int rounds);

/// Removes unused vertices and renumbers the triangles.
void compact(TriMesh& mesh);

} // namespace hc::mesh

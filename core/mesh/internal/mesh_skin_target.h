#pragma once
// The offline skin target (issue 10): an "ideal" skin of a pose for fitting pose-space
// correctives at build time, with no runtime budget. It takes the shipped skinning's output
// (hc::Skinner's default) and moves the blended vertices of the thumb's blend zone so that the
// thumb-index web keeps its shape (no near-flat creases) and the thenar keeps its volume. Not
// called at run time. Deterministic and continuous in the pose: continuous energies with
// smooth penalties (softplus, no activation sets), a fixed vertex order and fixed sweep count.

#include "handmesh.h"
#include "kinematics.h"

#include <vector>

namespace hc::mesh {

struct SkinTargetOptions {
    /// Gauss-Seidel sweeps over the zone (fixed: no convergence test that could switch).
    int sweeps = 120;
    /// Of those, the first sweeps without the flip penalty: Laplacian editing alone first
    /// smooths out the creases the input's untangling left, which the penalty would lock in.
    int freeSweeps = 0;
    /// Rings of blended vertices added around the thumb-weighted ones.
    int rings = 2;
    /// Weight of the squared distance from the input position.
    float fit = 0.02f;
    /// Weight of the squared distance from the Laplacian target: the neighbours' mean plus
    /// the bind Laplacian turned by the vertex's blended rotation (Laplacian editing).
    float laplacian = 1.0f;
    /// Weight of the squared change of a vertex's distance from its segment's bone axis.
    float radius = 0.3f;
    /// Triangles' signed area along their reference normal is kept above this fraction of the
    /// bind area by a softplus-squared penalty of this stiffness.
    float floor = 0.15f;
    float flipStiffness = 3000.0f;
    /// Edges are held under this multiple of their bind length (bind under 1 mm counts 1 mm).
    float maxStretch = 2.6f;
    float stretchStiffness = 100.0f;
    /// Width of the softplus that smooths the penalties' kink (fraction of the bind area or
    /// multiple of the bind length).
    float softness = 0.02f;
    /// Longest move of one update (mm); the step is scaled down, continuously, past it.
    float maxStep = 3.0f;
};

/// Precomputed topology and rest data of a mesh; solve() is const and may be called for many
/// poses (from one thread at a time per solver... it keeps no state, so from several too).
class SkinTargetSolver {
public:
    SkinTargetSolver(const HandModel& model, const HandMesh& mesh,
                     const SkinTargetOptions& options = {});
    /// `positions`: in, the mesh skinned to `pose` by the shipped Skinner; out, the target.
    /// Only the zone's blended vertices (mesh.weights[v][1] > 0) move.
    void solve(const JointTransforms& pose, std::vector<glm::vec3>& positions) const;
    /// The vertices solve() may move.
    const std::vector<std::uint32_t>& zone() const { return m_zone; }
    const SkinTargetOptions& options() const { return m_options; }

private:
    const HandMesh* m_mesh;
    SkinTargetOptions m_options;
    JointTransforms m_inverseBind{};
    std::vector<std::uint32_t> m_zone;
    // Per zone vertex (CSR m_first over m_neighbours / m_corners):
    std::vector<std::uint32_t> m_first, m_neighbours;
    std::vector<float> m_bindLength; // per m_neighbours entry, at least 1 mm
    std::vector<std::uint32_t> m_cornerFirst;
    struct Corner {
        std::uint32_t b, c;   // the other corners in winding order
        std::uint16_t bone;   // the triangle's dominant bone
        glm::vec3 bindNormal; // unit
        float inverseArea;    // 1 / bind area (0 for degenerate)
    };
    std::vector<Corner> m_corners;
    std::vector<glm::vec3> m_bindLaplacian; // bind position minus the neighbours' bind mean
    std::vector<glm::ivec2> m_axis;         // segment joints (from, to) or (-1, -1)
    std::vector<float> m_restRadius;        // bind distance from that axis
};

/// One-off convenience: builds a solver and solves one pose.
void solveSkinTarget(const HandModel& model, const HandMesh& mesh, const JointTransforms& pose,
                     std::vector<glm::vec3>& positions, const SkinTargetOptions& options = {});

} // namespace hc::mesh

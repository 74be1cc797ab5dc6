#pragma once
// The crease smoother: a cheap stage after the untangling (core/mesh/skinning.cpp) that takes
// the accordion-like creases out of the thumb's blend zone. Where the thumb bends toward the
// palm it compresses the web, and the untangled skin keeps every triangle the right way out
// but zigzags: neighbouring triangles fold up to 177 degrees against each other.
// The stage checks every edge of the thumb's blend with the palm, the wrist and the index (both
// triangles with a corner there; not only the web edges SkinMeasure counts). If an edge's
// dihedral angle changed by more than `trigger` from the bind mesh, it frees the blended
// vertices of the edge's two triangles and a ring of blended vertices around them. Gauss-Seidel
// sweeps then run a local Newton step on: a membrane (each vertex toward its neighbours' mean;
// `detail` adds back some of its bind Laplacian turned by its blended rotation), a weak pull to its
// input position, a floor under each triangle's signed area along the flip measure's reference
// normal, and a stretch limit on its edges. A safety net gives back half, a quarter or none of
// the moves if the sweeps turned a triangle over or left an edge near the moved vertices
// changed by more than the trigger and more than before. Up to three passes each find the
// edges still creased.
// Some poses are left alone: those whose worst edge folded past `giveUp` (the thumb pressing
// the skin into a pocket, skin through skin: D, H, P, U, V, W, ...), where local smoothing never
// made one better. A pose with no creased edge is left exactly as it came (bit for bit); a
// rigidly skinned vertex never moves. Deterministic: fixed order and iteration counts, no
// threads; apply() keeps no state, so one smoother may serve several threads.

#include "handmesh.h"
#include "kinematics.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hc::mesh {

/// The smoother's parameters (the defaults are the shipped ones; tools/skinfolds sets them
/// with --crease-NAME VALUE for experiments).
struct CreaseOptions {
    /// An edge whose dihedral angle changed by more than this (degrees) from the bind mesh
    /// starts the smoothing (the web's bound is 60).
    float trigger = 45.0f;
    /// A pose whose worst triggering edge changed by more than this (degrees) is left alone:
    /// there the thumb presses the skin into a fold that local smoothing cannot lay flat (over
    /// the shipped poses it never made one past 120 better; 150 takes one more of 100 random
    /// poses under 60 degrees, but spends 0.7 ms on D to give it back).
    float giveUp = 120.0f;
    /// Rings of blended vertices freed around the triggering edges' blended corners (2 was no
    /// better and slower).
    int rings = 1;
    /// Passes of the whole stage, each finding the edges still creased (over the shipped poses
    /// the first leaves a few over 60 degrees that the later ones take under it).
    int passes = 3;
    /// Gauss-Seidel sweeps over the freed vertices.
    int sweeps = 15;
    /// Weight of the squared distance from the input position (weak: compressed skin must be
    /// free to slide and even out).
    float fit = 0.02f;
    /// Weight of the squared distance from the neighbours' mean plus the bind Laplacian turned
    /// by the vertex's blended rotation (Laplacian editing).
    float bend = 1.0f;
    /// Scale of the bind Laplacian in that target (0: a membrane that forgets the rest detail).
    /// 0: with 0.25 the web of G stayed at 69 degrees, with 0 it came to 54 (on codes whose
    /// thumbs pressed the metacarpal flat across the palm).
    float detail = 0.0f;
    /// Tried (no better): whether that bind Laplacian is also scaled by how much the vertex's
    /// edges shrank or grew (their mean length, posed / bind).
    bool scaleDetail = false;
    /// Each triangle's signed area along its reference normal (the bind normal turned by its
    /// dominant bone) is held above this fraction of its bind area, with this stiffness.
    float floor = 0.1f;
    float stiffness = 3000.0f;
    /// Tried (no better, slower): if > 0, each triangle's signed area along its bind normal
    /// turned by the mean of its corners' blended rotations is also held above this fraction
    /// (same stiffness): a reference that does not jump where the dominant bone changes.
    float blendFloor = 0.0f;
    /// Edges are held under this multiple of their bind length (at least 1 mm), softly.
    float maxStretch = 2.5f;
    float stretchStiffness = 100.0f;
    /// Whether the input is given back when the sweeps made a pose worse (turned a triangle
    /// over, left a non-finite position or worsened the watched edges' worst dihedral
    /// change); off only to see what the sweeps do.
    bool safetyNet = true;
    /// Longest move of one update (mm).
    float maxStep = 2.0f;
};

/// Sets the option named `name` ("trigger", "rings", ...) to `value`; false for an unknown one.
bool setCreaseOption(CreaseOptions& options, const std::string& name, float value);

class CreaseSmoother {
public:
    /// Precomputes the zone's edges, the one-rings and the rest data of `mesh` (the mesh the
    /// positions passed to apply() are skinned from, either hand).
    CreaseSmoother(const HandModel& model, const HandMesh& mesh, const CreaseOptions& options = {});
    /// Smooths the creases of `positions` (the mesh skinned to `pose`, after the untangling) in
    /// place; returns how many vertices it moved (0: `positions` untouched). `freed`, if given,
    /// receives how many vertices it freed (more than it moved only if the safety net gave the
    /// input back).
    std::size_t apply(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                      std::size_t* freed = nullptr) const;
    const CreaseOptions& options() const { return m_options; }
    /// The edges whose dihedral angle is watched.
    std::size_t watchedEdges() const { return m_edgeCorners.size(); }

private:
    // A pass's search (mesh_crease_detect.cpp): the watched triangles' normals (not unit) and
    // squared lengths into `normal` and `length2` (every one, or those of `only`'s edges), the
    // edges out of range appended to `next`, their triangles' movable corners into `region`
    // (flagged in `inRegion`). Returns the worst change found (radians).
    float findCreases(const std::vector<glm::vec3>& positions,
                      const std::vector<std::uint32_t>* only, std::vector<glm::vec3>& normal,
                      std::vector<float>& length2, std::vector<char>& inRegion,
                      std::vector<std::uint32_t>& region, std::vector<std::uint32_t>& next) const;
    void watchedNormal(const std::vector<glm::vec3>& positions, std::size_t k,
                       std::vector<glm::vec3>& normal, std::vector<float>& length2) const;
    void addToRegion(std::uint32_t v, std::vector<char>& inRegion,
                     std::vector<std::uint32_t>& region) const;
    // One pass: detection (over `only`'s watched edges, or all), the sweeps and the safety
    // net; `freed` receives the freed count, `next` the edges the next pass must check (those
    // that creased and those beside the freed vertices).
    std::size_t smoothOnce(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                           std::size_t& freed, const std::vector<std::uint32_t>* only,
                           std::vector<std::uint32_t>& next) const;

    CreaseOptions m_options;
    JointTransforms m_inverseBind{};
    std::size_t m_vertices = 0;
    std::vector<char> m_movable;        // more than one influence
    std::uint32_t m_zoneBones = 0;      // the bones near the zone, a bit each
    std::vector<glm::u16vec4> m_joints; // the mesh's influences (for the blended rotations)
    std::vector<glm::vec4> m_weights;
    // Per vertex (CSR m_ringFirst): its neighbours; its bind Laplacian (position minus the
    // neighbours' mean).
    std::vector<std::uint32_t> m_ringFirst, m_ring;
    std::vector<glm::vec3> m_laplacian;
    std::vector<float> m_meanLength; // bind mean length of its edges
    std::vector<float> m_ringLimit2; // per m_ring entry: squared longest length allowed
    // Per vertex (CSR m_cornerFirst): its triangles as the other two corners (winding order)
    // and the triangle's index.
    struct Corner {
        std::uint32_t b, c, t;
    };
    std::vector<std::uint32_t> m_cornerFirst;
    std::vector<Corner> m_corners;
    // Per triangle: dominant bone, unit bind normal, 1 / bind area (0 if degenerate).
    std::vector<std::uint16_t> m_triangleBone;
    std::vector<glm::vec3> m_bindNormal;
    std::vector<float> m_inverseArea;
    // The watched edges: the triangles on either side (as indices into m_watchedCorners, the
    // corners of the triangles the watched edges border, whose normals apply() computes once),
    // the range of the cosine of the angle between their normals within the trigger of the
    // bind angle, and the bind angle.
    struct EdgeTriangles {
        std::uint32_t left, right;
    };
    std::vector<EdgeTriangles> m_edgeCorners;
    std::vector<float> m_cosMin, m_cosMax;
    std::vector<float> m_restAngle; // radians
    std::vector<std::array<std::uint32_t, 3>> m_watchedCorners;
};

} // namespace hc::mesh

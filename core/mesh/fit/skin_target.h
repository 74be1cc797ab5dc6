#pragma once
// The offline skin target (docs/skinning.md): an "ideal" skin of a pose for fitting pose-space
// correctives at build time, with no runtime budget. It takes the shipped skinning's output
// (hc::Skinner's default) and moves the blended vertices of the thumb's blend zone (the
// vertices with a thumb CMC or MCP share and two rings around them; never a rigidly skinned
// one) to lower a continuous energy. The defaults: 60 Gauss-Seidel sweeps of a local Newton
// step on the distance from the input (`fit`), a thin-plate bending energy (`bending`), a
// softplus-squared penalty on triangles whose signed area falls under `floor` of the bind
// area (`flipStiffness`) and on edges past `maxStretch`, and a per-segment volume pressure
// (`pressure`) that swells the flesh a bone shares with the palm. Measured over the shipped
// poses (tools/skintarget): no flips, stretch and every segment's radius within the bounds,
// the web's dihedral still over its bound. Deterministic (fixed vertex order and iteration
// counts) and continuous in the pose where its input is (no activation sets: softplus
// penalties, steps scaled down continuously); the shipped untangling that makes its input
// is not continuous itself, where the blend folds. The terms tried and dropped are listed,
// with their figures, in docs/skinning.md ("The offline skin target").

#include "handmesh.h"
#include "kinematics.h"

#include <string>
#include <vector>

namespace hc::mesh {

struct SkinTargetOptions {
    /// Gauss-Seidel sweeps over the zone (fixed: no convergence test that could switch).
    int sweeps = 60;
    /// The smoothWeb() preset's first stage, off by default: before the sweeps,
    /// conjugate-gradient iterations (fixed count) on the quadratic part alone, `fit` plus
    /// `smoothBending` times the bending energy: a global solve that smooths the input's
    /// creases, which local sweeps only shuffle. The sweeps then anchor their fit term to its
    /// result. 0 skips it.
    int smoothIterations = 0;
    float smoothBending = 1.0f;
    /// The smoothWeb() preset's second stage, off by default: before the sweeps (after the
    /// smoothing), Gauss-Newton rounds on fit + bending + the flip penalty over the whole zone
    /// at once, each a fixed number of conjugate-gradient iterations. 0 skips them.
    int globalRounds = 0;
    int globalIterations = 100;
    /// Rings of blended vertices added around the thumb-weighted ones.
    int rings = 2;
    /// Weight of the squared distance from the input position.
    float fit = 0.02f;
    /// Weight of the bending energy: the squared distance of each vertex's Laplacian (position
    /// minus the neighbours' mean) from the bind one turned by its blended rotation, summed
    /// over the zone and its first ring (least-squares Laplacian editing, a thin plate).
    float bending = 1.0f;
    /// Scale of the bind Laplacian in the bending target (0: a plate that forgets the rest
    /// detail).
    float detail = 1.0f;
    /// Volume as a pressure: every sweep, each segment's relative mean-radius deficit (the
    /// measure's: mean distance of the vertices it dominates from its axis, posed vs bind)
    /// times this gain (mm) is added to the segment's pressure, which pushes each zone vertex
    /// away from the axis by its weight on that bone. A smooth inflation rather than
    /// per-vertex radii.
    float pressure = 0.5f;
    /// If > 0, the push is scaled by `across` instead of the bone's weight: the flesh the bone
    /// shares with the palm or another digit (the thenar and the web for the thumb's
    /// metacarpal) swells, not its blend with its own digit's next bone.
    float pressureAcross = 1.0f;
    /// If > 0, the push is away from the axis' line rather than from the nearest point of the
    /// segment (which, past the segment's end, is the joint: a ball around it).
    float pressureRadial = 1.0f;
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

    /// The other end of the trade-off the defaults make: the web smoothed first, the volume
    /// not kept. A thin plate over the zone (300 conjugate-gradient iterations, fit 0.001, no
    /// rest detail), then 30 Gauss-Newton rounds with the flip penalty, no sweeps and no
    /// pressure: the web within 60 degrees on 126 of the 139 shipped poses (D 130, W 124,
    /// 64.5 in H, R, U, V), but the thumb metacarpal's radius as the shipped skin's (13 % in
    /// D), and about 8 times slower. Adding the pressure back creases the web again.
    static SkinTargetOptions smoothWeb() {
        SkinTargetOptions o;
        o.smoothIterations = 300;
        o.fit = 0.001f;
        o.detail = 0.0f;
        o.globalRounds = 30;
        o.sweeps = 0;
        return o;
    }
};

/// Sets the option a tool's flag names ("--sweeps", "--fit", ...; the list in
/// tools/skintarget/skintarget.cpp) to `value`; false for an unknown name.
bool setSkinTargetOption(SkinTargetOptions& options, const std::string& name, float value);

/// Precomputed topology and rest data of a mesh (set up once, about 10 ms); solve() keeps no
/// state, so one solver serves any number of poses.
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
    // Adds gain times each pressed segment's relative mean-radius deficit to its pressure.
    void addPressure(const JointTransforms& pose, const std::vector<glm::vec3>& positions,
                     float gain, const std::vector<char>& pressed,
                     std::vector<float>& pressure) const;
    // out = fit x + bend L^T (L x - detail) over the zone (detail null: 0), for x given on the
    // whole mesh; y is scratch sized to the mesh.
    void bendingOperator(const std::vector<glm::vec3>& x, const std::vector<glm::vec3>* detail,
                         float fit, float bend, std::vector<glm::vec3>& y,
                         std::vector<glm::vec3>& out) const;
    // The conjugate-gradient smoothing (SkinTargetOptions::smoothIterations;
    // skin_target_global.cpp).
    void smooth(const std::vector<glm::vec3>& detail, std::vector<glm::vec3>& positions) const;
    // The Gauss-Newton rounds (SkinTargetOptions::globalRounds; skin_target_global.cpp).
    void globalSolve(const std::vector<glm::vec3>& detail,
                     const std::array<glm::mat3, kJointCount>& turn,
                     std::vector<glm::vec3>& positions) const;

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
    // Every vertex's neighbours (CSR) and bind Laplacian, for the bending energy.
    std::vector<std::uint32_t> m_allFirst, m_all;
    std::vector<glm::vec3> m_allLaplacian;
    // The zone slot of each vertex (or -1) and the rows of the bending energy: the zone and
    // its first ring.
    std::vector<int> m_slot;
    std::vector<std::uint32_t> m_rows;
    // Per zone vertex (CSR m_axisFirst): the bone axes it keeps its distance from.
    struct AxisTerm {
        int from, to;     // the segment's joints
        float restRadius; // bind distance from the axis
        float weight;     // the influence's weight
        int segment;      // index into m_segments
        float across;     // 4 x weight x the weight on other digits' and the palm's bones
    };
    struct Segment {
        int from, to;
        float restMean = 0;                 // bind mean radius of its members
        std::vector<std::uint32_t> members; // the vertices whose first influence is its bone
    };
    std::vector<Segment> m_segments;
    // The triangles with a zone corner, for the Gauss-Newton rounds.
    struct Triangle {
        std::uint32_t v[3];
        std::uint16_t bone;
        glm::vec3 bindNormal; // unit
        float inverseArea;    // 0 for degenerate
    };
    std::vector<Triangle> m_triangles;
    std::vector<AxisTerm> m_axes;
    std::vector<std::uint32_t> m_axisFirst;
};

} // namespace hc::mesh

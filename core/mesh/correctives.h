#pragma once
// Pose-space correctives (docs/skinning.md, "Correctives"): per-vertex displacements added to
// the blended skin, each a sum over the joints near the vertex of a piecewise multilinear
// table of that joint's rotation, in the frame of the vertex's dominant bone. Fitted offline by
// least squares to what an expensive solver (the untangling) does to the blend over many
// sampled poses (core/mesh/fit/correctives_fit.h, at build time only); applied at run time in
// a few tens of microseconds.

#include "handmesh.h"
#include "kinematics.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hc {

/// Bind -> pose motion of each joint (pose transform times inverse bind transform).
using BoneMotions = std::array<glm::mat4, kJointCount>;

class SkinCorrectives {
public:
    /// Vertices with a corrective.
    std::size_t vertexCount() const { return m_vertices.size(); }
    /// Their indices, ascending: the vertices the fitted solver moved in some sample (by
    /// CorrectiveFitOptions::minDisplacement or more).
    std::vector<std::uint32_t> vertices() const;
    bool empty() const { return m_vertices.empty(); }
    /// The mesh vertex count the correctives were fitted for.
    std::size_t meshVertices() const { return m_meshVertices; }
    /// One line per joint table: the joint, its axes and knots (for tools and notes).
    std::string summary() const;
    /// Adds the pose's displacements to `positions`, the blended skin of a right hand (or,
    /// `mirrored`, of the left hand mirrored from it, with `motion` the right hand's).
    /// `moved`, if given, is sized to the mesh and marks (1) each vertex displaced.
    void apply(const BoneMotions& motion, std::vector<glm::vec3>& positions, bool mirrored = false,
               std::vector<char>* moved = nullptr) const;

    /// The same in three steps, for a caller that computes the displacements apart from the
    /// skin they are added to (Skinner does while it relaxes the blend): begin() once per pose,
    /// compute() for each chunk of [0, chunks) (the chunks write disjoint data: they may run on
    /// different threads), then add(). The floats are apply()'s.
    class Pending {
        friend class SkinCorrectives;
        BoneMotions m_motion{};
        bool m_mirrored = false;
        std::vector<glm::vec3> m_offset; // per corrective vertex (m_vertices order)
        std::vector<char> m_moves;       // 1 where it is displaced
        std::vector<char> m_still;       // per table: all its joints at their bind rotation
        std::vector<std::array<std::uint32_t, 8>> m_node;
        std::vector<std::array<float, 8>> m_weight;
        std::vector<std::uint32_t> m_count;
    };
    void begin(const BoneMotions& motion, bool mirrored, Pending& pending) const;
    void compute(Pending& pending, std::size_t chunk, std::size_t chunks) const;
    void add(const Pending& pending, std::vector<glm::vec3>& positions,
             std::vector<char>* moved = nullptr) const;

    /// The flat form the build embeds (raw float bits: a round trip is exact).
    std::vector<std::uint32_t> pack() const;
    /// The correctives of `words`, or empty ones when the words are not a valid packing.
    static SkinCorrectives unpack(const std::uint32_t* words, std::size_t count);

private:
    friend struct CorrectiveFit; // the build-time fitting (core/mesh/fit/correctives_fit.cpp)

    // A table's axes: each a joint's rotation vector (relative to its parent's) projected on
    // one of its principal axes, cut by `knots` knots from `lo` in steps of `step`. Most tables
    // are one joint's (one axis for a hinge, two for a knuckle); a few pair two joints.
    struct Grid {
        std::uint32_t dims;
        std::array<std::uint32_t, 3> joint;
        std::array<glm::vec3, 3> axis;
        std::array<float, 3> lo, step;
        std::array<std::uint32_t, 3> knots;
        std::uint32_t nodes() const;
    };
    struct Ref {
        std::uint32_t grid, offset; // offset into m_table of the grid's nodes for one vertex
    };
    struct Vertex {
        std::uint32_t index, bone, firstRef, refs;
        glm::vec3 rest; // the tables' sum at the bind pose, taken off so the bind pose gets 0
    };
    struct Corners {
        std::uint32_t count = 0;
        std::array<std::uint32_t, 8> node{};
        std::array<float, 8> weight{};
    };
    using Rotations = std::array<glm::vec3, kJointCount>;
    static glm::vec3 rotationOf(const BoneMotions& motion, int joint);
    static Rotations rotationsOf(const BoneMotions& motion);
    static Corners corners(const Grid& g, const Rotations& rotation);

    std::size_t m_meshVertices = 0;
    std::vector<Grid> m_grids;
    std::vector<Ref> m_refs;
    std::vector<Vertex> m_vertices;
    std::vector<glm::vec3> m_table;
};

/// A fingerprint of what the correctives depend on in a mesh: its size and its skin weights
/// (not its positions, so a right hand and its mirrored left hand have the same).
std::uint64_t skinFingerprint(const HandMesh& mesh);

/// The correctives the build fitted for the default mesh (core/mesh/generator/correctivegen.cpp)
/// when `mesh` is that mesh or its mirror image, else null. A Skinner uses them by default.
const SkinCorrectives* defaultSkinCorrectives(const HandMesh& mesh);

} // namespace hc

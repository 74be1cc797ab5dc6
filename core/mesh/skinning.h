#pragma once
// CPU skinning of the hand mesh: dual-quaternion by default, linear blend for comparison, each
// followed by a local relaxation of the joints' blend zones (backend-independent; see
// docs/skinning.md, "Relaxing the blend zones"). Its loops share the work with one helper
// thread (docs/skinning.md, "The same floats on every path"); skin() keeps no state between
// calls.

#include "correctives.h"
#include "handmesh.h"
#include "kinematics.h"

#include <memory>
#include <vector>

namespace hc {

namespace mesh {
class CreaseSmoother; // core/mesh/internal/mesh_crease.h
struct BlendLists;    // core/mesh/internal/mesh_dq_blend.h
} // namespace mesh

enum class SkinningMethod {
    DualQuaternion, ///< blends rigid motions: no collapse at bent joints (the default)
    LinearBlend,    ///< blends matrices: the classic method, loses volume at large bends
};

enum class SkinCorrection {
    /// Relax, then moves the blend-zone vertices of every triangle the blend turned inside
    /// out (or nearly) until none is: a crease instead of a fold; after the correctives, the
    /// creases of the thumb's blend zone are evened out (the default, for a still pose)
    Untangle,
    /// Relax, then adds the pose-space correctives fitted to the untangling (core/mesh/
    /// correctives.h), when the Skinner has them: most of the untangling at a fraction of its
    /// cost
    Corrected,
    Relax, ///< smooths the blend zones and adds back their rest detail
    None,  ///< the plain blend
};

/// Precomputed inverse bind matrices of a model's neutral pose and the relaxation's rest data.
class Skinner {
public:
    Skinner(const HandModel& model, const HandMesh& mesh,
            SkinningMethod method = SkinningMethod::DualQuaternion,
            SkinCorrection correction = SkinCorrection::Untangle);
    /// Deforms the mesh to the joint transforms; outputs positions and unit normals.
    void skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
              std::vector<glm::vec3>& normals) const {
        skin(pose, positions, normals, m_correction);
    }
    /// The same with at most the correction `upTo` (Untangle > Corrected > Relax > None; never more
    /// than the one it was built with): a view in motion skips the untangling (docs/skinning.md,
    /// "The stages"). `untangled`, if given, receives how many vertices the
    /// untangling moved (0 when nothing was folded).
    void skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
              std::vector<glm::vec3>& normals, SkinCorrection upTo,
              std::size_t* untangled = nullptr) const;
    const HandMesh& mesh() const { return *m_mesh; }
    SkinningMethod method() const { return m_method; }
    SkinCorrection correction() const { return m_correction; }
    /// Uses `correctives` (not owned; null for none) after the relaxation from now on. They
    /// must be fitted for this mesh's right hand (a left hand gets them mirrored).
    void setCorrectives(const SkinCorrectives* correctives);
    const SkinCorrectives* correctives() const { return m_correctives; }
    /// Whether a still pose's creases are evened out after the untangling (on by default; the
    /// crease smoother's tests and tools turn it off to see what it is given).
    void setSmoothsCreases(bool on) { m_smoothsCreases = on; }
    /// Inverse of each joint's bind transform.
    const JointTransforms& inverseBind() const { return m_inverseBind; }
    /// Vertices the relaxation moves (the blend zones), 0 without it.
    std::size_t relaxedVertices() const { return m_relaxed.size(); }

private:
    // Moves the relaxed vertices m_relaxOrder[from, to) toward their neighbours' mean, in place
    // (Gauss-Seidel).
    void smooth(std::vector<glm::vec3>& positions, std::size_t from, std::size_t to) const;
    // One pose's bone motions for the untangling.
    struct UntangleFrame {
        std::array<glm::mat4, kJointCount> motion;       // bind -> pose
        std::array<glm::mat3, kJointCount> turn;         // its rotation
        std::array<std::uint32_t, kJointCount> together; // the bones moving with each, a bit each
    };
    UntangleFrame untangleFrame(const JointTransforms& pose) const;
    // Appends to `starts` the watched triangles of [first, last) that start the untangling.
    // `corrected`, if given, marks the vertices the correctives moved (null: none).
    void findFolds(const UntangleFrame& frame, const std::vector<glm::vec3>& positions,
                   float trigger, bool coarse, const std::vector<char>* corrected,
                   std::size_t first, std::size_t last, std::vector<std::uint32_t>& starts) const;
    // Unfolds the triangles turned inside out (docs/skinning.md, "Untangling the folds"): those
    // whose area is under a trigger start it (findFolds lists them), and it lifts them to the
    // floor. `corrected`, if given, marks the vertices the correctives moved.
    std::size_t untangle(const UntangleFrame& frame, std::vector<glm::vec3>& positions,
                         const std::vector<char>* corrected,
                         const std::vector<std::vector<std::uint32_t>>& starts) const;
    void prepareUntangle(const std::vector<std::vector<std::uint32_t>>& around);
    // The blend alone; `turned`, if given, receives the relaxed vertices' rest detail turned
    // by their blended rotation (for the relaxation).
    void skinLinear(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>& normals, std::vector<glm::vec3>* turned) const;
    void skinDualQuaternion(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                            std::vector<glm::vec3>& normals, std::vector<glm::vec3>* turned) const;

    // Sorts the vertices by their number of influences (after m_slot is known).
    void prepareBlend();
    // The relaxation's tables, the correctives and the untangling's tables.
    void prepareCorrections();

    const HandMesh* m_mesh;
    // After the correctives and the untangling of a still pose: the creases of the thumb's
    // blend zone evened out (docs/skinning.md, "Creases"); shared by copies.
    std::shared_ptr<const mesh::CreaseSmoother> m_crease;
    bool m_smoothsCreases = true;
    SkinningMethod m_method;
    SkinCorrection m_correction;
    bool m_mirrored = false; // a left hand (the correctives are a right hand's)
    const SkinCorrectives* m_correctives = nullptr;
    JointTransforms m_inverseBind{};
    // The relaxed vertices, their neighbours (CSR: m_first[k] .. m_first[k + 1] into
    // m_neighbours), each one's slot or -1, and its rest detail (bind minus smoothed bind).
    std::vector<std::uint32_t> m_relaxed, m_first, m_neighbours;
    std::vector<int> m_slot;
    std::vector<float> m_meanStep; // kRelaxStep / neighbour count
    // The relaxed slots by connected part, the largest (m_relaxLargest of them) first.
    std::vector<std::uint32_t> m_relaxOrder;
    std::size_t m_relaxLargest = 0;
    std::vector<glm::vec3> m_detail;
    // The vertices by number of influences: one, then two, three and four; each with its
    // relaxation slot (m_slot) and its joints and weights.
    std::shared_ptr<const mesh::BlendLists> m_lists; // (shared by copies)
    // The untangling: the blended vertices (more than one influence) may move; the watched
    // triangles are those with such a corner, each with its dominant bone, bind normal and
    // 1 / bind area, bone by bone; per vertex its watched triangles and its neighbours (CSR
    // over all vertices).
    std::vector<char> m_movable;
    std::vector<std::array<std::uint32_t, 3>> m_watchedCorners; // each one's vertices
    std::vector<std::uint16_t> m_watchedBone;
    // (Per axis, each its own array: the search for folds reads four triangles at a time.)
    std::array<std::vector<float>, 3> m_watchedNormal;
    std::vector<float> m_watchedInverseArea;
    std::vector<std::uint32_t> m_watchedBones; // every bone of its corners, a bit each
    std::vector<std::uint32_t> m_watchedReach; // and of the neighbours of its relaxed corners
    // Squared longest edges (from corner c to c + 1), edge c in array c.
    std::array<std::vector<float>, 3> m_watchedStretch2;
    // The watched triangles [0, m_early) have no corner the relaxation or the correctives
    // m_earlyFor (those set when the tables were made) move.
    std::size_t m_early = 0;
    const SkinCorrectives* m_earlyFor = nullptr;
    std::vector<std::uint32_t> m_ringFirst, m_ring;
    std::vector<float> m_ringLimit2; // squared longest length allowed for each m_ring edge
    struct Corner {
        std::uint32_t b, c, slot; // the other corners (winding order) and the watched index
    };
    std::vector<Corner> m_corners; // per vertex (CSR m_cornerFirst), its watched triangles
    std::vector<std::uint32_t> m_cornerFirst;
};

} // namespace hc

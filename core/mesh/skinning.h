#pragma once
// CPU skinning of the hand mesh: dual-quaternion by default, linear blend for comparison, each
// followed by a local relaxation of the joints' blend zones (backend-independent; see
// docs/rendering.md, "Relaxing the blend zones").

#include "handmesh.h"
#include "kinematics.h"

#include <vector>

namespace hc {

enum class SkinningMethod {
    DualQuaternion, ///< blends rigid motions: no collapse at bent joints (the default)
    LinearBlend,    ///< blends matrices: the classic method, loses volume at large bends
};

enum class SkinCorrection {
    Relax, ///< smooths the blend zones and adds back their rest detail (the default)
    None,  ///< the plain blend
};

/// Precomputed inverse bind matrices of a model's neutral pose and the relaxation's rest data.
class Skinner {
public:
    Skinner(const HandModel& model, const HandMesh& mesh,
            SkinningMethod method = SkinningMethod::DualQuaternion,
            SkinCorrection correction = SkinCorrection::Relax);
    /// Deforms the mesh to the joint transforms; outputs positions and unit normals.
    void skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
              std::vector<glm::vec3>& normals) const;
    const HandMesh& mesh() const { return *m_mesh; }
    SkinningMethod method() const { return m_method; }
    SkinCorrection correction() const { return m_correction; }
    /// Vertices the relaxation moves (the blend zones), 0 without it.
    std::size_t relaxedVertices() const { return m_relaxed.size(); }

private:
    // Moves the relaxed vertices toward their neighbours' mean, in place (Gauss-Seidel).
    void smooth(std::vector<glm::vec3>& positions) const;
    void skinLinear(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>& normals) const;
    void skinDualQuaternion(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                            std::vector<glm::vec3>& normals) const;

    const HandMesh* m_mesh;
    SkinningMethod m_method;
    SkinCorrection m_correction;
    JointTransforms m_inverseBind{};
    // The relaxed vertices, their neighbours (CSR: m_first[k] .. m_first[k + 1] into
    // m_neighbours), each one's slot or -1, and its rest detail (bind minus smoothed bind).
    std::vector<std::uint32_t> m_relaxed, m_first, m_neighbours;
    std::vector<int> m_slot;
    std::vector<float> m_meanStep; // kRelaxStep / neighbour count
    std::vector<glm::vec3> m_detail;
};

} // namespace hc

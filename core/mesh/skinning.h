#pragma once
// CPU skinning of the hand mesh: dual-quaternion by default, linear blend for comparison
// (backend-independent; see docs/rendering.md).

#include "handmesh.h"
#include "kinematics.h"

#include <vector>

namespace hc {

enum class SkinningMethod {
    DualQuaternion, ///< blends rigid motions: no collapse at bent joints (the default)
    LinearBlend,    ///< blends matrices: the classic method, loses volume at large bends
};

/// Precomputed inverse bind matrices of a model's neutral pose.
class Skinner {
public:
    Skinner(const HandModel& model, const HandMesh& mesh,
            SkinningMethod method = SkinningMethod::DualQuaternion);
    /// Deforms the mesh to the joint transforms; outputs positions and unit normals.
    void skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
              std::vector<glm::vec3>& normals) const;
    const HandMesh& mesh() const { return *m_mesh; }
    SkinningMethod method() const { return m_method; }

private:
    void skinLinear(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>& normals) const;
    void skinDualQuaternion(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                            std::vector<glm::vec3>& normals) const;

    const HandMesh* m_mesh;
    SkinningMethod m_method;
    JointTransforms m_inverseBind{};
};

} // namespace hc

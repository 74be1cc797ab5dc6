#pragma once
// Linear blend skinning on the CPU (backend-independent; see docs/rendering.md).

#include "handmesh.h"
#include "kinematics.h"

#include <vector>

namespace hc {

/// Precomputed inverse bind matrices of a model's neutral pose.
class Skinner {
public:
    Skinner(const HandModel& model, const HandMesh& mesh);
    /// Deforms the mesh to the joint transforms; outputs positions and unit normals.
    void skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
              std::vector<glm::vec3>& normals) const;
    const HandMesh& mesh() const { return *m_mesh; }

private:
    const HandMesh* m_mesh;
    JointTransforms m_inverseBind{};
};

} // namespace hc

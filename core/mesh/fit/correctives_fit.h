#pragma once
// The build-time fitting of the pose-space correctives (docs/skinning.md, "Correctives"): least
// squares per group of vertices that share their joint tables, over sampled poses, to what the
// untangling (or the offline skin target, skin_target.h) does to the relaxed blend. Only the
// build's generators (core/mesh/generator/) and the developer tools link it; the running
// program applies the result (core/mesh/correctives.h).

#include "correctives.h"
#include "handmesh.h"
#include "kinematics.h"

#include <functional>
#include <vector>

namespace hc {

struct CorrectiveFitOptions {
    float knotSpacing = 0.35f;     ///< radians between a joint table's knots (about 20 degrees)
    double ridge = 1e-5;           ///< pull of each table value toward 0, per sample
    double smooth = 1e-4;          ///< pull of neighbouring table values together, per sample
    float minDisplacement = 0.15f; ///< mm: vertices the solver never moved further get none
};

/// Fits the correctives of `mesh` (a right hand) to samples: `motions[i]` is a pose and
/// `displacementOf(i, d)` fills d with each vertex's displacement from its blended position
/// (world, mm) that the correctives should reproduce for it.
SkinCorrectives
fitSkinCorrectives(const HandMesh& mesh, const std::vector<BoneMotions>& motions,
                   const std::function<void(std::size_t, std::vector<glm::vec3>&)>& displacementOf,
                   const CorrectiveFitOptions& options = {});

/// What correctives are fitted to reproduce, from the relaxed blend.
enum class CorrectiveTarget {
    /// The untangled skin.
    Untangle,
    /// The untangled skin moved to the offline skin target (skin_target.h: the web bent
    /// smoothly, the thenar's volume kept; about 60 ms a pose).
    SkinTarget,
};

/// Correctives for `mesh` (a right hand's), fitted to `to` over `poses` (the build's are in
/// core/mesh/generator/correctivegen.cpp, over correctiveSamplePoses(): sample_poses.h).
SkinCorrectives fitCorrectives(const HandModel& model, const HandMesh& mesh,
                               const std::vector<JointAngles>& poses, CorrectiveTarget to,
                               const CorrectiveFitOptions& options = {});

} // namespace hc

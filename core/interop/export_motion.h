#pragma once
// What an export holds and how its motion is sampled, shared by the glTF and BVH writers
// (docs/interop.md). Every transform comes from forwardKinematics (core/hand/kinematics.h):
// a joint's local transform is its parent's world transform inverted times its own, so the
// files follow any change to the kinematics without a second copy of them here.

#include "kinematics.h"
#include "motion.h"
#include "profile.h"
#include "result.h"
#include "skeleton.h"

#include <glm/gtc/quaternion.hpp>

#include <array>
#include <string>
#include <vector>

namespace hc::interop {

/// One motion to export: a pose or an animation, in the profile its steps count in.
struct Clip {
    std::string name; ///< the animation's name in the file ("HELLO", "Bent (paper)")
    Motion motion;
    Profile profile = paperProfile();
};

/// Everything a file is made from.
struct ExportInput {
    std::vector<Clip> clips;                 ///< one, or a category's entries (glTF only)
    HandModel model = HandModel::standard(); ///< proportions and handedness of the hand
    double fps = 0; ///< rate of baked keys and of BVH frames; 0: each animation's own fps
};

/// A joint's transform relative to its parent (the root's: to the world), in millimetres.
struct LocalTransform {
    glm::dvec3 translation{0};
    glm::dquat rotation{1, 0, 0, 0}; ///< unit length
};
using LocalPose = std::array<LocalTransform, kJointCount>;

/// The local transforms of a pose's world transforms (each joint relative to its parent).
LocalPose localPose(const JointTransforms& world);

/// The world transforms of a pose given in step counts.
JointTransforms poseWorld(const HandModel& model, const PoseVector& pose, const Profile& profile);

/// Most samples one clip may take (half an hour at 30 fps): each holds the whole skeleton's
/// transforms while a file is made, about 1.5 KB.
constexpr std::size_t kMaxExportSamples = 54'000;

/// One clip's timeline, sampled for export.
struct SampledClip {
    std::vector<double> seconds;  ///< ascending sample times (the first key at frame / fps)
    std::vector<LocalPose> local; ///< the hand at each time
    /// Positions in `seconds` of the animation's keys: the segments a writer may thin out.
    std::vector<std::size_t> keys;
    Interpolation mode = Interpolation::Linear; ///< the animation's (a pose: Stepped, one key)
    double rate = kDefaultFps;                  ///< the sampling rate used between the keys
};

/// The sampling rate of a clip: `fps` when positive, else the animation's own (a pose: 30).
double exportRate(const Clip& clip, double fps);
/// An error naming the clip when sampling it at `rate` would take more than kMaxExportSamples.
Status checkSampleCount(const Clip& clip, double rate);

/// Samples a clip: a pose is one sample; a stepped animation its keys; any other mode the
/// keys and every frame at exportRate() between them. Errors past kMaxExportSamples.
Result<SampledClip> sampleClip(const Clip& clip, const HandModel& model, double fps);

/// Angle (radians) between two rotations, either sign of either quaternion.
double rotationAngle(const glm::dquat& a, const glm::dquat& b);

/// Flips quaternions so that each has a non-negative dot product with the one before it
/// (the same rotations, interpolated the short way by slerp).
void makeSignContinuous(std::vector<glm::dquat>& rotations);

/// The Z X Y Euler angles (radians, returned as (x, y, z)) of a rotation r = Rz(z) Rx(x) Ry(y),
/// x in [-90°, 90°]: the BVH file's rotation order.
glm::dvec3 eulerZXY(const glm::dmat3& r);

} // namespace hc::interop

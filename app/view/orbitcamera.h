#pragma once
// Orbit / zoom / pan camera state around a target point (plain math, no Qt 3D).

#include "skeleton.h"
#include "viewtypes.h"

#include <glm/glm.hpp>

namespace hc {

/// A camera on a sphere around `target`: azimuth about +y (0 = on +z), elevation toward +y.
struct OrbitCamera {
    glm::vec3 target{0, 0, 0}; ///< mm
    float azimuth = 0;         ///< degrees; 90 = on +x
    float elevation = 0;       ///< degrees, -90..90; 90 = on +y looking down
    float distance = 500;      ///< mm from the target
    float fieldOfView = 28;    ///< vertical, degrees

    /// Eye position in world space (mm).
    glm::vec3 eye() const;
    /// Unit up vector of the image; well defined even straight above or below the target.
    glm::vec3 up() const;
    /// Unit vector from the eye to the target.
    glm::vec3 forward() const;
    /// Turns the camera by degrees (elevation clamped to ±90).
    void orbit(float degreesAzimuth, float degreesElevation);
    /// Multiplies the distance (wheel zoom), clamped to a sane range.
    void zoom(float factor);
    /// Moves the target in the image plane by mm (right, up).
    void pan(float right, float up);
    /// Distance at which a sphere of `radius` fills the shorter side of the image.
    float fitDistance(float radius, float aspect) const;

    /// The preset's angles; a left hand gets the mirror image of the right hand's view.
    static OrbitCamera preset(ViewPreset view, Handedness hand, glm::vec3 target, float distance);
};

} // namespace hc

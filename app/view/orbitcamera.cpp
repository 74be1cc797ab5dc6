#include "orbitcamera.h"

#include <algorithm>
#include <cmath>

namespace hc {

glm::vec3 OrbitCamera::eye() const {
    const float az = glm::radians(azimuth), el = glm::radians(elevation);
    return target + distance * glm::vec3(std::cos(el) * std::sin(az), std::sin(el),
                                         std::cos(el) * std::cos(az));
}

glm::vec3 OrbitCamera::up() const {
    // The derivative of eye() by elevation: never parallel to the view direction.
    const float az = glm::radians(azimuth), el = glm::radians(elevation);
    return glm::vec3(-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az));
}

glm::vec3 OrbitCamera::forward() const {
    return glm::normalize(target - eye());
}

void OrbitCamera::orbit(float degreesAzimuth, float degreesElevation) {
    azimuth = std::fmod(azimuth + degreesAzimuth, 360.0f);
    elevation = std::clamp(elevation + degreesElevation, -90.0f, 90.0f);
}

void OrbitCamera::zoom(float factor) {
    if (std::isfinite(factor) && factor > 0)
        distance = std::clamp(distance * factor, 60.0f, 5000.0f);
}

void OrbitCamera::pan(float right, float upwards) {
    const glm::vec3 r = glm::normalize(glm::cross(forward(), up()));
    target += r * right + up() * upwards;
}

float OrbitCamera::fitDistance(float radius, float aspect) const {
    float half = glm::radians(fieldOfView) / 2;
    if (aspect < 1) // the horizontal field is the narrower one
        half = std::atan(std::tan(half) * aspect);
    return radius / std::sin(half);
}

OrbitCamera OrbitCamera::preset(ViewPreset view, Handedness hand, glm::vec3 target,
                                float distance) {
    OrbitCamera c;
    c.target = target;
    c.distance = distance;
    switch (view) {
    case ViewPreset::Front:
        c.azimuth = 0;
        break;
    case ViewPreset::Back:
        c.azimuth = 180;
        break;
    case ViewPreset::Side:
        c.azimuth = 90;
        break;
    case ViewPreset::Top:
        c.elevation = 90;
        break;
    }
    if (hand == Handedness::Left)
        c.azimuth = -c.azimuth;
    return c;
}

} // namespace hc

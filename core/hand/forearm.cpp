#include "forearm.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace hc {
namespace {

// `angle` kept as it is up to half of `limit`, then eased toward `limit`: C1 (tanh' (0) = 1),
// monotone, and below the limit for any angle.
double ease(double angle, double limit) {
    const double knee = 0.5 * limit;
    if (angle <= knee)
        return angle;
    const double room = limit - knee;
    return knee + room * std::tanh((angle - knee) / room);
}

double share(double angle, double positive, double negative) {
    return angle >= 0 ? ease(angle, positive) : -ease(-angle, negative);
}

glm::mat4 rotation(double deg, glm::vec3 axis) {
    return glm::rotate(glm::mat4(1), glm::radians(float(deg)), axis);
}

} // namespace

WristBend wristBend(double pitch, double yaw, const WristComfort& c) {
    return {share(pitch, c.flexion, c.extension), share(yaw, c.radial, c.ulnar)};
}

glm::mat4 forearmTurn(double pitch, double yaw, const WristComfort& comfort) {
    // Rx(v) Rz(-w) = A Rx(f) Rz(-d)  =>  A = Rx(v) Rz(-(w - d)) Rx(-f).
    const WristBend b = wristBend(pitch, yaw, comfort);
    const glm::vec3 x(1, 0, 0), z(0, 0, 1);
    return rotation(pitch, x) * rotation(-(yaw - b.deviation), z) * rotation(-b.flexion, x);
}

glm::vec3 forearmDirection(const JointTransforms& t) {
    const glm::vec3 wrist(t[static_cast<std::size_t>(idx(JointId::Wrist))][3]);
    const glm::vec3 elbowEnd(t[static_cast<std::size_t>(idx(JointId::Forearm))][3]);
    return glm::normalize(wrist - elbowEnd);
}

glm::vec3 forearmPoint(const JointTransforms& t, float mm) {
    const glm::vec3 wrist(t[static_cast<std::size_t>(idx(JointId::Wrist))][3]);
    return wrist - forearmDirection(t) * mm;
}

} // namespace hc

#pragma once
// The implicit description of the default hand: a smooth blend of distance-field primitives
// placed along the skeleton of a pose. Internal to handmesh.cpp.

#include "kinematics.h"

#include <glm/glm.hpp>

#include <vector>

namespace hc::mesh {

/// A signed distance-like field (mm, negative inside) whose zero set is the skin of the hand.
class HandShape {
public:
    /// Places the primitives along `frames`, the joint transforms of a right hand.
    HandShape(const HandModel& model, const JointTransforms& frames);

    /// Field value at p (mm); < 0 inside the hand.
    float distance(const glm::vec3& p) const;
    /// Central-difference gradient of distance() (not normalised).
    glm::vec3 gradient(const glm::vec3& p) const;
    /// Axis-aligned box that contains the surface of the hand and the forearm's stub at the
    /// wrist, with a margin.
    glm::vec3 boundsMin() const { return m_lo; }
    glm::vec3 boundsMax() const { return m_hi; }
    /// The far end of the forearm (the centre of its flat cap) and its radius there: the rest
    /// of the forearm lies between the box and this end, the box's x and z extent round it.
    glm::vec3 forearmEnd() const { return m_forearmEnd; }
    float forearmEndRadius() const { return m_forearmEndRadius; }

    enum class Kind { Cone, Ellipsoid, Slab, Triangle, HalfSpace };
    struct Primitive {
        Kind kind = Kind::Cone;
        glm::mat3 toLocal{1}; ///< world -> local rotation (the transpose of the frame)
        glm::vec3 origin{0};
        // Cone: along local +y from 0 to length, radii r0 -> r1, local z squashed by depth.
        // Ellipsoid: semi-axes in `axes`. Slab: polygon in local xy, half-thickness r0.
        // Triangle: corners a, b, c (world), half-thickness r0 at a..r1 at the far edge.
        float length = 0, r0 = 0, r1 = 0, depth = 1;
        glm::vec3 axes{1};
        glm::vec3 a{0}, b{0}, c{0};
        std::vector<glm::vec2> polygon;
        float blend = 0;          ///< smooth-union radius with what came before (mm)
        bool subtract = false;    ///< smooth intersection with the complement instead
        glm::vec3 boundCenter{0}; ///< bounding sphere, to skip far primitives
        float boundRadius = 1e9f;
    };

private:
    void add(Primitive p);
    std::vector<Primitive> m_primitives;
    glm::vec3 m_lo{0}, m_hi{0};
    glm::vec3 m_forearmEnd{0};
    float m_forearmEndRadius = 0;
    std::size_t m_forearmBeyondStub = 0; ///< index of the primitive the box leaves out
};

} // namespace hc::mesh

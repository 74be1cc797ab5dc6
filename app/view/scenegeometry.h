#pragma once
// CPU-side geometry of the view: the default hand mesh, skinned hand vertices, the skeleton
// overlay and joint labels.
// Plain data (no Qt 3D), uploaded as-is into vertex buffers by the view.

#include "handmesh.h"
#include "kinematics.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hc {

/// The mesh of the standard hand of one handedness, built once per process on a worker thread
/// (prefetchHandMesh, handview.h, starts it); waits for it.
std::shared_ptr<const HandMesh> defaultHandMesh(Handedness hand);

/// Interleaved vertex of the shaded pass: 40 bytes, the layout the shaders expect.
struct ShadedVertex {
    glm::vec3 position; ///< world, mm
    glm::vec3 normal;   ///< unit
    glm::vec4 color;    ///< rgb: sRGB albedo; a: gloss (0 skin .. 1 nail or plastic)
};
static_assert(sizeof(ShadedVertex) == 40);

struct ShadedMesh {
    std::vector<ShadedVertex> vertices;
    std::vector<std::uint32_t> indices;
};

/// Appends a UV sphere.
void appendSphere(ShadedMesh& out, glm::vec3 centre, float radius, glm::vec4 color, int rings = 8,
                  int sides = 14);
/// Appends an open cylinder from a to b (nothing when a == b).
void appendCylinder(ShadedMesh& out, glm::vec3 a, glm::vec3 b, float radius, glm::vec4 color,
                    int sides = 10);

/// Albedos of one skin tone (sRGB).
struct SkinColors {
    glm::vec3 skin; ///< back of the hand
    glm::vec3 palm; ///< palm and finger pads (where the neutral normal faces +z)
    glm::vec3 nail;
};
/// Writes the skinned hand into `out` (resized to the mesh), colouring skin, palm and nail.
void fillHandVertices(const HandMesh& mesh, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals, const SkinColors& colors,
                      std::vector<ShadedVertex>& out);

/// The ball around the middle of the bounding box of `points` (not empty) that holds them all.
void boundingBall(const std::vector<glm::vec3>& points, glm::vec3& centre, float& radius);
/// How much of the drawn forearm a view frames, mm from the wrist: enough that its direction
/// reads; the rest runs out of the picture as an arm does.
constexpr float kFramedForearm = 100;
/// boundingBall of the posed skin `points` of the pose `t` but the forearm's part beyond
/// kFramedForearm: the hand and the start of its forearm.
void framingBall(const std::vector<glm::vec3>& points, const JointTransforms& t, glm::vec3& centre,
                 float& radius);

/// The thumb from its MCP on (not the thenar, which is palm): the triangles of `mesh` whose
/// corners all follow the thumb's MCP, IP or tip most.
std::vector<std::uint32_t> thumbTriangles(const HandMesh& mesh);

/// Teaching colour of a digit (sRGB), the same in the overlay and its labels.
glm::vec3 digitColor(Digit digit);

/// Balls at the joints and sticks for the bones of a posed skeleton.
ShadedMesh buildSkeletonOverlay(const HandModel& model, const JointTransforms& pose);

/// The DOF letters that act on one joint, e.g. {IndexMcp, "e h"}.
struct JointLabel {
    JointId joint;
    std::string text;
    Digit digit;
};
/// One label per joint that carries letters (under the model's bend order), plus "x y z" at
/// the forearm for the wrist translations.
std::vector<JointLabel> jointLabels(const HandModel& model);

} // namespace hc

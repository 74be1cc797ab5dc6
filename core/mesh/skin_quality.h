#pragma once
// Measures of how well a skinned mesh keeps its shape in a pose (docs/skinning.md, "Skin
// quality"). Plain geometry over the bind mesh, the bind and pose joint frames and the skinned
// positions; the tests bound them and the skinning benchmark prints them (--report).

#include "handmesh.h"
#include "kinematics.h"

#include <array>
#include <vector>

namespace hc {

/// The worst of each measure over one pose.
struct SkinQuality {
    /// Triangles whose normal turned more than 90 degrees away from the bind normal carried
    /// rigidly by the triangle's dominant bone (the bone with the most weight over its corners).
    int flippedTriangles = 0;
    /// The same triangles by dominant bone (JointId index).
    std::array<int, kJointCount> flippedByBone{};
    /// Flips against the other possible reference, the bind normal turned by each corner's
    /// weighted bone rotations: a check that the dominant bone does not count skin that merely
    /// turns with the second bone of a bend.
    int flippedAgainstBlend = 0;
    /// Largest skinned length / bind length of an edge (bind lengths under 1 mm count as 1 mm).
    float edgeStretch = 0;
    /// Largest change of the dihedral angle (degrees) at an edge inside the thumb-index web:
    /// the edges whose both triangles have every corner weighted partly to the thumb (CMC or
    /// MCP) and partly to the palm or index (wrist, index CMC/MCP), each share in 0.1..0.9, and
    /// no corner weighted to the forearm.
    float webDihedralChange = 0;
    /// The same at the edges of that blend whose triangles have a corner weighted to the
    /// forearm too: the ring around the thumb's base at the wrist joint (bind y -12..23 mm, the
    /// web itself 12..73), where a bent or deviated wrist creases real skin. Reported, not
    /// bounded (docs/skinning.md, "Skin quality").
    float thumbWristDihedralChange = 0;
    /// Largest edge stretch (as edgeStretch) over the edges with a corner in that web.
    float webEdgeStretch = 0;
    /// Largest relative change of a segment's mean radius: the mean distance of the vertices
    /// dominated by a phalanx (or a finger's palm segment) from the bone's axis segment, posed
    /// vs bind, as a fraction (0.1 = 10 %).
    float segmentRadiusChange = 0;
    /// The same over every segment but the thumb's metacarpal (CMC to MCP), whose vertices are
    /// mostly the thenar eminence and the web, flesh it shares with the palm.
    float radiusChangeBesideThenar = 0;
    /// The bone (its proximal joint) of the segment that gives segmentRadiusChange.
    int worstSegmentJoint = -1;
};

/// Precomputed topology of a mesh (edges, web edges, segments) for measure().
class SkinMeasure {
public:
    SkinMeasure(const HandModel& model, const HandMesh& mesh);
    /// Measures `positions` (the mesh skinned to `pose`) against the bind mesh.
    SkinQuality measure(const JointTransforms& pose, const std::vector<glm::vec3>& positions) const;
    /// The triangles (index into the mesh's triangle list) that measure() counts as flipped.
    std::vector<std::uint32_t> flipped(const JointTransforms& pose,
                                       const std::vector<glm::vec3>& positions) const;

    /// An edge of the thumb-index web (as webDihedralChange counts them) and its dihedral.
    struct WebEdge {
        std::uint32_t a, b;        ///< its vertices
        std::uint32_t left, right; ///< the triangles on either side
        float rest, now;           ///< dihedral angle (degrees) in the bind mesh and posed
    };
    /// The web edges whose dihedral changed by more than `minChange` degrees, worst first.
    std::vector<WebEdge> webCreases(const std::vector<glm::vec3>& positions, float minChange) const;

private:
    /// Bind -> pose rotation of each joint.
    std::array<glm::mat3, kJointCount> turns(const JointTransforms& pose) const;
    /// The angle (degrees) between the two triangles of edge e (m_edges) in `positions`.
    float edgeAngle(std::size_t e, const std::vector<glm::vec3>& positions) const;
    /// Whether triangle t faces away from its bind normal turned by its dominant bone.
    bool isFlipped(std::size_t t, const std::array<glm::mat3, kJointCount>& turn,
                   const std::vector<glm::vec3>& positions) const;

    struct Edge {
        std::uint32_t a, b;
        int left = -1, right = -1; // triangles on either side
    };
    const HandMesh* m_mesh;
    JointTransforms m_bind{};
    JointTransforms m_inverseBind{};
    std::vector<Edge> m_edges;
    std::vector<int> m_triangleBone;
    std::vector<std::size_t> m_webEdges;
    std::vector<float> m_webRestAngle;
    std::vector<std::size_t> m_wristEdges; // the blend's edges at the wrist (see SkinQuality)
    std::vector<float> m_wristRestAngle;
    std::vector<char> m_webVertex;
    // Per vertex: the segment it belongs to (index into m_segments) or -1.
    std::vector<int> m_vertexSegment;
    struct Segment {
        int from, to;        // joints at the ends of the bone axis
        double restMean = 0; // bind mean radius
        int count = 0;
    };
    std::vector<Segment> m_segments;
};

} // namespace hc

#include "handmesh.h"

#include "kinematics.h"
#include "mesh_polygonize.h"
#include "mesh_remesh.h"
#include "mesh_shape.h"
#include "mesh_weights.h"

#include <algorithm>
#include <cmath>

namespace hc {
namespace {

constexpr float kCell = 1.6f;      // polygonisation grid (mm)
constexpr float kEdge = 2.0f;      // target edge length after remeshing (mm)
constexpr float kClearance = 3.0f; // gap kept between neighbouring digits while meshing (mm)
constexpr int kRemeshRounds = 4;
// The thumb's base transition spread over 10 more rings of the web, 400 averaging rounds, its
// CMC and MCP weights smoothed each on its own: the worst web edge over the shipped poses
// stretches 3.05x instead of 5.5x (docs/skinning.md, "Skin weights").
constexpr int kWebRings = 10;
constexpr int kWebIterations = 400;

float pointSegment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 e = b - a;
    const float t = std::clamp(glm::dot(p - a, e) / std::max(glm::dot(e, e), 1e-9f), 0.0f, 1.0f);
    return glm::length(p - a - e * t);
}

// Smallest gap between the free parts of two digits (skin to skin, roughly).
float digitGap(const HandModel& model, const JointTransforms& f, int d1, int d2) {
    const std::array<int, 5> a = mesh::digitChain(d1), b = mesh::digitChain(d2);
    auto at = [&f](int j) { return glm::vec3(f[static_cast<std::size_t>(j)][3]); };
    float gap = 1e30f;
    for (int k = 0; k < 3; ++k)
        for (int s = 0; s <= 8; ++s) {
            // Skip the first half of the base segment: the digits meet there on purpose (webs).
            const float t = k == 0 ? 0.5f + 0.5f * float(s) / 8 : float(s) / 8;
            const glm::vec3 p = glm::mix(at(a[k + 1]), at(a[k + 2]), t);
            for (int l = 0; l < 3; ++l) {
                const float d = pointSegment(p, at(b[l + 1]), at(b[l + 2]));
                gap = std::min(gap, d - model.boneRadius(a[k + 2]) - model.boneRadius(b[l + 2]));
            }
        }
    return gap;
}

// The pose the surface is built in: neutral, with the digits turned apart just enough that
// no two of them touch, so that each gets its own skin whatever the neutral fan is.
JointAngles meshingPose(const HandModel& model) {
    JointAngles angles{};
    // Pairs from the middle finger outward, with the DOF that moves the outer one apart.
    // (+ spread is radial, toward the thumb; the thumb's + turns it away from the index.)
    struct Pair {
        Digit inner, outer;
        double sign;
    };
    constexpr Pair pairs[4] = {{Digit::Middle, Digit::Index, 1},
                               {Digit::Middle, Digit::Ring, -1},
                               {Digit::Ring, Digit::Pinky, -1},
                               {Digit::Index, Digit::Thumb, 1}};
    for (const Pair& p : pairs)
        for (int step = 0; step < 60; ++step) {
            if (digitGap(model, forwardKinematics(model, angles), int(p.outer), int(p.inner)) >=
                kClearance)
                break;
            angles[static_cast<std::size_t>(spreadDof(p.outer))] += 0.5 * p.sign;
        }
    return angles;
}

} // namespace

HandMesh generateHandMesh(const HandModel& model) {
    HandModel right = model;
    right.setHandedness(Handedness::Right);
    const JointTransforms meshing = forwardKinematics(right, meshingPose(right));
    const JointTransforms neutral = forwardKinematics(right, JointAngles{});

    const mesh::HandShape shape(right, meshing);
    const mesh::Field field = [&shape](const glm::vec3& p) { return shape.distance(p); };
    // The box of the hand, grown down the forearm (along -y in the meshing pose) by whole
    // blocks of the polygoniser: the grid round the hand is the same whatever the forearm's
    // length.
    const float below = shape.boundsMin().y - (shape.forearmEnd().y - 3);
    const int blocksBelow =
        below > 0 ? int(std::ceil(below / (mesh::kPolygonizeBlock * kCell))) : 0;
    mesh::TriMesh tri =
        mesh::polygonize(field, shape.boundsMin(), shape.boundsMax(), kCell, blocksBelow);
    mesh::remesh(tri, field, kEdge, kRemeshRounds);

    HandMesh out;
    const std::size_t n = tri.positions.size();
    std::vector<glm::vec3> normals(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 g = shape.gradient(tri.positions[i]);
        const float len = glm::length(g);
        normals[i] = len > 1e-9f ? g / len : glm::vec3(0, 0, 1);
    }
    mesh::computeSkinWeights(right, meshing, tri.positions, out.joints, out.weights);
    mesh::smoothThumbWeb(tri.triangles, kWebRings, kWebIterations, out.joints, out.weights);
    out.nail = mesh::computeNail(right, meshing, tri.positions, normals);

    // Carry the surface from the meshing pose to the neutral pose with its own skinning.
    std::array<glm::mat4, kJointCount> toNeutral;
    for (int j = 0; j < kJointCount; ++j)
        toNeutral[static_cast<std::size_t>(j)] = neutral[static_cast<std::size_t>(j)] *
                                                 glm::inverse(meshing[static_cast<std::size_t>(j)]);
    out.positions.resize(n);
    out.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        glm::mat4 m(0);
        for (int k = 0; k < kMaxInfluences; ++k)
            m += out.weights[i][k] * toNeutral[out.joints[i][k]];
        out.positions[i] = glm::vec3(m * glm::vec4(tri.positions[i], 1));
        const glm::vec3 nn = glm::mat3(m) * normals[i];
        const float len = glm::length(nn);
        out.normals[i] = len > 1e-9f ? nn / len : normals[i];
    }
    out.indices.reserve(tri.triangles.size() * 3);
    for (const glm::uvec3& t : tri.triangles)
        out.indices.insert(out.indices.end(), {t[0], t[1], t[2]});

    if (model.handedness() == Handedness::Left)
        mirrorHandMesh(out);
    return out;
}

void mirrorHandMesh(HandMesh& mesh) {
    // Mirror image in x; reversing the winding keeps the front faces outside.
    for (glm::vec3& p : mesh.positions)
        p.x = -p.x;
    for (glm::vec3& v : mesh.normals)
        v.x = -v.x;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
}

float weightOf(const HandMesh& mesh, std::size_t v, JointId j) {
    float w = 0;
    for (int k = 0; k < kMaxInfluences; ++k)
        if (mesh.joints[v][k] == idx(j))
            w += mesh.weights[v][k];
    return w;
}

std::array<float, kJointCount> movingWeights(const HandMesh& mesh, std::size_t v) {
    std::array<float, kJointCount> w{};
    for (int k = 0; k < kMaxInfluences; ++k) {
        int j = mesh.joints[v][k];
        while (!jointDef(j).movable && jointDef(j).parent >= 0)
            j = jointDef(j).parent;
        w[static_cast<std::size_t>(j)] += mesh.weights[v][k];
    }
    return w;
}

int dominantBone(const HandMesh& mesh, std::size_t t) {
    // At most 12 influences: summed per joint in corner order, without a joint-sized array.
    std::array<int, 3 * kMaxInfluences> bone{};
    std::array<float, 3 * kMaxInfluences> sum{};
    int used = 0;
    for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = mesh.indices[3 * t + std::size_t(c)];
        for (int k = 0; k < kMaxInfluences; ++k) {
            const float x = mesh.weights[v][k];
            if (x <= 0.0f)
                continue;
            const int j = mesh.joints[v][k];
            int at = 0;
            while (at < used && bone[std::size_t(at)] != j)
                ++at;
            if (at == used)
                bone[std::size_t(used++)] = j;
            sum[std::size_t(at)] += x;
        }
    }
    int best = 0;
    for (int i = 1; i < used; ++i)
        if (sum[std::size_t(i)] > sum[std::size_t(best)] ||
            (sum[std::size_t(i)] == sum[std::size_t(best)] &&
             bone[std::size_t(i)] < bone[std::size_t(best)]))
            best = i;
    return bone[std::size_t(best)];
}

} // namespace hc

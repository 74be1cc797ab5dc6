#include "handmesh.h"
#include "kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <set>

namespace hc {
namespace {

// Building the mesh takes a moment: share one per handedness across the tests.
const HandMesh& rightMesh() {
    static const HandMesh mesh = buildHandMesh(HandModel::standard());
    return mesh;
}

const HandMesh& leftMesh() {
    static const HandMesh mesh = [] {
        HandModel m = HandModel::standard();
        m.setHandedness(Handedness::Left);
        return buildHandMesh(m);
    }();
    return mesh;
}

std::size_t triangleCount(const HandMesh& m) {
    return m.indices.size() / 3;
}

glm::vec3 corner(const HandMesh& m, std::size_t t, int k) {
    return m.positions[m.indices[3 * t + k]];
}

double signedVolume(const HandMesh& m) {
    double v = 0;
    for (std::size_t t = 0; t < triangleCount(m); ++t)
        v += glm::dot(glm::dvec3(corner(m, t, 0)),
                      glm::cross(glm::dvec3(corner(m, t, 1)), glm::dvec3(corner(m, t, 2))));
    return v / 6;
}

// Generalised winding number of the closed mesh around p: 1 inside, 0 outside.
double windingNumber(const HandMesh& m, glm::vec3 p) {
    double sum = 0;
    for (std::size_t t = 0; t < triangleCount(m); ++t) {
        const glm::dvec3 a = glm::dvec3(corner(m, t, 0) - p), b = glm::dvec3(corner(m, t, 1) - p),
                         c = glm::dvec3(corner(m, t, 2) - p);
        const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
        const double num = glm::dot(a, glm::cross(b, c));
        const double den =
            la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
        sum += 2 * std::atan2(num, den);
    }
    return sum / (4 * std::numbers::pi);
}

int digitOf(int joint) {
    const Digit d = jointDef(joint).digit;
    return d == Digit::Wrist ? -1 : static_cast<int>(d);
}

TEST(HandMesh, HasAtLeast8000Vertices) {
    const HandMesh& m = rightMesh();
    EXPECT_GE(m.positions.size(), 8000u);
    EXPECT_EQ(m.normals.size(), m.positions.size());
    EXPECT_EQ(m.joints.size(), m.positions.size());
    EXPECT_EQ(m.weights.size(), m.positions.size());
    EXPECT_EQ(m.nail.size(), m.positions.size());
    EXPECT_EQ(m.indices.size() % 3, 0u);
}

TEST(HandMesh, IsClosedWithEveryEdgeSharedByTwoOppositeTriangles) {
    const HandMesh& m = rightMesh();
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t i = 0; i < m.indices.size(); ++i) {
        const std::uint32_t a = m.indices[i];
        const std::uint32_t b = m.indices[i % 3 == 2 ? i - 2 : i + 1];
        ASSERT_LT(a, m.positions.size());
        ++directed[{a, b}];
    }
    for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " repeated";
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u)
            << "edge " << edge.first << "-" << edge.second << " has no opposite";
    }
    // A single closed surface: V - E + F = 2 (a sphere; no handles, no extra shells).
    const long long v = static_cast<long long>(m.positions.size());
    const long long e = static_cast<long long>(directed.size() / 2);
    const long long f = static_cast<long long>(triangleCount(m));
    EXPECT_EQ(v - e + f, 2);
}

TEST(HandMesh, HasNoDegenerateTriangles) {
    const HandMesh& m = rightMesh();
    for (std::size_t t = 0; t < triangleCount(m); ++t) {
        const glm::vec3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
        const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
        ASSERT_GT(area, 1e-3f) << "triangle " << t;
        ASSERT_GT(std::min({glm::length(b - a), glm::length(c - b), glm::length(a - c)}), 1e-2f);
    }
}

TEST(HandMesh, HasFinitePositionsAndUnitNormals) {
    const HandMesh& m = rightMesh();
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            ASSERT_TRUE(std::isfinite(m.positions[i][k]));
            ASSERT_TRUE(std::isfinite(m.normals[i][k]));
        }
        ASSERT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-4f);
    }
}

TEST(HandMesh, FacesAndNormalsPointOutward) {
    const HandMesh& m = rightMesh();
    EXPECT_GT(signedVolume(m), 0);
    // Vertex normals agree with the faces around them (smooth, not flipped).
    std::vector<glm::vec3> faceSum(m.positions.size(), glm::vec3(0));
    for (std::size_t t = 0; t < triangleCount(m); ++t) {
        const glm::vec3 n =
            glm::cross(corner(m, t, 1) - corner(m, t, 0), corner(m, t, 2) - corner(m, t, 0));
        for (int k = 0; k < 3; ++k)
            faceSum[m.indices[3 * t + k]] += n;
    }
    std::size_t disagree = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        disagree += glm::dot(glm::normalize(faceSum[i]), m.normals[i]) < 0.5f;
    EXPECT_LT(disagree, m.positions.size() / 1000 + 1);
}

TEST(HandMesh, EnclosesTheBonesAndNothingFarAway) {
    const HandMesh& m = rightMesh();
    const HandModel model = HandModel::standard();
    const JointTransforms fk = forwardKinematics(model, JointAngles{});
    // The middle of every digit bone and the palm lie inside the skin.
    for (int j = idx(JointId::ThumbMcp); j < kJointCount; ++j) {
        const int parent = jointDef(j).parent;
        if (jointDef(parent).digit != jointDef(j).digit || !jointDef(parent).movable)
            continue;
        const glm::vec3 mid = 0.5f * (jointPosition(fk, static_cast<JointId>(j)) +
                                      glm::vec3(fk[static_cast<std::size_t>(parent)][3]));
        EXPECT_NEAR(windingNumber(m, mid), 1.0, 1e-3) << jointDef(j).name;
    }
    EXPECT_NEAR(windingNumber(m, {0, 40, 2}), 1.0, 1e-3);
    EXPECT_NEAR(windingNumber(m, {0, -30, 0}), 1.0, 1e-3);  // forearm at the wrist
    EXPECT_NEAR(windingNumber(m, {0, -60, 0}), 1.0, 1e-3);  // where its two parts join
    EXPECT_NEAR(windingNumber(m, {0, -190, 0}), 1.0, 1e-3); // near its far end
    EXPECT_NEAR(windingNumber(m, {0, 40, 60}), 0.0, 1e-3);  // in front of the palm
    EXPECT_NEAR(windingNumber(m, {0, -210, 0}), 0.0, 1e-3); // beyond the forearm cap
    EXPECT_NEAR(windingNumber(m, {0, -120, 40}), 0.0, 1e-3); // in front of the forearm
}

TEST(HandMesh, WeightsAreNonNegativeAndSumToOne) {
    const HandMesh& m = rightMesh();
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        float sum = 0;
        for (int k = 0; k < kMaxInfluences; ++k) {
            ASSERT_GE(m.weights[i][k], 0.0f);
            ASSERT_LT(m.joints[i][k], kJointCount);
            sum += m.weights[i][k];
        }
        ASSERT_NEAR(sum, 1.0f, 1e-5f) << "vertex " << i;
    }
}

TEST(HandMesh, FingerVerticesAreWeightedToTheirOwnDigitOnly) {
    const HandMesh& m = rightMesh();
    std::size_t fingerVertices = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        // A vertex moved by a middle or end joint of a digit is on that digit (past the webs).
        int digit = -1;
        for (int k = 0; k < kMaxInfluences; ++k) {
            const int j = m.joints[i][k];
            const JointDef& d = jointDef(j);
            if (m.weights[i][k] > 0 && d.movable && jointDef(d.parent).digit == d.digit &&
                jointDef(d.parent).movable)
                digit = digitOf(j);
        }
        if (digit < 0)
            continue;
        ++fingerVertices;
        for (int k = 0; k < kMaxInfluences; ++k)
            if (m.weights[i][k] > 0) {
                const int other = digitOf(m.joints[i][k]);
                ASSERT_TRUE(other == -1 || other == digit)
                    << "vertex " << i << " of digit " << digit << " weighted to "
                    << jointDef(m.joints[i][k]).name;
            }
    }
    EXPECT_GT(fingerVertices, m.positions.size() / 5);
}


// The thumb-index web: a step in the thumb's CMC or MCP share between neighbouring vertices
// becomes a stretched edge (and a fin) when the thumb crosses the palm.
TEST(HandMesh, ThumbWebWeightsChangeGraduallyBetweenNeighbours) {
    const HandMesh& m = rightMesh();
    auto inWeb = [&](std::size_t v) {
        const float thumb = weightOf(m, v, JointId::ThumbCmc) + weightOf(m, v, JointId::ThumbMcp);
        bool moved = weightOf(m, v, JointId::ThumbIp) > 0;
        for (Digit d : kDigits)
            if (d != Digit::Thumb)
                moved |= weightOf(m, v, digitJoints(d).base) > 0;
        return !moved && thumb > 0.01f && thumb < 0.99f;
    };
    float cmcStep = 0, mcpStep = 0;
    std::size_t webEdges = 0;
    for (std::size_t t = 0; t < triangleCount(m); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m.indices[3 * t + k], b = m.indices[3 * t + (k + 1) % 3];
            if (!inWeb(a) || !inWeb(b))
                continue;
            ++webEdges;
            cmcStep = std::max(cmcStep, std::abs(weightOf(m, a, JointId::ThumbCmc) -
                                                 weightOf(m, b, JointId::ThumbCmc)));
            mcpStep = std::max(mcpStep, std::abs(weightOf(m, a, JointId::ThumbMcp) -
                                                 weightOf(m, b, JointId::ThumbMcp)));
        }
    std::cout << webEdges << " web edges, largest step: CMC " << cmcStep << ", MCP " << mcpStep
              << "\n";
    EXPECT_GT(webEdges, 1000u);
    EXPECT_LT(cmcStep, 0.15f);
    EXPECT_LT(mcpStep, 0.15f);
}

TEST(HandMesh, EveryJointThatMovesTheSkinHasVertices) {
    const HandMesh& m = rightMesh();
    std::set<int> used;
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        for (int k = 0; k < kMaxInfluences; ++k)
            if (m.weights[i][k] > 0.5f)
                used.insert(m.joints[i][k]);
    for (JointId j : {JointId::Forearm, JointId::Wrist, JointId::ThumbCmc, JointId::ThumbMcp,
                      JointId::ThumbIp, JointId::IndexMcp, JointId::IndexPip, JointId::IndexDip,
                      JointId::MiddleDip, JointId::RingDip, JointId::PinkyDip})
        EXPECT_TRUE(used.count(idx(j))) << jointDef(idx(j)).name;
}

TEST(HandMesh, MarksANailOnTheBackOfEachDigitTip) {
    const HandMesh& m = rightMesh();
    const HandModel model = HandModel::standard();
    const JointTransforms fk = forwardKinematics(model, JointAngles{});
    const JointId ends[5] = {JointId::ThumbIp, JointId::IndexDip, JointId::MiddleDip,
                             JointId::RingDip, JointId::PinkyDip};
    for (JointId end : ends) {
        const glm::mat4& frame = fk[static_cast<std::size_t>(idx(end))];
        const glm::vec3 tip(fk[static_cast<std::size_t>(idx(end) + 1)][3]);
        const glm::vec3 back = -glm::normalize(glm::vec3(frame[2]));
        const float r = model.boneRadius(idx(end) + 1);
        std::size_t nail = 0;
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            if (m.nail[i] > 0.9f && glm::length(m.positions[i] - tip) < 3 * r) {
                ++nail;
                EXPECT_GT(glm::dot(m.normals[i], back), 0.0f) << jointDef(idx(end)).name;
            }
        EXPECT_GT(nail, 10u) << jointDef(idx(end)).name;
    }
    std::size_t any = 0;
    for (float v : m.nail) {
        ASSERT_GE(v, 0.0f);
        ASSERT_LE(v, 1.0f);
        any += v > 0.5f;
    }
    EXPECT_LT(any, m.positions.size() / 10); // nails are small
}

TEST(HandMesh, LeftHandIsTheMirrorImageOfTheRight) {
    const HandMesh& r = rightMesh();
    const HandMesh& l = leftMesh();
    ASSERT_EQ(l.positions.size(), r.positions.size());
    ASSERT_EQ(l.indices.size(), r.indices.size());
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
        ASSERT_NEAR(glm::length(l.positions[i] - r.positions[i] * glm::vec3(-1, 1, 1)), 0.0f,
                    1e-4f);
        ASSERT_NEAR(glm::length(l.normals[i] - r.normals[i] * glm::vec3(-1, 1, 1)), 0.0f, 1e-4f);
        ASSERT_EQ(l.joints[i], r.joints[i]);
    }
    EXPECT_GT(signedVolume(l), 0); // winding reversed with the mirror: still outward
    EXPECT_NEAR(signedVolume(l), signedVolume(r), 1e-3 * signedVolume(r));
}

TEST(HandMesh, FollowsTheModelsSize) {
    HandModel big = HandModel::standard();
    big.scale(1.2f);
    const HandMesh b = buildHandMesh(big);
    const HandMesh& r = rightMesh();
    auto height = [](const HandMesh& m) {
        float lo = 1e30f, hi = -1e30f;
        for (const glm::vec3& p : m.positions) {
            lo = std::min(lo, p.y);
            hi = std::max(hi, p.y);
        }
        return hi - lo;
    };
    EXPECT_NEAR(height(b) / height(r), 1.2f, 0.03f);
    const JointTransforms fk = forwardKinematics(big, JointAngles{});
    EXPECT_NEAR(windingNumber(b, jointPosition(fk, JointId::MiddleDip)), 1.0, 1e-3);
}

bool sameMesh(const HandMesh& a, const HandMesh& b) {
    return a.positions == b.positions && a.normals == b.normals && a.joints == b.joints &&
           a.weights == b.weights && a.nail == b.nail && a.indices == b.indices;
}

TEST(HandMeshCache, EmbeddedDefaultMeshEqualsAFreshBuild) {
    // given the mesh embedded at build time and one generated now from the same model
    const HandMesh fresh = generateHandMesh(HandModel::standard());
    // then they are the same to the bit
    EXPECT_TRUE(sameMesh(rightMesh(), fresh));
    EXPECT_GT(rightMesh().positions.size(), 1000u);
}

TEST(HandMeshCache, LeftHandIsTheMirrorOfTheEmbeddedMesh) {
    HandModel left = HandModel::standard();
    left.setHandedness(Handedness::Left);
    EXPECT_TRUE(sameMesh(leftMesh(), generateHandMesh(left)));
}

TEST(HandMeshCache, KeyIgnoresHandednessAndBendOrderButNotProportions) {
    const HandModel standard = HandModel::standard();
    HandModel other = standard;
    other.setHandedness(Handedness::Left);
    other.setBendOrder(BendOrder::BaseToTip);
    EXPECT_EQ(handMeshKey(other), handMeshKey(standard));
    HandModel longer = standard;
    longer.scaleBone(idx(digitJoints(Digit::Index).mid), 1.1f);
    EXPECT_NE(handMeshKey(longer), handMeshKey(standard));
}

} // namespace
} // namespace hc

#include "scenegeometry.h"

#include <gtest/gtest.h>

#include <set>

namespace hc {
namespace {

TEST(JointLabels, EveryLetterAppearsExactlyOnce) {
    for (BendOrder order : {BendOrder::BaseToTip, BendOrder::TipToBase}) {
        HandModel model = HandModel::standard();
        model.setBendOrder(order);
        std::multiset<char> letters;
        for (const JointLabel& l : jointLabels(model))
            for (char c : l.text)
                if (c != ' ')
                    letters.insert(c);
        ASSERT_EQ(letters.size(), 26u);
        for (char c = 'a'; c <= 'z'; ++c)
            EXPECT_EQ(letters.count(c), 1u) << c;
    }
}

TEST(JointLabels, FollowTheBendOrder) {
    HandModel model = HandModel::standard();
    model.setBendOrder(BendOrder::BaseToTip);
    auto textAt = [](const std::vector<JointLabel>& labels, JointId j) {
        for (const JointLabel& l : labels)
            if (l.joint == j)
                return l.text;
        return std::string();
    };
    EXPECT_EQ(textAt(jointLabels(model), JointId::IndexMcp), "e h");
    EXPECT_EQ(textAt(jointLabels(model), JointId::Wrist), "u v w");
    EXPECT_EQ(textAt(jointLabels(model), JointId::Forearm), "x y z");
    model.setBendOrder(BendOrder::TipToBase);
    EXPECT_EQ(textAt(jointLabels(model), JointId::IndexMcp), "g h");
    EXPECT_EQ(textAt(jointLabels(model), JointId::IndexDip), "e");
}

TEST(SkeletonOverlay, HasABallAtEveryJointAndValidIndices) {
    const HandModel model = HandModel::standard();
    const ShadedMesh m = buildSkeletonOverlay(model, forwardKinematics(model, PoseVector{}));
    ASSERT_FALSE(m.vertices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (std::uint32_t i : m.indices)
        ASSERT_LT(i, m.vertices.size());
    // Every joint position lies inside the overlay's bounds.
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const ShadedVertex& v : m.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    const JointTransforms t = forwardKinematics(model, PoseVector{});
    for (int j = 0; j < kJointCount; ++j) {
        const glm::vec3 p = jointPosition(t, static_cast<JointId>(j));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(lo, p)) && glm::all(glm::lessThanEqual(p, hi)));
    }
}

TEST(SkeletonOverlay, FollowsThePose) {
    const HandModel model = HandModel::standard();
    PoseVector fist{};
    for (int dof : {4, 5, 6, 8, 9, 10})
        fist[std::size_t(dof)] = 8;
    const ShadedMesh a = buildSkeletonOverlay(model, forwardKinematics(model, PoseVector{}));
    const ShadedMesh b = buildSkeletonOverlay(model, forwardKinematics(model, fist));
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    float moved = 0;
    for (std::size_t i = 0; i < a.vertices.size(); ++i)
        moved = std::max(moved, glm::length(a.vertices[i].position - b.vertices[i].position));
    EXPECT_GT(moved, 20.0f);
}

TEST(Primitives, SphereNormalsPointOutward) {
    ShadedMesh m;
    appendSphere(m, glm::vec3(1, 2, 3), 5, glm::vec4(1));
    for (const ShadedVertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position - glm::vec3(1, 2, 3)), 5.0f, 1e-4f);
        EXPECT_GT(glm::dot(v.normal, v.position - glm::vec3(1, 2, 3)), 0.0f);
    }
}

TEST(Primitives, DegenerateCylinderAddsNothing) {
    ShadedMesh m;
    appendCylinder(m, glm::vec3(1), glm::vec3(1), 2, glm::vec4(1));
    EXPECT_TRUE(m.vertices.empty());
    EXPECT_TRUE(m.indices.empty());
}

TEST(HandVertices, ColourFollowsBackPalmAndNail) {
    // given the back of the hand, the palm, and a nail on the back
    HandMesh mesh;
    mesh.normals = {glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)};
    mesh.nail = {0.0f, 0.0f, 1.0f};
    const std::vector<glm::vec3> p(3, glm::vec3(0));
    const std::vector<glm::vec3> n(3, glm::vec3(1, 0, 0)); // posed normals do not matter
    const SkinColors colors{glm::vec3(0.5f), glm::vec3(0.7f), glm::vec3(0.9f)};
    std::vector<ShadedVertex> out;
    // when
    fillHandVertices(mesh, p, n, colors, out);
    // then
    ASSERT_EQ(out.size(), 3u);
    EXPECT_FLOAT_EQ(out[0].color.r, 0.5f);
    EXPECT_FLOAT_EQ(out[1].color.r, 0.7f);
    EXPECT_FLOAT_EQ(out[2].color.r, 0.9f);
    EXPECT_FLOAT_EQ(out[0].color.a, 0.0f);
    EXPECT_GT(out[2].color.a, 0.0f);
    EXPECT_EQ(out[1].normal, glm::vec3(1, 0, 0));
}

} // namespace
} // namespace hc

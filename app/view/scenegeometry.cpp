#include "scenegeometry.h"

#include "forearm.h"
#include "handview.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <mutex>

namespace hc {
namespace {

constexpr float kPi = 3.14159265358979f;

// Any unit vector perpendicular to `v`.
glm::vec3 perpendicular(glm::vec3 v) {
    const glm::vec3 helper = std::abs(v.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    return glm::normalize(glm::cross(v, helper));
}

// Building the hand surface takes about a second, so it is built once per process, on a
// worker thread started as early as possible; the left hand is its mirror image, exactly as
// buildHandMesh() makes it, without building it again.
std::shared_future<std::shared_ptr<const HandMesh>> rightHandMesh() {
    static std::once_flag once;
    static std::shared_future<std::shared_ptr<const HandMesh>> future;
    std::call_once(once, [] {
        future = std::async(std::launch::async, [] {
                     return std::shared_ptr<const HandMesh>(
                         std::make_shared<HandMesh>(buildHandMesh(HandModel::standard())));
                 }).share();
    });
    return future;
}

} // namespace

void prefetchHandMesh() {
    rightHandMesh();
}

std::shared_ptr<const HandMesh> defaultHandMesh(Handedness hand) {
    std::shared_ptr<const HandMesh> right = rightHandMesh().get();
    if (hand == Handedness::Right)
        return right;
    static std::mutex mutex;
    static std::shared_ptr<const HandMesh> left;
    std::lock_guard lock(mutex);
    if (!left) {
        auto m = std::make_shared<HandMesh>(*right);
        for (glm::vec3& p : m->positions)
            p.x = -p.x;
        for (glm::vec3& n : m->normals)
            n.x = -n.x;
        for (std::size_t i = 0; i + 2 < m->indices.size(); i += 3)
            std::swap(m->indices[i + 1], m->indices[i + 2]);
        left = std::move(m);
    }
    return left;
}

void appendSphere(ShadedMesh& out, glm::vec3 centre, float radius, glm::vec4 color, int rings,
                  int sides) {
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (int i = 0; i <= rings; ++i) {
        const float phi = kPi * float(i) / float(rings);
        for (int s = 0; s <= sides; ++s) {
            const float theta = 2 * kPi * float(s) / float(sides);
            const glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi),
                              std::sin(phi) * std::sin(theta));
            out.vertices.push_back({centre + radius * n, n, color});
        }
    }
    const auto row = static_cast<std::uint32_t>(sides + 1);
    for (int i = 0; i < rings; ++i)
        for (int s = 0; s < sides; ++s) {
            const std::uint32_t a = base + std::uint32_t(i) * row + std::uint32_t(s);
            const std::uint32_t b = a + row;
            // Counter-clockwise seen from outside.
            out.indices.insert(out.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
}

void appendCylinder(ShadedMesh& out, glm::vec3 a, glm::vec3 b, float radius, glm::vec4 color,
                    int sides) {
    const glm::vec3 axis = b - a;
    const float length = glm::length(axis);
    if (length < 1e-4f)
        return;
    const glm::vec3 y = axis / length;
    const glm::vec3 x = perpendicular(y);
    const glm::vec3 z = glm::cross(x, y);
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (int s = 0; s <= sides; ++s) {
        const float theta = 2 * kPi * float(s) / float(sides);
        const glm::vec3 n = std::cos(theta) * x + std::sin(theta) * z;
        out.vertices.push_back({a + radius * n, n, color});
        out.vertices.push_back({b + radius * n, n, color});
    }
    for (int s = 0; s < sides; ++s) {
        const std::uint32_t i = base + 2 * std::uint32_t(s);
        out.indices.insert(out.indices.end(), {i, i + 2, i + 1, i + 1, i + 2, i + 3});
    }
}

void fillHandVertices(const HandMesh& mesh, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals, const SkinColors& colors,
                      std::vector<ShadedVertex>& out) {
    const std::size_t n = std::min(positions.size(), normals.size());
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const float k = i < mesh.nail.size() ? mesh.nail[i] : 0.0f;
        // The neutral normal tells the palm side, whatever the pose.
        const float z = i < mesh.normals.size() ? mesh.normals[i].z : 0.0f;
        const float t = std::clamp((z - 0.1f) / 0.6f, 0.0f, 1.0f);
        const glm::vec3 skin = glm::mix(colors.skin, colors.palm, t * t * (3 - 2 * t));
        out[i] = {positions[i], normals[i], glm::vec4(glm::mix(skin, colors.nail, k), 0.7f * k)};
    }
}

void boundingBall(const std::vector<glm::vec3>& points, glm::vec3& centre, float& radius) {
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    centre = (lo + hi) * 0.5f;
    radius = 0;
    for (const glm::vec3& p : points)
        radius = std::max(radius, glm::length(p - centre));
}

void framingBall(const std::vector<glm::vec3>& points, const JointTransforms& t, glm::vec3& centre,
                 float& radius) {
    const glm::vec3 wrist = jointPosition(t, JointId::Wrist);
    const glm::vec3 toElbow = -forearmDirection(t);
    std::vector<glm::vec3> framed;
    framed.reserve(points.size());
    for (const glm::vec3& p : points)
        if (glm::dot(p - wrist, toElbow) <= kFramedForearm)
            framed.push_back(p);
    boundingBall(framed.empty() ? points : framed, centre, radius);
}

std::vector<std::uint32_t> thumbTriangles(const HandMesh& mesh) {
    std::vector<std::uint32_t> out;
    const auto onThumb = [&](std::uint32_t v) {
        const auto j = JointId(mesh.joints[v][0]);
        return j == JointId::ThumbMcp || j == JointId::ThumbIp || j == JointId::ThumbTip;
    };
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        if (onThumb(mesh.indices[i]) && onThumb(mesh.indices[i + 1]) &&
            onThumb(mesh.indices[i + 2]))
            out.insert(out.end(), {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]});
    return out;
}

glm::vec3 digitColor(Digit digit) {
    switch (digit) {
    case Digit::Thumb:
        return {0.90f, 0.30f, 0.25f};
    case Digit::Index:
        return {0.95f, 0.65f, 0.15f};
    case Digit::Middle:
        return {0.30f, 0.70f, 0.30f};
    case Digit::Ring:
        return {0.20f, 0.55f, 0.90f};
    case Digit::Pinky:
        return {0.60f, 0.35f, 0.85f};
    case Digit::Wrist:
        break;
    }
    return {0.55f, 0.57f, 0.62f};
}

ShadedMesh buildSkeletonOverlay(const HandModel& model, const JointTransforms& pose) {
    ShadedMesh out;
    const float s = model.overallScale();
    const glm::vec4 boneColor(0.92f, 0.92f, 0.90f, 0.5f);
    for (int j = 0; j < kJointCount; ++j) {
        const JointDef& def = jointDef(j);
        const glm::vec3 p = jointPosition(pose, static_cast<JointId>(j));
        if (def.parent >= 0)
            appendCylinder(out, jointPosition(pose, static_cast<JointId>(def.parent)), p, 1.6f * s,
                           boneColor);
        const bool tip = def.name.ends_with("_tip");
        const float radius = (def.movable ? 4.2f : tip ? 2.6f : 3.0f) * s;
        const glm::vec3 c =
            def.movable || tip ? digitColor(def.digit) : glm::vec3(0.75f, 0.76f, 0.78f);
        appendSphere(out, p, radius, glm::vec4(c, 0.6f));
    }
    return out;
}

std::vector<JointLabel> jointLabels(const HandModel& model) {
    std::vector<JointLabel> labels;
    auto labelFor = [&labels](JointId j) -> JointLabel& {
        for (auto& l : labels)
            if (l.joint == j)
                return l;
        labels.push_back({j, "", jointDef(idx(j)).digit});
        return labels.back();
    };
    for (int dof = 0; dof < kDofCount; ++dof) {
        const JointId j = isTranslation(dof) ? JointId::Forearm : dofJoint(dof, model.bendOrder());
        JointLabel& l = labelFor(j);
        if (!l.text.empty())
            l.text += ' ';
        l.text += dofInfo(dof).letter;
    }
    return labels;
}

} // namespace hc

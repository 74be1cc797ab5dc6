#include "skin_quality.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace hc {
namespace {

glm::vec3 at(const JointTransforms& f, int joint) {
    return glm::vec3(f[static_cast<std::size_t>(joint)][3]);
}

float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 e = b - a;
    const float t = std::clamp(glm::dot(p - a, e) / std::max(glm::dot(e, e), 1e-9f), 0.0f, 1.0f);
    return glm::length(p - a - e * t);
}

glm::vec3 faceNormal(const std::vector<glm::vec3>& p, const std::uint32_t* t) {
    return glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
}

float angleDegrees(const glm::vec3& a, const glm::vec3& b) {
    const float len = glm::length(a) * glm::length(b);
    if (len <= 1e-20f)
        return 0;
    return glm::degrees(std::acos(std::clamp(glm::dot(a, b) / len, -1.0f, 1.0f)));
}

} // namespace

SkinMeasure::SkinMeasure(const HandModel& model, const HandMesh& mesh) : m_mesh(&mesh) {
    m_bind = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < m_bind.size(); ++j)
        m_inverseBind[j] = glm::inverse(m_bind[j]);
    const std::size_t nv = mesh.positions.size(), nt = mesh.indices.size() / 3;

    // Edges with the triangles on either side.
    std::unordered_map<std::uint64_t, std::size_t> edgeOf;
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            const std::uint64_t key =
                (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
            auto [it, fresh] = edgeOf.try_emplace(key, m_edges.size());
            if (fresh)
                m_edges.push_back({a, b, int(t), -1});
            else
                m_edges[it->second].right = int(t);
        }

    // Dominant bone of each triangle.
    m_triangleBone.resize(nt);
    for (std::size_t t = 0; t < nt; ++t)
        m_triangleBone[t] = dominantBone(mesh, t);

    // The thumb-index web, by weights.
    std::vector<char> web(nv, 0);
    for (std::size_t v = 0; v < nv; ++v) {
        const DigitJoints thumb = digitJoints(Digit::Thumb), index = digitJoints(Digit::Index);
        const float thumbShare = weightOf(mesh, v, thumb.base) + weightOf(mesh, v, thumb.mid);
        const float palmShare = weightOf(mesh, v, JointId::Wrist) +
                                weightOf(mesh, v, JointId(jointDef(idx(index.base)).parent)) +
                                weightOf(mesh, v, index.base);
        web[v] = thumbShare >= 0.1f && thumbShare <= 0.9f && palmShare >= 0.1f && palmShare <= 0.9f;
    }
    auto webTriangle = [&](int t) {
        return t >= 0 && web[mesh.indices[3 * t]] && web[mesh.indices[3 * t + 1]] &&
               web[mesh.indices[3 * t + 2]];
    };
    // Where the thumb's blend with the palm also takes in the forearm's, the skin is the ring
    // around the thumb's base at the wrist joint, not the web between the thumb and the index.
    std::vector<char> forearm(nv, 0);
    for (std::size_t v = 0; v < nv; ++v)
        forearm[v] = weightOf(mesh, v, JointId::Forearm) > 0.0f;
    auto atWrist = [&](int t) {
        const std::uint32_t* tri = &mesh.indices[3 * std::size_t(t)];
        return forearm[tri[0]] || forearm[tri[1]] || forearm[tri[2]];
    };
    for (std::size_t e = 0; e < m_edges.size(); ++e)
        if (webTriangle(m_edges[e].left) && webTriangle(m_edges[e].right)) {
            const bool wrist = atWrist(m_edges[e].left) || atWrist(m_edges[e].right);
            (wrist ? m_wristEdges : m_webEdges).push_back(e);
            (wrist ? m_wristRestAngle : m_webRestAngle).push_back(edgeAngle(e, mesh.positions));
        }
    for (std::size_t v = 0; v < nv; ++v)
        web[v] = web[v] && !forearm[v];
    m_webVertex = web;

    // Segments: each phalanx, and each finger's palm segment (its CMC joint to its knuckle).
    std::vector<int> segmentOfBone(kJointCount, -1);
    for (Digit d : kDigits) {
        const DigitJoints j = digitJoints(d);
        if (d != Digit::Thumb) {
            segmentOfBone[jointDef(idx(j.base)).parent] = int(m_segments.size());
            m_segments.push_back({jointDef(idx(j.base)).parent, idx(j.base)});
        }
        const JointId chain[4] = {j.base, j.mid, j.end, j.tip};
        for (int k = 0; k < 3; ++k) {
            segmentOfBone[idx(chain[k])] = int(m_segments.size());
            m_segments.push_back({idx(chain[k]), idx(chain[k + 1])});
        }
    }
    m_vertexSegment.resize(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        const int s = segmentOfBone[mesh.joints[v][0]];
        m_vertexSegment[v] = s;
        if (s < 0)
            continue;
        Segment& seg = m_segments[static_cast<std::size_t>(s)];
        seg.restMean +=
            segmentDistance(mesh.positions[v], at(m_bind, seg.from), at(m_bind, seg.to));
        ++seg.count;
    }
    for (Segment& seg : m_segments)
        seg.restMean /= std::max(seg.count, 1);
}

std::array<glm::mat3, kJointCount> SkinMeasure::turns(const JointTransforms& pose) const {
    std::array<glm::mat3, kJointCount> turn;
    for (std::size_t j = 0; j < turn.size(); ++j)
        turn[j] = glm::mat3(pose[j] * m_inverseBind[j]);
    return turn;
}

bool SkinMeasure::isFlipped(std::size_t t, const std::array<glm::mat3, kJointCount>& turn,
                            const std::vector<glm::vec3>& p) const {
    const std::uint32_t* tri = &m_mesh->indices[3 * t];
    const glm::vec3 bind = faceNormal(m_mesh->positions, tri);
    if (glm::dot(bind, bind) < 1e-8f)
        return false; // degenerate in the bind mesh: no orientation to keep
    const std::size_t b = static_cast<std::size_t>(m_triangleBone[t]);
    return glm::dot(turn[b] * bind, faceNormal(p, tri)) < 0;
}

std::vector<std::uint32_t> SkinMeasure::flipped(const JointTransforms& pose,
                                                const std::vector<glm::vec3>& p) const {
    const std::array<glm::mat3, kJointCount> turn = turns(pose);
    std::vector<std::uint32_t> out;
    for (std::size_t t = 0; t < m_triangleBone.size(); ++t)
        if (isFlipped(t, turn, p))
            out.push_back(std::uint32_t(t));
    return out;
}

SkinQuality SkinMeasure::measure(const JointTransforms& pose,
                                 const std::vector<glm::vec3>& p) const {
    const HandMesh& mesh = *m_mesh;
    SkinQuality q;
    const std::array<glm::mat3, kJointCount> turn = turns(pose);
    for (std::size_t t = 0; t < m_triangleBone.size(); ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        const glm::vec3 bind = faceNormal(mesh.positions, tri);
        if (glm::dot(bind, bind) < 1e-8f)
            continue; // degenerate in the bind mesh: no orientation to keep
        if (isFlipped(t, turn, p)) {
            ++q.flippedTriangles;
            ++q.flippedByBone[static_cast<std::size_t>(m_triangleBone[t])];
        }
        const glm::vec3 now = faceNormal(p, tri);
        glm::mat3 blend(0);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < kMaxInfluences; ++k)
                blend += turn[mesh.joints[tri[c]][k]] * mesh.weights[tri[c]][k];
        if (glm::dot(blend * bind, now) < 0)
            ++q.flippedAgainstBlend;
    }
    for (const Edge& e : m_edges) {
        const float bind = std::max(1.0f, glm::length(mesh.positions[e.a] - mesh.positions[e.b]));
        const float stretch = glm::length(p[e.a] - p[e.b]) / bind;
        q.edgeStretch = std::max(q.edgeStretch, stretch);
        if (m_webVertex[e.a] || m_webVertex[e.b])
            q.webEdgeStretch = std::max(q.webEdgeStretch, stretch);
    }
    for (std::size_t k = 0; k < m_webEdges.size(); ++k)
        q.webDihedralChange = std::max(q.webDihedralChange,
                                       std::abs(edgeAngle(m_webEdges[k], p) - m_webRestAngle[k]));
    for (std::size_t k = 0; k < m_wristEdges.size(); ++k)
        q.thumbWristDihedralChange =
            std::max(q.thumbWristDihedralChange,
                     std::abs(edgeAngle(m_wristEdges[k], p) - m_wristRestAngle[k]));
    std::vector<double> sum(m_segments.size(), 0.0);
    for (std::size_t v = 0; v < p.size(); ++v) {
        const int s = m_vertexSegment[v];
        if (s < 0)
            continue;
        const Segment& seg = m_segments[static_cast<std::size_t>(s)];
        sum[static_cast<std::size_t>(s)] +=
            segmentDistance(p[v], at(pose, seg.from), at(pose, seg.to));
    }
    for (std::size_t s = 0; s < m_segments.size(); ++s) {
        const Segment& seg = m_segments[s];
        if (seg.count == 0 || seg.restMean <= 0)
            continue;
        const float change = float(std::abs(sum[s] / seg.count / seg.restMean - 1));
        if (change > q.segmentRadiusChange) {
            q.segmentRadiusChange = change;
            q.worstSegmentJoint = seg.from;
        }
        if (seg.from != idx(JointId::ThumbCmc))
            q.radiusChangeBesideThenar = std::max(q.radiusChangeBesideThenar, change);
    }
    return q;
}

float SkinMeasure::edgeAngle(std::size_t edge, const std::vector<glm::vec3>& p) const {
    const Edge& e = m_edges[edge];
    return angleDegrees(faceNormal(p, &m_mesh->indices[3 * e.left]),
                        faceNormal(p, &m_mesh->indices[3 * e.right]));
}

std::vector<SkinMeasure::WebEdge> SkinMeasure::webCreases(const std::vector<glm::vec3>& p,
                                                          float minChange) const {
    std::vector<WebEdge> out;
    for (std::size_t k = 0; k < m_webEdges.size(); ++k) {
        const Edge& e = m_edges[m_webEdges[k]];
        const float now = edgeAngle(m_webEdges[k], p);
        if (std::abs(now - m_webRestAngle[k]) > minChange)
            out.push_back(
                {e.a, e.b, std::uint32_t(e.left), std::uint32_t(e.right), m_webRestAngle[k], now});
    }
    std::sort(out.begin(), out.end(), [](const WebEdge& x, const WebEdge& y) {
        return std::abs(x.now - x.rest) > std::abs(y.now - y.rest);
    });
    return out;
}

} // namespace hc

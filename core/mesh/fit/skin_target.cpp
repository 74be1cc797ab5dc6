#include "skin_target.h"

#include "skin_target_terms.h"

#include <algorithm>
#include <cmath>

namespace hc::mesh {
namespace {

using skintarget::at;
using skintarget::closestOnSegment;

// The segment (bone axis) a vertex belongs to, as SkinMeasure counts them: by its first
// influence, a phalanx or a finger's palm segment (CMC to knuckle); (-1, -1) for none.
std::array<glm::ivec2, kJointCount> segmentsByBone() {
    std::array<glm::ivec2, kJointCount> out;
    out.fill(glm::ivec2(-1));
    for (Digit d : kDigits) {
        const DigitJoints j = digitJoints(d);
        if (d != Digit::Thumb)
            out[static_cast<std::size_t>(jointDef(idx(j.base)).parent)] =
                glm::ivec2(jointDef(idx(j.base)).parent, idx(j.base));
        const JointId chain[4] = {j.base, j.mid, j.end, j.tip};
        for (int k = 0; k < 3; ++k)
            out[static_cast<std::size_t>(idx(chain[k]))] =
                glm::ivec2(idx(chain[k]), idx(chain[k + 1]));
    }
    return out;
}

} // namespace

SkinTargetSolver::SkinTargetSolver(const HandModel& model, const HandMesh& mesh,
                                   const SkinTargetOptions& options)
    : m_mesh(&mesh), m_options(options) {
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < bind.size(); ++j)
        m_inverseBind[j] = glm::inverse(bind[j]);
    const std::size_t n = mesh.positions.size(), nt = mesh.indices.size() / 3;
    if (n == 0 || mesh.weights.size() != n || mesh.joints.size() != n)
        return;

    std::vector<std::vector<std::uint32_t>> around(n);
    std::vector<std::vector<std::uint32_t>> trianglesOf(n);
    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        if (tri[0] >= n || tri[1] >= n || tri[2] >= n)
            continue;
        for (int k = 0; k < 3; ++k) {
            around[tri[k]].push_back(tri[(k + 1) % 3]);
            around[tri[(k + 1) % 3]].push_back(tri[k]);
            trianglesOf[tri[k]].push_back(std::uint32_t(t));
        }
    }
    for (std::vector<std::uint32_t>& a : around) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
    }

    m_allFirst.push_back(0);
    for (std::size_t v = 0; v < n; ++v) {
        glm::vec3 mean(0);
        for (std::uint32_t u : around[v]) {
            m_all.push_back(u);
            mean += mesh.positions[u];
        }
        m_allFirst.push_back(std::uint32_t(m_all.size()));
        m_allLaplacian.push_back(
            around[v].empty() ? glm::vec3(0) : mesh.positions[v] - mean / float(around[v].size()));
    }

    // The zone: the blended vertices with a share of the thumb's CMC or MCP (the web, the
    // thenar, the thumb's own bends) and `rings` rings of blended vertices around them.
    std::vector<char> in(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
        if (!(mesh.weights[v][1] > 0.0f))
            continue;
        const std::array<float, kJointCount> w = movingWeights(mesh, v);
        in[v] =
            w[std::size_t(idx(JointId::ThumbCmc))] + w[std::size_t(idx(JointId::ThumbMcp))] > 0.0f;
    }
    for (int r = 0; r < options.rings; ++r) {
        std::vector<char> next = in;
        for (std::size_t v = 0; v < n; ++v)
            if (in[v])
                for (std::uint32_t u : around[v])
                    if (mesh.weights[u][1] > 0.0f)
                        next[u] = 1;
        in.swap(next);
    }

    m_slot.assign(n, -1);
    std::vector<char> row(n, 0);
    for (std::size_t v = 0, k = 0; v < n; ++v)
        if (in[v]) {
            m_slot[v] = int(k++);
            row[v] = 1;
            for (std::uint32_t u : around[v])
                row[u] = 1;
        }
    for (std::size_t v = 0; v < n; ++v)
        if (row[v])
            m_rows.push_back(std::uint32_t(v));

    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t* tri = &mesh.indices[3 * t];
        if (tri[0] >= n || tri[1] >= n || tri[2] >= n || !(in[tri[0]] || in[tri[1]] || in[tri[2]]))
            continue;
        const glm::vec3 cross = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                           mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        const float area = 0.5f * glm::length(cross);
        Triangle T;
        for (int c = 0; c < 3; ++c)
            T.v[c] = tri[c];
        T.bone = std::uint16_t(dominantBone(mesh, t));
        T.bindNormal = area > 1e-6f ? cross / (2.0f * area) : glm::vec3(0);
        T.inverseArea = area > 1e-6f ? 1.0f / area : 0.0f;
        m_triangles.push_back(T);
    }

    const std::array<glm::ivec2, kJointCount> segments = segmentsByBone();
    std::array<int, kJointCount> segmentOf;
    segmentOf.fill(-1);
    for (std::size_t j = 0; j < segments.size(); ++j)
        if (segments[j].x >= 0) {
            segmentOf[j] = int(m_segments.size());
            m_segments.push_back({segments[j].x, segments[j].y, 0.0f, {}});
        }
    for (std::size_t v = 0; v < n; ++v) {
        const int s = segmentOf[mesh.joints[v][0]];
        if (s < 0)
            continue;
        Segment& seg = m_segments[std::size_t(s)];
        seg.members.push_back(std::uint32_t(v));
        const glm::vec3 x = mesh.positions[v];
        seg.restMean += glm::length(x - closestOnSegment(x, at(bind, seg.from), at(bind, seg.to)));
    }
    for (Segment& seg : m_segments)
        seg.restMean /= float(std::max<std::size_t>(seg.members.size(), 1));
    m_first.push_back(0);
    m_cornerFirst.push_back(0);
    m_axisFirst.push_back(0);
    for (std::size_t v = 0; v < n; ++v) {
        if (!in[v])
            continue;
        m_zone.push_back(std::uint32_t(v));
        for (std::uint32_t u : around[v]) {
            m_neighbours.push_back(u);
            m_bindLength.push_back(
                std::max(1.0f, glm::length(mesh.positions[u] - mesh.positions[v])));
        }
        m_first.push_back(std::uint32_t(m_neighbours.size()));
        for (std::uint32_t t : trianglesOf[v]) {
            const std::uint32_t* tri = &mesh.indices[3 * t];
            const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
            const std::uint32_t b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
            const glm::vec3 cross = glm::cross(mesh.positions[b] - mesh.positions[v],
                                               mesh.positions[c] - mesh.positions[v]);
            const float area = 0.5f * glm::length(cross);
            Corner corner;
            corner.b = b;
            corner.c = c;
            corner.bone = std::uint16_t(dominantBone(mesh, t));
            corner.bindNormal = area > 1e-6f ? cross / (2.0f * area) : glm::vec3(0);
            corner.inverseArea = area > 1e-6f ? 1.0f / area : 0.0f;
            m_corners.push_back(corner);
        }
        m_cornerFirst.push_back(std::uint32_t(m_corners.size()));
        for (int i = 0; i < kMaxInfluences; ++i) {
            const glm::ivec2 axis = segments[mesh.joints[v][i]];
            if (mesh.weights[v][i] <= 0.0f || axis.x < 0)
                continue;
            const glm::vec3 x = mesh.positions[v];
            m_axes.push_back(
                {axis.x, axis.y,
                 glm::length(x - closestOnSegment(x, at(bind, axis.x), at(bind, axis.y))),
                 mesh.weights[v][i], segmentOf[mesh.joints[v][i]], 0.0f});
            // Its weight times the vertex's weight on other digits' and the palm's bones.
            float other = 0;
            for (int q = 0; q < kMaxInfluences; ++q)
                if (jointDef(mesh.joints[v][q]).digit != jointDef(mesh.joints[v][i]).digit)
                    other += mesh.weights[v][q];
            m_axes.back().across = 4.0f * mesh.weights[v][i] * other;
        }
        m_axisFirst.push_back(std::uint32_t(m_axes.size()));
    }
}

bool setSkinTargetOption(SkinTargetOptions& o, const std::string& name, float value) {
    const struct {
        const char* name;
        float* f;
        int* i;
    } table[] = {
        {"--sweeps", nullptr, &o.sweeps},
        {"--smooth", nullptr, &o.smoothIterations},
        {"--smooth-bending", &o.smoothBending, nullptr},
        {"--global", nullptr, &o.globalRounds},
        {"--global-iterations", nullptr, &o.globalIterations},
        {"--rings", nullptr, &o.rings},
        {"--fit", &o.fit, nullptr},
        {"--bending", &o.bending, nullptr},
        {"--detail", &o.detail, nullptr},
        {"--floor", &o.floor, nullptr},
        {"--pressure", &o.pressure, nullptr},
        {"--pressure-across", &o.pressureAcross, nullptr},
        {"--pressure-radial", &o.pressureRadial, nullptr},
        {"--flip", &o.flipStiffness, nullptr},
        {"--stretch", &o.maxStretch, nullptr},
        {"--stretch-stiffness", &o.stretchStiffness, nullptr},
        {"--softness", &o.softness, nullptr},
        {"--max-step", &o.maxStep, nullptr},
    };
    for (const auto& t : table)
        if (name == t.name) {
            if (t.f)
                *t.f = value;
            else
                *t.i = int(value);
            return true;
        }
    return false;
}

} // namespace hc::mesh

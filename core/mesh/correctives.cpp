#include "correctives.h"

#include "mesh_parallel.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace hc {
namespace {

constexpr std::uint32_t kMagic = 0x48435343; // "HCSC"
constexpr std::uint32_t kVersion = 2;
template <typename T> void put(std::vector<std::uint32_t>& w, const T& value) {
    static_assert(sizeof(T) % 4 == 0);
    const std::size_t at = w.size();
    w.resize(at + sizeof(T) / 4);
    std::memcpy(&w[at], &value, sizeof(T));
}

} // namespace

std::uint32_t SkinCorrectives::Grid::nodes() const {
    std::uint32_t n = 1;
    for (std::uint32_t d = 0; d < dims; ++d)
        n *= knots[d];
    return n;
}

glm::vec3 SkinCorrectives::rotationOf(const BoneMotions& motion, int joint) {
    const int parent = jointDef(joint).parent;
    const glm::mat3 r = glm::transpose(glm::mat3(motion[static_cast<std::size_t>(parent)])) *
                        glm::mat3(motion[static_cast<std::size_t>(joint)]);
    glm::quat q = glm::quat_cast(r);
    if (q.w < 0)
        q = -q;
    const glm::vec3 v(q.x, q.y, q.z);
    const float s = glm::length(v);
    if (s < 1e-7f)
        return 2.0f * v;
    return v * (2.0f * std::atan2(s, q.w) / s);
}

SkinCorrectives::Rotations SkinCorrectives::rotationsOf(const BoneMotions& motion) {
    Rotations r{};
    for (int j = 0; j < kJointCount; ++j)
        if (jointDef(j).parent >= 0)
            r[static_cast<std::size_t>(j)] = rotationOf(motion, j);
    return r;
}

SkinCorrectives::Corners SkinCorrectives::corners(const Grid& g, const Rotations& rotation) {
    Corners c;
    std::array<std::uint32_t, 3> cell{};
    std::array<float, 3> t{};
    for (std::uint32_t d = 0; d < g.dims; ++d) {
        const float last = float(g.knots[d] - 1);
        const float u = std::clamp(
            (glm::dot(rotation[g.joint[d]], g.axis[d]) - g.lo[d]) / g.step[d], 0.0f, last);
        const std::uint32_t i = std::min(std::uint32_t(u), g.knots[d] - 2);
        cell[d] = i;
        t[d] = u - float(i);
    }
    c.count = 1u << g.dims;
    for (std::uint32_t k = 0; k < c.count; ++k) {
        std::uint32_t node = 0, stride = 1;
        float w = 1;
        for (std::uint32_t d = 0; d < g.dims; ++d) {
            const std::uint32_t up = (k >> d) & 1u;
            node += (cell[d] + up) * stride;
            stride *= g.knots[d];
            w *= up ? t[d] : 1 - t[d];
        }
        c.node[k] = node;
        c.weight[k] = w;
    }
    return c;
}

std::vector<std::uint32_t> SkinCorrectives::vertices() const {
    std::vector<std::uint32_t> out;
    out.reserve(m_vertices.size());
    for (const Vertex& v : m_vertices)
        out.push_back(v.index);
    std::sort(out.begin(), out.end());
    return out;
}

std::string SkinCorrectives::summary() const {
    std::string out;
    char line[160];
    for (const Grid& g : m_grids) {
        for (std::uint32_t d = 0; d < g.dims; ++d) {
            std::snprintf(line, sizeof line,
                          "%s%-10s (%5.2f %5.2f %5.2f) %5.0f..%4.0f deg, %u knots", d ? "  " : "",
                          std::string(jointDef(int(g.joint[d])).name).c_str(), g.axis[d].x,
                          g.axis[d].y, g.axis[d].z, glm::degrees(g.lo[d]),
                          glm::degrees(g.lo[d] + g.step[d] * float(g.knots[d] - 1)), g.knots[d]);
            out += line;
        }
        out += "\n";
    }
    return out;
}

void SkinCorrectives::apply(const BoneMotions& motion, std::vector<glm::vec3>& positions,
                            bool mirrored, std::vector<char>* moved) const {
    if (moved)
        moved->assign(positions.size(), 0);
    if (m_vertices.empty() || positions.size() != m_meshVertices)
        return;
    Pending pending;
    begin(motion, mirrored, pending);
    // In chunks, shared with the helper thread (mesh_parallel.h): each vertex is its own.
    constexpr std::size_t kChunks = 4;
    mesh::runChunks(kChunks, [&](std::size_t chunk) { compute(pending, chunk, kChunks); });
    add(pending, positions, moved);
}

void SkinCorrectives::begin(const BoneMotions& motion, bool mirrored, Pending& pending) const {
    pending.m_motion = motion;
    pending.m_mirrored = mirrored;
    pending.m_offset.resize(m_vertices.size());
    pending.m_moves.assign(m_vertices.size(), 0);
    const Rotations rotation = rotationsOf(motion);
    const std::size_t grids = m_grids.size();
    pending.m_node.resize(grids);
    pending.m_weight.resize(grids);
    pending.m_count.resize(grids);
    // A table whose joints are all at their bind rotation adds nothing (its rest value is
    // taken off): a vertex whose tables all are gets exactly 0 and is skipped.
    pending.m_still.assign(grids, 1);
    for (std::size_t g = 0; g < grids; ++g) {
        const Corners at = corners(m_grids[g], rotation);
        pending.m_node[g] = at.node;
        pending.m_weight[g] = at.weight;
        pending.m_count[g] = at.count;
        for (std::uint32_t d = 0; d < m_grids[g].dims; ++d)
            pending.m_still[g] &=
                glm::dot(rotation[m_grids[g].joint[d]], rotation[m_grids[g].joint[d]]) < 1e-12f;
    }
}

void SkinCorrectives::compute(Pending& pending, std::size_t chunk, std::size_t chunks) const {
    if (pending.m_offset.size() != m_vertices.size() || chunks == 0)
        return;
    const std::size_t first = m_vertices.size() * chunk / chunks,
                      last = m_vertices.size() * (chunk + 1) / chunks;
    for (std::size_t i = first; i < last; ++i) {
        const Vertex& v = m_vertices[i];
        bool moves = false;
        for (std::uint32_t r = v.firstRef; r < v.firstRef + v.refs && !moves; ++r)
            moves = !pending.m_still[m_refs[r].grid];
        if (!moves)
            continue;
        glm::vec3 sum = -v.rest;
        for (std::uint32_t r = v.firstRef; r < v.firstRef + v.refs; ++r) {
            const std::uint32_t g = m_refs[r].grid;
            const std::array<std::uint32_t, 8>& node = pending.m_node[g];
            const std::array<float, 8>& weight = pending.m_weight[g];
            const glm::vec3* table = &m_table[m_refs[r].offset];
            for (std::uint32_t k = 0; k < pending.m_count[g]; ++k)
                sum += weight[k] * table[node[k]];
        }
        glm::vec3 d = glm::mat3(pending.m_motion[v.bone]) * sum;
        if (pending.m_mirrored)
            d.x = -d.x;
        pending.m_offset[i] = d;
        pending.m_moves[i] = 1;
    }
}

void SkinCorrectives::add(const Pending& pending, std::vector<glm::vec3>& positions,
                          std::vector<char>* moved) const {
    if (moved)
        moved->assign(positions.size(), 0);
    if (pending.m_offset.size() != m_vertices.size() || positions.size() != m_meshVertices)
        return;
    for (std::size_t i = 0; i < m_vertices.size(); ++i)
        if (pending.m_moves[i]) {
            positions[m_vertices[i].index] += pending.m_offset[i];
            if (moved)
                (*moved)[m_vertices[i].index] = 1;
        }
}

std::vector<std::uint32_t> SkinCorrectives::pack() const {
    std::vector<std::uint32_t> w;
    w.push_back(kMagic);
    w.push_back(kVersion);
    w.push_back(std::uint32_t(m_meshVertices));
    w.push_back(std::uint32_t(m_grids.size()));
    w.push_back(std::uint32_t(m_refs.size()));
    w.push_back(std::uint32_t(m_vertices.size()));
    w.push_back(std::uint32_t(m_table.size()));
    for (const Grid& g : m_grids)
        put(w, g);
    for (const Ref& r : m_refs)
        put(w, r);
    for (const Vertex& v : m_vertices)
        put(w, v);
    for (const glm::vec3& t : m_table)
        put(w, t);
    return w;
}

SkinCorrectives SkinCorrectives::unpack(const std::uint32_t* words, std::size_t count) {
    SkinCorrectives out;
    if (!words || count < 7 || words[0] != kMagic || words[1] != kVersion)
        return out;
    const std::size_t grids = words[3], refs = words[4], vertices = words[5], table = words[6];
    const std::size_t need = 7 + grids * sizeof(Grid) / 4 + refs * sizeof(Ref) / 4 +
                             vertices * sizeof(Vertex) / 4 + table * sizeof(glm::vec3) / 4;
    if (count != need)
        return out;
    std::size_t at = 7;
    auto take = [&](auto& v, std::size_t n) {
        v.resize(n);
        std::memcpy(v.data(), words + at, n * sizeof(v[0]));
        at += n * sizeof(v[0]) / 4;
    };
    take(out.m_grids, grids);
    take(out.m_refs, refs);
    take(out.m_vertices, vertices);
    take(out.m_table, table);
    out.m_meshVertices = words[2];
    // Every index in range, or nothing: a bad packing must not read out of bounds.
    for (const Grid& g : out.m_grids) {
        if (g.dims < 1 || g.dims > 3)
            return {};
        for (std::uint32_t d = 0; d < g.dims; ++d)
            if (g.joint[d] >= std::uint32_t(kJointCount) || jointDef(int(g.joint[d])).parent < 0 ||
                g.knots[d] < 2 || g.knots[d] > 64 || !(g.step[d] > 0.0f))
                return {};
    }
    for (const Ref& r : out.m_refs)
        if (r.grid >= grids || std::size_t(r.offset) + out.m_grids[r.grid].nodes() > table)
            return {};
    for (const Vertex& v : out.m_vertices)
        if (v.index >= out.m_meshVertices || v.bone >= std::uint32_t(kJointCount) ||
            std::size_t(v.firstRef) + v.refs > refs)
            return {};
    return out;
}

std::uint64_t skinFingerprint(const HandMesh& mesh) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    auto add = [&h](const void* data, std::size_t bytes) {
        const unsigned char* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) {
            h ^= p[i];
            h *= 0x100000001b3ull; // FNV-1a
        }
    };
    const std::uint64_t sizes[3] = {mesh.positions.size(), mesh.indices.size(),
                                    mesh.weights.size()};
    add(sizes, sizeof sizes);
    add(mesh.joints.data(), mesh.joints.size() * sizeof(mesh.joints[0]));
    add(mesh.weights.data(), mesh.weights.size() * sizeof(mesh.weights[0]));
    return h;
}

} // namespace hc

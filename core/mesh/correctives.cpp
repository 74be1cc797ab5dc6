#include "correctives.h"

#include "joint_limits.h"
#include "mesh_parallel.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>

namespace hc {
namespace {

constexpr std::uint32_t kMagic = 0x48435343; // "HCSC"
constexpr std::uint32_t kVersion = 2;
// A joint whose rotation varies less than this (radians, standard deviation along an axis)
// over the samples, or less than kMinShare of its widest spread, gets no table axis there: a
// hinge gets one axis, a knuckle two (the twist its two rotations compose to follows them).
constexpr float kMinSpread = 0.03f;
constexpr float kMinShare = 0.25f;
// Knots at most along a table's first, second and third axis.
constexpr std::uint32_t kMaxKnots[3] = {10, 6, 4};

// Eigenvectors of a symmetric 3x3 matrix (cyclic Jacobi), largest eigenvalue first.
void principalAxes(glm::dmat3 a, std::array<glm::vec3, 3>& axis, std::array<double, 3>& value) {
    glm::dmat3 v(1.0);
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if (off < 1e-30)
            break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::abs(a[p][q]) < 1e-300)
                    continue;
                const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
                const double t =
                    (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
                const double c = 1 / std::sqrt(t * t + 1), s = t * c;
                glm::dmat3 r(1.0);
                r[p][p] = c, r[q][q] = c, r[q][p] = s, r[p][q] = -s; // column-major: r[col][row]
                a = glm::transpose(r) * a * r;
                v = v * r;
            }
    }
    std::array<int, 3> order = {0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return a[x][x] > a[y][y]; });
    for (int k = 0; k < 3; ++k) {
        axis[static_cast<std::size_t>(k)] = glm::vec3(glm::normalize(v[order[k]]));
        value[static_cast<std::size_t>(k)] = a[order[k]][order[k]];
    }
}

// Ancestors of a joint, itself first.
std::vector<int> lineage(int joint) {
    std::vector<int> out;
    for (int j = joint; j >= 0; j = jointDef(j).parent)
        out.push_back(j);
    return out;
}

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

std::vector<JointAngles> correctiveSamplePoses(const HandModel& model, std::size_t count,
                                               std::uint32_t seed, double natural) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.15);
    auto range = [&](int dof) {
        const DofRange r = dofRange(dof, model.bendOrder());
        return std::pair(std::isfinite(r.min) ? r.min : -90.0, std::isfinite(r.max) ? r.max : 90.0);
    };
    std::vector<JointAngles> out(count);
    for (JointAngles& a : out) {
        a.fill(0.0);
        if (unit(random) >= natural) {
            // Every rotational DOF at 0 or uniform over its range (x, y, z only translate).
            for (int dof = 0; dof <= kWristYawDof; ++dof) {
                const auto [lo, hi] = range(dof);
                const double keep = unit(random), u = unit(random);
                a[static_cast<std::size_t>(dof)] =
                    keep < 0.35 ? std::clamp(0.0, lo, hi) : lo + (hi - lo) * u;
            }
            continue;
        }
        // A hand shape: each finger curled by one amount (each joint near it), spread a
        // little; the thumb and the wrist anywhere.
        for (Digit d : kDigits) {
            const double curl = unit(random);
            for (int level = 0; level < kBendLevels; ++level) {
                const int dof = bendDof(d, level);
                const auto [lo, hi] = range(dof);
                const double t =
                    d == Digit::Thumb ? unit(random) : std::clamp(curl + noise(random), 0.0, 1.0);
                a[static_cast<std::size_t>(dof)] = lo + (hi - lo) * t;
            }
            const int spread = spreadDof(d);
            const auto [lo, hi] = range(spread);
            const double t = unit(random);
            a[static_cast<std::size_t>(spread)] =
                d == Digit::Thumb ? lo + (hi - lo) * t
                                  : std::clamp(0.0, lo, hi) + 0.5 * (lo + (hi - lo) * t);
        }
        for (int dof : {kWristRollDof, kWristPitchDof, kWristYawDof}) {
            const auto [lo, hi] = range(dof);
            if (unit(random) < 0.5)
                a[static_cast<std::size_t>(dof)] = lo + (hi - lo) * unit(random);
        }
    }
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

SkinCorrectives SkinCorrectives::fit(
    const HandMesh& mesh, const std::vector<BoneMotions>& motions,
    const std::function<void(std::size_t, std::vector<glm::vec3>&)>& displacementOf,
    const FitOptions& options) {
    SkinCorrectives out;
    const std::size_t n = mesh.positions.size(), samples = motions.size();
    if (n == 0 || samples == 0 || mesh.weights.size() != n || mesh.joints.size() != n)
        return out;
    out.m_meshVertices = n;

    // The tables' axes: each movable joint's rotation over the samples, by principal axes.
    std::vector<Rotations> rotations(samples);
    for (std::size_t i = 0; i < samples; ++i)
        rotations[i] = rotationsOf(motions[i]);
    struct Axis {
        std::uint32_t joint;
        glm::vec3 axis;
        float lo, hi;
    };
    std::vector<std::vector<Axis>> axesOf(kJointCount);
    for (int j = 0; j < kJointCount; ++j) {
        if (!jointDef(j).movable || jointDef(j).parent < 0)
            continue;
        glm::dmat3 cov(0.0);
        for (const Rotations& r : rotations)
            cov += glm::outerProduct(glm::dvec3(r[std::size_t(j)]), glm::dvec3(r[std::size_t(j)]));
        cov /= double(samples);
        std::array<glm::vec3, 3> axis;
        std::array<double, 3> value;
        principalAxes(cov, axis, value);
        const double widest = std::sqrt(std::max(value[0], 0.0));
        for (std::size_t d = 0; d < 3; ++d) {
            const double spread = std::sqrt(std::max(value[d], 0.0));
            if (spread < kMinSpread || spread < kMinShare * widest)
                continue;
            Axis x{std::uint32_t(j), axis[d], 0.0f, 0.0f}; // the bind pose (0) always inside
            for (const Rotations& r : rotations) {
                x.lo = std::min(x.lo, glm::dot(r[std::size_t(j)], axis[d]));
                x.hi = std::max(x.hi, glm::dot(r[std::size_t(j)], axis[d]));
            }
            x.lo -= 1e-3f, x.hi += 1e-3f;
            axesOf[std::size_t(j)].push_back(x);
        }
    }
    auto addGrid = [&](const std::vector<Axis>& axes) {
        Grid g{};
        for (const Axis& x : axes) {
            if (g.dims == 3)
                break;
            const std::uint32_t d = g.dims++;
            g.joint[d] = x.joint;
            g.axis[d] = x.axis;
            g.knots[d] =
                std::clamp(std::uint32_t(std::ceil((x.hi - x.lo) / options.knotSpacing)) + 1, 2u,
                           kMaxKnots[d]);
            g.lo[d] = x.lo;
            g.step[d] = (x.hi - x.lo) / float(g.knots[d] - 1);
        }
        out.m_grids.push_back(g);
        return int(out.m_grids.size() - 1);
    };
    std::vector<int> gridOf(kJointCount, -1);
    for (int j = 0; j < kJointCount; ++j)
        if (!axesOf[std::size_t(j)].empty())
            gridOf[std::size_t(j)] = addGrid(axesOf[std::size_t(j)]);
    // Pairs: where the thumb crosses the palm, how its web folds depends on its CMC and MCP
    // together and on the index knuckle (most of what the single tables leave is there).
    struct Pair {
        JointId a, b;
        int grid = -1;
    };
    std::vector<Pair> pairs = {{JointId::ThumbCmc, JointId::ThumbMcp},
                               {JointId::ThumbCmc, JointId::IndexMcp}};
    for (Pair& pr : pairs) {
        std::vector<Axis> axes = axesOf[std::size_t(idx(pr.a))];
        const std::vector<Axis>& second = axesOf[std::size_t(idx(pr.b))];
        if (axes.empty() || second.empty() || !options.pairs)
            continue;
        axes.resize(std::min<std::size_t>(axes.size(), 2));
        axes.push_back(second[0]);
        pr.grid = addGrid(axes);
    }

    // Each blended vertex's tables: the joints between the bones that move it or its
    // neighbours two rings out (the joints on their paths to their common ancestor).
    std::vector<std::vector<std::uint32_t>> around(n);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[i + k], b = mesh.indices[i + (k + 1) % 3];
            if (a < n && b < n)
                around[a].push_back(b), around[b].push_back(a);
        }
    std::vector<std::uint32_t> bonesOf(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
        const std::array<float, kJointCount> w = movingWeights(mesh, v);
        for (int j = 0; j < kJointCount; ++j)
            if (w[static_cast<std::size_t>(j)] > 0)
                bonesOf[v] |= 1u << j;
    }
    std::map<std::vector<int>, std::size_t> groupOf;
    std::vector<std::vector<int>> groupGrids;
    std::vector<std::size_t> vertexGroup(n, SIZE_MAX);
    std::vector<std::uint32_t> dominant(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
        if (!(mesh.weights[v][1] > 0.0f))
            continue; // rigidly skinned: never corrected
        std::uint32_t bones = bonesOf[v];
        for (std::uint32_t u : around[v]) {
            bones |= bonesOf[u];
            for (std::uint32_t x : around[u])
                bones |= bonesOf[x];
        }
        std::vector<std::vector<int>> lines;
        for (int j = 0; j < kJointCount; ++j)
            if (bones & (1u << j))
                lines.push_back(lineage(j));
        if (lines.empty())
            continue;
        // The common ancestor: the first of the first lineage that every lineage holds.
        int common = -1;
        for (int a : lines[0])
            if (std::all_of(lines.begin(), lines.end(), [a](const std::vector<int>& l) {
                    return std::find(l.begin(), l.end(), a) != l.end();
                })) {
                common = a;
                break;
            }
        std::vector<int> grids;
        std::uint32_t between = 0; // the joints on the paths, a bit each
        for (const std::vector<int>& l : lines)
            for (int j : l) {
                if (j == common)
                    break;
                between |= 1u << j;
                if (gridOf[static_cast<std::size_t>(j)] >= 0)
                    grids.push_back(gridOf[static_cast<std::size_t>(j)]);
            }
        for (const Pair& pr : pairs)
            if (pr.grid >= 0 && (between >> idx(pr.a) & 1u) && (between >> idx(pr.b) & 1u))
                grids.push_back(pr.grid);
        std::sort(grids.begin(), grids.end());
        grids.erase(std::unique(grids.begin(), grids.end()), grids.end());
        if (grids.empty())
            continue;
        auto [it, fresh] = groupOf.try_emplace(grids, groupGrids.size());
        if (fresh)
            groupGrids.push_back(grids);
        vertexGroup[v] = it->second;
        // The vertex's own heaviest bone carries its displacement.
        dominant[v] = mesh.joints[v][0];
    }

    // Least squares per group of vertices that share their tables: one normal matrix per
    // group, one right-hand side per vertex.
    const std::size_t groups = groupGrids.size();
    std::vector<std::size_t> size(groups, 0);
    std::vector<std::vector<std::size_t>> offset(groups);
    for (std::size_t g = 0; g < groups; ++g)
        for (int grid : groupGrids[g]) {
            offset[g].push_back(size[g]);
            size[g] += out.m_grids[static_cast<std::size_t>(grid)].nodes();
        }
    std::vector<std::vector<double>> normal(groups);
    for (std::size_t g = 0; g < groups; ++g)
        normal[g].assign(size[g] * size[g], 0.0);
    std::vector<std::vector<double>> rhs(n);
    std::vector<float> furthest(n, 0.0f);
    for (std::size_t v = 0; v < n; ++v)
        if (vertexGroup[v] != SIZE_MAX)
            rhs[v].assign(size[vertexGroup[v]] * 3, 0.0);

    const Rotations bindRotation{};
    std::vector<Corners> rest(out.m_grids.size());
    for (std::size_t g = 0; g < out.m_grids.size(); ++g)
        rest[g] = corners(out.m_grids[g], bindRotation);
    std::vector<glm::vec3> displacement;
    std::vector<std::pair<std::uint32_t, float>> feature;
    std::vector<std::vector<std::pair<std::uint32_t, float>>> gridFeature(out.m_grids.size());
    for (std::size_t i = 0; i < samples; ++i) {
        displacement.assign(n, glm::vec3(0));
        displacementOf(i, displacement);
        if (displacement.size() != n)
            return {};
        // Each table's features: its interpolation weights now minus at the bind pose.
        for (std::size_t g = 0; g < out.m_grids.size(); ++g) {
            const Corners now = corners(out.m_grids[g], rotations[i]);
            std::map<std::uint32_t, float> f;
            for (std::uint32_t k = 0; k < now.count; ++k)
                f[now.node[k]] += now.weight[k];
            for (std::uint32_t k = 0; k < rest[g].count; ++k)
                f[rest[g].node[k]] -= rest[g].weight[k];
            gridFeature[g].assign(f.begin(), f.end());
        }
        for (std::size_t g = 0; g < groups; ++g) {
            feature.clear();
            for (std::size_t k = 0; k < groupGrids[g].size(); ++k)
                for (const auto& [node, value] :
                     gridFeature[static_cast<std::size_t>(groupGrids[g][k])])
                    if (value != 0.0f)
                        feature.push_back({std::uint32_t(offset[g][k] + node), value});
            double* a = normal[g].data();
            for (const auto& [p, x] : feature)
                for (const auto& [q, y] : feature)
                    a[p * size[g] + q] += double(x) * y;
        }
        for (std::size_t v = 0; v < n; ++v) {
            const std::size_t g = vertexGroup[v];
            if (g == SIZE_MAX)
                continue;
            const glm::vec3 local =
                glm::transpose(glm::mat3(motions[i][dominant[v]])) * displacement[v];
            furthest[v] = std::max(furthest[v], glm::length(local));
            double* b = rhs[v].data();
            for (std::size_t k = 0; k < groupGrids[g].size(); ++k)
                for (const auto& [node, value] :
                     gridFeature[static_cast<std::size_t>(groupGrids[g][k])]) {
                    const std::size_t p = offset[g][k] + node;
                    b[3 * p] += double(value) * local.x;
                    b[3 * p + 1] += double(value) * local.y;
                    b[3 * p + 2] += double(value) * local.z;
                }
        }
    }

    // Regularise (toward 0, and neighbouring knots together), then Cholesky per group.
    for (std::size_t g = 0; g < groups; ++g) {
        const std::size_t m = size[g];
        double* a = normal[g].data();
        for (std::size_t p = 0; p < m; ++p)
            a[p * m + p] += options.ridge * double(samples);
        for (std::size_t k = 0; k < groupGrids[g].size(); ++k) {
            const Grid& grid = out.m_grids[static_cast<std::size_t>(groupGrids[g][k])];
            std::uint32_t stride = 1;
            for (std::uint32_t d = 0; d < grid.dims; ++d) {
                for (std::uint32_t node = 0; node < grid.nodes(); ++node) {
                    if ((node / stride) % grid.knots[d] + 1 >= grid.knots[d])
                        continue;
                    const std::size_t p = offset[g][k] + node, q = p + stride;
                    const double s = options.smooth * double(samples);
                    a[p * m + p] += s, a[q * m + q] += s;
                    a[p * m + q] -= s, a[q * m + p] -= s;
                }
                stride *= grid.knots[d];
            }
        }
        // In place: lower triangle L with A = L L^T.
        for (std::size_t j = 0; j < m; ++j) {
            double d = a[j * m + j];
            for (std::size_t k = 0; k < j; ++k)
                d -= a[j * m + k] * a[j * m + k];
            d = std::sqrt(std::max(d, 1e-12));
            a[j * m + j] = d;
            for (std::size_t i = j + 1; i < m; ++i) {
                double s = a[i * m + j];
                for (std::size_t k = 0; k < j; ++k)
                    s -= a[i * m + k] * a[j * m + k];
                a[i * m + j] = s / d;
            }
        }
    }
    for (std::size_t v = 0; v < n; ++v) {
        const std::size_t g = vertexGroup[v];
        if (g == SIZE_MAX || furthest[v] < options.minDisplacement)
            continue;
        const std::size_t m = size[g];
        const double* a = normal[g].data();
        std::vector<double>& b = rhs[v];
        for (int c = 0; c < 3; ++c) {
            for (std::size_t i = 0; i < m; ++i) { // L y = b
                double s = b[3 * i + c];
                for (std::size_t k = 0; k < i; ++k)
                    s -= a[i * m + k] * b[3 * k + c];
                b[3 * i + c] = s / a[i * m + i];
            }
            for (std::size_t i = m; i-- > 0;) { // L^T x = y
                double s = b[3 * i + c];
                for (std::size_t k = i + 1; k < m; ++k)
                    s -= a[k * m + i] * b[3 * k + c];
                b[3 * i + c] = s / a[i * m + i];
            }
        }
        Vertex vx{};
        vx.index = std::uint32_t(v);
        vx.bone = dominant[v];
        vx.firstRef = std::uint32_t(out.m_refs.size());
        vx.refs = std::uint32_t(groupGrids[g].size());
        vx.rest = glm::vec3(0);
        for (std::size_t k = 0; k < groupGrids[g].size(); ++k) {
            const std::uint32_t grid = std::uint32_t(groupGrids[g][k]);
            const std::uint32_t start = std::uint32_t(out.m_table.size());
            out.m_refs.push_back({grid, start});
            for (std::uint32_t node = 0; node < out.m_grids[grid].nodes(); ++node) {
                const std::size_t p = offset[g][k] + node;
                out.m_table.push_back(glm::vec3(b[3 * p], b[3 * p + 1], b[3 * p + 2]));
            }
            for (std::uint32_t c = 0; c < rest[grid].count; ++c)
                vx.rest += rest[grid].weight[c] * out.m_table[start + rest[grid].node[c]];
        }
        out.m_vertices.push_back(vx);
    }
    return out;
}

} // namespace hc

#include "correctives_fit.h"

#include "joint_limits.h"
#include "skin_target.h"
#include "skinning.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace hc {

// SkinCorrectives' friend: it fills the tables the runtime applies.
struct CorrectiveFit {
    using Grid = SkinCorrectives::Grid;
    using Vertex = SkinCorrectives::Vertex;
    using Corners = SkinCorrectives::Corners;
    using Rotations = SkinCorrectives::Rotations;
    static SkinCorrectives
    fit(const HandMesh& mesh, const std::vector<BoneMotions>& motions,
        const std::function<void(std::size_t, std::vector<glm::vec3>&)>& displacementOf,
        const CorrectiveFitOptions& options);
};

namespace {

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

} // namespace

SkinCorrectives
CorrectiveFit::fit(const HandMesh& mesh, const std::vector<BoneMotions>& motions,
                   const std::function<void(std::size_t, std::vector<glm::vec3>&)>& displacementOf,
                   const CorrectiveFitOptions& options) {
    SkinCorrectives out;
    const std::size_t n = mesh.positions.size(), samples = motions.size();
    if (n == 0 || samples == 0 || mesh.weights.size() != n || mesh.joints.size() != n)
        return out;
    out.m_meshVertices = n;

    // The tables' axes: each movable joint's rotation over the samples, by principal axes.
    std::vector<Rotations> rotations(samples);
    for (std::size_t i = 0; i < samples; ++i)
        rotations[i] = SkinCorrectives::rotationsOf(motions[i]);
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
        std::vector<int> grids; // of the joints on the paths
        for (const std::vector<int>& l : lines)
            for (int j : l) {
                if (j == common)
                    break;
                if (gridOf[static_cast<std::size_t>(j)] >= 0)
                    grids.push_back(gridOf[static_cast<std::size_t>(j)]);
            }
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
        rest[g] = SkinCorrectives::corners(out.m_grids[g], bindRotation);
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
            const Corners now = SkinCorrectives::corners(out.m_grids[g], rotations[i]);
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

SkinCorrectives
fitSkinCorrectives(const HandMesh& mesh, const std::vector<BoneMotions>& motions,
                   const std::function<void(std::size_t, std::vector<glm::vec3>&)>& displacementOf,
                   const CorrectiveFitOptions& options) {
    return CorrectiveFit::fit(mesh, motions, displacementOf, options);
}

SkinCorrectives fitCorrectives(const HandModel& model, const HandMesh& mesh,
                               const std::vector<JointAngles>& angles, CorrectiveTarget to,
                               const CorrectiveFitOptions& options) {
    Skinner skinner(model, mesh, SkinningMethod::DualQuaternion, SkinCorrection::Untangle);
    skinner.setCorrectives(nullptr);
    std::vector<BoneMotions> motions;
    std::vector<JointTransforms> poses;
    for (const JointAngles& a : angles) {
        const JointTransforms pose = forwardKinematics(model, a);
        BoneMotions m;
        for (std::size_t j = 0; j < kJointCount; ++j)
            m[j] = pose[j] * skinner.inverseBind()[j];
        poses.push_back(pose);
        motions.push_back(m);
    }
    std::vector<glm::vec3> blended, untangled, normals;
    std::optional<mesh::SkinTargetSolver> target; // set up only when fitted to
    if (to == CorrectiveTarget::SkinTarget)
        target.emplace(model, mesh);
    return fitSkinCorrectives(
        mesh, motions,
        [&](std::size_t i, std::vector<glm::vec3>& d) {
            skinner.skin(poses[i], blended, normals, SkinCorrection::Relax);
            skinner.skin(poses[i], untangled, normals, SkinCorrection::Untangle);
            if (target)
                target->solve(poses[i], untangled);
            for (std::size_t v = 0; v < d.size(); ++v)
                d[v] = untangled[v] - blended[v];
        },
        options);
}

} // namespace hc

// skinfolds: the skin-quality measures (core/mesh/skin_quality.h) of every entry of library seed
// or export files, at every key of an animation, for the shipped skinning and for corrections
// that were tried against its folds and did not remove them (docs/skinning.md, "Why blending
// alone leaves folds"). Built with -DHANDCODE_TOOLS=ON.
//   build/tools/skinfolds [--method NAME] [--each] [--where NAME] db/seed/*.tsv
//   build/tools/skinfolds [--method NAME] --sweep
// --where NAME prints the flipped triangles of the pose NAME (as --each names it): each corner's
// index, bind position and weights.
// --contacts (implies --each) adds to each pose's line the pairs of triangles with a corner in
// the thumb's blend with the palm that pass through other skin (thumbContacts below).
// --random N adds N random poses (hc::correctiveSamplePoses, seed 7, as tools/correctives
// samples them), named "random K".
// --crease-NAME VALUE sets an option of the crease smoother (core/mesh/internal/mesh_crease.h,
// hc::mesh::setCreaseOption: --crease-sweeps 12, --crease-fit 0.05, ...).
// --web NAME prints the web edges of the pose NAME whose dihedral angle changed by more than
// 60 degrees (skin_quality.h, webDihedralChange): bind and posed position, the two triangles'
// areas, bind and posed.
// --sweep moves each rotational DOF alone from the neutral pose, a step at a time, both ways to
// the end of its range (core/hand/joint_limits.h), and prints the first angle at which a
// triangle flips, the flips at the end of the range and the bone most of them belong to: where
// a single joint's blend starts to fold the skin, before any contact between digits.
// Methods:
//   shipped  DQS + the relaxation + the correctives + the untangling of the folds + the
//            crease smoother (hc::Skinner's default)
//   uncreased  shipped without the crease smoother (Skinner::setSmoothsCreases(false))
//   crease   uncreased, then the crease smoother with the --crease-NAME options
//            (core/mesh/internal/mesh_crease.h); also prints its cost per pose (mean and worst
//            of 20 runs each, and how many poses it moved)
//   relaxed  DQS + the relaxation of the blend zones (the default before the untangling)
//   plain    DQS alone;  linear  linear blend + relaxation
//   cor      centre-of-rotation skinning: the blended rotation about each vertex's centre, the
//            centre moved by linear blend (centres: weight-similar triangles, sigma 0.1)
//   smooth   relaxed, then 6 passes: 4 rounds of Laplacian smoothing over the flipped
//            triangles' corners and 2 rings around them
//   laplace  relaxed, then 100 Gauss-Seidel rounds of Laplacian editing (neighbour mean plus
//            the bind Laplacian turned by the vertex's blended rotation) over the thumb's blend
//            zone (thumb CMC + MCP share in 0.02..0.98)
//   pbd      relaxed, then 50 rounds of position-based constraints over every blended vertex:
//            rest edge lengths (stiffness 0.5) and each triangle's orientation (signed area
//            along its reference normal kept >= 0.2 of its rest area)
//   membrane relaxed, then 4 passes over the flipped triangles' corners and 6 rings around
//            them: 300 Gauss-Seidel rounds moving each to the mean of its neighbours by its
//            bind mean value coordinates (a fixed-boundary membrane, Tutte-like)
//   arap     relaxed, then as-rigid-as-possible over every blended vertex (uniform weights, the
//            rigidly skinned vertices fixed): a global step from the blended bone rotations,
//            then 4 rounds of local rotation fits (iterative extraction) and global steps
//            (conjugate gradients)
// Prints the worst of each measure and the flipped triangles by dominant bone over all poses.
#include "correctives.h"
#include "handmesh.h"
#include "joint_limits.h"
#include "kinematics.h"
#include "mesh_crease.h"
#include "motion.h"
#include "profile.h"
#include "sample_poses.h"
#include "seed_entries.h"
#include "skin_quality.h"
#include "skinning.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace {

using Weights = std::array<float, hc::kJointCount>;

struct Shape {
    std::string name;
    hc::PoseVector pose;
    std::optional<hc::JointAngles> angles; // a random pose's (--random), instead of `pose`
};

std::vector<Shape> readShapes(const std::vector<std::string>& files) {
    std::vector<Shape> out;
    for (const hc::tools::NamedPose& p : hc::tools::readNamedPoses(files, "skinfolds"))
        out.push_back({p.name, p.pose, std::nullopt});
    return out;
}

class Experiment {
public:
    Experiment(const hc::HandModel& model, const hc::HandMesh& mesh, std::string method,
               const hc::mesh::CreaseOptions& crease = {})
        : m_crease(model, mesh, crease), m_mesh(mesh), m_method(std::move(method)),
          m_shipped(model, mesh), m_uncreased(model, mesh),
          m_relaxed(model, mesh, hc::SkinningMethod::DualQuaternion, hc::SkinCorrection::Relax),
          m_plain(model, mesh, hc::SkinningMethod::DualQuaternion, hc::SkinCorrection::None),
          m_linear(model, mesh, hc::SkinningMethod::LinearBlend), m_measure(model, mesh),
          m_bind(hc::forwardKinematics(model, hc::JointAngles{})) {
        m_uncreased.setSmoothsCreases(false);
        const std::size_t n = mesh.positions.size(), nt = mesh.indices.size() / 3;
        m_neighbours.resize(n);
        for (std::size_t t = 0; t < nt; ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = mesh.indices[3 * t + k],
                                    b = mesh.indices[3 * t + (k + 1) % 3];
                m_neighbours[a].push_back(b);
                m_neighbours[b].push_back(a);
            }
        for (auto& a : m_neighbours) {
            std::sort(a.begin(), a.end());
            a.erase(std::unique(a.begin(), a.end()), a.end());
        }
        m_weights.resize(n);
        for (std::size_t v = 0; v < n; ++v)
            m_weights[v] = hc::movingWeights(mesh, v);
        if (m_method == "cor")
            computeCentres();
        if (m_method == "laplace")
            prepareLaplace();
        if (m_method == "pbd")
            preparePbd();
        if (m_method == "arap")
            prepareArap();
        if (m_method == "membrane")
            prepareMembrane();
    }

    bool known() const {
        for (const char* m : {"shipped", "uncreased", "crease", "relaxed", "plain", "linear", "cor",
                              "smooth", "laplace", "pbd", "arap", "membrane"})
            if (m_method == m)
                return true;
        return false;
    }

    void skin(const hc::JointTransforms& pose, std::vector<glm::vec3>& p) {
        for (std::size_t j = 0; j < hc::kJointCount; ++j) {
            m_motion[j] = pose[j] * glm::inverse(m_bind[j]);
            m_turn[j] = glm::normalize(glm::quat_cast(glm::mat3(m_motion[j])));
        }
        std::vector<glm::vec3> normals;
        if (m_method == "plain")
            m_plain.skin(pose, p, normals);
        else if (m_method == "linear")
            m_linear.skin(pose, p, normals);
        else if (m_method == "cor")
            skinCor(p);
        else if (m_method == "shipped")
            m_shipped.skin(pose, p, normals);
        else if (m_method == "uncreased" || m_method == "crease")
            m_uncreased.skin(pose, p, normals);
        else
            m_relaxed.skin(pose, p, normals);
        if (m_method == "smooth")
            smoothFolds(pose, p);
        else if (m_method == "laplace")
            laplace(p);
        else if (m_method == "pbd")
            pbd(p);
        else if (m_method == "arap")
            arap(p);
        else if (m_method == "membrane")
            membrane(pose, p);
        else if (m_method == "crease")
            crease(pose, p);
    }

    // The crease smoother's cost over the poses skin() was given (crease only).
    void printCost() const {
        if (m_method != "crease" || m_creaseRuns == 0)
            return;
        std::printf("  crease smoother: %.4f ms mean, %.4f ms worst (%s) per pose; moved %ld "
                    "vertices in %d of %d poses; gave the input back in %d; %zu watched edges\n",
                    m_creaseTotal / m_creaseRuns, m_creaseWorst, m_creaseWorstAt.c_str(),
                    m_creaseMoved, m_creasePoses, m_creaseRuns, m_creaseReverted,
                    m_crease.watchedEdges());
    }
    std::string current; // the name of the pose being skinned (for printCost)

    const hc::SkinMeasure& measure() const { return m_measure; }

private:
    // The blended rotation of vertex v in the pose skin() was last given.
    glm::quat blendedRotation(std::size_t v) const {
        glm::quat sum(0, 0, 0, 0), first(1, 0, 0, 0);
        bool seen = false;
        for (std::size_t j = 0; j < hc::kJointCount; ++j) {
            if (m_weights[v][j] <= 0)
                continue;
            glm::quat q = m_turn[j];
            if (!seen)
                first = q, seen = true;
            if (glm::dot(q, first) < 0)
                q = -q;
            sum = sum + q * m_weights[v][j];
        }
        return glm::normalize(sum);
    }

    // Centre of rotation per blended vertex: the area-weighted mean of the triangles whose
    // weights are similar (Le and Hodgins 2016, sigma 0.1).
    void computeCentres() {
        const std::size_t n = m_mesh.positions.size(), nt = m_mesh.indices.size() / 3;
        std::vector<Weights> wt(nt);
        std::vector<glm::vec3> centre(nt);
        std::vector<float> area(nt);
        std::map<std::pair<int, int>, std::vector<int>> byPair;
        for (std::size_t t = 0; t < nt; ++t) {
            const std::uint32_t* tri = &m_mesh.indices[3 * t];
            for (int c = 0; c < 3; ++c)
                for (std::size_t j = 0; j < hc::kJointCount; ++j)
                    wt[t][j] += m_weights[tri[c]][j] / 3;
            const glm::vec3 a = m_mesh.positions[tri[0]], b = m_mesh.positions[tri[1]],
                            c = m_mesh.positions[tri[2]];
            centre[t] = (a + b + c) / 3.0f;
            area[t] = 0.5f * glm::length(glm::cross(b - a, c - a));
            std::vector<int> js;
            for (int j = 0; j < hc::kJointCount; ++j)
                if (wt[t][static_cast<std::size_t>(j)] > 0)
                    js.push_back(j);
            for (std::size_t x = 0; x < js.size(); ++x)
                for (std::size_t y = x + 1; y < js.size(); ++y)
                    byPair[{js[x], js[y]}].push_back(int(t));
        }
        m_centre.assign(n, glm::vec3(0));
        m_hasCentre.assign(n, 0);
        constexpr float kSigma = 0.1f;
        for (std::size_t v = 0; v < n; ++v) {
            std::vector<int> js;
            for (int j = 0; j < hc::kJointCount; ++j)
                if (m_weights[v][static_cast<std::size_t>(j)] > 0)
                    js.push_back(j);
            if (js.size() < 2)
                continue;
            std::vector<int> candidates;
            for (std::size_t x = 0; x < js.size(); ++x)
                for (std::size_t y = x + 1; y < js.size(); ++y)
                    if (auto it = byPair.find({js[x], js[y]}); it != byPair.end())
                        candidates.insert(candidates.end(), it->second.begin(), it->second.end());
            std::sort(candidates.begin(), candidates.end());
            candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
            glm::dvec3 sum(0);
            double total = 0;
            for (int t : candidates) {
                const Weights& a = m_weights[v];
                const Weights& b = wt[static_cast<std::size_t>(t)];
                double s = 0;
                for (std::size_t x = 0; x < js.size(); ++x)
                    for (std::size_t y = x + 1; y < js.size(); ++y) {
                        const std::size_t j = std::size_t(js[x]), k = std::size_t(js[y]);
                        const float d = a[j] * b[k] - a[k] * b[j];
                        s += a[j] * a[k] * b[j] * b[k] * std::exp(-d * d / (kSigma * kSigma));
                    }
                s *= area[static_cast<std::size_t>(t)];
                sum += glm::dvec3(centre[static_cast<std::size_t>(t)]) * s;
                total += s;
            }
            if (total > 1e-12) {
                m_centre[v] = glm::vec3(sum / total);
                m_hasCentre[v] = 1;
            }
        }
    }

    void skinCor(std::vector<glm::vec3>& p) const {
        const std::size_t n = m_mesh.positions.size();
        p.resize(n);
        for (std::size_t v = 0; v < n; ++v) {
            glm::mat4 linear(0);
            for (std::size_t j = 0; j < hc::kJointCount; ++j)
                if (m_weights[v][j] > 0)
                    linear += m_motion[j] * m_weights[v][j];
            const glm::vec3 x = m_mesh.positions[v];
            if (!m_hasCentre[v]) {
                p[v] = glm::vec3(linear * glm::vec4(x, 1));
                continue;
            }
            const glm::mat3 r = glm::mat3_cast(blendedRotation(v));
            p[v] = r * (x - m_centre[v]) + glm::vec3(linear * glm::vec4(m_centre[v], 1));
        }
    }

    void smoothFolds(const hc::JointTransforms& pose, std::vector<glm::vec3>& p) const {
        std::vector<int> mark(p.size(), -1);
        for (int pass = 0; pass < 6; ++pass) {
            std::vector<std::uint32_t> front;
            for (std::uint32_t t : m_measure.flipped(pose, p))
                for (int c = 0; c < 3; ++c) {
                    const std::uint32_t v = m_mesh.indices[3 * t + c];
                    if (mark[v] != pass)
                        mark[v] = pass, front.push_back(v);
                }
            if (front.empty())
                return;
            std::vector<std::uint32_t> region = front;
            for (int ring = 0; ring < 2; ++ring) {
                std::vector<std::uint32_t> next;
                for (std::uint32_t v : front)
                    for (std::uint32_t u : m_neighbours[v])
                        if (mark[u] != pass)
                            mark[u] = pass, next.push_back(u), region.push_back(u);
                front.swap(next);
            }
            for (int round = 0; round < 4; ++round)
                for (std::uint32_t v : region) {
                    glm::vec3 sum(0);
                    for (std::uint32_t u : m_neighbours[v])
                        sum += p[u];
                    p[v] += 0.5f * (sum / float(m_neighbours[v].size()) - p[v]);
                }
        }
    }

    void prepareLaplace() {
        const int cmc = hc::idx(hc::JointId::ThumbCmc), mcp = hc::idx(hc::JointId::ThumbMcp);
        for (std::size_t v = 0; v < m_mesh.positions.size(); ++v) {
            const float thumb = m_weights[v][std::size_t(cmc)] + m_weights[v][std::size_t(mcp)];
            if (thumb <= 0.02f || thumb >= 0.98f)
                continue;
            glm::vec3 sum(0);
            for (std::uint32_t u : m_neighbours[v])
                sum += m_mesh.positions[u];
            m_zone.push_back(std::uint32_t(v));
            m_delta.push_back(m_mesh.positions[v] - sum / float(m_neighbours[v].size()));
        }
    }

    void laplace(std::vector<glm::vec3>& p) const {
        std::vector<glm::vec3> turned(m_zone.size());
        for (std::size_t k = 0; k < m_zone.size(); ++k)
            turned[k] = glm::mat3_cast(blendedRotation(m_zone[k])) * m_delta[k];
        for (int round = 0; round < 100; ++round)
            for (std::size_t k = 0; k < m_zone.size(); ++k) {
                const std::uint32_t v = m_zone[k];
                glm::vec3 sum(0);
                for (std::uint32_t u : m_neighbours[v])
                    sum += p[u];
                p[v] = sum / float(m_neighbours[v].size()) + turned[k];
            }
    }

    void preparePbd() {
        const std::size_t n = m_mesh.positions.size(), nt = m_mesh.indices.size() / 3;
        m_free.assign(n, 0);
        for (std::size_t v = 0; v < n; ++v)
            m_free[v] = m_mesh.weights[v][1] > 0;
        std::map<std::pair<std::uint32_t, std::uint32_t>, float> edges;
        for (std::size_t t = 0; t < nt; ++t) {
            const std::uint32_t* tri = &m_mesh.indices[3 * t];
            bool any = false;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
                any = any || m_free[a];
                if (m_free[a] || m_free[b])
                    edges[{std::min(a, b), std::max(a, b)}] =
                        glm::length(m_mesh.positions[a] - m_mesh.positions[b]);
            }
            if (!any)
                continue;
            const glm::vec3 normal =
                glm::cross(m_mesh.positions[tri[1]] - m_mesh.positions[tri[0]],
                           m_mesh.positions[tri[2]] - m_mesh.positions[tri[0]]);
            if (glm::length(normal) < 1e-9f)
                continue;
            m_triangles.push_back(std::uint32_t(t));
            m_triangleBone.push_back(hc::dominantBone(m_mesh, t));
            m_restNormal.push_back(glm::normalize(normal));
            m_restArea.push_back(0.5f * glm::length(normal));
        }
        for (const auto& [key, length] : edges) {
            m_edges.push_back({key.first, key.second});
            m_restLength.push_back(length);
        }
    }

    void pbd(std::vector<glm::vec3>& p) const {
        std::vector<glm::vec3> reference(m_triangles.size());
        for (std::size_t i = 0; i < m_triangles.size(); ++i)
            reference[i] = glm::mat3(m_motion[std::size_t(m_triangleBone[i])]) * m_restNormal[i];
        for (int round = 0; round < 50; ++round) {
            for (std::size_t i = 0; i < m_edges.size(); ++i) {
                const auto [a, b] = m_edges[i];
                const glm::vec3 d = p[b] - p[a];
                const float length = glm::length(d);
                const float wa = m_free[a], wb = m_free[b];
                if (length < 1e-6f || wa + wb == 0)
                    continue;
                const glm::vec3 c = d * ((length - m_restLength[i]) / length * 0.5f / (wa + wb));
                p[a] += wa * c;
                p[b] -= wb * c;
            }
            for (std::size_t i = 0; i < m_triangles.size(); ++i) {
                const std::uint32_t* tri = &m_mesh.indices[3 * m_triangles[i]];
                glm::vec3 &a = p[tri[0]], &b = p[tri[1]], &c = p[tri[2]];
                const glm::vec3 n = reference[i];
                const float area = 0.5f * glm::dot(glm::cross(b - a, c - a), n);
                const float target = 0.2f * m_restArea[i];
                if (area >= target)
                    continue;
                // The signed area grows fastest along n x (opposite edge) at each corner.
                const glm::vec3 ga = 0.5f * glm::cross(n, c - b), gb = 0.5f * glm::cross(n, a - c),
                                gc = 0.5f * glm::cross(n, b - a);
                const float fa = m_free[tri[0]], fb = m_free[tri[1]], fc = m_free[tri[2]];
                const float den =
                    fa * glm::dot(ga, ga) + fb * glm::dot(gb, gb) + fc * glm::dot(gc, gc);
                if (den < 1e-12f)
                    continue;
                const float lambda = (target - area) / den;
                a += fa * lambda * ga;
                b += fb * lambda * gb;
                c += fc * lambda * gc;
            }
        }
    }

    void prepareArap() {
        m_slot.assign(m_mesh.positions.size(), -1);
        for (std::size_t v = 0; v < m_mesh.positions.size(); ++v)
            if (m_mesh.weights[v][1] > 0) {
                m_slot[v] = int(m_arapFree.size());
                m_arapFree.push_back(std::uint32_t(v));
            }
    }

    // The rotation nearest A (Mueller et al. 2016, "A robust method to extract the rotational
    // part of deformations"), from q.
    static glm::quat nearestRotation(const glm::mat3& a, glm::quat q) {
        for (int i = 0; i < 20; ++i) {
            const glm::mat3 r = glm::mat3_cast(q);
            const glm::vec3 omega =
                (glm::cross(r[0], a[0]) + glm::cross(r[1], a[1]) + glm::cross(r[2], a[2])) /
                (std::abs(glm::dot(r[0], a[0]) + glm::dot(r[1], a[1]) + glm::dot(r[2], a[2])) +
                 1e-9f);
            const float w = glm::length(omega);
            if (w < 1e-9f)
                break;
            q = glm::normalize(glm::angleAxis(w, omega / w) * q);
        }
        return q;
    }

    void arap(std::vector<glm::vec3>& p) const {
        const std::size_t n = p.size(), f = m_arapFree.size();
        std::vector<glm::quat> rotation(n);
        for (std::size_t v = 0; v < n; ++v)
            rotation[v] = blendedRotation(v);
        std::vector<glm::vec3> x(f), b(f), r(f), d(f), ad(f);
        // The uniform Laplacian over the free vertices; fixed neighbours go to the right side.
        auto apply = [&](const std::vector<glm::vec3>& in, std::vector<glm::vec3>& out) {
            for (std::size_t k = 0; k < f; ++k) {
                const std::uint32_t v = m_arapFree[k];
                glm::vec3 acc = float(m_neighbours[v].size()) * in[k];
                for (std::uint32_t u : m_neighbours[v])
                    if (m_slot[u] >= 0)
                        acc -= in[static_cast<std::size_t>(m_slot[u])];
                out[k] = acc;
            }
        };
        for (int round = 0; round < 5; ++round) {
            if (round > 0)
                for (std::uint32_t v : m_arapFree) {
                    glm::mat3 s(0);
                    for (std::uint32_t u : m_neighbours[v])
                        s += glm::outerProduct(p[v] - p[u],
                                               m_mesh.positions[v] - m_mesh.positions[u]);
                    rotation[v] = nearestRotation(s, rotation[v]);
                }
            for (std::size_t k = 0; k < f; ++k) {
                const std::uint32_t v = m_arapFree[k];
                const glm::mat3 ri = glm::mat3_cast(rotation[v]);
                glm::vec3 rhs(0);
                for (std::uint32_t u : m_neighbours[v]) {
                    rhs += 0.5f * (ri + glm::mat3_cast(rotation[u])) *
                           (m_mesh.positions[v] - m_mesh.positions[u]);
                    if (m_slot[u] < 0)
                        rhs += p[u];
                }
                b[k] = rhs;
                x[k] = p[v];
            }
            apply(x, ad);
            double rr = 0;
            for (std::size_t k = 0; k < f; ++k) {
                r[k] = b[k] - ad[k];
                d[k] = r[k];
                rr += glm::dot(r[k], r[k]);
            }
            for (int it = 0; it < 200 && rr > 1e-6; ++it) {
                apply(d, ad);
                double dad = 0;
                for (std::size_t k = 0; k < f; ++k)
                    dad += glm::dot(d[k], ad[k]);
                const float alpha = float(rr / dad);
                double next = 0;
                for (std::size_t k = 0; k < f; ++k) {
                    x[k] += alpha * d[k];
                    r[k] -= alpha * ad[k];
                    next += glm::dot(r[k], r[k]);
                }
                const float beta = float(next / rr);
                rr = next;
                for (std::size_t k = 0; k < f; ++k)
                    d[k] = r[k] + beta * d[k];
            }
            for (std::size_t k = 0; k < f; ++k)
                p[m_arapFree[k]] = x[k];
        }
    }

    // Mean value coordinates of every vertex over its one-ring in the bind mesh.
    void prepareMembrane() {
        const std::size_t n = m_mesh.positions.size(), nt = m_mesh.indices.size() / 3;
        std::vector<std::map<std::uint32_t, float>> w(n);
        for (std::size_t t = 0; t < nt; ++t)
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t v = m_mesh.indices[3 * t + c],
                                    a = m_mesh.indices[3 * t + (c + 1) % 3],
                                    b = m_mesh.indices[3 * t + (c + 2) % 3];
                const glm::vec3 x = m_mesh.positions[v], ea = m_mesh.positions[a] - x,
                                eb = m_mesh.positions[b] - x;
                const float la = glm::length(ea), lb = glm::length(eb);
                if (la < 1e-6f || lb < 1e-6f)
                    continue;
                const float cosA = std::clamp(glm::dot(ea, eb) / (la * lb), -1.0f, 1.0f);
                const float t2 = std::tan(0.5f * std::acos(cosA));
                w[v][a] += t2 / la;
                w[v][b] += t2 / lb;
            }
        m_mvFirst.push_back(0);
        for (std::size_t v = 0; v < n; ++v) {
            float sum = 0;
            for (const auto& [u, x] : w[v])
                sum += x;
            for (const auto& [u, x] : w[v]) {
                m_mvNeighbour.push_back(u);
                m_mvWeight.push_back(x / sum);
            }
            m_mvFirst.push_back(std::uint32_t(m_mvNeighbour.size()));
        }
    }

    void membrane(const hc::JointTransforms& pose, std::vector<glm::vec3>& p) const {
        std::vector<char> inRegion(p.size(), 0);
        std::vector<std::uint32_t> region;
        for (int pass = 0; pass < 4; ++pass) {
            std::vector<std::uint32_t> front;
            for (std::uint32_t t : m_measure.flipped(pose, p))
                for (int c = 0; c < 3; ++c) {
                    const std::uint32_t v = m_mesh.indices[3 * t + c];
                    if (!inRegion[v])
                        inRegion[v] = 1, front.push_back(v), region.push_back(v);
                }
            if (front.empty())
                return;
            for (int ring = 0; ring < 6; ++ring) {
                std::vector<std::uint32_t> next;
                for (std::uint32_t v : front)
                    for (std::uint32_t u : m_neighbours[v])
                        if (!inRegion[u])
                            inRegion[u] = 1, next.push_back(u), region.push_back(u);
                front.swap(next);
            }
            for (int round = 0; round < 300; ++round)
                for (std::uint32_t v : region) {
                    glm::vec3 sum(0);
                    for (std::uint32_t e = m_mvFirst[v]; e < m_mvFirst[v + 1]; ++e)
                        sum += m_mvWeight[e] * p[m_mvNeighbour[e]];
                    p[v] = sum;
                }
        }
    }

    // Times 20 runs of the smoother on copies of the input and keeps the last result.
    void crease(const hc::JointTransforms& pose, std::vector<glm::vec3>& p) {
        constexpr int kRuns = 20;
        std::vector<glm::vec3> copy;
        std::size_t moved = 0, freed = 0;
        double best = 1e30;
        for (int run = 0; run < kRuns; ++run) {
            copy = p;
            const auto start = std::chrono::steady_clock::now();
            moved = m_crease.apply(pose, copy, &freed);
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
            best = std::min(best, ms);
        }
        p = copy;
        m_creaseTotal += best;
        if (best > m_creaseWorst)
            m_creaseWorst = best, m_creaseWorstAt = current;
        ++m_creaseRuns;
        m_creaseMoved += long(moved);
        m_creasePoses += moved > 0;
        m_creaseReverted += freed > moved;
        lastMoved = moved, lastFreed = freed;
    }

public:
    std::size_t lastMoved = 0, lastFreed = 0; // the crease smoother's, in the last pose

private:
    hc::mesh::CreaseSmoother m_crease;
    double m_creaseTotal = 0, m_creaseWorst = 0;
    std::string m_creaseWorstAt;
    int m_creaseRuns = 0, m_creasePoses = 0, m_creaseReverted = 0;
    long m_creaseMoved = 0;

    std::vector<std::uint32_t> m_mvFirst, m_mvNeighbour;
    std::vector<float> m_mvWeight;

    const hc::HandMesh& m_mesh;
    std::string m_method;
    hc::Skinner m_shipped, m_uncreased, m_relaxed, m_plain, m_linear;
    hc::SkinMeasure m_measure;
    hc::JointTransforms m_bind;
    std::array<glm::mat4, hc::kJointCount> m_motion{}; ///< bind -> pose, set by skin()
    std::array<glm::quat, hc::kJointCount> m_turn{};   ///< their rotations
    std::vector<std::vector<std::uint32_t>> m_neighbours;
    std::vector<Weights> m_weights;
    std::vector<glm::vec3> m_centre;
    std::vector<char> m_hasCentre;
    std::vector<std::uint32_t> m_zone;
    std::vector<glm::vec3> m_delta;
    std::vector<char> m_free;
    std::vector<std::array<std::uint32_t, 2>> m_edges;
    std::vector<float> m_restLength;
    std::vector<std::uint32_t> m_triangles;
    std::vector<int> m_triangleBone;
    std::vector<glm::vec3> m_restNormal;
    std::vector<float> m_restArea;
    std::vector<std::uint32_t> m_arapFree;
    std::vector<int> m_slot;
};

float area(const std::vector<glm::vec3>& p, const hc::HandMesh& mesh, std::uint32_t t) {
    const std::uint32_t* i = &mesh.indices[3 * t];
    return 0.5f * glm::length(glm::cross(p[i[1]] - p[i[0]], p[i[2]] - p[i[0]]));
}

void printWebCreases(const hc::HandMesh& mesh, const std::vector<hc::SkinMeasure::WebEdge>& edges,
                     const std::vector<glm::vec3>& posed) {
    std::printf("%zu web edges changed by more than 60 deg\n", edges.size());
    for (const hc::SkinMeasure::WebEdge& e : edges) {
        const glm::vec3 x = mesh.positions[e.a];
        const glm::vec3 y = posed[e.a];
        std::printf("edge v%u-v%u at (%.1f %.1f %.1f), posed (%.1f %.1f %.1f): %.1f -> %.1f deg; "
                    "areas %.2f/%.2f -> %.2f/%.2f mm2; length %.2f -> %.2f mm\n",
                    e.a, e.b, double(x.x), double(x.y), double(x.z), double(y.x), double(y.y),
                    double(y.z), double(e.rest), double(e.now),
                    double(area(mesh.positions, mesh, e.left)),
                    double(area(mesh.positions, mesh, e.right)), double(area(posed, mesh, e.left)),
                    double(area(posed, mesh, e.right)),
                    double(glm::length(mesh.positions[e.a] - mesh.positions[e.b])),
                    double(glm::length(posed[e.a] - posed[e.b])));
    }
}

// Whether the segment o..e crosses triangle abc (Moller-Trumbore, the ends excluded).
bool segmentCrosses(glm::vec3 o, glm::vec3 e, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 d = e - o, e1 = b - a, e2 = c - a, h = glm::cross(d, e2);
    const float det = glm::dot(e1, h);
    if (std::abs(det) < 1e-12f)
        return false;
    const glm::vec3 s = o - a, q = glm::cross(s, e1);
    const float u = glm::dot(s, h) / det, v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
    return u >= 0 && v >= 0 && u + v <= 1 && t > 0 && t < 1;
}

// Pairs of triangles (sharing no corner) that pass through each other in `p`, with a corner in
// the thumb's blend with the palm (thumb CMC + MCP share strictly between 0 and 1): skin the
// thumb presses through skin, which no smoothing of the blend zone alone can lay flat. A
// uniform grid of 3 mm cells finds the candidates.
int thumbContacts(const hc::HandMesh& mesh, const std::vector<glm::vec3>& p) {
    const std::size_t nt = mesh.indices.size() / 3;
    std::vector<char> zone(mesh.positions.size());
    for (std::size_t v = 0; v < zone.size(); ++v) {
        const Weights w = hc::movingWeights(mesh, v);
        const float thumb = w[std::size_t(hc::idx(hc::JointId::ThumbCmc))] +
                            w[std::size_t(hc::idx(hc::JointId::ThumbMcp))];
        zone[v] = thumb > 0 && thumb < 1;
    }
    constexpr float kCell = 3.0f;
    auto cellOf = [](float x) { return int(std::floor(x / kCell)); };
    std::map<std::array<int, 3>, std::vector<std::uint32_t>> grid;
    for (std::uint32_t t = 0; t < nt; ++t) {
        const std::uint32_t* i = &mesh.indices[3 * t];
        const glm::vec3 lo = glm::min(p[i[0]], glm::min(p[i[1]], p[i[2]]));
        const glm::vec3 hi = glm::max(p[i[0]], glm::max(p[i[1]], p[i[2]]));
        for (int x = cellOf(lo.x); x <= cellOf(hi.x); ++x)
            for (int y = cellOf(lo.y); y <= cellOf(hi.y); ++y)
                for (int z = cellOf(lo.z); z <= cellOf(hi.z); ++z)
                    grid[{x, y, z}].push_back(t);
    }
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    int count = 0;
    for (const auto& [cell, list] : grid)
        for (std::size_t x = 0; x < list.size(); ++x)
            for (std::size_t y = x + 1; y < list.size(); ++y) {
                const std::uint32_t ta = std::min(list[x], list[y]),
                                    tb = std::max(list[x], list[y]);
                const std::uint32_t *a = &mesh.indices[3 * ta], *b = &mesh.indices[3 * tb];
                bool near = false, shared = false;
                for (int i = 0; i < 3; ++i) {
                    near = near || zone[a[i]] || zone[b[i]];
                    for (int j = 0; j < 3; ++j)
                        shared = shared || a[i] == b[j];
                }
                if (!near || shared || !seen.insert({ta, tb}).second)
                    continue;
                bool hit = false;
                for (int e = 0; e < 3 && !hit; ++e)
                    hit = segmentCrosses(p[a[e]], p[a[(e + 1) % 3]], p[b[0]], p[b[1]], p[b[2]]) ||
                          segmentCrosses(p[b[e]], p[b[(e + 1) % 3]], p[a[0]], p[a[1]], p[a[2]]);
                count += hit;
            }
    return count;
}

int usage() {
    std::fprintf(
        stderr,
        "usage: skinfolds [--method "
        "shipped|uncreased|crease|relaxed|plain|linear|cor|smooth|laplace|pbd|arap|membrane] "
        "[--crease-NAME VALUE] [--random N] [--each] [--contacts] [--where NAME] [--web NAME] "
        "FILE.tsv... "
        "| --sweep\n");
    return 2;
}

// One DOF at a time from the neutral pose (see --sweep above).
void sweep(const hc::HandModel& model, Experiment& experiment) {
    const hc::Profile& profile = hc::paperProfile();
    std::vector<glm::vec3> positions;
    std::printf("%-3s %-28s %-12s %-18s %s\n", "dof", "joint", "range", "first flip",
                "flips at the end (mostly)");
    for (int dof = 0; dof < 23; ++dof) { // a..w: the rotations; x, y, z only translate
        const hc::DofRange range = hc::dofRange(dof, model.bendOrder());
        const double step = profile.step[static_cast<std::size_t>(dof)];
        for (int sign : {1, -1}) {
            const double end = sign > 0 ? range.max : range.min;
            if (!std::isfinite(end))
                continue;
            const int steps = int(std::floor(std::abs(end) / step + 1e-9));
            if (steps == 0)
                continue;
            double first = 0;
            hc::SkinQuality last;
            for (int k = 1; k <= steps; ++k) {
                hc::PoseVector pose{};
                pose[static_cast<std::size_t>(dof)] = sign * k;
                const hc::JointTransforms fk =
                    hc::forwardKinematics(model, hc::toAngles(pose, profile));
                experiment.skin(fk, positions);
                last = experiment.measure().measure(fk, positions);
                if (last.flippedTriangles > 0 && first == 0)
                    first = sign * k * step;
            }
            const auto most =
                std::max_element(last.flippedByBone.begin(), last.flippedByBone.end());
            const char letter[2] = {char((sign > 0 ? 'a' : 'A') + dof), 0};
            char rangeText[32], firstText[32];
            std::snprintf(rangeText, sizeof rangeText, "%.0f..%.0f", range.min, range.max);
            if (first == 0)
                std::snprintf(firstText, sizeof firstText, "none");
            else
                std::snprintf(firstText, sizeof firstText, "%+.0f deg", first);
            std::printf("%-3s %-28s %-12s %-18s %d at %+.0f deg", letter,
                        std::string(range.joint).c_str(), rangeText, firstText,
                        last.flippedTriangles, sign * steps * step);
            if (last.flippedTriangles > 0)
                std::printf(
                    " (%s %d)",
                    std::string(hc::jointDef(int(most - last.flippedByBone.begin())).name).c_str(),
                    *most);
            std::printf("\n");
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    std::string method = "shipped", where, webOf;
    hc::mesh::CreaseOptions crease;
    long randoms = 0;
    bool each = false, sweepDofs = false, contacts = false;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--method" && i + 1 < argc)
            method = argv[++i];
        else if (a == "--each")
            each = true;
        else if (a == "--contacts")
            contacts = each = true;
        else if (a == "--sweep")
            sweepDofs = true;
        else if (a == "--where" && i + 1 < argc)
            where = argv[++i];
        else if (a == "--web" && i + 1 < argc)
            webOf = argv[++i];
        else if (a == "--random" && i + 1 < argc)
            randoms = std::max(0L, std::strtol(argv[++i], nullptr, 10));
        else if (a.rfind("--crease-", 0) == 0 && i + 1 < argc) {
            if (!hc::mesh::setCreaseOption(crease, a.substr(9), std::strtof(argv[++i], nullptr)))
                return usage();
        } else if (!a.empty() && a[0] == '-')
            return usage();
        else
            files.push_back(a);
    }
    std::vector<Shape> shapes = readShapes(files);
    const hc::HandModel model = hc::HandModel::standard();
    for (const hc::JointAngles& a : hc::correctiveSamplePoses(model, std::size_t(randoms), 7))
        shapes.push_back({"random " + std::to_string(shapes.size()), {}, a});
    if (shapes.empty() && !sweepDofs)
        return usage();
    const hc::HandMesh mesh = hc::buildHandMesh(model);
    Experiment experiment(model, mesh, method, crease);
    if (!experiment.known())
        return usage();
    if (sweepDofs) {
        sweep(model, experiment);
        return 0;
    }

    hc::SkinQuality worst;
    std::string flippedAt, stretchAt, webAt, wristAt, radiusAt, besideAt;
    long total = 0, againstTotal = 0;
    int againstWorst = 0;
    std::string againstAt;
    std::array<long, hc::kJointCount> byBone{};
    std::vector<glm::vec3> positions;
    for (const Shape& s : shapes) {
        const hc::JointTransforms pose = hc::forwardKinematics(
            model, s.angles ? *s.angles : hc::toAngles(s.pose, hc::paperProfile()));
        experiment.current = s.name;
        experiment.skin(pose, positions);
        const hc::SkinQuality q = experiment.measure().measure(pose, positions);
        total += q.flippedTriangles;
        againstTotal += q.flippedAgainstBlend;
        if (q.flippedAgainstBlend > againstWorst)
            againstWorst = q.flippedAgainstBlend, againstAt = s.name;
        if (s.name == where)
            for (std::uint32_t t : experiment.measure().flipped(pose, positions)) {
                std::printf("triangle %u:", t);
                for (int c = 0; c < 3; ++c) {
                    const std::uint32_t v = mesh.indices[3 * t + c];
                    const glm::vec3 x = mesh.positions[v];
                    std::printf("  v%u (%.1f %.1f %.1f)", v, double(x.x), double(x.y), double(x.z));
                    for (int k = 0; k < hc::kMaxInfluences; ++k)
                        if (mesh.weights[v][k] > 0)
                            std::printf(" %s %.2f",
                                        std::string(hc::jointDef(mesh.joints[v][k]).name).c_str(),
                                        double(mesh.weights[v][k]));
                }
                std::printf("\n");
            }
        if (s.name == webOf)
            printWebCreases(mesh, experiment.measure().webCreases(positions, 60.0f), positions);
        for (std::size_t j = 0; j < byBone.size(); ++j)
            byBone[j] += q.flippedByBone[j];
        if (q.flippedTriangles > worst.flippedTriangles || flippedAt.empty())
            worst.flippedTriangles = q.flippedTriangles, flippedAt = s.name;
        if (q.edgeStretch > worst.edgeStretch)
            worst.edgeStretch = q.edgeStretch, stretchAt = s.name;
        if (q.webDihedralChange > worst.webDihedralChange)
            worst.webDihedralChange = q.webDihedralChange, webAt = s.name;
        if (q.thumbWristDihedralChange > worst.thumbWristDihedralChange)
            worst.thumbWristDihedralChange = q.thumbWristDihedralChange, wristAt = s.name;
        if (q.segmentRadiusChange > worst.segmentRadiusChange)
            worst.segmentRadiusChange = q.segmentRadiusChange,
            radiusAt =
                s.name + ", " +
                (q.worstSegmentJoint >= 0 ? std::string(hc::jointDef(q.worstSegmentJoint).name)
                                          : std::string("?"));
        if (q.radiusChangeBesideThenar > worst.radiusChangeBesideThenar)
            worst.radiusChangeBesideThenar = q.radiusChangeBesideThenar, besideAt = s.name;
        const int touching = contacts ? thumbContacts(mesh, positions) : 0;
        if (each && method == "crease")
            std::printf("%-30s flipped %4d  stretch %.2f  web %5.1f  radius %4.1f %%  crease "
                        "moved %zu of %zu",
                        s.name.c_str(), q.flippedTriangles, double(q.edgeStretch),
                        double(q.webDihedralChange), 100.0 * double(q.segmentRadiusChange),
                        experiment.lastMoved, experiment.lastFreed);
        else if (each)
            std::printf("%-30s flipped %4d  stretch %.2f  web %5.1f  radius %4.1f %%",
                        s.name.c_str(), q.flippedTriangles, double(q.edgeStretch),
                        double(q.webDihedralChange), 100.0 * double(q.segmentRadiusChange));
        if (each && contacts)
            std::printf("  thumb contacts %d", touching);
        if (each)
            std::printf("\n");
    }
    std::printf("%s over %zu poses:\n  flipped triangles   %d (%s), %ld in all\n"
                "  edge stretch        %.2f (%s)\n  web dihedral change %.1f deg (%s)\n"
                "  at the wrist        %.1f deg (%s)\n"
                "  segment radius      %.1f %% (%s)\n  beside the thenar   %.1f %% (%s)\n"
                "  flipped by dominant bone:",
                method.c_str(), shapes.size(), worst.flippedTriangles, flippedAt.c_str(), total,
                double(worst.edgeStretch), stretchAt.c_str(), double(worst.webDihedralChange),
                webAt.c_str(), double(worst.thumbWristDihedralChange), wristAt.c_str(),
                100.0 * double(worst.segmentRadiusChange), radiusAt.c_str(),
                100.0 * double(worst.radiusChangeBesideThenar), besideAt.c_str());
    for (std::size_t j = 0; j < byBone.size(); ++j)
        if (byBone[j] > 0)
            std::printf(" %s %ld", std::string(hc::jointDef(int(j)).name).c_str(), byBone[j]);
    std::printf("\n  flipped against the corners' blended rotations: %d (%s), %ld in all\n",
                againstWorst, againstAt.c_str(), againstTotal);
    experiment.printCost();
    return 0;
}

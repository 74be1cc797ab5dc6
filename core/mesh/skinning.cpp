#include "skinning.h"

#include "mesh_crease.h"
#include "mesh_dq_blend.h"
#include "mesh_parallel.h"
#include "mesh_untangle.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

namespace hc {
namespace {

using mesh::untangling::kFloor;

// The relaxation (docs/skinning.md, "Relaxing the blend zones"): the vertices whose weights
// differ from a neighbour's by more than kRelaxWeightStep (L1, a fixed finger CMC counted as
// the wrist it moves with; over a third of the mesh) are moved kRelaxStep of the way to their
// neighbours' mean, kRelaxRounds times in place, and get back their rest detail turned by their
// own skinning rotation. A rigidly moved zone comes out as plain skinning gives it (to float
// rounding); where neighbours move apart or together (the palm side of a bent knuckle, the web)
// the mesh evens out: the worst edge stretch over the shipped poses falls from 3.45 to 2.62,
// and D's fin beside the index knuckle (0.05 thumb weight next to none) rounds off.
constexpr float kRelaxWeightStep = 0.1f;
constexpr int kRelaxRounds = 3;
constexpr float kRelaxStep = 0.5f;

// The independent loops are cut into this many chunks for the helper thread (mesh_parallel.h):
// a few per thread, so that one slow to start leaves the other less to wait for.
constexpr std::size_t kDetectChunks = 4;
// While the blend is relaxed: the correctives' displacements in this many chunks, and the
// search among the triangles neither moves in this many.
constexpr std::size_t kDisplaceChunks = 4;
constexpr std::size_t kEarlyChunks = 2;

} // namespace

Skinner::Skinner(const HandModel& model, const HandMesh& mesh, SkinningMethod method,
                 SkinCorrection correction)
    : m_mesh(&mesh), m_method(method), m_correction(correction),
      m_mirrored(model.handedness() == Handedness::Left) {
    const JointTransforms bind = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < bind.size(); ++j)
        m_inverseBind[j] = glm::inverse(bind[j]);
    const std::size_t n = mesh.positions.size();
    m_slot.assign(n, -1);
    if (correction == SkinCorrection::None || mesh.weights.size() != n || mesh.joints.size() != n) {
        prepareBlend();
        return;
    }
    // The crease smoother sets itself up from the mesh alone: on the helper thread, while this
    // one prepares the relaxation and the untangling (mesh_parallel.h; half the set-up time).
    const bool crease =
        correction == SkinCorrection::Untangle && method == SkinningMethod::DualQuaternion;
    mesh::runChunks(crease ? 2 : 1, [&](std::size_t chunk) {
        if (chunk == 1)
            m_crease = std::make_shared<const mesh::CreaseSmoother>(model, mesh);
        else
            prepareCorrections();
    });
    prepareBlend();
}

void Skinner::prepareCorrections() {
    const HandMesh& mesh = *m_mesh;
    const std::size_t n = mesh.positions.size();
    std::vector<std::vector<std::uint32_t>> around(n);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[i + k], b = mesh.indices[i + (k + 1) % 3];
            if (a < n && b < n) {
                around[a].push_back(b);
                around[b].push_back(a);
            }
        }
    std::vector<std::array<float, kJointCount>> w(n);
    for (std::size_t v = 0; v < n; ++v)
        w[v] = movingWeights(mesh, v);
    for (std::vector<std::uint32_t>& a : around) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
    }
    // (Fitted to the dual-quaternion blend: linear blend goes without.)
    if (m_method == SkinningMethod::DualQuaternion)
        setCorrectives(defaultSkinCorrectives(mesh));
    m_first.push_back(0);
    for (std::size_t v = 0; v < n; ++v) {
        const std::vector<std::uint32_t>& a = around[v];
        const bool step = std::any_of(a.begin(), a.end(), [&](std::uint32_t u) {
            float d = 0;
            for (std::size_t j = 0; j < kJointCount; ++j)
                d += std::abs(w[v][j] - w[u][j]);
            return d > kRelaxWeightStep;
        });
        if (!step)
            continue;
        m_slot[v] = int(m_relaxed.size());
        m_relaxed.push_back(std::uint32_t(v));
        m_neighbours.insert(m_neighbours.end(), a.begin(), a.end());
        m_first.push_back(std::uint32_t(m_neighbours.size()));
    }
    m_meanStep.resize(m_relaxed.size());
    for (std::size_t k = 0; k < m_relaxed.size(); ++k)
        m_meanStep[k] = kRelaxStep / float(m_first[k + 1] - m_first[k]);
    // The relaxed vertices in connected parts (a part reads and writes none of another's
    // relaxed vertices, so each can be relaxed on its own, in its own order, with the same
    // floats): the largest first (the palm, wrist and thumb: about two thirds), then the others.
    {
        std::vector<int> part(m_relaxed.size(), -1);
        std::vector<std::vector<std::uint32_t>> parts;
        for (std::size_t k0 = 0; k0 < m_relaxed.size(); ++k0) {
            if (part[k0] >= 0)
                continue;
            const int id = int(parts.size());
            parts.emplace_back();
            std::vector<std::uint32_t> stack{std::uint32_t(k0)};
            part[k0] = id;
            while (!stack.empty()) {
                const std::uint32_t k = stack.back();
                stack.pop_back();
                parts.back().push_back(k);
                for (std::uint32_t e = m_first[k]; e < m_first[k + 1]; ++e)
                    if (const int s = m_slot[m_neighbours[e]]; s >= 0 && part[std::size_t(s)] < 0) {
                        part[std::size_t(s)] = id;
                        stack.push_back(std::uint32_t(s));
                    }
            }
            std::sort(parts.back().begin(), parts.back().end()); // (Gauss-Seidel's order)
        }
        std::stable_sort(parts.begin(), parts.end(),
                         [](const auto& a, const auto& b) { return a.size() > b.size(); });
        m_relaxOrder.clear();
        for (const std::vector<std::uint32_t>& q : parts) {
            m_relaxOrder.insert(m_relaxOrder.end(), q.begin(), q.end());
            if (&q == &parts.front())
                m_relaxLargest = q.size();
        }
    }
    // The rest detail: what the same smoothing takes off the bind mesh.
    std::vector<glm::vec3> smoothed = mesh.positions;
    smooth(smoothed, 0, m_relaxOrder.size());
    m_detail.resize(m_relaxed.size());
    for (std::size_t k = 0; k < m_relaxed.size(); ++k)
        m_detail[k] = mesh.positions[m_relaxed[k]] - smoothed[m_relaxed[k]];
    if (m_correction == SkinCorrection::Untangle)
        prepareUntangle(around);
}

void Skinner::prepareBlend() {
    m_lists = std::make_shared<const mesh::BlendLists>(mesh::blendLists(*m_mesh, m_slot));
}

void Skinner::skin(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                   std::vector<glm::vec3>& normals, SkinCorrection upTo,
                   std::size_t* untangled) const {
    const bool relax = upTo != SkinCorrection::None;
    std::vector<glm::vec3> detail; // the relaxed vertices' rest detail, turned
    if (m_method == SkinningMethod::LinearBlend)
        skinLinear(pose, positions, normals, relax ? &detail : nullptr);
    else
        skinDualQuaternion(pose, positions, normals, relax ? &detail : nullptr);
    const bool corrected =
        (upTo == SkinCorrection::Untangle || upTo == SkinCorrection::Corrected) &&
        (m_correction == SkinCorrection::Untangle || m_correction == SkinCorrection::Corrected) &&
        m_correctives != nullptr;
    const bool untangling = upTo == SkinCorrection::Untangle &&
                            m_correction == SkinCorrection::Untangle && !m_watchedCorners.empty();
    SkinCorrectives::Pending pending;
    if (corrected) {
        BoneMotions motion;
        for (std::size_t j = 0; j < kJointCount; ++j)
            motion[j] = pose[j] * m_inverseBind[j];
        if (m_mirrored) {
            // The right hand's motions: S * M * S for the mirror S in x.
            const glm::mat4 s = glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1));
            for (glm::mat4& m : motion)
                m = s * m * s;
        }
        m_correctives->begin(motion, m_mirrored, pending);
    }
    std::optional<UntangleFrame> frame;
    if (untangling)
        frame = untangleFrame(pose);
    // After the correctives only a triangle actually turned over starts an untangling (what
    // they leave near the floor is not a fold); the plain blend starts one under the floor.
    const float trigger = corrected ? 0.0f : kFloor;
    // The relaxation's smaller parts, the correctives' displacements and the search for folds
    // among the triangles whose corners neither the relaxation nor the correctives move need
    // only the blend: the helper thread does them while this one relaxes the largest part
    // (mesh_parallel.h; the same floats whoever runs what).
    const std::size_t early =
        untangling && (!corrected || m_correctives == m_earlyFor) ? m_early : 0;
    const std::size_t relaxChunks = relax && !m_relaxed.empty() ? 2 : 0,
                      displaceChunks = corrected ? kDisplaceChunks : 0,
                      earlyChunks = early ? kEarlyChunks : 0;
    std::vector<std::vector<std::uint32_t>> starts(earlyChunks + (untangling ? kDetectChunks : 0));
    mesh::runChunks(
        relaxChunks + displaceChunks + earlyChunks,
        [&](std::size_t chunk) {
            if (chunk < relaxChunks) {
                // The largest part on this thread, the others on the helper (or after it).
                const std::size_t from = chunk == 0 ? 0 : m_relaxLargest,
                                  to = chunk == 0 ? m_relaxLargest : m_relaxOrder.size();
                smooth(positions, from, to);
                for (std::size_t i = from; i < to; ++i)
                    positions[m_relaxed[m_relaxOrder[i]]] += detail[m_relaxOrder[i]];
                return;
            }
            chunk -= relaxChunks;
            if (chunk < displaceChunks) {
                m_correctives->compute(pending, chunk, displaceChunks);
                return;
            }
            chunk -= displaceChunks;
            findFolds(*frame, positions, trigger, corrected, nullptr, early * chunk / earlyChunks,
                      early * (chunk + 1) / earlyChunks, starts[chunk]);
        },
        /*callerFirst=*/relaxChunks > 0);
    std::vector<char> movedByCorrectives; // only the untangling reads it
    if (corrected)
        m_correctives->add(pending, positions, untangling ? &movedByCorrectives : nullptr);
    std::size_t moved = 0;
    if (untangling) {
        // The rest of the search, in chunks shared with the helper thread; each lists the
        // triangles that start the untangling, and they join in order.
        const std::vector<char>* flags = corrected ? &movedByCorrectives : nullptr;
        // (Where the correctives moved nothing, as in a pose with no joint bent, no triangle
        // needs its corners looked up.)
        if (flags && std::find(flags->begin(), flags->end(), 1) == flags->end())
            flags = nullptr;
        const std::size_t rest = m_watchedCorners.size() - early;
        mesh::runChunks(kDetectChunks, [&](std::size_t chunk) {
            findFolds(*frame, positions, trigger, corrected, flags,
                      early + rest * chunk / kDetectChunks,
                      early + rest * (chunk + 1) / kDetectChunks, starts[earlyChunks + chunk]);
        });
        moved = untangle(*frame, positions, corrected ? &movedByCorrectives : nullptr, starts);
    }
    // Then, after the correctives, the creases they and the untangling leave in the thumb's
    // web are evened out (the skin the correctives are fitted from goes without).
    if (untangling && corrected && m_crease && m_smoothsCreases)
        m_crease->apply(pose, positions);
    if (untangled)
        *untangled = moved;
}

void Skinner::setCorrectives(const SkinCorrectives* correctives) {
    m_correctives = correctives && correctives->meshVertices() == m_mesh->positions.size()
                        ? correctives
                        : nullptr;
}

void Skinner::smooth(std::vector<glm::vec3>& p, std::size_t from, std::size_t to) const {
    for (int round = 0; round < kRelaxRounds; ++round)
        for (std::size_t i = from; i < to; ++i) {
            const std::uint32_t k = m_relaxOrder[i];
            glm::vec3 sum(0);
            for (std::uint32_t e = m_first[k]; e < m_first[k + 1]; ++e)
                sum += p[m_neighbours[e]];
            glm::vec3& q = p[m_relaxed[k]];
            q += sum * m_meanStep[k] - kRelaxStep * q;
        }
}

void Skinner::skinLinear(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                         std::vector<glm::vec3>& normals, std::vector<glm::vec3>* turned) const {
    // Bind -> pose matrices without their constant last row: 12 floats per joint.
    std::array<glm::mat4x3, kJointCount> skinning;
    for (std::size_t j = 0; j < skinning.size(); ++j)
        skinning[j] = glm::mat4x3(pose[j] * m_inverseBind[j]);

    const HandMesh& mesh = *m_mesh;
    const std::size_t n = mesh.positions.size();
    positions.resize(n);
    normals.resize(n);
    const glm::vec3* src = mesh.positions.data();
    const glm::vec3* srcNormal = mesh.normals.data();
    const glm::u16vec4* joints = mesh.joints.data();
    const glm::vec4* weights = mesh.weights.data();
    std::vector<glm::vec3> scratch;
    std::vector<glm::vec3>& detail = turned ? *turned : scratch;
    detail.resize(m_relaxed.size());
    for (std::size_t i = 0; i < n; ++i) {
        const glm::u16vec4 j = joints[i];
        const glm::vec4 w = weights[i];
        glm::mat4x3 m = skinning[j.x] * w.x;
        // Most vertices have one or two influences; skip the empty slots.
        if (w.y != 0.0f)
            m += skinning[j.y] * w.y;
        if (w.z != 0.0f)
            m += skinning[j.z] * w.z;
        if (w.w != 0.0f)
            m += skinning[j.w] * w.w;
        const glm::vec3 p = src[i];
        positions[i] = m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3];
        const glm::vec3 v = srcNormal[i];
        const glm::vec3 nn = m[0] * v.x + m[1] * v.y + m[2] * v.z;
        const float len2 = glm::dot(nn, nn);
        normals[i] = len2 > 1e-20f ? nn * (1.0f / std::sqrt(len2)) : v;
        if (const int s = m_slot[i]; s >= 0) {
            const glm::vec3 d = m_detail[static_cast<std::size_t>(s)];
            detail[static_cast<std::size_t>(s)] = m[0] * d.x + m[1] * d.y + m[2] * d.z;
        }
    }
}

void Skinner::skinDualQuaternion(const JointTransforms& pose, std::vector<glm::vec3>& positions,
                                 std::vector<glm::vec3>& normals,
                                 std::vector<glm::vec3>* turned) const {
    // Bind -> pose motions are rigid (the skeleton's frames are rotations and translations,
    // mirrored hands included), so each is exactly one unit dual quaternion.
    std::array<glm::mat4, kJointCount> bindToPose;
    for (std::size_t j = 0; j < kJointCount; ++j)
        bindToPose[j] = pose[j] * m_inverseBind[j];
    const mesh::PoseMotions motions = mesh::poseMotions(bindToPose);

    const HandMesh& mesh = *m_mesh;
    const std::size_t n = mesh.positions.size();
    positions.resize(n);
    normals.resize(n);
    const glm::vec3* src = mesh.positions.data();
    const glm::vec3* srcNormal = mesh.normals.data();
    std::vector<glm::vec3> scratch;
    std::vector<glm::vec3>& detail = turned ? *turned : scratch;
    detail.resize(m_relaxed.size());
    const mesh::BlendTargets targets{src,
                                     srcNormal,
                                     m_detail.data(),
                                     positions.data(),
                                     normals.data(),
                                     detail.data(),
                                     motions.motion.data(),
                                     motions.hemisphere.data(),
                                     motions.rigid.data()};
    // Each list in halves, shared with the helper thread (mesh_parallel.h).
    mesh::runChunks(2 * kMaxInfluences, [&](std::size_t chunk) {
        const std::size_t count = chunk / 2 + 1;
        const std::vector<mesh::Influenced>& list =
            count == 1 ? m_lists->single : m_lists->blended[count - 2];
        const mesh::Influenced* from = list.data() + list.size() * (chunk % 2) / 2;
        const mesh::Influenced* to = list.data() + list.size() * (chunk % 2 + 1) / 2;
        // (mesh_dq_blend.h: four vertices at a time, the scalar code's floats.)
        if (count == 1)
            mesh::blendSingle(from, to, targets);
        else
            mesh::blendDualQuaternions(int(count), from, to, targets);
    });
}

} // namespace hc

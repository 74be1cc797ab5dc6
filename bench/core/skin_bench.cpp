// Hand mesh generation, loading and CPU skinning (targets: FK + skin of one pose <= 0.5 ms;
// loading the default mesh costs a copy, not a build).

#include "code.h"
#include "mesh_dq_blend.h"
#include "motion.h"
#include "profile.h"
#include "seed_codes.h"
#include "skinning.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

namespace {

hc::JointAngles fist() {
    hc::JointAngles a{};
    for (hc::Digit d : hc::kDigits) {
        if (d == hc::Digit::Thumb)
            continue;
        a[static_cast<std::size_t>(hc::bendDof(d, 0))] = 90;
        a[static_cast<std::size_t>(hc::bendDof(d, 1))] = 100;
        a[static_cast<std::size_t>(hc::bendDof(d, 2))] = 70;
    }
    a[static_cast<std::size_t>(hc::bendDof(hc::Digit::Thumb, 0))] = 30;
    a[static_cast<std::size_t>(hc::bendDof(hc::Digit::Thumb, 1))] = 20;
    a[hc::kWristPitchDof] = 20;
    return a;
}

const hc::HandMesh& sharedMesh() {
    static const hc::HandMesh mesh = hc::buildHandMesh(hc::HandModel::standard());
    return mesh;
}

void BM_GenerateHandMesh(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    for (auto _ : state) {
        hc::HandMesh mesh = hc::generateHandMesh(model);
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    state.counters["vertices"] = double(sharedMesh().positions.size());
}
BENCHMARK(BM_GenerateHandMesh)->Unit(benchmark::kMillisecond)->Iterations(3);

// What a process pays at start-up for the default mesh: the embedded copy, unpacked.
void BM_LoadDefaultHandMesh(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    for (auto _ : state) {
        hc::HandMesh mesh = hc::buildHandMesh(model);
        benchmark::DoNotOptimize(mesh.positions.data());
    }
}
BENCHMARK(BM_LoadDefaultHandMesh)->Unit(benchmark::kMillisecond);

// Setting up a Skinner (inverse bind matrices, the relaxation's and the untangling's tables):
// paid once per view, at start-up. Argument: the correction (2 untangle, 1 relax, 0 none).
void BM_SkinnerSetup(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::SkinCorrection correction = state.range(0) == 2   ? hc::SkinCorrection::Untangle
                                          : state.range(0) == 1 ? hc::SkinCorrection::Relax
                                                                : hc::SkinCorrection::None;
    for (auto _ : state) {
        const hc::Skinner skinner(model, sharedMesh(), hc::SkinningMethod::DualQuaternion,
                                  correction);
        benchmark::DoNotOptimize(&skinner);
    }
}
BENCHMARK(BM_SkinnerSetup)->Arg(2)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The shape the blend folds most (a D whose thumb's metacarpal is pressed flat across the palm,
// which turns its web inside out; not the shipped D), for the untangling's worst case; fixed so
// that figures from different builds compare.
hc::JointAngles letterD() {
    const auto pose = hc::parseCode("a5BcD4i4j7k5m8n8o2p2q4r7s5");
    return pose.ok() ? hc::toAngles(pose.value(), hc::paperProfile()) : hc::JointAngles{};
}

// 3 the correctives, 2 untangle (after them: the default), 1 the relaxation alone, 0 none.
hc::SkinCorrection correctionOf(std::int64_t arg) {
    return arg == 3   ? hc::SkinCorrection::Corrected
           : arg == 2 ? hc::SkinCorrection::Untangle
           : arg == 1 ? hc::SkinCorrection::Relax
                      : hc::SkinCorrection::None;
}

// One pose of the default mesh: FK plus skinning of positions and normals. Arguments: the
// method (0 dual quaternion, 1 linear blend), the correction (correctionOf) and the pose (0 a fist,
// 1 the letter D, 2 the neutral hand, which nothing folds: the untangling only looks).
void BM_FkAndSkinOnePose(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::SkinCorrection correction = correctionOf(state.range(1));
    const hc::Skinner skinner(model, sharedMesh(),
                              state.range(0) == 0 ? hc::SkinningMethod::DualQuaternion
                                                  : hc::SkinningMethod::LinearBlend,
                              correction);
    std::vector<glm::vec3> positions, normals;
    const hc::JointAngles a = state.range(2) == 0   ? fist()
                              : state.range(2) == 1 ? letterD()
                                                    : hc::JointAngles{};
    std::size_t untangled = 0;
    for (auto _ : state) {
        skinner.skin(hc::forwardKinematics(model, a), positions, normals, correction, &untangled);
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    state.counters["vertices"] = double(sharedMesh().positions.size());
    state.counters["relaxed"] = double(skinner.relaxedVertices());
    state.counters["untangled"] = double(untangled);
    state.counters["one_influence"] =
        double(std::count_if(sharedMesh().weights.begin(), sharedMesh().weights.end(),
                             [](const glm::vec4& w) { return w.y == 0.0f; }));
}
BENCHMARK(BM_FkAndSkinOnePose)
    ->Args({0, 3, 0})
    ->Args({0, 3, 1})
    ->Args({0, 3, 2})
    ->Args({0, 2, 0})
    ->Args({0, 2, 1})
    ->Args({0, 2, 2})
    ->Args({0, 1, 2})
    ->Args({0, 1, 0})
    ->Args({0, 1, 1})
    ->Args({0, 0, 0})
    ->Args({1, 1, 0})
    ->Args({1, 0, 0})
    ->Unit(benchmark::kMillisecond);

// Every shipped pose in turn (each entry of db/seed/*.tsv, each key of each animation, as
// tests/core/skin_quality_test.cpp measures them): the mean cost of FK + skinning per pose
// over the library. Argument: the correction (correctionOf). Counters: the poses, and the
// worst single pose in ms (timed once each, outside the loop).
void BM_FkAndSkinEveryShippedPose(benchmark::State& state) {
    const hc::HandModel model = hc::HandModel::standard();
    const hc::SkinCorrection correction = correctionOf(state.range(0));
    const hc::Skinner skinner(model, sharedMesh(), hc::SkinningMethod::DualQuaternion, correction);
    std::vector<hc::JointAngles> poses;
    hc::MotionOptions stored;
    stored.ignoreWhitespace = false;
    for (const std::string& file : hc::test::seedFiles())
        for (const hc::test::SeedEntry& e : hc::test::readSeedEntries(file)) {
            const hc::Result<hc::Motion> m = hc::parseMotion(e.code, stored);
            if (!m.ok())
                continue;
            if (!m->isAnimation())
                poses.push_back(hc::toAngles(m->pose(), hc::paperProfile()));
            else
                for (const hc::Keyframe& k : m->animation().keys())
                    poses.push_back(hc::toAngles(k.pose, hc::paperProfile()));
        }
    if (poses.empty()) {
        state.SkipWithError("no shipped poses");
        return;
    }
    std::vector<glm::vec3> positions, normals;
    for (auto _ : state) {
        for (const hc::JointAngles& a : poses) {
            skinner.skin(hc::forwardKinematics(model, a), positions, normals, correction);
            benchmark::DoNotOptimize(positions.data());
            benchmark::ClobberMemory();
        }
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(poses.size()));
    state.counters["poses"] = double(poses.size());
    state.counters["per_pose_ms"] = benchmark::Counter(
        double(poses.size()) * 1e-3,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
// With --benchmark_repetitions, a "min" row beside the mean and median: this shared machine's
// speed varies by a third within minutes, and the best repetition is the code's cost.
BENCHMARK(BM_FkAndSkinEveryShippedPose)
    ->Arg(2)
    ->Arg(3)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", [](const std::vector<double>& v) {
        return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
    });

// The dual-quaternion skinning's per-vertex loops (core/mesh/internal/mesh_dq_blend.h) over the
// default mesh in the fist, on one thread: the scalar reference against the SSE2 loops (the
// same floats). Arguments: the loops (0 the vertices with one influence, 1 those with 2 to 4,
// every list in turn), then 0 the reference or 1 the SSE2 loops. Counter: ns per vertex.
void BM_DqBlendLoops(benchmark::State& state) {
    using hc::mesh::Influenced;
    const hc::HandModel model = hc::HandModel::standard();
    const hc::HandMesh& mesh = sharedMesh();
    const std::size_t n = mesh.positions.size();
    // The relaxed vertices have a slot, as in the Skinner (a neighbour's moving weights differ
    // by more than 0.1, L1): those also turn their rest detail.
    std::vector<std::vector<std::uint32_t>> around(n);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[i + k], b = mesh.indices[i + (k + 1) % 3];
            around[a].push_back(b);
            around[b].push_back(a);
        }
    std::vector<std::array<float, hc::kJointCount>> moving(n);
    for (std::size_t v = 0; v < n; ++v)
        moving[v] = hc::movingWeights(mesh, v);
    std::vector<int> slot(n, -1);
    std::vector<glm::vec3> restDetail;
    for (std::size_t v = 0; v < n; ++v) {
        const bool relaxed = std::any_of(around[v].begin(), around[v].end(), [&](std::uint32_t u) {
            float d = 0;
            for (std::size_t j = 0; j < hc::kJointCount; ++j)
                d += std::abs(moving[v][j] - moving[u][j]);
            return d > 0.1f;
        });
        if (relaxed) {
            slot[v] = int(restDetail.size());
            restDetail.push_back(0.1f * mesh.normals[v]);
        }
    }
    const hc::mesh::BlendLists sorted = hc::mesh::blendLists(mesh, slot);
    auto listOf = [&](int count) -> const std::vector<Influenced>& {
        return count == 1 ? sorted.single : sorted.blended[std::size_t(count - 2)];
    };
    // The fist's motions as Skinner::skinDualQuaternion tabulates them.
    const hc::JointTransforms bind = hc::forwardKinematics(model, hc::JointAngles{});
    const hc::JointTransforms pose = hc::forwardKinematics(model, fist());
    std::array<glm::mat4, hc::kJointCount> bindToPose;
    for (std::size_t j = 0; j < hc::kJointCount; ++j)
        bindToPose[j] = pose[j] * glm::inverse(bind[j]);
    const hc::mesh::PoseMotions m = hc::mesh::poseMotions(bindToPose);
    std::vector<glm::vec3> positions(n), normals(n), detail(restDetail.size());
    const hc::mesh::BlendTargets t{mesh.positions.data(), mesh.normals.data(), restDetail.data(),
                                   positions.data(),      normals.data(),      detail.data(),
                                   m.motion.data(),       m.hemisphere.data(), m.rigid.data()};
    const bool blended = state.range(0) == 1, simd = state.range(1) == 1;
    std::size_t vertices = 0;
    for (int count = blended ? 2 : 1; count <= (blended ? hc::kMaxInfluences : 1); ++count)
        vertices += listOf(count).size();
    for (auto _ : state) {
        if (!blended) {
            const std::vector<Influenced>& l = listOf(1);
            (simd ? hc::mesh::blendSingle : hc::mesh::blendSingleReference)(l.data(),
                                                                            l.data() + l.size(), t);
        } else
            for (int count = 2; count <= hc::kMaxInfluences; ++count) {
                const std::vector<Influenced>& l = listOf(count);
                (simd ? hc::mesh::blendDualQuaternions : hc::mesh::blendDualQuaternionsReference)(
                    count, l.data(), l.data() + l.size(), t);
            }
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    state.counters["vertices"] = double(vertices);
    state.counters["ns_per_vertex"] =
        benchmark::Counter(double(vertices) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}
BENCHMARK(BM_DqBlendLoops)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1});

} // namespace

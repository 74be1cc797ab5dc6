// The skinning's chunks shared with a helper thread (core/mesh/internal/mesh_parallel.h): every
// chunk runs exactly once, whoever calls, however often and from however many threads, and the
// skin comes out the same float for float.

#include "mesh_parallel.h"
#include "profile.h"
#include "shipped_poses.h"
#include "skinning.h"

#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <thread>
#include <vector>

namespace hc {
namespace {

// Runs `chunks` chunks and checks each ran once.
void expectEachChunkOnce(std::size_t chunks) {
    std::vector<std::atomic<int>> runs(chunks);
    mesh::runChunks(chunks, [&](std::size_t k) { runs[k].fetch_add(1); });
    for (std::size_t k = 0; k < chunks; ++k)
        ASSERT_EQ(runs[k].load(), 1) << "chunk " << k << " of " << chunks;
}

TEST(MeshParallel, RunsEveryChunkExactlyOnce) {
    for (std::size_t chunks : {0, 1, 2, 3, 4, 7, 8, 64, 1000})
        expectEachChunkOnce(chunks);
}

TEST(MeshParallel, ManyCallsInARowNeitherLoseNorRepeatAChunk) {
    // The helper spins between jobs, then sleeps: calls back to back and after pauses both
    // exercise the hand-over.
    for (int call = 0; call < 2000; ++call) {
        expectEachChunkOnce(std::size_t(2 + call % 7));
        if (call % 500 == 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

// With callerFirst, chunk 0 (the skinning's relaxation) is the caller's own, and runs first;
// the others still run exactly once.
TEST(MeshParallel, TheCallersFirstChunkRunsOnTheCaller) {
    const std::thread::id caller = std::this_thread::get_id();
    for (int call = 0; call < 500; ++call) {
        const std::size_t chunks = std::size_t(1 + call % 6);
        std::vector<std::atomic<int>> runs(chunks);
        std::atomic<bool> firstHere{false};
        mesh::runChunks(
            chunks,
            [&](std::size_t k) {
                if (k == 0)
                    firstHere = std::this_thread::get_id() == caller;
                runs[k].fetch_add(1);
            },
            /*callerFirst=*/true);
        ASSERT_TRUE(firstHere.load()) << "call " << call;
        for (std::size_t k = 0; k < chunks; ++k)
            ASSERT_EQ(runs[k].load(), 1) << "chunk " << k << " of " << chunks;
    }
    expectEachChunkOnce(0);
}

TEST(MeshParallel, CallersOnSeveralThreadsEachGetTheirOwnChunks) {
    // One caller has the helper at a time; the others run their chunks themselves.
    std::atomic<int> failures{0};
    std::vector<std::thread> callers;
    for (int t = 0; t < 4; ++t)
        callers.emplace_back([&failures, t] {
            for (int call = 0; call < 300; ++call) {
                const std::size_t chunks = std::size_t(3 + (call + t) % 5);
                std::vector<std::atomic<int>> runs(chunks);
                mesh::runChunks(chunks, [&](std::size_t k) { runs[k].fetch_add(1); });
                for (std::size_t k = 0; k < chunks; ++k)
                    failures += runs[k].load() != 1;
            }
        });
    for (std::thread& c : callers)
        c.join();
    EXPECT_EQ(failures.load(), 0);
}

TEST(MeshParallel, ChunkWritesAreVisibleToTheCallerWhenItReturns) {
    std::vector<std::uint64_t> sums(16, 0);
    for (int call = 0; call < 200; ++call) {
        mesh::runChunks(sums.size(), [&](std::size_t k) {
            std::uint64_t s = 0;
            for (std::uint64_t i = 0; i < 5000; ++i)
                s += i * (k + 1);
            sums[k] = s + std::uint64_t(call);
        });
        for (std::size_t k = 0; k < sums.size(); ++k)
            ASSERT_EQ(sums[k], 12497500ull * (k + 1) + std::uint64_t(call));
    }
}

// Skinners on several threads at once (the helper goes to one of them at a time) give each
// pose the same floats as one Skinner alone.
TEST(MeshParallel, SkinsTheSameOnEveryThread) {
    const HandModel model = HandModel::standard();
    const HandMesh mesh = buildHandMesh(model);
    JointAngles bent{};
    for (int dof = 0; dof < 20; ++dof)
        bent[std::size_t(dof)] = 10.0 + 3.0 * dof;
    const JointTransforms pose = forwardKinematics(model, bent);
    const Skinner reference(model, mesh);
    std::vector<glm::vec3> want, wantNormals;
    reference.skin(pose, want, wantNormals);
    std::atomic<int> differ{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 3; ++t)
        threads.emplace_back([&] {
            const Skinner skinner(model, mesh);
            std::vector<glm::vec3> p, n;
            for (int round = 0; round < 20; ++round) {
                skinner.skin(pose, p, n);
                differ += p != want || n != wantNormals;
            }
        });
    for (std::thread& t : threads)
        t.join();
    EXPECT_EQ(differ.load(), 0);
    std::cout << "helper thread " << (mesh::chunksRunInParallel() ? "on" : "off") << "\n";
}

// The search for folds among the triangles neither the relaxation nor the correctives move
// runs while the blend is relaxed (Skinner::skin). With other correctives than those its
// tables were made for (here an equal copy) it runs after them with the rest: every shipped
// pose comes out the same float for float either way.
TEST(MeshParallel, TheSearchDuringTheRelaxationFindsWhatItWouldAfterIt) {
    const HandModel model = HandModel::standard();
    const HandMesh mesh = buildHandMesh(model);
    const SkinCorrectives* shipped = defaultSkinCorrectives(mesh);
    ASSERT_NE(shipped, nullptr);
    const SkinCorrectives copy = *shipped;
    const Skinner early(model, mesh);
    Skinner late(model, mesh);
    late.setCorrectives(&copy);
    ASSERT_EQ(late.correctives(), &copy);
    std::vector<glm::vec3> a, an, b, bn;
    std::size_t poses = 0, untangled = 0, moved = 0;
    for (const test::Shape& s : test::shippedShapes()) {
        const JointTransforms pose = forwardKinematics(model, toAngles(s.pose, paperProfile()));
        early.skin(pose, a, an, SkinCorrection::Untangle, &moved);
        late.skin(pose, b, bn);
        ASSERT_EQ(a, b) << s.name;
        ASSERT_EQ(an, bn) << s.name;
        ++poses;
        untangled += moved > 0;
    }
    EXPECT_GT(untangled, 10u); // (the untangling did run in some of them)
    std::cout << poses << " poses, " << untangled << " untangled\n";
}

} // namespace
} // namespace hc

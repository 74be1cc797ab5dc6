// The glTF and BVH exports read back: glTF through TinyGLTF's reader (counts, weights, unit and
// sign-continuous quaternions, interpolation modes, the skeleton's pose against forward
// kinematics), BVH through a small parser of its own (docs/interop.md).

#include "export.h"

#include "animation_text.h"
#include "handmesh.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace hc::interop {
namespace {

tinygltf::Model readGlb(const std::string& bytes) {
    tinygltf::Model model;
    tinygltf::TinyGLTF reader;
    std::string err, warn;
    const bool ok = reader.LoadBinaryFromMemory(
        &model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
        static_cast<unsigned>(bytes.size()));
    EXPECT_TRUE(ok) << err;
    EXPECT_EQ(warn, "");
    return model;
}

// The elements of a float accessor, flattened.
std::vector<float> floats(const tinygltf::Model& m, int accessor) {
    const tinygltf::Accessor& a = m.accessors.at(std::size_t(accessor));
    EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    const tinygltf::BufferView& v = m.bufferViews.at(std::size_t(a.bufferView));
    const int n = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    std::vector<float> out(a.count * std::size_t(n));
    std::memcpy(out.data(), m.buffers[0].data.data() + v.byteOffset + a.byteOffset,
                out.size() * sizeof(float));
    return out;
}

Clip clipOf(const std::string& text, const std::string& name = "clip") {
    auto motion = parseMotion(text);
    EXPECT_TRUE(motion) << motion.error().describe();
    return Clip{name, *motion, paperProfile()};
}

ExportInput inputOf(const std::string& text) {
    ExportInput in;
    in.clips.push_back(clipOf(text));
    return in;
}

std::string glb(const ExportInput& in, ExportReport* report = nullptr) {
    auto bytes = glbBytes(in, report);
    EXPECT_TRUE(bytes) << bytes.error().describe();
    return bytes ? *bytes : std::string();
}

// The world transforms of the nodes' own TRS (millimetres).
JointTransforms nodeWorld(const tinygltf::Model& m) {
    JointTransforms world;
    for (int j = 0; j < kJointCount; ++j) {
        const tinygltf::Node& n = m.nodes[std::size_t(j)];
        glm::mat4 local = glm::mat4_cast(glm::quat(float(n.rotation[3]), float(n.rotation[0]),
                                                   float(n.rotation[1]), float(n.rotation[2])));
        local[3] = glm::vec4(float(n.translation[0] * 1000), float(n.translation[1] * 1000),
                             float(n.translation[2] * 1000), 1);
        const int parent = jointDef(j).parent;
        world[std::size_t(j)] = parent < 0 ? local : world[std::size_t(parent)] * local;
    }
    return world;
}

void expectSameWorld(const JointTransforms& got, const JointTransforms& want) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
        EXPECT_LT(glm::length(glm::vec3(got[j][3]) - glm::vec3(want[j][3])), 1e-3f)
            << jointDef(int(j)).name;
        for (int c = 0; c < 3; ++c)
            EXPECT_LT(glm::length(glm::vec3(got[j][c]) - glm::vec3(want[j][c])), 1e-5f)
                << jointDef(int(j)).name;
    }
}

TEST(GltfExport, HoldsTheSkinnedDefaultMeshAndNamedJoints) {
    ExportReport report;
    const tinygltf::Model m = readGlb(glb(inputOf("a4b3c3DhLm4n9o6pq5r9s6T"), &report));
    const HandMesh mesh = buildHandMesh(HandModel::standard());
    ASSERT_EQ(m.nodes.size(), std::size_t(kJointCount + 1));
    EXPECT_EQ(m.nodes[0].name, "forearm");
    EXPECT_EQ(m.nodes[idx(JointId::Wrist)].name, "wrist");
    EXPECT_EQ(m.nodes[idx(JointId::IndexPip)].name, "index_pip");
    EXPECT_EQ(m.nodes[idx(JointId::ThumbTip)].name, "thumb_tip");
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].joints.size(), std::size_t(kJointCount));
    ASSERT_EQ(m.meshes.size(), 1u);
    const tinygltf::Primitive& p = m.meshes[0].primitives[0];
    for (const char* attribute : {"POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"})
        ASSERT_TRUE(p.attributes.count(attribute)) << attribute;
    EXPECT_EQ(m.accessors[std::size_t(p.attributes.at("POSITION"))].count, mesh.positions.size());
    EXPECT_EQ(m.accessors[std::size_t(p.indices)].count, mesh.indices.size());
    EXPECT_EQ(report.vertices, mesh.positions.size());
    EXPECT_LT(report.maxWeightSumError, 1e-5);

    // Weights: four a vertex, non-negative, summing to 1; normals of unit length.
    const std::vector<float> w = floats(m, p.attributes.at("WEIGHTS_0"));
    for (std::size_t v = 0; v < w.size() / 4; ++v) {
        const float sum = w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3];
        ASSERT_NEAR(sum, 1.0f, 1e-6f) << "vertex " << v;
        for (int k = 0; k < 4; ++k)
            ASSERT_GE(w[4 * v + std::size_t(k)], 0.0f);
    }
    const std::vector<float> n = floats(m, p.attributes.at("NORMAL"));
    for (std::size_t v = 0; v < n.size() / 3; ++v)
        ASSERT_NEAR(std::hypot(n[3 * v], n[3 * v + 1], n[3 * v + 2]), 1.0f, 1e-4f);
}

TEST(GltfExport, APoseIsTheSkeletonsPoseAndTheBindIsNeutral) {
    const std::string code = "a4b3c3DhLm4n9o6pq5r9s6Tu2v1x3";
    const tinygltf::Model m = readGlb(glb(inputOf(code)));
    EXPECT_TRUE(m.animations.empty());
    const HandModel model = HandModel::standard();
    expectSameWorld(nodeWorld(m), forwardKinematics(model, *parseCode(code), paperProfile()));
    // Each inverse bind matrix undoes its joint's neutral world transform (in metres).
    const std::vector<float> ibm = floats(m, m.skins[0].inverseBindMatrices);
    const JointTransforms rest = forwardKinematics(model, JointAngles{});
    for (std::size_t j = 0; j < kJointCount; ++j) {
        glm::mat4 inverse;
        std::memcpy(&inverse[0][0], &ibm[16 * j], 16 * sizeof(float));
        glm::mat4 world = rest[j];
        world[3] = glm::vec4(glm::vec3(world[3]) * 0.001f, 1);
        const glm::mat4 product = inverse * world;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                ASSERT_NEAR(product[c][r], c == r ? 1.0f : 0.0f, 1e-5f) << jointDef(int(j)).name;
    }
}

TEST(GltfExport, QuaternionsAreUnitAndSignContinuous) {
    // The wrist rolls through 180° and back: without care, quaternion signs flip on the way.
    const tinygltf::Model m =
        readGlb(glb(inputOf("# fps=30 interpolation=flat\n0: 20:u9 40:U9 60:")));
    ASSERT_EQ(m.animations.size(), 1u);
    int rotations = 0;
    for (const tinygltf::AnimationChannel& c : m.animations[0].channels) {
        if (c.target_path != "rotation")
            continue;
        ++rotations;
        const std::vector<float> q =
            floats(m, m.animations[0].samplers[std::size_t(c.sampler)].output);
        for (std::size_t i = 0; i < q.size() / 4; ++i) {
            ASSERT_NEAR(std::sqrt(q[4 * i] * q[4 * i] + q[4 * i + 1] * q[4 * i + 1] +
                                  q[4 * i + 2] * q[4 * i + 2] + q[4 * i + 3] * q[4 * i + 3]),
                        1.0f, 1e-6f);
            if (i > 0) {
                float dot = 0;
                for (int k = 0; k < 4; ++k)
                    dot += q[4 * i + std::size_t(k)] * q[4 * (i - 1) + std::size_t(k)];
                ASSERT_GE(dot, 0.0f) << "key " << i << " of node " << c.target_node;
            }
        }
    }
    EXPECT_GT(rotations, 0);
}

// The sampler of a node's channel on `path`, or null.
const tinygltf::AnimationSampler* samplerOf(const tinygltf::Animation& a, int node,
                                            const std::string& path) {
    for (const tinygltf::AnimationChannel& c : a.channels)
        if (c.target_node == node && c.target_path == path)
            return &a.samplers[std::size_t(c.sampler)];
    return nullptr;
}

TEST(GltfExport, MapsTheInterpolationModes) {
    const int pip = idx(JointId::IndexPip);
    const int forearm = idx(JointId::Forearm);
    const auto sampler = [&](const std::string& mode, int node, const std::string& path) {
        const tinygltf::Model m =
            readGlb(glb(inputOf("# fps=30 interpolation=" + mode + "\n0: 15:f9x3 30:")));
        const tinygltf::AnimationSampler* s = samplerOf(m.animations.at(0), node, path);
        EXPECT_TRUE(s) << mode << " " << node << " " << path;
        return std::make_pair(s ? s->interpolation : "",
                              s ? m.accessors[std::size_t(s->input)].count : 0);
    };
    using Keys = std::pair<std::string, std::size_t>;
    // Stepped: STEP at the keys.
    EXPECT_EQ(sampler("stepped", pip, "rotation"), Keys("STEP", 3));
    // Linear: LINEAR; a straight slide needs only its keys. A turn is baked at the frame rate
    // (slerp and a lerp of the components part by up to 0.9° inside a 90° turn).
    EXPECT_EQ(sampler("linear", forearm, "translation"), Keys("LINEAR", 3));
    EXPECT_EQ(sampler("linear", pip, "rotation"), Keys("LINEAR", 31));
    // Flat and smooth are eased: baked at the frame rate, as LINEAR keys.
    EXPECT_EQ(sampler("flat", forearm, "translation"), Keys("LINEAR", 31));
    EXPECT_EQ(sampler("flat", pip, "rotation"), Keys("LINEAR", 31));
    EXPECT_EQ(sampler("smooth", pip, "rotation"), Keys("LINEAR", 31));
}

TEST(GltfExport, StillChannelsKeepOnlyTheirKeys) {
    // The index bends in the first half only: its second segment is two keys, the first baked.
    const tinygltf::Model m = readGlb(glb(inputOf("0: 10:f9 20:f9")));
    const tinygltf::AnimationSampler* s =
        samplerOf(m.animations.at(0), idx(JointId::IndexPip), "rotation");
    ASSERT_TRUE(s);
    EXPECT_EQ(m.accessors[std::size_t(s->input)].count, 11u + 1u);
}

TEST(GltfExport, KeysReproduceForwardKinematics) {
    const char* text = "# fps=24 interpolation=flat\n0:a2x3 12:e4f9g9h3u2v2w1Y2 30:";
    const Clip clip = clipOf(text);
    ExportInput in;
    in.clips = {clip};
    in.model.setHandedness(Handedness::Left);
    tinygltf::Model m = readGlb(glb(in));
    ASSERT_EQ(m.animations.size(), 1u);
    // At the keys and at frames between them, the channels played on the nodes give the FK of
    // that time (the thinned segments within kRotationTolerance, docs/interop.md).
    for (double frame : {0.0, 5.0, 12.0, 19.0, 23.0, 30.0}) {
        const double t = frame / 24;
        tinygltf::Model posed = m;
        for (const tinygltf::AnimationChannel& c : m.animations[0].channels) {
            const tinygltf::AnimationSampler& s = m.animations[0].samplers[std::size_t(c.sampler)];
            const std::vector<float> times = floats(m, s.input);
            const std::vector<float> values = floats(m, s.output);
            const std::size_t n = c.target_path == "rotation" ? 4 : 3;
            // As a reader plays it: LINEAR between the keys around t (slerp for rotations).
            std::size_t i = 0;
            while (i + 2 < times.size() && times[i + 1] <= t)
                ++i;
            const double u = std::clamp((t - times[i]) / (times[i + 1] - times[i]), 0.0, 1.0);
            const auto at = [&](std::size_t k, std::size_t c) { return double(values[n * k + c]); };
            std::vector<double> value(n);
            if (n == 4) {
                const glm::dquat q = glm::slerp(
                    glm::dquat(at(i, 3), at(i, 0), at(i, 1), at(i, 2)),
                    glm::dquat(at(i + 1, 3), at(i + 1, 0), at(i + 1, 1), at(i + 1, 2)), u);
                value = {q.x, q.y, q.z, q.w};
            } else {
                for (std::size_t c = 0; c < 3; ++c)
                    value[c] = at(i, c) + u * (at(i + 1, c) - at(i, c));
            }
            (c.target_path == "rotation" ? posed.nodes[std::size_t(c.target_node)].rotation
                                         : posed.nodes[std::size_t(c.target_node)].translation) =
                value;
        }
        expectSameWorld(nodeWorld(posed),
                        forwardKinematics(
                            in.model, clip.motion.animation().sample(frame * 1.0, paperProfile())));
    }
}

TEST(GltfExport, ACategoryIsOneAnimationPerEntry) {
    ExportInput in;
    in.clips = {clipOf("0:a 10:b", "First"), clipOf("g5", "Pose"), clipOf("0: 8:x2 16:", "Slide")};
    ExportReport report;
    const tinygltf::Model m = readGlb(glb(in, &report));
    ASSERT_EQ(m.animations.size(), 3u);
    EXPECT_EQ(m.animations[1].name, "Pose");
    EXPECT_EQ(report.animations, 3);
    // Every animation moves the same channels (the wrist's translation among them), so one
    // played after another leaves nothing of the first behind.
    for (const tinygltf::Animation& a : m.animations) {
        EXPECT_EQ(a.channels.size(), m.animations[0].channels.size());
        EXPECT_TRUE(samplerOf(a, idx(JointId::Forearm), "translation")) << a.name;
    }
    EXPECT_FALSE(bvhText(in));
}

TEST(GltfExport, FollowsTheHandsProportions) {
    ExportInput in = inputOf("0: 10:g5");
    in.model.scale(1.25f);
    const tinygltf::Model m = readGlb(glb(in));
    const float forearm = HandModel::standard().boneLength(idx(JointId::Wrist));
    EXPECT_NEAR(m.nodes[idx(JointId::Wrist)].translation[1], forearm * 1.25 * 0.001, 1e-6);
    EXPECT_NEAR(m.nodes[idx(JointId::IndexPip)].translation[1],
                in.model.boneLength(idx(JointId::IndexPip)) * 0.001, 1e-6);
}

TEST(GltfExport, WritesAGltfWithItsBin) {
    const std::string dir = ::testing::TempDir();
    const std::string path = dir + "/interop_export_test.gltf";
    ASSERT_TRUE(writeExport(inputOf("0: 10:g5"), Format::Gltf, path));
    tinygltf::Model m;
    tinygltf::TinyGLTF reader;
    std::string err, warn;
    ASSERT_TRUE(reader.LoadASCIIFromFile(&m, &err, &warn, path)) << err;
    EXPECT_EQ(m.buffers.at(0).uri, "interop_export_test.bin");
    EXPECT_EQ(m.animations.size(), 1u);
    const Status bad = writeExport(inputOf("g5"), Format::Glb, dir + "/no/such/folder/x.glb");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("no/such/folder/x.glb"), std::string::npos);
}

TEST(Export, RefusesMoreFramesThanItCanHold) {
    // A nine-hour animation at 1000 frames per second: an error naming it, in both formats.
    ExportInput in = inputOf("# fps=30\n0: 1000000:a");
    in.fps = 1000;
    const auto glbFile = glbBytes(in);
    ASSERT_FALSE(glbFile);
    EXPECT_NE(glbFile.error().message.find("'clip' is 33333"), std::string::npos)
        << glbFile.error().message;
    EXPECT_FALSE(bvhText(in));
    // Half an hour at 30 fps fits.
    in = inputOf("# fps=30\n0: 53000:a");
    EXPECT_TRUE(bvhText(in));
}

TEST(GltfExport, AnAnimationThatHoldsStillStillHasChannels) {
    // glTF requires one channel an animation: the root's, held at its keys.
    const tinygltf::Model m = readGlb(glb(inputOf("0: 10:")));
    ASSERT_EQ(m.animations.size(), 1u);
    const tinygltf::AnimationSampler* s =
        samplerOf(m.animations[0], idx(JointId::Forearm), "rotation");
    ASSERT_TRUE(s);
    EXPECT_EQ(m.accessors[std::size_t(s->input)].count, 2u);
}

// --- BVH ---------------------------------------------------------------------------------

struct Bvh {
    std::vector<std::string> joints; ///< ROOT and JOINT names, in order
    int channels = 0;
    int endSites = 0;
    std::size_t frames = 0;
    double frameTime = 0;
    std::vector<std::vector<double>> motion;
};

Bvh parseBvh(const std::string& text) {
    Bvh b;
    std::istringstream in(text);
    std::string word;
    while (in >> word && word != "MOTION") {
        if (word == "ROOT" || word == "JOINT") {
            in >> word;
            b.joints.push_back(word);
        } else if (word == "CHANNELS") {
            int n = 0;
            in >> n;
            b.channels += n;
        } else if (word == "End") {
            ++b.endSites;
        }
    }
    in >> word >> b.frames >> word >> word >> b.frameTime;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::istringstream values(line);
        std::vector<double> row;
        for (double v; values >> v;)
            row.push_back(v);
        b.motion.push_back(row);
    }
    return b;
}

TEST(BvhExport, WritesTheHierarchyAndOneLineAFrame) {
    ExportReport report;
    auto text = bvhText(inputOf("# fps=25 interpolation=flat\n0: 10:g5u2 20:"), &report);
    ASSERT_TRUE(text) << text.error().describe();
    const Bvh b = parseBvh(*text);
    ASSERT_FALSE(b.joints.empty());
    EXPECT_EQ(b.joints[0], "forearm");
    EXPECT_EQ(b.joints.size(), std::size_t(kJointCount - 5)); // the five tips are end sites
    EXPECT_EQ(b.endSites, 5);
    EXPECT_EQ(b.channels, 6 + 3 * (kJointCount - 6));
    EXPECT_EQ(b.frames, 21u);
    EXPECT_EQ(report.frames, 21u);
    EXPECT_NEAR(b.frameTime, 1.0 / 25, 1e-8);
    ASSERT_EQ(b.motion.size(), 21u);
    for (const auto& row : b.motion)
        ASSERT_EQ(row.size(), std::size_t(b.channels));
    // Frame 0 rests: the forearm sits its length below the wrist and nothing turns.
    EXPECT_NEAR(b.motion[0][1], -HandModel::standard().boneLength(idx(JointId::Wrist)), 1e-4);
    for (std::size_t c = 3; c < b.motion[0].size(); ++c)
        EXPECT_NEAR(b.motion[0][c], 0, 1e-5);
    // At frame 10 the forearm rolls 40° about y (its Yrotation, the root's sixth channel).
    EXPECT_NEAR(b.motion[10][5], 40, 1e-3);
}

TEST(BvhExport, RotationOrderIsZxy) {
    const glm::dvec3 angles(0.3, -1.1, 2.0); // x, y, z
    const glm::dmat3 r = glm::dmat3(glm::rotate(glm::dmat4(1), angles.z, {0, 0, 1}) *
                                    glm::rotate(glm::dmat4(1), angles.x, {1, 0, 0}) *
                                    glm::rotate(glm::dmat4(1), angles.y, {0, 1, 0}));
    const glm::dvec3 back = eulerZXY(r);
    EXPECT_NEAR(back.x, angles.x, 1e-12);
    EXPECT_NEAR(back.y, angles.y, 1e-12);
    EXPECT_NEAR(back.z, angles.z, 1e-12);
}

TEST(BvhExport, OffsetsFollowTheBoneLengths) {
    ExportInput in = inputOf("g5");
    in.model.scale(2);
    auto text = bvhText(in);
    ASSERT_TRUE(text);
    // The wrist hangs its forearm's length (200 mm, scaled) above the root.
    char offset[96];
    std::snprintf(offset, sizeof offset, "JOINT wrist\n  {\n    OFFSET 0.000000 %.6f 0.000000",
                  double(in.model.boneLength(idx(JointId::Wrist))));
    EXPECT_DOUBLE_EQ(in.model.boneLength(idx(JointId::Wrist)), 400.0);
    EXPECT_NE(text->find(offset), std::string::npos);
}

} // namespace
} // namespace hc::interop

// Reading rigs: what is recognised by name, what a mapping file adds, and every malformed file
// refused with a message that says what is wrong (never a crash).

#include "asl_builtin.h"
#include "code.h"
#include "test_rig.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace hc::rig::test {
namespace {

Result<RiggedHand> parseHand(const tinygltf::Model& model) {
    const std::vector<std::uint8_t> glb = writeGlb(model);
    auto file = parseRig(glb.data(), glb.size(), "");
    if (!file)
        return file.error();
    return RiggedHand::create(std::move(file.value()));
}

// The refusal's message, or a failure if the rig was accepted.
std::string refusal(const tinygltf::Model& model) {
    auto hand = parseHand(model);
    EXPECT_FALSE(hand.ok());
    return hand.ok() ? std::string() : hand.error().message;
}

tinygltf::Model mixamo() {
    return buildRigModel(Naming::Mixamo, Handedness::Right);
}

int attribute(const tinygltf::Model& m, const char* name) {
    return m.meshes[0].primitives[0].attributes.at(name);
}

// The bytes an accessor's first element starts at.
unsigned char* firstElement(tinygltf::Model& m, int accessor) {
    const tinygltf::Accessor& a = m.accessors[std::size_t(accessor)];
    const tinygltf::BufferView& v = m.bufferViews[std::size_t(a.bufferView)];
    return m.buffers[0].data.data() + v.byteOffset + a.byteOffset;
}

TEST(RigNames, TheCommonSchemesAreRecognised) {
    const auto is = [](const char* name, JointId j, std::optional<Handedness> side) {
        const auto m = recogniseName(name);
        ASSERT_TRUE(m) << name;
        EXPECT_EQ(m->joint, j) << name;
        EXPECT_EQ(m->side, side) << name;
    };
    is("wrist", JointId::Wrist, std::nullopt);
    is("index-finger-phalanx-proximal", JointId::IndexMcp, std::nullopt);
    is("pinky-finger-tip", JointId::PinkyTip, std::nullopt);
    is("thumb-metacarpal", JointId::ThumbCmc, std::nullopt);
    is("INDEX_FINGER_PIP", JointId::IndexPip, std::nullopt); // MediaPipe
    is("THUMB_IP", JointId::ThumbIp, std::nullopt);
    is("mixamorig:RightHandIndex1", JointId::IndexMcp, Handedness::Right);
    is("mixamorig:LeftHandThumb4", JointId::ThumbTip, Handedness::Left);
    is("mixamorig:LeftHand", JointId::Wrist, Handedness::Left);
    is("rightIndexProximal", JointId::IndexMcp, Handedness::Right);
    is("leftLittleDistal", JointId::PinkyDip, Handedness::Left);
    is("rightThumbMetacarpal", JointId::ThumbCmc, Handedness::Right);
    is("middle_01_r", JointId::MiddleMcp, Handedness::Right);
    is("hand.L", JointId::Wrist, Handedness::Left);
    EXPECT_FALSE(recogniseName("mixamorig:RightForeArm"));
    EXPECT_FALSE(recogniseName("Armature"));
    // VRM 0.x: the thumb's Proximal is its CMC.
    EXPECT_EQ(recogniseName("rightThumbProximal", true)->joint, JointId::ThumbCmc);
    EXPECT_EQ(recogniseName("rightThumbIntermediate", true)->joint, JointId::ThumbMcp);
}

TEST(RigNames, OpenXrNamesAreRecognised) {
    EXPECT_EQ(recogniseName("XR_HAND_JOINT_INDEX_PROXIMAL_EXT")->joint, JointId::IndexMcp);
    EXPECT_EQ(recogniseName("XR_HAND_JOINT_WRIST_EXT")->joint, JointId::Wrist);
    EXPECT_EQ(recogniseName("INDEX_PROXIMAL")->joint, JointId::IndexMcp);
    EXPECT_EQ(recogniseName("LITTLE_INTERMEDIATE")->joint, JointId::PinkyPip);
    EXPECT_EQ(recogniseName("THUMB_METACARPAL")->joint, JointId::ThumbCmc);
}

// The WebXR left hand lists its joints in the opposite order to the right: by name it maps
// the same.
TEST(RigNames, WebXrLeftHandInReverseOrderMapsByName) {
    for (Handedness side : {Handedness::Right, Handedness::Left}) {
        const RiggedHand hand = buildRig(Naming::WebXr, side);
        EXPECT_EQ(hand.side(), side);
        const RigFile& f = hand.file();
        EXPECT_EQ(f.nodes[std::size_t(hand.map().at(JointId::IndexPip))].name,
                  "index-finger-phalanx-intermediate");
        EXPECT_EQ(f.nodes[std::size_t(hand.map().at(JointId::ThumbCmc))].name, "thumb-metacarpal");
    }
    std::string why;
    const auto left = webxrHand(Handedness::Left, why), right = webxrHand(Handedness::Right, why);
    ASSERT_TRUE(left && right) << why;
    auto l = RiggedHand::load(*left), r = RiggedHand::load(*right);
    ASSERT_TRUE(l.ok() && r.ok());
    // The files' skins list the joints in opposite orders ...
    EXPECT_EQ(l->file().nodes[std::size_t(l->file().skinJoints.front())].name, "pinky-finger-tip");
    EXPECT_EQ(r->file().nodes[std::size_t(r->file().skinJoints.front())].name, "wrist");
    // ... and every joint of ours is the node of the same name on both.
    for (int j = idx(JointId::Wrist); j < kJointCount; ++j)
        if (l->map().node[std::size_t(j)] >= 0 || r->map().node[std::size_t(j)] >= 0) {
            EXPECT_EQ(l->file().nodes[std::size_t(l->map().node[std::size_t(j)])].name,
                      r->file().nodes[std::size_t(r->map().node[std::size_t(j)])].name);
        }
    EXPECT_EQ(l->rigSide(), Handedness::Left);
    EXPECT_EQ(r->rigSide(), Handedness::Right);
}

TEST(RigMapFile, MapsAnyNames) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handcode-rig-map";
    std::filesystem::create_directories(dir);
    const std::vector<std::uint8_t> glb =
        writeGlb(buildRigModel(Naming::Custom, Handedness::Right));
    std::ofstream(dir / "bones.glb", std::ios::binary)
        .write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
    // Without a mapping the names mean nothing, and the message says which joints are missing.
    auto plain = RiggedHand::load((dir / "bones.glb").string());
    ASSERT_FALSE(plain.ok());
    EXPECT_NE(plain.error().message.find("index_pip"), std::string::npos) << plain.error().message;
    std::string map = "# the custom rig\nmodel = bones.glb\nside = right\n";
    for (int j = idx(JointId::Wrist); j < kJointCount; ++j)
        map += std::string(jointDef(j).name) + " = Bone." + std::to_string(j) + "\n";
    std::ofstream(dir / "bones.handmap") << map;
    auto hand = RiggedHand::load((dir / "bones.handmap").string());
    ASSERT_TRUE(hand.ok()) << hand.error().message;
    const RigPose a(*hand, *builtinAslPose("A"));
    EXPECT_LT(a.straightness(Digit::Index), 0.6f);
    std::filesystem::remove_all(dir);
}

TEST(RigMapFile, ErrorsHaveLineAndColumn) {
    const auto error = [](const char* text) {
        auto m = parseMapFile(text);
        EXPECT_FALSE(m.ok()) << text;
        return m.ok() ? std::string() : m.error().describe();
    };
    EXPECT_EQ(error("model = a.glb\n  knuckle = Bone"),
              "line 2, column 3: unknown joint 'knuckle' (joints are named as in docs/rigs.md: "
              "wrist, thumb_cmc, index_mcp, ...)");
    EXPECT_EQ(error("wrist Bone"), "line 1, column 1: expected 'our_joint = their_node'");
    EXPECT_EQ(error("side = up"), "line 1, column 8: side is 'left' or 'right', not 'up'");
    EXPECT_EQ(error("wrist = A\nwrist = B"), "line 2, column 1: 'wrist' is mapped twice");
    EXPECT_EQ(error("wrist ="), "line 1, column 1: 'wrist' has no value");
    EXPECT_TRUE(parseMapFile("# only a comment\r\n\r\n").ok());
}

TEST(RigRefused, TruncatedFiles) {
    const std::vector<std::uint8_t> glb = writeGlb(mixamo());
    for (std::size_t size : {std::size_t(0), std::size_t(3), std::size_t(12), std::size_t(19),
                             glb.size() / 2, glb.size() - 1}) {
        auto rig = parseRig(glb.data(), size, "");
        ASSERT_FALSE(rig.ok()) << size;
        EXPECT_FALSE(rig.error().message.empty());
    }
    EXPECT_NE(parseRig(glb.data(), glb.size() - 1, "").error().message.find("truncated"),
              std::string::npos);
    // Every cut of the JSON text is refused as well.
    const std::string text = writeGltf(mixamo());
    for (std::size_t size = 1; size < text.size(); size += 53)
        EXPECT_FALSE(parseRig(reinterpret_cast<const std::uint8_t*>(text.data()), size, "").ok())
            << size;
    EXPECT_TRUE(parseRig(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "").ok());
}

TEST(RigRefused, WrongCounts) {
    tinygltf::Model m = mixamo();
    m.accessors[std::size_t(attribute(m, "JOINTS_0"))].count -= 1;
    EXPECT_NE(refusal(m).find("positions but"), std::string::npos) << refusal(m);
    m = mixamo();
    m.accessors[std::size_t(m.skins[0].inverseBindMatrices)].count = 3;
    EXPECT_NE(refusal(m).find("3 matrices for"), std::string::npos) << refusal(m);
    m = mixamo();
    m.accessors[std::size_t(m.meshes[0].primitives[0].indices)].count -= 1;
    EXPECT_NE(refusal(m).find("not whole triangles"), std::string::npos) << refusal(m);
}

TEST(RigRefused, OutOfRangeIndices) {
    tinygltf::Model m = mixamo();
    m.meshes[0].primitives[0].attributes["POSITION"] = 999;
    EXPECT_NE(refusal(m).find("accessor 999 does not exist"), std::string::npos) << refusal(m);
    m = mixamo();
    m.accessors[0].bufferView = 77;
    EXPECT_NE(refusal(m).find("buffer view 77"), std::string::npos) << refusal(m);
    m = mixamo();
    m.bufferViews[0].byteLength = m.buffers[0].data.size() + 1;
    EXPECT_NE(refusal(m).find("past the end of its buffer"), std::string::npos) << refusal(m);
    m = mixamo();
    m.accessors[0].byteOffset = 8;
    EXPECT_NE(refusal(m).find("run past the end of buffer view"), std::string::npos) << refusal(m);
    m = mixamo();
    m.nodes[0].children.push_back(999);
    EXPECT_NE(refusal(m).find("child 999 does not exist"), std::string::npos) << refusal(m);
    m = mixamo();
    m.skins[0].joints[3] = 999;
    EXPECT_NE(refusal(m).find("joint node 999"), std::string::npos) << refusal(m);
    m = mixamo();
    std::uint16_t joint = 200;
    std::memcpy(firstElement(m, attribute(m, "JOINTS_0")), &joint, 2);
    EXPECT_NE(refusal(m).find("names joint 200"), std::string::npos) << refusal(m);
    m = mixamo();
    std::uint32_t index = 99999;
    std::memcpy(firstElement(m, m.meshes[0].primitives[0].indices), &index, 4);
    EXPECT_NE(refusal(m).find("is 99999, past the"), std::string::npos) << refusal(m);
    m = mixamo();
    m.nodes[1].mesh = 5;
    EXPECT_NE(refusal(m).find("mesh 5 does not exist"), std::string::npos) << refusal(m);
}

TEST(RigRefused, CyclicNodeTrees) {
    tinygltf::Model m = mixamo();
    m.nodes.back().children.push_back(0); // the root under one of its descendants
    EXPECT_NE(refusal(m).find("cycle"), std::string::npos) << refusal(m);
    m = mixamo();
    m.nodes[3].children.push_back(3);
    EXPECT_NE(refusal(m).find("not form a tree"), std::string::npos) << refusal(m);
    m = mixamo();
    m.nodes[2].children.push_back(m.nodes[0].children.back()); // two parents
    EXPECT_NE(refusal(m).find("not form a tree"), std::string::npos) << refusal(m);
}

TEST(RigRefused, HugeAccessorsBeforeAllocating) {
    tinygltf::Model m = mixamo();
    m.accessors[std::size_t(attribute(m, "POSITION"))].count = std::size_t(1) << 40;
    EXPECT_NE(refusal(m).find("elements (at most"), std::string::npos) << refusal(m);
    m = mixamo();
    m.accessors[std::size_t(attribute(m, "POSITION"))].count = kMaxAccessorElements;
    EXPECT_NE(refusal(m).find("run past the end"), std::string::npos) << refusal(m);
}

TEST(RigRefused, UnmappableSkinNamesTheMissingJoints) {
    tinygltf::Model m = mixamo();
    for (tinygltf::Node& n : m.nodes)
        if (n.name == "mixamorig:RightHandIndex2" || n.name == "mixamorig:RightHandRing3")
            n.name = "Bone";
    const std::string why = refusal(m);
    EXPECT_NE(why.find("cannot be mapped"), std::string::npos) << why;
    EXPECT_NE(why.find("index_pip, ring_dip"), std::string::npos) << why;
    // A joint that must move but does not deform the skin is no use either.
    m = mixamo();
    m.skins[0].joints.erase(m.skins[0].joints.begin() + 5);
    EXPECT_FALSE(parseHand(m).ok());
}

TEST(RigRefused, HostileText) {
    std::string deep(100000, '[');
    EXPECT_NE(parseRig(reinterpret_cast<const std::uint8_t*>(deep.data()), deep.size(), "")
                  .error()
                  .message.find("nests deeper"),
              std::string::npos);
    for (std::string text : {"{}", "not json", "{\"asset\":{\"version\":\"2.0\"}}", "glTF\x02"})
        EXPECT_FALSE(
            parseRig(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "").ok())
            << text;
    // An external buffer outside the .gltf's folder is never read.
    tinygltf::Model m = mixamo();
    std::string gltf = writeGltf(m);
    const std::size_t uri = gltf.find("data:application/octet-stream;base64,");
    ASSERT_NE(uri, std::string::npos);
    gltf.replace(uri, gltf.find('"', uri) - uri, "../../etc/passwd");
    auto rig = parseRig(reinterpret_cast<const std::uint8_t*>(gltf.data()), gltf.size(), "/tmp");
    ASSERT_FALSE(rig.ok());
    EXPECT_NE(rig.error().message.find("refused"), std::string::npos) << rig.error().message;
}

// A .gltf whose buffer is a file beside it.
TEST(RigFiles, GltfWithAnExternalBuffer) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handcode-rig-gltf";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    tinygltf::Model m = buildRigModel(Naming::Mixamo, Handedness::Left);
    m.buffers[0].uri = "hand.bin";
    tinygltf::TinyGLTF writer;
    ASSERT_TRUE(
        writer.WriteGltfSceneToFile(&m, (dir / "hand.gltf").string(), false, false, true, false));
    ASSERT_TRUE(std::filesystem::exists(dir / "hand.bin"));
    auto hand = RiggedHand::load((dir / "hand.gltf").string());
    ASSERT_TRUE(hand.ok()) << hand.error().message;
    EXPECT_EQ(hand->side(), Handedness::Left);
    // Without the buffer the file is refused, naming the file.
    std::filesystem::remove(dir / "hand.bin");
    auto missing = RiggedHand::load((dir / "hand.gltf").string());
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message.rfind("hand.gltf: ", 0), 0u) << missing.error().message;
    std::filesystem::remove_all(dir);
}

TEST(RigRefused, FilesOverTheSizeLimitAreNotRead) {
    const auto path = std::filesystem::temp_directory_path() / "handcode-rig-huge.glb";
    std::ofstream(path).put('g');
    std::filesystem::resize_file(path, kMaxFileBytes + 1);
    auto rig = loadRigFile(path.string());
    std::filesystem::remove(path);
    ASSERT_FALSE(rig.ok());
    EXPECT_NE(rig.error().message.find("at most"), std::string::npos) << rig.error().message;
    EXPECT_FALSE(loadRigFile("/nonexistent/hand.glb").ok());
}

// The fuzz target's seeds (tests/fuzz/corpus/rig_loader): the built rigs and a few refusals.
// HANDCODE_WRITE_RIG_SEEDS=DIR writes them again; either way the valid ones must load.
TEST(RigSeeds, TheFuzzCorpusLoads) {
    const std::filesystem::path corpus = HANDCODE_SOURCE_DIR "/tests/fuzz/corpus/rig_loader";
    if (const char* dir = std::getenv("HANDCODE_WRITE_RIG_SEEDS")) {
        const std::filesystem::path out(dir);
        const auto put = [&](const char* name, const std::string& bytes) {
            std::ofstream(out / name, std::ios::binary) << bytes;
        };
        const auto glb = [](const tinygltf::Model& m) {
            const auto b = writeGlb(m);
            return std::string(b.begin(), b.end());
        };
        put("mixamo_right.glb", glb(buildRigModel(Naming::Mixamo, Handedness::Right)));
        put("webxr_left.glb", glb(buildRigModel(Naming::WebXr, Handedness::Left)));
        put("vrm_right.gltf", writeGltf(buildRigModel(Naming::Vrm, Handedness::Right)));
        const std::string whole = glb(buildRigModel(Naming::Mixamo, Handedness::Left));
        put("error_truncated.glb", whole.substr(0, whole.size() / 2));
        tinygltf::Model cyclic = buildRigModel(Naming::Vrm, Handedness::Left);
        cyclic.nodes.back().children.push_back(0);
        put("error_cycle.gltf", writeGltf(cyclic));
        tinygltf::Model unnamed = buildRigModel(Naming::Custom, Handedness::Right);
        put("error_unmapped.gltf", writeGltf(unnamed));
    }
    for (const char* valid : {"mixamo_right.glb", "webxr_left.glb", "vrm_right.gltf"}) {
        auto bytes = readFileBytes((corpus / valid).string(), kMaxFileBytes);
        ASSERT_TRUE(bytes.ok()) << valid;
        auto file = parseRig(bytes->data(), bytes->size(), "");
        ASSERT_TRUE(file.ok()) << valid << ": " << file.error().message;
        EXPECT_TRUE(RiggedHand::create(std::move(file.value())).ok()) << valid;
    }
}

TEST(RigRefused, DegenerateSkeletons) {
    // The index PIP moved onto the MCP: that bone has no direction.
    tinygltf::Model m = buildRigModel(Naming::Vrm, Handedness::Right);
    int mcp = -1, pip = -1;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        if (m.nodes[i].name == "rightIndexProximal")
            mcp = int(i);
        if (m.nodes[i].name == "rightIndexIntermediate")
            pip = int(i);
    }
    ASSERT_GE(mcp, 0);
    ASSERT_GE(pip, 0);
    std::vector<double> identity(16, 0.0);
    for (int k = 0; k < 4; ++k)
        identity[std::size_t(5 * k)] = 1;
    m.nodes[std::size_t(pip)].matrix = identity; // at its parent's origin
    const std::string why = refusal(m);
    EXPECT_NE(why.find("index_mcp to index_pip has no length"), std::string::npos) << why;
}

// VRM 0.x calls the thumb's bones Proximal, Intermediate, Distal; VRM 1.0 Metacarpal,
// Proximal, Distal. The same rig named either way maps the same.
TEST(RigNames, VrmZeroThumbNames) {
    tinygltf::Model m = buildRigModel(Naming::Vrm, Handedness::Right);
    for (tinygltf::Node& n : m.nodes) {
        if (n.name == "rightThumbProximal")
            n.name = "rightThumbIntermediate";
        else if (n.name == "rightThumbMetacarpal")
            n.name = "rightThumbProximal";
    }
    auto hand = parseHand(m);
    ASSERT_TRUE(hand.ok()) << hand.error().message;
    const auto name = [&](JointId j) {
        return hand->file().nodes[std::size_t(hand->map().at(j))].name;
    };
    EXPECT_EQ(name(JointId::ThumbCmc), "rightThumbProximal");
    EXPECT_EQ(name(JointId::ThumbMcp), "rightThumbIntermediate");
    EXPECT_EQ(name(JointId::ThumbIp), "rightThumbDistal");
    EXPECT_EQ(name(JointId::IndexMcp), "rightIndexProximal");
}

} // namespace
} // namespace hc::rig::test

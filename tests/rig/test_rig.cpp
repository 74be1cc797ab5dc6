#include "test_rig.h"

#include "webxr_cache.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <sys/wait.h>

namespace hc::rig::test {
namespace {

// The node names of a scheme, per joint of ours ("" = the scheme has no such node).
std::string nodeName(Naming naming, Handedness side, JointId j) {
    const bool right = side == Handedness::Right;
    const JointDef& def = jointDef(idx(j));
    static const char* kMixamoDigit[] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
    static const char* kVrmDigit[] = {"Thumb", "Index", "Middle", "Ring", "Little"};
    static const char* kWebXrDigit[] = {"thumb", "index-finger", "middle-finger", "ring-finger",
                                        "pinky-finger"};
    if (j == JointId::Forearm)
        return "";
    if (naming == Naming::Custom)
        return "Bone." + std::to_string(idx(j));
    if (j == JointId::Wrist)
        return naming == Naming::Mixamo
                   ? std::string("mixamorig:") + (right ? "Right" : "Left") + "Hand"
               : naming == Naming::Vrm ? std::string(right ? "right" : "left") + "Hand"
                                       : "wrist";
    const int digit = int(def.digit);
    const DigitJoints dj = digitJoints(def.digit);
    int level = -1; // -1: a finger's metacarpal
    for (int l = 0; l < 4; ++l)
        if (dj.at(l) == j)
            level = l;
    switch (naming) {
    case Naming::Mixamo:
        if (level < 0)
            return "";
        return std::string("mixamorig:") + (right ? "Right" : "Left") + "Hand" +
               kMixamoDigit[digit] + std::to_string(level + 1);
    case Naming::Vrm: {
        if (level < 0 || level == 3)
            return "";
        static const char* kThumb[] = {"Metacarpal", "Proximal", "Distal"};
        static const char* kFinger[] = {"Proximal", "Intermediate", "Distal"};
        return std::string(right ? "right" : "left") + kVrmDigit[digit] +
               (digit == 0 ? kThumb[level] : kFinger[level]);
    }
    default: {
        static const char* kThumb[] = {"metacarpal", "phalanx-proximal", "phalanx-distal", "tip"};
        static const char* kFinger[] = {"phalanx-proximal", "phalanx-intermediate",
                                        "phalanx-distal", "tip"};
        return std::string(kWebXrDigit[digit]) + "-" +
               (level < 0    ? "metacarpal"
                : digit == 0 ? kThumb[level]
                             : kFinger[level]);
    }
    }
}

struct Writer {
    tinygltf::Model model;
    std::vector<unsigned char>& data() { return model.buffers[0].data; }

    int accessor(const void* bytes, std::size_t size, int componentType, int type,
                 std::size_t count) {
        while (data().size() % 4)
            data().push_back(0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data().size();
        view.byteLength = size;
        data().insert(data().end(), static_cast<const unsigned char*>(bytes),
                      static_cast<const unsigned char*>(bytes) + size);
        model.bufferViews.push_back(view);
        tinygltf::Accessor a;
        a.bufferView = int(model.bufferViews.size()) - 1;
        a.componentType = componentType;
        a.type = type;
        a.count = count;
        model.accessors.push_back(a);
        return int(model.accessors.size()) - 1;
    }
};

// A box around the segment a-b (metres), its 8 corners added to the mesh.
void addBox(glm::vec3 a, glm::vec3 b, float half, glm::vec3 up, std::uint16_t joint,
            std::vector<glm::vec3>& pos, std::vector<std::uint16_t>& joints,
            std::vector<float>& weights, std::vector<std::uint32_t>& indices) {
    const glm::vec3 axis = glm::normalize(b - a);
    const glm::vec3 side = glm::normalize(glm::cross(axis, up)) * half;
    const glm::vec3 front = glm::normalize(glm::cross(side, axis)) * half;
    const auto first = std::uint32_t(pos.size());
    for (int end = 0; end < 2; ++end)
        for (int k = 0; k < 4; ++k) {
            const glm::vec3 c = end ? b : a;
            pos.push_back(c + (k & 1 ? side : -side) + (k & 2 ? front : -front));
            joints.insert(joints.end(), {joint, 0, 0, 0});
            weights.insert(weights.end(), {1, 0, 0, 0});
        }
    const std::uint32_t faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 7, 5}, {4, 6, 7},
                                        {0, 4, 5}, {0, 5, 1}, {2, 3, 7}, {2, 7, 6},
                                        {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
    for (const auto& f : faces)
        for (std::uint32_t v : f)
            indices.push_back(first + v);
}

} // namespace

tinygltf::Model buildRigModel(Naming naming, Handedness side) {
    // Our neutral hand, in metres, mirrored for a left hand, then turned and moved into a frame
    // of the rig's own (fingers along -z, palm down) so that nothing can lean on ours.
    HandModel ours = HandModel::standard();
    ours.setHandedness(side);
    const JointTransforms fk = forwardKinematics(ours, JointAngles{});
    const glm::mat4 place = glm::translate(glm::mat4(1), glm::vec3(0.2f, 1.1f, -0.05f)) *
                            glm::rotate(glm::mat4(1), glm::radians(-90.0f), glm::vec3(1, 0, 0)) *
                            glm::rotate(glm::mat4(1), glm::radians(30.0f), glm::vec3(0, 1, 0)) *
                            glm::scale(glm::mat4(1), glm::vec3(0.001f));
    const bool mixamo = naming == Naming::Mixamo;
    // Mixamo's armature works in centimetres under a 0.01 scale.
    const glm::mat4 armature = glm::scale(glm::mat4(1), glm::vec3(mixamo ? 0.01f : 1.0f));
    std::array<glm::vec3, kJointCount> p{};
    for (int j = 0; j < kJointCount; ++j)
        p[std::size_t(j)] = glm::vec3(place * fk[std::size_t(j)][3]);

    Writer w;
    w.model.asset.version = "2.0";
    w.model.buffers.resize(1);
    std::array<int, kJointCount> node{};
    node.fill(-1);
    std::vector<glm::mat4> world;
    // Node 0: the armature; 1: the skinned mesh; then the joints the scheme names.
    w.model.nodes.resize(2);
    w.model.nodes[0].name = "Armature";
    w.model.nodes[0].scale = {armature[0][0], armature[1][1], armature[2][2]};
    w.model.nodes[0].children = {1};
    w.model.nodes[1].name = "HandMesh";
    world = {armature, glm::mat4(1)};
    std::vector<int> skinJoints;
    for (int j = 0; j < kJointCount; ++j) {
        const std::string name = nodeName(naming, side, JointId(j));
        if (name.empty())
            continue;
        // Nested under the nearest ancestor the scheme has (WebXR: every joint under the armature).
        int parent = 0;
        if (naming != Naming::WebXr)
            for (int a = jointDef(j).parent; a >= 0 && parent == 0; a = jointDef(a).parent)
                if (node[std::size_t(a)] >= 0)
                    parent = node[std::size_t(a)];
        const glm::mat4 turn =
            glm::mat4_cast(glm::angleAxis(0.7f * float(j), glm::normalize(glm::vec3(1, 2, 3))));
        const glm::mat4 nodeWorld =
            glm::translate(glm::mat4(1), p[std::size_t(j)]) * armature * turn;
        const glm::mat4 local = glm::inverse(world[std::size_t(parent)]) * nodeWorld;
        tinygltf::Node n;
        n.name = name;
        n.matrix.assign(glm::value_ptr(local), glm::value_ptr(local) + 16);
        node[std::size_t(j)] = int(w.model.nodes.size());
        w.model.nodes[std::size_t(parent)].children.push_back(node[std::size_t(j)]);
        w.model.nodes.push_back(n);
        world.push_back(nodeWorld);
        skinJoints.push_back(node[std::size_t(j)]);
    }
    // The WebXR left hand lists its joints tip first.
    if (naming == Naming::WebXr && side == Handedness::Left)
        std::reverse(skinJoints.begin(), skinJoints.end());

    std::vector<glm::vec3> pos;
    std::vector<std::uint16_t> joints;
    std::vector<float> weights;
    std::vector<std::uint32_t> indices;
    const glm::vec3 up = glm::vec3(place * glm::vec4(0, 0, 1, 0));
    const auto skinIndex = [&](int j) {
        for (int a = j; a >= 0; a = jointDef(a).parent)
            if (node[std::size_t(a)] >= 0)
                return std::uint16_t(
                    std::find(skinJoints.begin(), skinJoints.end(), node[std::size_t(a)]) -
                    skinJoints.begin());
        return std::uint16_t(0);
    };
    const glm::vec3 wrist = p[std::size_t(idx(JointId::Wrist))];
    addBox(wrist, p[std::size_t(idx(JointId::MiddleMcp))], 0.03f, up,
           skinIndex(idx(JointId::Wrist)), pos, joints, weights, indices);
    for (Digit d : kDigits) {
        const DigitJoints dj = digitJoints(d);
        for (int level = 0; level < 3; ++level)
            addBox(p[std::size_t(idx(dj.at(level)))], p[std::size_t(idx(dj.at(level + 1)))], 0.007f,
                   up, skinIndex(idx(dj.at(level))), pos, joints, weights, indices);
    }
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = w.accessor(
        pos.data(), pos.size() * 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, pos.size());
    prim.attributes["JOINTS_0"] =
        w.accessor(joints.data(), joints.size() * 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                   TINYGLTF_TYPE_VEC4, pos.size());
    prim.attributes["WEIGHTS_0"] =
        w.accessor(weights.data(), weights.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                   TINYGLTF_TYPE_VEC4, pos.size());
    prim.indices =
        w.accessor(indices.data(), indices.size() * 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                   TINYGLTF_TYPE_SCALAR, indices.size());
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(prim);
    w.model.meshes.push_back(mesh);
    std::vector<glm::mat4> inverseBind;
    for (int n : skinJoints)
        inverseBind.push_back(glm::inverse(world[std::size_t(n)]));
    tinygltf::Skin skin;
    skin.joints = skinJoints;
    skin.inverseBindMatrices =
        w.accessor(inverseBind.data(), inverseBind.size() * 64, TINYGLTF_COMPONENT_TYPE_FLOAT,
                   TINYGLTF_TYPE_MAT4, inverseBind.size());
    w.model.skins.push_back(skin);
    w.model.nodes[1].mesh = 0;
    w.model.nodes[1].skin = 0;
    tinygltf::Scene scene;
    scene.nodes = {0};
    w.model.scenes.push_back(scene);
    w.model.defaultScene = 0;
    return w.model;
}

std::vector<std::uint8_t> writeGlb(const tinygltf::Model& model) {
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    writer.WriteGltfSceneToStream(&model, out, false, true);
    const std::string s = out.str();
    return {s.begin(), s.end()};
}

std::string writeGltf(const tinygltf::Model& model) {
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    writer.WriteGltfSceneToStream(&model, out, false, false);
    return out.str();
}

RiggedHand buildRig(Naming naming, Handedness side) {
    const std::vector<std::uint8_t> glb = writeGlb(buildRigModel(naming, side));
    auto file = parseRig(glb.data(), glb.size(), "");
    EXPECT_TRUE(file.ok()) << (file.ok() ? "" : file.error().message);
    auto hand = RiggedHand::create(file.ok() ? file.value() : RigFile{});
    EXPECT_TRUE(hand.ok()) << (hand.ok() ? "" : hand.error().message);
    return std::move(hand.value());
}

std::optional<std::string> webxrHand(Handedness side, std::string& why) {
    namespace fs = std::filesystem;
    const fs::path cache = webxrCache();
    const fs::path file = webxrHandFile(side == Handedness::Left);
    if (fs::exists(file))
        return file.string();
    std::error_code ec;
    fs::create_directories(cache, ec);
    // The package is a 94 MB tarball; only the two hands (and the licence) are kept.
    const std::string command =
        "cd '" + cache.string() +
        "' && timeout 600 npm pack --silent @webxr-input-profiles/assets@1.0.20 "
        ">/dev/null && tar xzf webxr-input-profiles-assets-1.0.20.tgz "
        "package/LICENSE.md package/dist/profiles/generic-hand && "
        "rm -f webxr-input-profiles-assets-1.0.20.tgz";
    const int status = std::system(command.c_str());
    if (status != 0 || !fs::exists(file)) {
        why = "cannot fetch the WebXR generic hand (npm pack @webxr-input-profiles/assets@1.0.20 "
              "into " +
              cache.string() + " failed with exit status " +
              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) +
              "): is the npm registry reachable?";
        return std::nullopt;
    }
    return file.string();
}

RigPose::RigPose(const RiggedHand& hand, const PoseVector& pose)
    : m_joints(hand.joints(toAngles(pose, paperProfile()))) {}

glm::vec3 RigPose::at(JointId j) const {
    return glm::vec3(m_joints[std::size_t(idx(j))][3]);
}

float RigPose::straightness(Digit d) const {
    const DigitJoints j = digitJoints(d);
    float bones = 0;
    for (int level = 0; level < 3; ++level)
        bones += glm::length(at(j.at(level + 1)) - at(j.at(level)));
    return glm::length(at(j.tip) - at(j.base)) / bones;
}

glm::vec3 RigPose::direction(Digit d) const {
    const DigitJoints j = digitJoints(d);
    return glm::normalize(at(j.tip) - at(d == Digit::Thumb ? j.mid : j.base));
}

float RigPose::angleBetween(Digit a, Digit b) const {
    return glm::degrees(std::acos(std::clamp(glm::dot(direction(a), direction(b)), -1.0f, 1.0f)));
}

float RigPose::tipDistance(Digit a, Digit b) const {
    return glm::length(at(digitJoints(a).tip) - at(digitJoints(b).tip));
}

} // namespace hc::rig::test

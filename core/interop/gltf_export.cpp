#include "gltf_export.h"

#include "handmesh.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

namespace hc::interop {

namespace {

// glTF's unit is the metre, the hand's the millimetre.
constexpr double kMetre = 0.001;
// A channel's samples inside a segment between two keys are left out when LINEAR between
// the segment's ends reproduces every one of them within these (docs/interop.md,
// "Interpolation and keys").
constexpr double kRotationTolerance = 1e-4;    // radians (0.006°)
constexpr double kTranslationTolerance = 1e-4; // millimetres
// The skin's colour (the app's medium tone, linear RGB) and its roughness.
constexpr double kSkinColour[4] = {0.62, 0.40, 0.30, 1.0};
constexpr double kSkinRoughness = 0.6;
constexpr int kMeshNode = kJointCount; // nodes 0..25 are the joints, by JointId

// Appends typed data to the one buffer as its own buffer view, 4-byte aligned.
class BufferWriter {
public:
    explicit BufferWriter(tinygltf::Model& model) : m_model(model) {
        m_model.buffers.emplace_back();
    }

    template <typename T> int view(const std::vector<T>& data, int target) {
        std::vector<unsigned char>& bytes = m_model.buffers[0].data;
        while (bytes.size() % 4 != 0)
            bytes.push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bytes.size();
        v.byteLength = data.size() * sizeof(T);
        v.target = target;
        bytes.resize(bytes.size() + v.byteLength);
        if (!data.empty())
            std::memcpy(bytes.data() + v.byteOffset, data.data(), v.byteLength);
        m_model.bufferViews.push_back(v);
        return static_cast<int>(m_model.bufferViews.size()) - 1;
    }

    // An accessor over a view of its own; `components` floats (or ints) per element.
    template <typename T>
    int accessor(const std::vector<T>& data, int components, int type, int componentType,
                 int target = 0, bool bounds = false) {
        tinygltf::Accessor a;
        a.bufferView = view(data, target);
        a.componentType = componentType;
        a.type = type;
        a.count = data.size() / static_cast<std::size_t>(components);
        if (bounds && a.count > 0) {
            a.minValues.assign(components, 0);
            a.maxValues.assign(components, 0);
            for (int c = 0; c < components; ++c) {
                a.minValues[c] = a.maxValues[c] = double(data[c]);
                for (std::size_t i = 1; i < a.count; ++i) {
                    const double v = double(data[i * components + c]);
                    a.minValues[c] = std::min(a.minValues[c], v);
                    a.maxValues[c] = std::max(a.maxValues[c], v);
                }
            }
        }
        m_model.accessors.push_back(a);
        return static_cast<int>(m_model.accessors.size()) - 1;
    }

    // The accessor of a list of times, shared by every sampler with the same list.
    int times(const std::vector<float>& seconds) {
        auto [it, added] = m_times.try_emplace(seconds, -1);
        if (added)
            it->second =
                accessor(seconds, 1, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_FLOAT, 0, true);
        return it->second;
    }

private:
    tinygltf::Model& m_model;
    std::map<std::vector<float>, int> m_times;
};

std::vector<double> metres(const glm::dvec3& mm) {
    return {mm.x * kMetre, mm.y * kMetre, mm.z * kMetre};
}

std::vector<double> components(const glm::dquat& q) {
    return {q.x, q.y, q.z, q.w};
}

void addMesh(tinygltf::Model& model, BufferWriter& buffer, const HandMesh& mesh,
             ExportReport& report) {
    std::vector<float> positions, normals, weights;
    std::vector<std::uint16_t> joints;
    positions.reserve(mesh.positions.size() * 3);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        for (int c = 0; c < 3; ++c) {
            positions.push_back(float(mesh.positions[v][c] * kMetre));
            normals.push_back(mesh.normals[v][c]);
        }
        glm::dvec4 w(mesh.weights[v]);
        const double sum = w.x + w.y + w.z + w.w;
        report.maxWeightSumError = std::max(report.maxWeightSumError, std::fabs(sum - 1));
        w /= sum;
        // In floats, with the largest weight (the first) taking the rounding, so the sum is 1
        // as closely as floats allow; an unused influence names joint 0 with weight 0.
        float f[4];
        for (int k = 0; k < 4; ++k)
            f[k] = float(w[k]);
        f[0] = 1.0f - (f[1] + f[2] + f[3]);
        for (int k = 0; k < 4; ++k) {
            weights.push_back(f[k]);
            joints.push_back(f[k] > 0 ? mesh.joints[v][k] : 0);
        }
    }
    std::vector<std::uint32_t> indices(mesh.indices.begin(), mesh.indices.end());

    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.attributes["POSITION"] =
        buffer.accessor(positions, 3, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                        TINYGLTF_TARGET_ARRAY_BUFFER, true);
    p.attributes["NORMAL"] =
        buffer.accessor(normals, 3, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                        TINYGLTF_TARGET_ARRAY_BUFFER);
    p.attributes["JOINTS_0"] =
        buffer.accessor(joints, 4, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                        TINYGLTF_TARGET_ARRAY_BUFFER);
    p.attributes["WEIGHTS_0"] =
        buffer.accessor(weights, 4, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                        TINYGLTF_TARGET_ARRAY_BUFFER);
    p.indices =
        buffer.accessor(indices, 1, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                        TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    p.material = 0;

    tinygltf::Material skin;
    skin.name = "skin";
    skin.pbrMetallicRoughness.baseColorFactor.assign(std::begin(kSkinColour),
                                                     std::end(kSkinColour));
    skin.pbrMetallicRoughness.metallicFactor = 0;
    skin.pbrMetallicRoughness.roughnessFactor = kSkinRoughness;
    model.materials.push_back(skin);

    tinygltf::Mesh m;
    m.name = "hand";
    m.primitives.push_back(p);
    model.meshes.push_back(m);
    report.vertices = mesh.positions.size();
    report.triangles = mesh.indices.size() / 3;
}

// The joints as nodes 0..25 (by JointId) posed as `pose`, the skin over them, and the mesh's
// node beside the skeleton's root (a skinned mesh's own transform is ignored).
void addSkeleton(tinygltf::Model& model, BufferWriter& buffer, const LocalPose& pose,
                 const JointTransforms& bind) {
    for (int j = 0; j < kJointCount; ++j) {
        tinygltf::Node n;
        n.name = std::string(jointDef(j).name);
        n.translation = metres(pose[std::size_t(j)].translation);
        n.rotation = components(pose[std::size_t(j)].rotation);
        model.nodes.push_back(n);
    }
    for (int j = 0; j < kJointCount; ++j)
        if (jointDef(j).parent >= 0)
            model.nodes[std::size_t(jointDef(j).parent)].children.push_back(j);

    tinygltf::Skin skin;
    skin.name = "hand";
    skin.skeleton = idx(JointId::Forearm);
    std::vector<float> inverseBind;
    for (int j = 0; j < kJointCount; ++j) {
        skin.joints.push_back(j);
        glm::dmat4 m = glm::inverse(glm::dmat4(bind[std::size_t(j)]));
        m[3] = glm::dvec4(glm::dvec3(m[3]) * kMetre, 1);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                inverseBind.push_back(float(m[c][r]));
    }
    skin.inverseBindMatrices =
        buffer.accessor(inverseBind, 16, TINYGLTF_TYPE_MAT4, TINYGLTF_COMPONENT_TYPE_FLOAT);
    model.skins.push_back(skin);

    tinygltf::Node hand;
    hand.name = "hand";
    hand.mesh = 0;
    hand.skin = 0;
    model.nodes.push_back(hand);
    tinygltf::Scene scene;
    scene.name = "hand";
    scene.nodes = {idx(JointId::Forearm), kMeshNode};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
}

// A clip and its samples.
struct ClipPoses {
    const Clip* clip;
    SampledClip samples;
};

// Which samples of one channel to keep: under STEP all (they are the keys); otherwise the keys,
// and a segment's inner samples unless LINEAR between its ends reproduces them all.
template <typename Off> std::vector<std::size_t> keptSamples(const SampledClip& s, Off off) {
    if (s.mode == Interpolation::Stepped || s.keys.size() < 2) {
        std::vector<std::size_t> all(s.seconds.size());
        for (std::size_t i = 0; i < all.size(); ++i)
            all[i] = i;
        return all;
    }
    std::vector<std::size_t> kept{s.keys.front()};
    for (std::size_t k = 0; k + 1 < s.keys.size(); ++k) {
        const std::size_t a = s.keys[k];
        const std::size_t b = s.keys[k + 1];
        bool linear = true;
        for (std::size_t i = a + 1; i < b && linear; ++i)
            linear = !off(a, b, i, (s.seconds[i] - s.seconds[a]) / (s.seconds[b] - s.seconds[a]));
        for (std::size_t i = linear ? b : a + 1; i <= b; ++i)
            kept.push_back(i);
    }
    return kept;
}

void addChannel(tinygltf::Animation& animation, BufferWriter& buffer, const SampledClip& s,
                const std::vector<std::size_t>& kept, int node, const std::string& path,
                std::vector<float>&& values, ExportReport& report) {
    std::vector<float> times;
    for (std::size_t i : kept)
        times.push_back(float(s.seconds[i]));
    tinygltf::AnimationSampler sampler;
    sampler.input = buffer.times(times);
    const bool rotation = path == "rotation";
    sampler.output = buffer.accessor(values, rotation ? 4 : 3,
                                     rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
                                     TINYGLTF_COMPONENT_TYPE_FLOAT);
    sampler.interpolation = s.mode == Interpolation::Stepped ? "STEP" : "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
    report.channels += 1;
    report.keys += kept.size();
}

// One animation per clip. A channel is written for every joint and path that moves in any
// clip of the file, so that playing one animation after another leaves nothing behind, and
// always for the root: an animation has at least one channel, even one that holds still.
void addAnimations(tinygltf::Model& model, BufferWriter& buffer,
                   const std::vector<ClipPoses>& clips, const LocalPose& rest,
                   ExportReport& report) {
    std::array<bool, kJointCount> turns{}, moves{};
    turns[idx(JointId::Forearm)] = moves[idx(JointId::Forearm)] = true;
    for (const ClipPoses& c : clips)
        for (const LocalPose& p : c.samples.local)
            for (std::size_t j = 0; j < kJointCount; ++j) {
                turns[j] =
                    turns[j] || rotationAngle(p[j].rotation, rest[j].rotation) > kRotationTolerance;
                moves[j] = moves[j] || glm::length(p[j].translation - rest[j].translation) >
                                           kTranslationTolerance;
            }
    for (const ClipPoses& c : clips) {
        tinygltf::Animation animation;
        animation.name = c.clip->name;
        const SampledClip& s = c.samples;
        for (std::size_t j = 0; j < kJointCount; ++j) {
            if (turns[j]) {
                std::vector<glm::dquat> q;
                for (const LocalPose& p : c.samples.local)
                    q.push_back(p[j].rotation);
                makeSignContinuous(q);
                // Both ways readers interpolate a LINEAR rotation must land on the samples:
                // slerp (the glTF specification, three.js) and the components' lerp,
                // normalised (Blender's F-curves).
                const auto kept = keptSamples(s, [&](std::size_t a, std::size_t b, std::size_t i,
                                                     double u) {
                    const glm::dquat lerp = glm::normalize(q[a] * (1 - u) + q[b] * u);
                    return rotationAngle(glm::slerp(q[a], q[b], u), q[i]) > kRotationTolerance ||
                           rotationAngle(lerp, q[i]) > kRotationTolerance;
                });
                std::vector<float> values;
                for (std::size_t i : kept) {
                    const glm::quat f = glm::normalize(glm::quat(q[i]));
                    values.insert(values.end(), {f.x, f.y, f.z, f.w});
                }
                addChannel(animation, buffer, s, kept, int(j), "rotation", std::move(values),
                           report);
            }
            if (moves[j]) {
                const auto at = [&](std::size_t i) { return c.samples.local[i][j].translation; };
                const auto kept = keptSamples(s, [&](std::size_t a, std::size_t b, std::size_t i,
                                                     double u) {
                    return glm::length(glm::mix(at(a), at(b), u) - at(i)) > kTranslationTolerance;
                });
                std::vector<float> values;
                for (std::size_t i : kept)
                    for (double v : metres(at(i)))
                        values.push_back(float(v));
                addChannel(animation, buffer, s, kept, int(j), "translation", std::move(values),
                           report);
            }
        }
        model.animations.push_back(animation);
        report.animations += 1;
    }
}

Result<tinygltf::Model> buildModel(const ExportInput& input, ExportReport& report) {
    if (input.clips.empty())
        return Error{"nothing to export"};
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Handcode";
    BufferWriter buffer(model);

    const JointTransforms bind = forwardKinematics(input.model, JointAngles{});
    const LocalPose rest = localPose(bind);
    // One pose alone is the nodes' pose; anything else animates nodes that rest.
    const bool still = input.clips.size() == 1 && !input.clips[0].motion.isAnimation();
    const LocalPose shown = still ? localPose(poseWorld(input.model, input.clips[0].motion.pose(),
                                                        input.clips[0].profile))
                                  : rest;
    addMesh(model, buffer, buildHandMesh(input.model), report);
    addSkeleton(model, buffer, shown, bind);
    if (!still) {
        std::vector<ClipPoses> clips;
        for (const Clip& clip : input.clips) {
            auto samples = sampleClip(clip, input.model, input.fps);
            if (!samples)
                return samples.error();
            clips.push_back({&clip, std::move(samples).value()});
        }
        addAnimations(model, buffer, clips, rest, report);
    }
    return model;
}

} // namespace

Result<std::string> glbBytes(const ExportInput& input, ExportReport* report) {
    ExportReport local;
    auto model = buildModel(input, report ? *report : local);
    if (!model)
        return model.error();
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&*model, out, false, true))
        return Error{"the glTF writer failed"};
    return out.str();
}

Status writeGltfFile(const ExportInput& input, const std::string& path, ExportReport* report) {
    ExportReport local;
    auto model = buildModel(input, report ? *report : local);
    if (!model)
        return model.error();
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToFile(&*model, path, false, false, true, false))
        return Error{"cannot write '" + path + "' and its .bin"};
    return Ok{};
}

} // namespace hc::interop

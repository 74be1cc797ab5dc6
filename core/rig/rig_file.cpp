#include "rig_file.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

namespace hc::rig {
namespace {

Error fail(std::string message) {
    return Error{std::move(message)};
}

// tinygltf's JSON parser recurses per nesting level: a hostile file of a million brackets
// would overflow the stack before any check of ours ran.
bool nestingWithin(const char* text, std::size_t size, int limit) {
    int depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit)
                return false;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return true;
}

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

// The GLB container's header and chunk lengths, checked before tinygltf reads them.
Status checkGlb(const std::uint8_t* b, std::size_t size) {
    if (size < 20)
        return fail("truncated .glb file: " + std::to_string(size) + " bytes, no JSON chunk");
    if (le32(b + 4) != 2)
        return fail(".glb version " + std::to_string(le32(b + 4)) + " (only glTF 2 is read)");
    if (le32(b + 8) != size)
        return fail("truncated .glb file: its header says " + std::to_string(le32(b + 8)) +
                    " bytes, the file has " + std::to_string(size));
    const std::uint32_t jsonLength = le32(b + 12);
    if (le32(b + 16) != 0x4E4F534Au || jsonLength > size - 20)
        return fail(".glb file: the first chunk is not a JSON chunk inside the file");
    if (!nestingWithin(reinterpret_cast<const char*>(b + 20), jsonLength, kMaxJsonDepth))
        return fail("the JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    const std::size_t next = 20 + std::size_t(jsonLength);
    if (next < size && (size - next < 8 || le32(b + next) > size - next - 8))
        return fail("truncated .glb file: the binary chunk runs past the end of the file");
    return Ok{};
}

// External buffers: plain file names beside the .gltf, each within the size limit.
struct FileAccess {
    std::string baseDir;
};

bool plainName(const std::string& name) {
    return !name.empty() && name.find('/') == std::string::npos &&
           name.find('\\') == std::string::npos && name != "." && name != "..";
}

std::string baseName(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool fileExists(const std::string& path, void* user) {
    const auto* access = static_cast<const FileAccess*>(user);
    return !access->baseDir.empty() && plainName(baseName(path)) && std::ifstream(path).good();
}

std::string expandPath(const std::string& path, void*) {
    return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    const auto* access = static_cast<const FileAccess*>(user);
    const std::string name = path.substr(std::min(path.size(), access->baseDir.size() + 1));
    if (access->baseDir.empty() || path.compare(0, access->baseDir.size(), access->baseDir) != 0 ||
        !plainName(name)) {
        if (err)
            *err += "external file '" + path + "' refused: only files beside the .gltf are read\n";
        return false;
    }
    auto bytes = readFileBytes(path, kMaxFileBytes);
    if (!bytes) {
        if (err)
            *err += bytes.error().message + "\n";
        return false;
    }
    *out = std::move(bytes.value());
    return true;
}

bool writeWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
    return false;
}

// Images are never decoded: the hand is drawn in the app's own skin colours.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
}

template <class T> bool inRange(int index, const std::vector<T>& items) {
    return index >= 0 && std::size_t(index) < items.size();
}

// One accessor's components as doubles (integers converted, normalised ones scaled to 0..1),
// after checking every index and bound it involves.
struct AccessorSpec {
    const char* what; // "POSITION of mesh 0, primitive 1"
    int type;         // TINYGLTF_TYPE_*
    std::vector<int> componentTypes;
};

Result<std::vector<double>> readAccessor(const tinygltf::Model& m, int index,
                                         const AccessorSpec& spec) {
    const std::string name = std::string(spec.what) + " (accessor " + std::to_string(index) + ")";
    if (!inRange(index, m.accessors))
        return fail(std::string(spec.what) + ": accessor " + std::to_string(index) +
                    " does not exist (the file has " + std::to_string(m.accessors.size()) + ")");
    const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
    if (a.sparse.isSparse)
        return fail(name + ": sparse accessors are not read");
    if (a.type != spec.type || std::find(spec.componentTypes.begin(), spec.componentTypes.end(),
                                         a.componentType) == spec.componentTypes.end())
        return fail(name + ": wrong element type");
    if (a.count == 0 || a.count > kMaxAccessorElements)
        return fail(name + ": " + std::to_string(a.count) + " elements (at most " +
                    std::to_string(kMaxAccessorElements) + ")");
    if (!inRange(a.bufferView, m.bufferViews))
        return fail(name + ": buffer view " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(a.bufferView)];
    if (!inRange(view.buffer, m.buffers))
        return fail(name + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::size_t bufferSize = m.buffers[std::size_t(view.buffer)].data.size();
    if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset)
        return fail(name + ": buffer view " + std::to_string(a.bufferView) +
                    " runs past the end of its buffer");
    const int components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
    const int componentSize = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
    if (components <= 0 || componentSize <= 0)
        return fail(name + ": unknown element type");
    const std::size_t elementSize = std::size_t(components) * std::size_t(componentSize);
    const std::size_t stride = view.byteStride ? view.byteStride : elementSize;
    if (stride < elementSize || stride > 256)
        return fail(name + ": byte stride " + std::to_string(stride) +
                    " does not fit its elements");
    // Both factors are capped, so the product cannot overflow.
    if (a.byteOffset > view.byteLength ||
        (a.count - 1) * stride + elementSize > view.byteLength - a.byteOffset)
        return fail(name + ": " + std::to_string(a.count) +
                    " elements run past the end of buffer view " + std::to_string(a.bufferView));
    const std::uint8_t* base =
        m.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + a.byteOffset;
    std::vector<double> out(a.count * std::size_t(components));
    for (std::size_t e = 0; e < a.count; ++e) {
        for (int c = 0; c < components; ++c) {
            const std::uint8_t* p = base + e * stride + std::size_t(c * componentSize);
            double v = 0;
            switch (a.componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                float f;
                std::memcpy(&f, p, 4);
                v = f;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                v = a.normalized ? *p / 255.0 : *p;
                break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t s;
                std::memcpy(&s, p, 2);
                v = a.normalized ? s / 65535.0 : s;
                break;
            }
            default: {
                std::uint32_t u;
                std::memcpy(&u, p, 4);
                v = u;
            }
            }
            if (!std::isfinite(v))
                return fail(name + ": element " + std::to_string(e) + " is not a finite number");
            out[e * std::size_t(components) + std::size_t(c)] = v;
        }
    }
    return out;
}

Result<glm::mat4> nodeTransform(const tinygltf::Node& n, std::size_t index) {
    const std::string name = "node " + std::to_string(index);
    const auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (!finite(n.matrix) || !finite(n.translation) || !finite(n.rotation) || !finite(n.scale))
        return fail(name + ": a transform value is not a finite number");
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16)
            return fail(name + ": a matrix needs 16 numbers, it has " +
                        std::to_string(n.matrix.size()));
        glm::mat4 m;
        for (int i = 0; i < 16; ++i)
            glm::value_ptr(m)[i] = float(n.matrix[std::size_t(i)]);
        return m;
    }
    if ((!n.translation.empty() && n.translation.size() != 3) ||
        (!n.rotation.empty() && n.rotation.size() != 4) ||
        (!n.scale.empty() && n.scale.size() != 3))
        return fail(name + ": translation, rotation or scale has the wrong number of values");
    glm::mat4 t(1);
    if (!n.translation.empty())
        t[3] =
            glm::vec4(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]), 1);
    if (!n.rotation.empty()) {
        glm::quat q(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                    float(n.rotation[2]));
        if (glm::length(q) < 1e-6f)
            return fail(name + ": its rotation is not a rotation (a zero quaternion)");
        t = t * glm::mat4_cast(glm::normalize(q));
    }
    if (!n.scale.empty())
        t = t * glm::scale(glm::mat4(1),
                           glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2])));
    return t;
}

// The node tree: every child index in range, one parent per node, no cycle.
Status readNodes(const tinygltf::Model& m, RigFile& out) {
    if (m.nodes.empty())
        return fail("the file has no nodes");
    if (m.nodes.size() > kMaxNodes)
        return fail(std::to_string(m.nodes.size()) + " nodes (at most " +
                    std::to_string(kMaxNodes) + ")");
    out.nodes.resize(m.nodes.size());
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        auto local = nodeTransform(m.nodes[i], i);
        if (!local)
            return local.error();
        out.nodes[i].local = *local;
        out.nodes[i].name = m.nodes[i].name;
    }
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
        for (int child : m.nodes[i].children) {
            if (!inRange(child, m.nodes))
                return fail("node " + std::to_string(i) + ": child " + std::to_string(child) +
                            " does not exist (the file has " + std::to_string(m.nodes.size()) +
                            " nodes)");
            if (out.nodes[std::size_t(child)].parent != -1 || std::size_t(child) == i)
                return fail("node " + std::to_string(child) +
                            " has two parents or is its own: the nodes do not form a tree");
            out.nodes[std::size_t(child)].parent = int(i);
        }
    // Depth of each node by walking up; a walk longer than the node count is a cycle.
    std::vector<int> depth(out.nodes.size(), -1);
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
        std::vector<int> path;
        int n = int(i);
        while (n != -1 && depth[std::size_t(n)] < 0) {
            if (path.size() > out.nodes.size())
                return fail("the node tree has a cycle through node " + std::to_string(i));
            path.push_back(n);
            n = out.nodes[std::size_t(n)].parent;
        }
        int d = n == -1 ? -1 : depth[std::size_t(n)];
        for (auto it = path.rbegin(); it != path.rend(); ++it)
            depth[std::size_t(*it)] = ++d;
    }
    out.order.resize(out.nodes.size());
    for (std::size_t i = 0; i < out.order.size(); ++i)
        out.order[i] = int(i);
    std::stable_sort(out.order.begin(), out.order.end(),
                     [&](int a, int b) { return depth[std::size_t(a)] < depth[std::size_t(b)]; });
    return Ok{};
}

Status readSkin(const tinygltf::Model& m, int skinIndex, RigFile& out) {
    const tinygltf::Skin& skin = m.skins[std::size_t(skinIndex)];
    const std::string name = "skin " + std::to_string(skinIndex);
    if (skin.joints.empty() || skin.joints.size() > kMaxNodes)
        return fail(name + ": " + std::to_string(skin.joints.size()) + " joints");
    for (int j : skin.joints)
        if (!inRange(j, m.nodes))
            return fail(name + ": joint node " + std::to_string(j) +
                        " does not exist (the file has " + std::to_string(m.nodes.size()) +
                        " nodes)");
    out.skinJoints = skin.joints;
    out.inverseBind.assign(skin.joints.size(), glm::mat4(1));
    if (skin.inverseBindMatrices >= 0) {
        const std::string what = "inverse bind matrices of " + name;
        auto values =
            readAccessor(m, skin.inverseBindMatrices,
                         {what.c_str(), TINYGLTF_TYPE_MAT4, {TINYGLTF_COMPONENT_TYPE_FLOAT}});
        if (!values)
            return values.error();
        if (values->size() < 16 * skin.joints.size())
            return fail(what + ": " + std::to_string(values->size() / 16) + " matrices for " +
                        std::to_string(skin.joints.size()) + " joints");
        for (std::size_t j = 0; j < skin.joints.size(); ++j)
            for (int k = 0; k < 16; ++k)
                glm::value_ptr(out.inverseBind[j])[k] = float((*values)[16 * j + std::size_t(k)]);
    }
    return Ok{};
}

Status readPrimitive(const tinygltf::Model& m, int meshIndex, std::size_t p, RigMesh& mesh,
                     std::size_t jointCount) {
    const tinygltf::Primitive& prim = m.meshes[std::size_t(meshIndex)].primitives[p];
    const std::string where =
        " of mesh " + std::to_string(meshIndex) + ", primitive " + std::to_string(p);
    const auto attribute = [&](const char* key) {
        const auto it = prim.attributes.find(key);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    const std::string pw = "POSITION" + where, nw = "NORMAL" + where, jw = "JOINTS_0" + where,
                      ww = "WEIGHTS_0" + where, iw = "indices" + where;
    for (const char* key : {"POSITION", "JOINTS_0", "WEIGHTS_0"})
        if (attribute(key) < 0)
            return fail(std::string("mesh ") + std::to_string(meshIndex) + ", primitive " +
                        std::to_string(p) + " has no " + key);
    const int f = TINYGLTF_COMPONENT_TYPE_FLOAT, ub = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
              us = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
              ui = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    auto pos = readAccessor(m, attribute("POSITION"), {pw.c_str(), TINYGLTF_TYPE_VEC3, {f}});
    if (!pos)
        return pos.error();
    const std::size_t count = pos->size() / 3;
    const std::size_t first = mesh.positions.size();
    if (first + count > kMaxAccessorElements)
        return fail("the mesh has more than " + std::to_string(kMaxAccessorElements) + " vertices");
    auto joints =
        readAccessor(m, attribute("JOINTS_0"), {jw.c_str(), TINYGLTF_TYPE_VEC4, {ub, us}});
    if (!joints)
        return joints.error();
    auto weights =
        readAccessor(m, attribute("WEIGHTS_0"), {ww.c_str(), TINYGLTF_TYPE_VEC4, {f, ub, us}});
    if (!weights)
        return weights.error();
    std::vector<double> normals;
    if (attribute("NORMAL") >= 0) {
        auto n = readAccessor(m, attribute("NORMAL"), {nw.c_str(), TINYGLTF_TYPE_VEC3, {f}});
        if (!n)
            return n.error();
        normals = std::move(n.value());
    }
    if (joints->size() != 4 * count || weights->size() != 4 * count ||
        (!normals.empty() && normals.size() != 3 * count))
        return fail(
            "mesh " + std::to_string(meshIndex) + ", primitive " + std::to_string(p) + ": " +
            std::to_string(count) + " positions but " + std::to_string(joints->size() / 4) +
            " joints, " + std::to_string(weights->size() / 4) + " weights" +
            (normals.empty() ? "" : ", " + std::to_string(normals.size() / 3) + " normals"));
    std::vector<double> indices;
    if (prim.indices >= 0) {
        auto i = readAccessor(m, prim.indices, {iw.c_str(), TINYGLTF_TYPE_SCALAR, {ub, us, ui}});
        if (!i)
            return i.error();
        indices = std::move(i.value());
    } else {
        for (std::size_t v = 0; v < count; ++v)
            indices.push_back(double(v));
    }
    if (indices.size() % 3 != 0)
        return fail(iw + ": " + std::to_string(indices.size()) + " indices, not whole triangles");
    for (std::size_t k = 0; k < indices.size(); ++k) {
        if (indices[k] >= double(count))
            return fail(iw + ": index " + std::to_string(k) + " is " +
                        std::to_string(std::uint64_t(indices[k])) + ", past the " +
                        std::to_string(count) + " vertices");
        mesh.indices.push_back(std::uint32_t(first + std::size_t(indices[k])));
    }
    for (std::size_t v = 0; v < count; ++v) {
        mesh.positions.emplace_back((*pos)[3 * v], (*pos)[3 * v + 1], (*pos)[3 * v + 2]);
        mesh.normals.push_back(
            normals.empty() ? glm::vec3(0)
                            : glm::vec3(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]));
        std::array<std::uint16_t, 4> j{};
        glm::vec4 w(0);
        for (int k = 0; k < 4; ++k) {
            const double jk = (*joints)[4 * v + std::size_t(k)];
            w[k] = float((*weights)[4 * v + std::size_t(k)]);
            if (w[k] < 0)
                return fail(ww + ": vertex " + std::to_string(v) + " has a negative weight");
            if (jk >= double(jointCount) && w[k] > 0)
                return fail(jw + ": vertex " + std::to_string(v) + " names joint " +
                            std::to_string(std::uint64_t(jk)) + ", but the skin has " +
                            std::to_string(jointCount) + " joints");
            j[std::size_t(k)] = jk < double(jointCount) ? std::uint16_t(jk) : 0;
        }
        const float sum = w.x + w.y + w.z + w.w;
        mesh.joints.push_back(j);
        mesh.weights.push_back(sum > 1e-6f ? w / sum : glm::vec4(1, 0, 0, 0));
    }
    return Ok{};
}

// Unit normals of a mesh that came without them (or with zero ones): area-weighted faces.
void fillNormals(RigMesh& mesh) {
    std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a],
                                       mesh.positions[c] - mesh.positions[a]);
        sum[a] += n;
        sum[b] += n;
        sum[c] += n;
    }
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
        glm::vec3& n = mesh.normals[v];
        if (glm::length(n) < 1e-6f)
            n = sum[v];
        n = glm::length(n) > 1e-12f ? glm::normalize(n) : glm::vec3(0, 0, 1);
    }
}

} // namespace

std::vector<glm::mat4> RigFile::restWorld() const {
    std::vector<glm::mat4> world(nodes.size(), glm::mat4(1));
    for (int n : order) {
        const RigNode& node = nodes[std::size_t(n)];
        world[std::size_t(n)] =
            node.parent < 0 ? node.local : world[std::size_t(node.parent)] * node.local;
    }
    return world;
}

int RigFile::findNode(const std::string& name) const {
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].name == name)
            return int(i);
    return -1;
}

Result<std::vector<std::uint8_t>> readFileBytes(const std::string& path, std::size_t limit) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in)
        return fail("cannot open '" + path + "'");
    const std::streamoff size = in.tellg();
    if (size < 0)
        return fail("cannot read '" + path + "'");
    if (std::uint64_t(size) > limit)
        return fail("'" + path + "' is " + std::to_string(size) + " bytes (at most " +
                    std::to_string(limit) + ")");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
        return fail("cannot read '" + path + "'");
    return bytes;
}

Result<RigFile> parseRig(const std::uint8_t* bytes, std::size_t size, const std::string& baseDir) {
    if (size > kMaxFileBytes)
        return fail("the file is " + std::to_string(size) + " bytes (at most " +
                    std::to_string(kMaxFileBytes) + ")");
    if (size == 0)
        return fail("the file is empty");
    const bool binary = size >= 4 && std::memcmp(bytes, "glTF", 4) == 0;
    if (binary) {
        if (Status s = checkGlb(bytes, size); !s)
            return s.error();
    } else if (!nestingWithin(reinterpret_cast<const char*>(bytes), size, kMaxJsonDepth)) {
        return fail("the JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    FileAccess access{baseDir};
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    loader.SetFsCallbacks({fileExists, expandPath, readWholeFile, writeWholeFile, &access});
    tinygltf::Model model;
    std::string err, warn;
    const bool ok =
        binary
            ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes, unsigned(size), baseDir)
            : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes),
                                         unsigned(size), baseDir);
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' '))
            err.pop_back();
        return fail("not a readable glTF file: " +
                    (err.empty() ? std::string("parse error") : err));
    }
    RigFile out;
    if (Status s = readNodes(model, out); !s)
        return s.error();
    // The skinned mesh: the first node with both a mesh and a skin.
    int meshIndex = -1, skinIndex = -1;
    for (std::size_t i = 0; i < model.nodes.size() && meshIndex < 0; ++i) {
        const tinygltf::Node& n = model.nodes[i];
        if (n.mesh < 0 && n.skin < 0)
            continue;
        if (!inRange(n.mesh, model.meshes) || !inRange(n.skin, model.skins)) {
            if (n.mesh >= 0 && !inRange(n.mesh, model.meshes))
                return fail("node " + std::to_string(i) + ": mesh " + std::to_string(n.mesh) +
                            " does not exist");
            if (n.skin >= 0 && !inRange(n.skin, model.skins))
                return fail("node " + std::to_string(i) + ": skin " + std::to_string(n.skin) +
                            " does not exist");
            continue;
        }
        meshIndex = n.mesh;
        skinIndex = n.skin;
    }
    if (meshIndex < 0)
        return fail("no skinned mesh: no node has both a mesh and a skin");
    if (Status s = readSkin(model, skinIndex, out); !s)
        return s.error();
    const auto& primitives = model.meshes[std::size_t(meshIndex)].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
        if (primitives[p].mode != TINYGLTF_MODE_TRIANGLES && primitives[p].mode != -1)
            continue;
        if (Status s = readPrimitive(model, meshIndex, p, out.mesh, out.skinJoints.size()); !s)
            return s.error();
    }
    if (out.mesh.indices.empty())
        return fail("mesh " + std::to_string(meshIndex) + " has no triangles");
    fillNormals(out.mesh);
    return out;
}

Result<RigFile> loadRigFile(const std::string& path) {
    auto bytes = readFileBytes(path, kMaxFileBytes);
    if (!bytes)
        return bytes.error();
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
    auto rig = parseRig(bytes->data(), bytes->size(), dir);
    if (!rig)
        return Error{baseName(path) + ": " + rig.error().message};
    return rig;
}

} // namespace hc::rig

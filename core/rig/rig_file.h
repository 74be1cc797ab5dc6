#pragma once
// A rigged hand as read from a glTF 2.0 file (.gltf or .glb): the node tree and its rest pose,
// one skin, and the triangles of the skinned mesh. Everything is checked after tinygltf has
// parsed it (indices, counts, bounds, the tree's shape), and the sizes are capped before
// anything is allocated: a malformed file is an Error, never a crash (docs/rigs.md,
// "Refused files").

#include "result.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hc::rig {

/// Largest file (and largest external buffer) read, in bytes.
constexpr std::size_t kMaxFileBytes = std::size_t(64) << 20;
/// Most elements one accessor may hold (vertices, indices, matrices).
constexpr std::size_t kMaxAccessorElements = std::size_t(1) << 20;
/// Most nodes a file may have.
constexpr std::size_t kMaxNodes = 4096;
/// Deepest nesting of the JSON text.
constexpr int kMaxJsonDepth = 64;

struct RigNode {
    std::string name;
    int parent = -1;
    glm::mat4 local{1}; ///< rest transform relative to the parent
};

/// The skinned mesh, every triangle primitive of it merged.
struct RigMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<std::uint32_t> indices;               ///< triangles
    std::vector<std::array<std::uint16_t, 4>> joints; ///< per vertex: indices into skinJoints
    std::vector<glm::vec4> weights;                   ///< per vertex, summing to 1
};

struct RigFile {
    std::vector<RigNode> nodes;
    /// The nodes in an order that puts every parent before its children.
    std::vector<int> order;
    std::vector<int> skinJoints;        ///< node index of each joint of the skin
    std::vector<glm::mat4> inverseBind; ///< one per skin joint
    RigMesh mesh;

    /// World transforms of the nodes in the rest pose (the file's units, metres).
    std::vector<glm::mat4> restWorld() const;
    /// The node named `name`, or -1.
    int findNode(const std::string& name) const;
};

/// Reads a rig from the bytes of a .glb or .gltf file. External buffers of a .gltf are read
/// from `baseDir` only (plain file names, no folders); an empty `baseDir` allows none.
Result<RigFile> parseRig(const std::uint8_t* bytes, std::size_t size, const std::string& baseDir);
/// Reads the file at `path` (at most kMaxFileBytes).
Result<RigFile> loadRigFile(const std::string& path);

/// The bytes of a file, or an error naming it (larger than `limit`: an error, nothing read).
Result<std::vector<std::uint8_t>> readFileBytes(const std::string& path, std::size_t limit);

} // namespace hc::rig

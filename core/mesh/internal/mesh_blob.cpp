#include "mesh_blob.h"

#include <cstring>

namespace hc::mesh {
namespace {

template <class T> void put(std::vector<std::uint32_t>& out, const std::vector<T>& v) {
    static_assert(sizeof(T) % 4 == 0);
    const std::size_t at = out.size();
    out.resize(at + v.size() * sizeof(T) / 4);
    if (!v.empty())
        std::memcpy(out.data() + at, v.data(), v.size() * sizeof(T));
}

template <class T>
const std::uint32_t* take(const std::uint32_t* in, std::vector<T>& v, std::size_t n) {
    v.resize(n);
    if (n)
        std::memcpy(v.data(), in, n * sizeof(T));
    return in + n * sizeof(T) / 4;
}

} // namespace

std::vector<std::uint32_t> packMesh(const HandMesh& m) {
    std::vector<std::uint32_t> out;
    out.reserve(packedWords(m.positions.size(), m.indices.size()));
    put(out, m.positions);
    put(out, m.normals);
    put(out, m.joints);
    put(out, m.weights);
    put(out, m.nail);
    put(out, m.indices);
    return out;
}

HandMesh unpackMesh(const std::uint32_t* words, std::size_t count, std::size_t vertices,
                    std::size_t indices) {
    HandMesh m;
    if (count != packedWords(vertices, indices))
        return m;
    const std::uint32_t* in = words;
    in = take(in, m.positions, vertices);
    in = take(in, m.normals, vertices);
    in = take(in, m.joints, vertices);
    in = take(in, m.weights, vertices);
    in = take(in, m.nail, vertices);
    take(in, m.indices, indices);
    return m;
}

} // namespace hc::mesh

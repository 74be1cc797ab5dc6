#include "mesh_polygonize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace hc::mesh {
namespace {

struct Grid {
    int nx = 0, ny = 0, nz = 0;
    glm::vec3 lo{0};
    float cell = 1;
    int rowsBelow = 0; // rows j below lo.y: point j is lo.y + (j - rowsBelow) cells
    std::size_t index(int i, int j, int k) const {
        return (std::size_t(k) * std::size_t(ny) + std::size_t(j)) * std::size_t(nx) +
               std::size_t(i);
    }
    glm::vec3 point(int i, int j, int k) const {
        return lo + glm::vec3(i, j - rowsBelow, k) * cell;
    }
};

constexpr int kBlock = kPolygonizeBlock; // coarse blocks of cells skip the space far from the surface

// Samples f on the grid; blocks that are clearly far from the surface only get a sign.
std::vector<float> sample(const Field& f, const Grid& g) {
    const std::size_t n = std::size_t(g.nx) * std::size_t(g.ny) * std::size_t(g.nz);
    std::vector<float> value(n, 0.0f);
    std::vector<unsigned char> exact(n, 0);
    const int bx = (g.nx - 1) / kBlock, by = (g.ny - 1) / kBlock, bz = (g.nz - 1) / kBlock;
    // The field is only roughly distance-like (squashed primitives), hence the factor 2.
    const float far = 2.0f * std::sqrt(3.0f) * float(kBlock) * g.cell;
    auto eval = [&](int i, int j, int k) {
        const std::size_t id = g.index(i, j, k);
        if (!exact[id]) {
            float v = f(g.point(i, j, k));
            if (v == 0.0f || !std::isfinite(v))
                v = 1e-6f; // no sample exactly on the surface: keeps every triangle proper
            value[id] = v;
            exact[id] = 1;
        }
        return value[id];
    };
    for (int k = 0; k < bz; ++k)
        for (int j = 0; j < by; ++j)
            for (int i = 0; i < bx; ++i) {
                const int i0 = i * kBlock, j0 = j * kBlock, k0 = k * kBlock;
                float lo = 1e30f, hi = -1e30f;
                for (int c = 0; c < 8; ++c) {
                    const float v = eval(i0 + (c & 1) * kBlock, j0 + ((c >> 1) & 1) * kBlock,
                                         k0 + ((c >> 2) & 1) * kBlock);
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
                const bool outside = lo > far, inside = hi < -far;
                for (int kk = k0; kk <= k0 + kBlock; ++kk)
                    for (int jj = j0; jj <= j0 + kBlock; ++jj)
                        for (int ii = i0; ii <= i0 + kBlock; ++ii) {
                            if (outside || inside) {
                                const std::size_t id = g.index(ii, jj, kk);
                                if (!exact[id])
                                    value[id] = outside ? lo : hi;
                            } else {
                                eval(ii, jj, kk);
                            }
                        }
            }
    // The outer layer is outside whatever the field says, so the surface is always closed.
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i)
                if (i == 0 || j == 0 || k == 0 || i == g.nx - 1 || j == g.ny - 1 || k == g.nz - 1) {
                    float& v = value[g.index(i, j, k)];
                    v = std::max(v, g.cell);
                }
    return value;
}

double det3(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::dot(a, glm::cross(b, c));
}

} // namespace

TriMesh polygonize(const Field& f, glm::vec3 lo, glm::vec3 hi, float cell, int blocksBelow) {
    Grid g;
    g.cell = cell;
    g.lo = lo;
    g.rowsBelow = std::max(0, blocksBelow) * kBlock;
    auto count = [&](float extent) {
        const int cells = std::max(1, int(std::ceil(extent / cell)));
        return (cells + kBlock - 1) / kBlock * kBlock + 1;
    };
    g.nx = count(hi.x - lo.x);
    g.ny = count(hi.y - lo.y) + g.rowsBelow;
    g.nz = count(hi.z - lo.z);
    const std::vector<float> value = sample(f, g);

    TriMesh mesh;
    std::unordered_map<std::uint64_t, std::uint32_t> edgeVertex;
    edgeVertex.reserve(1 << 17);
    // Vertex on the grid edge from point a to a + d (d in {0,1}^3), keyed by a and d.
    auto vertexOn = [&](const glm::ivec3& a, const glm::ivec3& b) -> std::uint32_t {
        const glm::ivec3 d = b - a;
        const std::uint64_t key =
            std::uint64_t(g.index(a.x, a.y, a.z)) * 8 + std::uint64_t(d.x + 2 * d.y + 4 * d.z);
        auto [it, inserted] = edgeVertex.try_emplace(key, std::uint32_t(mesh.positions.size()));
        if (inserted) {
            const float va = value[g.index(a.x, a.y, a.z)], vb = value[g.index(b.x, b.y, b.z)];
            const float t = va / (va - vb);
            mesh.positions.push_back(glm::mix(g.point(a.x, a.y, a.z), g.point(b.x, b.y, b.z), t));
        }
        return it->second;
    };
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (a != b && b != c && a != c)
            mesh.triangles.push_back({a, b, c});
    };

    // Kuhn subdivision: the 6 tetrahedra 0 -> e_p0 -> e_p0 + e_p1 -> (1,1,1) of each cube.
    constexpr std::array<std::array<int, 3>, 6> kPerm = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (int k = 0; k + 1 < g.nz; ++k)
        for (int j = 0; j + 1 < g.ny; ++j)
            for (int i = 0; i + 1 < g.nx; ++i) {
                int insideCount = 0;
                for (int c = 0; c < 8; ++c)
                    insideCount +=
                        value[g.index(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))] < 0;
                if (insideCount == 0 || insideCount == 8)
                    continue;
                for (const auto& perm : kPerm) {
                    std::array<glm::ivec3, 4> v;
                    v[0] = {i, j, k};
                    v[1] = v[0];
                    v[1][perm[0]] += 1;
                    v[2] = v[1];
                    v[2][perm[1]] += 1;
                    v[3] = {i + 1, j + 1, k + 1};
                    std::array<int, 4> in{}, out{};
                    int ni = 0, no = 0;
                    for (int q = 0; q < 4; ++q) {
                        if (value[g.index(v[q].x, v[q].y, v[q].z)] < 0)
                            in[ni++] = q;
                        else
                            out[no++] = q;
                    }
                    if (ni == 0 || no == 0)
                        continue;
                    // Edges run from the lower to the higher Kuhn vertex (monotone offsets).
                    auto edge = [&](int p, int q) {
                        return p < q ? vertexOn(v[p], v[q]) : vertexOn(v[q], v[p]);
                    };
                    auto gv = [&](int q) { return glm::dvec3(v[q]); };
                    if (ni == 1 || no == 1) {
                        // One corner alone: a triangle around it; orientation from the exact
                        // grid geometry so that the normal points from inside to outside.
                        const bool lonelyInside = ni == 1;
                        const int a = lonelyInside ? in[0] : out[0];
                        const std::array<int, 3> o =
                            lonelyInside ? std::array<int, 3>{out[0], out[1], out[2]}
                                         : std::array<int, 3>{in[0], in[1], in[2]};
                        const double d = det3(gv(o[0]) - gv(a), gv(o[1]) - gv(a), gv(o[2]) - gv(a));
                        const bool keep = lonelyInside ? d > 0 : d < 0;
                        const std::uint32_t e0 = edge(a, o[0]), e1 = edge(a, o[1]),
                                            e2 = edge(a, o[2]);
                        if (keep)
                            emit(e0, e1, e2);
                        else
                            emit(e0, e2, e1);
                    } else {
                        // Two in, two out: a quad through the four crossing edges.
                        const int a = in[0], b = in[1], c = out[0], d = out[1];
                        std::array<std::uint32_t, 4> quad = {edge(a, c), edge(a, d), edge(b, d),
                                                             edge(b, c)};
                        const glm::dvec3 m0 = 0.5 * (gv(a) + gv(c)), m1 = 0.5 * (gv(a) + gv(d)),
                                         m2 = 0.5 * (gv(b) + gv(d));
                        const glm::dvec3 n = glm::cross(m1 - m0, m2 - m0);
                        if (glm::dot(n, gv(c) + gv(d) - gv(a) - gv(b)) < 0)
                            std::swap(quad[1], quad[3]);
                        // Split along the shorter diagonal.
                        const float d02 =
                            glm::length(mesh.positions[quad[0]] - mesh.positions[quad[2]]);
                        const float d13 =
                            glm::length(mesh.positions[quad[1]] - mesh.positions[quad[3]]);
                        if (d02 <= d13) {
                            emit(quad[0], quad[1], quad[2]);
                            emit(quad[0], quad[2], quad[3]);
                        } else {
                            emit(quad[0], quad[1], quad[3]);
                            emit(quad[1], quad[2], quad[3]);
                        }
                    }
                }
            }
    return mesh;
}

bool isClosedManifold(const TriMesh& mesh) {
    // Each directed edge exactly once, and its reverse exactly once.
    std::unordered_map<std::uint64_t, int> directed;
    directed.reserve(mesh.triangles.size() * 3);
    for (const glm::uvec3& t : mesh.triangles)
        for (int e = 0; e < 3; ++e) {
            const std::uint64_t a = t[e], b = t[(e + 1) % 3];
            if (a == b)
                return false;
            if (++directed[(a << 32) | b] > 1)
                return false;
        }
    for (const auto& [key, n] : directed) {
        const std::uint64_t reverse = (key << 32) | (key >> 32);
        if (directed.find(reverse) == directed.end())
            return false;
    }
    return true;
}

} // namespace hc::mesh

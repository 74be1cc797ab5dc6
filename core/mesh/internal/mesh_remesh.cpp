#include "mesh_remesh.h"

#include <algorithm>
#include <cmath>

namespace hc::mesh {
namespace {

using Index = std::uint32_t;

// Triangle soup with vertex -> triangle adjacency, edited in place.
class Editor {
public:
    Editor(TriMesh& mesh) : m_mesh(mesh), m_alive(mesh.triangles.size(), 1) {
        m_adj.resize(mesh.positions.size());
        for (Index t = 0; t < mesh.triangles.size(); ++t)
            for (int e = 0; e < 3; ++e)
                m_adj[mesh.triangles[t][e]].push_back(t);
    }

    int collapsePass(float shortest, float longest);
    int flipPass();
    void relax(const Field& f, float maxStep);
    void finish();

private:
    glm::vec3 normal(const glm::uvec3& t) const {
        const auto& p = m_mesh.positions;
        return glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
    }
    bool otherTriangle(Index u, Index v, Index not_, Index& out) const {
        for (Index t : m_adj[u])
            if (t != not_ && contains(m_mesh.triangles[t], v)) {
                out = t;
                return true;
            }
        return false;
    }
    static bool contains(const glm::uvec3& t, Index v) {
        return t[0] == v || t[1] == v || t[2] == v;
    }
    static Index third(const glm::uvec3& t, Index u, Index v) {
        for (int e = 0; e < 3; ++e)
            if (t[e] != u && t[e] != v)
                return t[e];
        return t[0];
    }
    void neighbours(Index v, std::vector<Index>& out) const {
        out.clear();
        for (Index t : m_adj[v])
            for (int e = 0; e < 3; ++e) {
                const Index w = m_mesh.triangles[t][e];
                if (w != v && std::find(out.begin(), out.end(), w) == out.end())
                    out.push_back(w);
            }
    }
    static void erase(std::vector<Index>& list, Index t) {
        list.erase(std::remove(list.begin(), list.end(), t), list.end());
    }
    bool tryCollapse(Index t1, Index u, Index v, float longest);

    TriMesh& m_mesh;
    std::vector<unsigned char> m_alive;
    std::vector<std::vector<Index>> m_adj;
    std::vector<Index> m_nu, m_nv;
};

bool Editor::tryCollapse(Index t1, Index u, Index v, float longest) {
    Index t2;
    if (!otherTriangle(u, v, t1, t2))
        return false;
    const Index a = third(m_mesh.triangles[t1], u, v), b = third(m_mesh.triangles[t2], u, v);
    if (a == b || m_adj[a].size() <= 3 || m_adj[b].size() <= 3)
        return false;
    // Link condition: u and v may only share the two opposite vertices, or the surface
    // would pinch.
    neighbours(u, m_nu);
    neighbours(v, m_nv);
    int common = 0;
    for (Index w : m_nu)
        common += std::find(m_nv.begin(), m_nv.end(), w) != m_nv.end();
    if (common != 2)
        return false;
    auto& p = m_mesh.positions;
    const glm::vec3 target = 0.5f * (p[u] + p[v]);
    // No surrounding triangle may flip, degenerate or grow a long edge.
    for (Index w : {u, v})
        for (Index t : m_adj[w]) {
            if (t == t1 || t == t2)
                continue;
            glm::uvec3 tri = m_mesh.triangles[t];
            const glm::vec3 before = normal(tri);
            glm::vec3 q[3];
            for (int e = 0; e < 3; ++e) {
                q[e] = (tri[e] == u || tri[e] == v) ? target : p[tri[e]];
                if (tri[e] != u && tri[e] != v && glm::length(q[e] - target) > longest)
                    return false;
            }
            const glm::vec3 after = glm::cross(q[1] - q[0], q[2] - q[0]);
            const float la = glm::length(after), lb = glm::length(before);
            if (la < 1e-6f || glm::dot(after, before) < 0.5f * la * lb)
                return false;
        }
    for (Index t : m_adj[v]) {
        if (t == t1 || t == t2)
            continue;
        for (int e = 0; e < 3; ++e)
            if (m_mesh.triangles[t][e] == v)
                m_mesh.triangles[t][e] = u;
        m_adj[u].push_back(t);
    }
    m_alive[t1] = m_alive[t2] = 0;
    erase(m_adj[u], t1);
    erase(m_adj[u], t2);
    erase(m_adj[a], t1);
    erase(m_adj[b], t2);
    m_adj[v].clear();
    p[u] = target;
    return true;
}

int Editor::collapsePass(float shortest, float longest) {
    int n = 0;
    for (Index t = 0; t < m_mesh.triangles.size(); ++t) {
        for (int e = 0; e < 3 && m_alive[t]; ++e) {
            const Index u = m_mesh.triangles[t][e], v = m_mesh.triangles[t][(e + 1) % 3];
            if (glm::length(m_mesh.positions[u] - m_mesh.positions[v]) < shortest &&
                tryCollapse(t, u, v, longest))
                ++n;
        }
    }
    return n;
}

float minAngleCos(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    // Largest cosine among the three corners = the smallest angle.
    auto cosAt = [](glm::vec3 o, glm::vec3 p, glm::vec3 q) {
        const glm::vec3 x = p - o, y = q - o;
        return glm::dot(x, y) / std::max(1e-12f, glm::length(x) * glm::length(y));
    };
    return std::max({cosAt(a, b, c), cosAt(b, c, a), cosAt(c, a, b)});
}

int Editor::flipPass() {
    int n = 0;
    auto& p = m_mesh.positions;
    for (Index t = 0; t < m_mesh.triangles.size(); ++t) {
        for (int e = 0; e < 3 && m_alive[t]; ++e) {
            const glm::uvec3 tri = m_mesh.triangles[t];
            const Index u = tri[e], v = tri[(e + 1) % 3], a = tri[(e + 2) % 3];
            if (u > v)
                continue;
            Index t2;
            if (!otherTriangle(u, v, t, t2))
                continue;
            const Index b = third(m_mesh.triangles[t2], u, v);
            const int vu = int(m_adj[u].size()), vv = int(m_adj[v].size());
            const int va = int(m_adj[a].size()), vb = int(m_adj[b].size());
            if (a == b || vu <= 3 || vv <= 3)
                continue;
            auto sq = [](int x) { return x * x; };
            const int before = sq(vu - 6) + sq(vv - 6) + sq(va - 6) + sq(vb - 6);
            const int after = sq(vu - 7) + sq(vv - 7) + sq(va - 5) + sq(vb - 5);
            const float oldQuality =
                std::max(minAngleCos(p[u], p[v], p[a]), minAngleCos(p[v], p[u], p[b]));
            const float newQuality =
                std::max(minAngleCos(p[u], p[b], p[a]), minAngleCos(p[b], p[v], p[a]));
            // Flip for better valences unless the triangles get much worse, or for much
            // better triangles unless the valences get worse.
            const bool valenceWins = after < before && newQuality < std::max(oldQuality, 0.94f);
            const bool shapeWins = after <= before + 2 && newQuality < oldQuality - 0.05f;
            if (!valenceWins && !shapeWins)
                continue;
            bool exists = false;
            for (Index s : m_adj[a])
                exists = exists || contains(m_mesh.triangles[s], b);
            if (exists)
                continue;
            const glm::vec3 n1 = glm::cross(p[b] - p[u], p[a] - p[u]);
            const glm::vec3 n2 = glm::cross(p[v] - p[b], p[a] - p[b]);
            const glm::vec3 o = normal(tri) + normal(m_mesh.triangles[t2]);
            const float l1 = glm::length(n1), l2 = glm::length(n2), lo = glm::length(o);
            if (l1 < 1e-6f || l2 < 1e-6f || glm::dot(n1, o) < 0.85f * l1 * lo ||
                glm::dot(n2, o) < 0.85f * l2 * lo)
                continue;
            m_mesh.triangles[t] = {u, b, a};
            m_mesh.triangles[t2] = {b, v, a};
            erase(m_adj[u], t2);
            erase(m_adj[v], t);
            m_adj[a].push_back(t2);
            m_adj[b].push_back(t);
            ++n;
        }
    }
    return n;
}

void Editor::relax(const Field& f, float maxStep) {
    auto& p = m_mesh.positions;
    std::vector<glm::vec3> next(p);
    std::vector<Index> nb;
    for (Index v = 0; v < p.size(); ++v) {
        if (m_adj[v].empty())
            continue;
        glm::vec3 n(0);
        for (Index t : m_adj[v])
            n += normal(m_mesh.triangles[t]);
        const float ln = glm::length(n);
        if (ln < 1e-9f)
            continue;
        n /= ln;
        neighbours(v, nb);
        glm::vec3 c(0);
        for (Index w : nb)
            c += p[w];
        c /= float(nb.size());
        const glm::vec3 d = c - p[v];
        next[v] = projectToSurface(f, p[v] + 0.6f * (d - n * glm::dot(n, d)), maxStep);
    }
    p.swap(next);
}

void Editor::finish() {
    std::vector<glm::uvec3> kept;
    kept.reserve(m_mesh.triangles.size());
    for (Index t = 0; t < m_mesh.triangles.size(); ++t)
        if (m_alive[t])
            kept.push_back(m_mesh.triangles[t]);
    m_mesh.triangles.swap(kept);
    compact(m_mesh);
}

} // namespace

glm::vec3 projectToSurface(const Field& f, glm::vec3 p, float maxStep) {
    constexpr float e = 0.1f;
    for (int it = 0; it < 4; ++it) {
        const float d = f(p);
        if (std::abs(d) < 1e-3f)
            break;
        const glm::vec3 g(f(p + glm::vec3(e, 0, 0)) - f(p - glm::vec3(e, 0, 0)),
                          f(p + glm::vec3(0, e, 0)) - f(p - glm::vec3(0, e, 0)),
                          f(p + glm::vec3(0, 0, e)) - f(p - glm::vec3(0, 0, e)));
        const glm::vec3 grad = g / (2 * e);
        const float gg = glm::dot(grad, grad);
        if (gg < 1e-8f)
            break;
        glm::vec3 step = grad * (d / gg);
        const float len = glm::length(step);
        if (len > maxStep)
            step *= maxStep / len;
        p -= step;
    }
    return p;
}

void remesh(TriMesh& mesh, const Field& f, float edge, int rounds) {
    Editor editor(mesh);
    for (int r = 0; r < rounds; ++r) {
        for (int pass = 0; pass < 4; ++pass)
            if (editor.collapsePass(0.75f * edge, 1.4f * edge) == 0)
                break;
        editor.flipPass();
        editor.relax(f, 0.5f * edge);
    }
    editor.flipPass();
    editor.relax(f, 0.5f * edge);
    editor.finish();
}

void compact(TriMesh& mesh) {
    std::vector<Index> remap(mesh.positions.size(), ~Index(0));
    std::vector<glm::vec3> positions;
    positions.reserve(mesh.positions.size());
    for (glm::uvec3& t : mesh.triangles)
        for (int e = 0; e < 3; ++e) {
            Index& r = remap[t[e]];
            if (r == ~Index(0)) {
                r = Index(positions.size());
                positions.push_back(mesh.positions[t[e]]);
            }
            t[e] = r;
        }
    mesh.positions.swap(positions);
}

} // namespace hc::mesh

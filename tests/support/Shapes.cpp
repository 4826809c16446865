#include "support/Shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace mrmesh::test {

TriangleMesh tetrahedron() {
    TriangleMesh m;
    m.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    m.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    return m;
}

TriangleMesh cube() {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                   {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    return m;
}

TriangleMesh torus(int n, int m, double R, double r) {
    TriangleMesh t;
    const double twoPi = 2 * std::numbers::pi;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            double u = twoPi * i / n, v = twoPi * j / m;
            t.positions.push_back(
                {(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
        }
    auto id = [&](int i, int j) { return VertexId(((i + n) % n) * m + (j + m) % m); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            t.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            t.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return t;
}

TriangleMesh disk(int rings, int segments) {
    TriangleMesh d;
    d.positions.push_back({0, 0, 0});
    for (int k = 1; k <= rings; ++k)
        for (int s = 0; s < segments; ++s) {
            double a = 2 * std::numbers::pi * s / segments, rad = double(k) / rings;
            d.positions.push_back({rad * std::cos(a), rad * std::sin(a), 0});
        }
    auto id = [&](int k, int s) {
        return k == 0 ? VertexId(0) : VertexId(1 + (k - 1) * segments + (s % segments));
    };
    for (int s = 0; s < segments; ++s) d.triangles.push_back({id(0, 0), id(1, s), id(1, s + 1)});
    for (int k = 1; k < rings; ++k)
        for (int s = 0; s < segments; ++s) {
            d.triangles.push_back({id(k, s), id(k + 1, s), id(k + 1, s + 1)});
            d.triangles.push_back({id(k, s), id(k + 1, s + 1), id(k, s + 1)});
        }
    return d;
}

TriangleMesh grid(int nx, int ny, double size) {
    TriangleMesh g;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) g.positions.push_back({size * i / nx, size * j / ny, 0});
    auto id = [&](int i, int j) { return VertexId(j * (nx + 1) + i); };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            g.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            g.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return g;
}

TriangleMesh icosphere(int subdivisions, double radius) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    TriangleMesh s;
    s.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    s.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<VertexId, VertexId>, VertexId> mid;
        auto midpoint = [&](VertexId a, VertexId b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            VertexId id = VertexId(s.positions.size());
            s.positions.push_back((s.positions[a] + s.positions[b]) * 0.5);
            mid.emplace(key, id);
            return id;
        };
        std::vector<Triangle> next;
        for (const Triangle& f : s.triangles) {
            VertexId a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
            next.push_back({f[0], a, c});
            next.push_back({f[1], b, a});
            next.push_back({f[2], c, b});
            next.push_back({a, b, c});
        }
        s.triangles = std::move(next);
    }
    for (Vec3& p : s.positions) p = p * (radius / norm(p));
    return s;
}

TriangleMesh cone(int segments, bool closed) {
    TriangleMesh c;
    c.positions.push_back({0, 0, 1});
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * std::numbers::pi * i / segments;
        c.positions.push_back({std::cos(a), std::sin(a), 0});
    }
    const VertexId bottom = VertexId(segments + 1);
    if (closed) c.positions.push_back({0, 0, 0});
    for (int i = 0; i < segments; ++i) {
        const VertexId a = VertexId(1 + i), b = VertexId(1 + (i + 1) % segments);
        c.triangles.push_back({0, a, b});
        if (closed) c.triangles.push_back({bottom, b, a});
    }
    return c;
}

TriangleMesh translated(TriangleMesh mesh, const Vec3& offset) {
    for (Vec3& p : mesh.positions) p += offset;
    return mesh;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
    TriangleMesh m = a;
    VertexId base = VertexId(a.positions.size());
    m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
    for (Triangle t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    return m;
}

TriangleMesh twoComponents() {
    return merged(tetrahedron(), translated(cube(), {5, 0, 0}));
}

TriangleMesh pinchedTetrahedra() {
    // The second tetrahedron is the first mirrored through vertex 0 = (1,1,1), sharing it.
    TriangleMesh a = tetrahedron();
    TriangleMesh m = a;
    const Vec3 apex = a.positions[0];
    for (int i = 1; i < 4; ++i) m.positions.push_back(apex * 2.0 - a.positions[i]);
    auto id = [](VertexId v) { return v == 0 ? VertexId(0) : VertexId(v + 3); };
    // A point reflection has determinant -1, so the copied triangles are flipped to stay outward.
    for (Triangle t : a.triangles) m.triangles.push_back({id(t[0]), id(t[2]), id(t[1])});
    return m;
}

} // namespace mrmesh::test

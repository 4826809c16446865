#include "support/SubdividedParametrization.h"

#include "support/Shapes.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mrmesh::test {

double warpWeight(VertexId v) {
    return 1.0 + 0.6 * double((v * 7u) % 4u);
}

TriangleMesh octahedron() {
    TriangleMesh m;
    m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

Parametrization subdividedParametrization(const TriangleMesh& base,
                                          const SubdividedParametrizationOptions& o) {
    const int n = 1 << o.splits;
    Parametrization p;
    p.base.faces = base.triangles;
    p.base.vertexOnMesh.assign(base.vertexCount(), kInvalidId);
    // A lattice point is identified by its integer weights on the base vertices, the same
    // from every face containing it.
    using Key = std::array<std::pair<VertexId, int>, 3>;
    std::map<Key, VertexId> ids;
    for (std::uint32_t f = 0; f < base.faceCount(); ++f) {
        const Triangle& t = base.triangles[f];
        auto vertex = [&](int j, int k) -> std::pair<VertexId, Barycentric> {
            int w[3] = {n - j - k, j, k};
            Key key{};
            int count = 0;
            for (int c = 0; c < 3; ++c)
                if (w[c] > 0) key[count++] = {t[c], w[c]};
            for (int a = 0; a < count; ++a) // at most three entries
                for (int b = a + 1; b < count; ++b)
                    if (key[b] < key[a]) std::swap(key[a], key[b]);
            Barycentric lattice{double(w[0]) / n, double(w[1]) / n, double(w[2]) / n};
            Barycentric param = lattice;
            if (o.warp) {
                double sum = 0;
                for (int c = 0; c < 3; ++c) sum += param[c] *= warpWeight(t[c]);
                for (double& x : param) x /= sum;
            }
            auto [it, inserted] = ids.emplace(key, VertexId(p.mesh.positions.size()));
            if (inserted) {
                Vec3 x = lattice[0] * base.positions[t[0]] + lattice[1] * base.positions[t[1]] +
                         lattice[2] * base.positions[t[2]];
                p.mesh.positions.push_back(o.shape ? o.shape(x) : x);
                if (count == 1) p.base.vertexOnMesh[key[0].first] = it->second;
            }
            return {it->second, param};
        };
        auto addFace = [&](std::pair<VertexId, Barycentric> a, std::pair<VertexId, Barycentric> b,
                           std::pair<VertexId, Barycentric> c) {
            p.mesh.triangles.push_back({a.first, b.first, c.first});
            p.baseFaceOfFace.push_back(f);
            p.cornerParams.push_back(a.second);
            p.cornerParams.push_back(b.second);
            p.cornerParams.push_back(c.second);
        };
        for (int j = 0; j < n; ++j)
            for (int k = 0; j + k < n; ++k) {
                addFace(vertex(j, k), vertex(j + 1, k), vertex(j, k + 1));
                if (j + k + 2 <= n) addFace(vertex(j + 1, k), vertex(j + 1, k + 1), vertex(j, k + 1));
            }
    }
    return p;
}

std::vector<CoarseCase> coarseCases() {
    auto sphere = [](const Vec3& x) { return x / norm(x); };
    auto bump = [](const Vec3& x) {
        Vec3 c{0.3, 0.2, 0.9};
        return x + Vec3{0, 0, 0.4 * std::exp(-4 * squaredNorm(x - c))};
    };
    return {
        {"octahedron", octahedron(), sphere},
        {"icosahedron", icosphere(0), [=](const Vec3& x) { return bump(sphere(x)); }},
        {"tetrahedron", tetrahedron(), sphere},
        {"disk", disk(1, 6), bump},
        {"torus", torus(8, 4), bump},
        {"twoComponents", twoComponents(), {}},
    };
}

} // namespace mrmesh::test

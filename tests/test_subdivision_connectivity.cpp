#include "codec/encode/remesh/resampling/SubdivisionConnectivity.h"
#include "mesh/Topology.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>

using namespace mrmesh;

namespace {

std::uint64_t undirectedEdges(const std::vector<Triangle>& tris) {
    std::set<std::pair<VertexId, VertexId>> e;
    for (const Triangle& t : tris)
        for (int k = 0; k < 3; ++k) e.insert(std::minmax(t[k], t[(k + 1) % 3]));
    return e.size();
}

TriangleMesh asMesh(const std::vector<Triangle>& tris, std::size_t vertices) {
    TriangleMesh m;
    m.positions.resize(vertices);
    m.triangles = tris;
    return m;
}

} // namespace

TEST_CASE("subdivisionCountsFollowTheClosedFormAndKeepTheEulerCharacteristic") {
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        BaseComplex base{c.base.triangles, std::vector<VertexId>(c.base.vertexCount(), 0)};
        SubdivisionConnectivity k = subdivisionConnectivity(base, 4);
        REQUIRE(k.levels() == 4);
        const std::uint64_t r = base.faces.size(), m = base.vertexCount(), e0 = undirectedEdges(base.faces);
        MeshTopology t0 = analyzeTopology(c.base);
        std::uint64_t vertices = m;
        for (int j = 0; j <= 4; ++j) {
            CAPTURE(j);
            // Each split doubles the edges and adds three inside every face:
            // E_j = 2^j E_0 + 3 r 2^(j-1) (2^j - 1); V_j = m + E_0 + ... + E_(j-1).
            const std::uint64_t p2 = 1ull << j;
            const std::uint64_t ej = p2 * e0 + 3 * r * p2 * (p2 - 1) / 2;
            CHECK(k.faces[j].size() == r * p2 * p2);
            CHECK(k.vertexCountAtLevel[j] == vertices);
            CHECK(undirectedEdges(k.faces[j]) == ej);
            MeshTopology tj = analyzeTopology(asMesh(k.faces[j], k.vertexCountAtLevel[j]));
            CHECK(tj.eulerCharacteristic == t0.eulerCharacteristic);
            CHECK(tj.boundaryLoops == t0.boundaryLoops);
            CHECK(tj.components.size() == t0.components.size());
            CHECK(tj.manifold());
            CHECK(tj.misorientedEdges == 0);
            vertices += ej;
        }
        // Closed surfaces: 3r = 2E_0, so V_J = m + E_0 (4^J - 1) / 3.
        if (t0.boundaryLoops == 0) CHECK(k.vertexCount() == m + e0 * (256 - 1) / 3);
    }
}

TEST_CASE("newVerticesFollowTheSpecNumbering") {
    // Re-derives spec/FORMAT.md §9 from its prose, independently of the table-driven code:
    // K⁰'s edges in first-met order; then the two halves of every edge (in edge order) and
    // the three inner edges of every face (in face order, sides of the middle child).
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        BaseComplex base{c.base.triangles, std::vector<VertexId>(c.base.vertexCount(), 0)};
        SubdivisionConnectivity k = subdivisionConnectivity(base, 3);
        for (VertexId v = 0; v < k.baseVertexCount; ++v) CHECK(k.level[v] == 0);
        std::vector<std::pair<VertexId, VertexId>> edges; // directed, in spec order
        {
            std::set<std::pair<VertexId, VertexId>> seen;
            for (const Triangle& t : base.faces)
                for (int e = 0; e < 3; ++e)
                    if (seen.insert(std::minmax(t[e], t[(e + 1) % 3])).second)
                        edges.push_back({t[e], t[(e + 1) % 3]});
        }
        for (int j = 1; j <= 3; ++j) {
            const std::vector<Triangle>& coarse = k.faces[j - 1];
            const VertexId first = k.vertexCountAtLevel[j - 1];
            REQUIRE(k.vertexCountAtLevel[j] == first + edges.size());
            std::map<std::pair<VertexId, VertexId>, VertexId> midpoint;
            for (std::size_t e = 0; e < edges.size(); ++e) {
                const VertexId v = first + VertexId(e);
                CHECK(k.level[v] == j);
                CHECK(k.parents[v][0] == edges[e].first);
                CHECK(k.parents[v][1] == edges[e].second);
                midpoint[std::minmax(edges[e].first, edges[e].second)] = v;
                const auto [a, b] = edges[e];
                std::uint32_t s = k.parentEdgeSides[v][0];
                CHECK(coarse[s / 3][s % 3] == a);
                CHECK(coarse[s / 3][(s % 3 + 1) % 3] == b);
                if (std::uint32_t s2 = k.parentEdgeSides[v][1]; s2 != kInvalidId) {
                    CHECK(coarse[s2 / 3][s2 % 3] == b);
                    CHECK(coarse[s2 / 3][(s2 % 3 + 1) % 3] == a);
                }
            }
            std::vector<std::pair<VertexId, VertexId>> finer;
            for (std::size_t e = 0; e < edges.size(); ++e) {
                const VertexId m = first + VertexId(e);
                finer.push_back({edges[e].first, m});
                finer.push_back({m, edges[e].second});
            }
            for (const Triangle& t : coarse) {
                VertexId n[3];
                for (int e = 0; e < 3; ++e) n[e] = midpoint.at(std::minmax(t[e], t[(e + 1) % 3]));
                for (int e = 0; e < 3; ++e) finer.push_back({n[e], n[(e + 1) % 3]});
            }
            edges = std::move(finer);
        }
    }
}

TEST_CASE("childrenOfAFaceFollowTheDocumentedCornerOrder") {
    BaseComplex base{test::octahedron().triangles, std::vector<VertexId>(6, 0)};
    SubdivisionConnectivity k = subdivisionConnectivity(base, 2);
    for (int j = 1; j <= 2; ++j)
        for (FaceId t = 0; t < k.faces[j - 1].size(); ++t) {
            const Triangle& f = k.faces[j - 1][t];
            auto mid = [&](int e) {
                for (VertexId v = k.vertexCountAtLevel[j - 1]; v < k.vertexCountAtLevel[j]; ++v)
                    if (std::minmax(k.parents[v][0], k.parents[v][1]) == std::minmax(f[e], f[(e + 1) % 3]))
                        return v;
                return kInvalidId;
            };
            VertexId ab = mid(0), bc = mid(1), ca = mid(2);
            CHECK(k.faces[j][4 * t + 0] == Triangle{f[0], ab, ca});
            CHECK(k.faces[j][4 * t + 1] == Triangle{ab, f[1], bc});
            CHECK(k.faces[j][4 * t + 2] == Triangle{ca, bc, f[2]});
            CHECK(k.faces[j][4 * t + 3] == Triangle{ab, bc, ca});
            for (int i = 0; i < 4; ++i)
                CHECK(SubdivisionConnectivity::baseFaceOf(4 * t + i, j) ==
                      SubdivisionConnectivity::baseFaceOf(t, j - 1));
        }
}

#include "mesh/Error.h"
#include "mesh/HalfedgeMesh.h"
#include "mesh/Topology.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <set>

using namespace mrmesh;

namespace {

void checkClosedGenus(const TriangleMesh& m, std::int64_t genus) {
    MeshTopology t = analyzeTopology(m);
    CHECK(t.manifold());
    CHECK(t.orientable);
    CHECK(t.components.size() == 1);
    CHECK(t.boundaryLoops == 0);
    CHECK(t.eulerCharacteristic == 2 - 2 * genus);
    REQUIRE(t.genus.has_value());
    CHECK(*t.genus == genus);
}

} // namespace

TEST_CASE("topologyOfClosedShapesGivesTheirGenus") {
    checkClosedGenus(test::tetrahedron(), 0);
    checkClosedGenus(test::cube(), 0);
    checkClosedGenus(test::icosphere(2), 0);
    checkClosedGenus(test::torus(12, 8), 1);
}

TEST_CASE("topologyOfDiskHasOneBoundaryLoopAndGenusZero") {
    MeshTopology t = analyzeTopology(test::disk(4, 12));
    CHECK(t.manifold());
    CHECK(t.boundaryLoops == 1);
    CHECK(t.eulerCharacteristic == 1);
    REQUIRE(t.genus.has_value());
    CHECK(*t.genus == 0);
}

TEST_CASE("topologyCountsComponentsSeparately") {
    MeshTopology t = analyzeTopology(test::twoComponents());
    REQUIRE(t.components.size() == 2);
    CHECK(t.components[0].faces == 4);
    CHECK(t.components[1].faces == 12);
    CHECK(t.components[0].eulerCharacteristic == 2);
    CHECK(t.components[1].eulerCharacteristic == 2);
    CHECK(*t.genus == 0);
}

TEST_CASE("topologyDetectsPinchedVertexAsNonManifold") {
    MeshTopology t = analyzeTopology(test::pinchedTetrahedra());
    CHECK(t.nonManifoldEdges == 0);
    CHECK(t.nonManifoldVertices == 1);
    CHECK_FALSE(t.manifold());
    CHECK_FALSE(t.genus.has_value());
}

TEST_CASE("topologyDetectsEdgeWithThreeFaces") {
    TriangleMesh book;
    book.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    book.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    MeshTopology t = analyzeTopology(book);
    CHECK(t.nonManifoldEdges == 1);
    CHECK_FALSE(t.manifold());
}

TEST_CASE("topologyDetectsInconsistentOrientation") {
    TriangleMesh m = test::cube();
    std::swap(m.triangles[3][1], m.triangles[3][2]);
    MeshTopology t = analyzeTopology(m);
    CHECK(t.manifold());
    CHECK(t.orientable); // still orientable: flipping the face back fixes it
    CHECK(t.misorientedEdges == 3);
}

TEST_CASE("halfedgeMeshTurnsAroundEveryVertex") {
    for (const TriangleMesh& m :
         {test::icosphere(1), test::torus(10, 6), test::disk(3, 10), test::twoComponents()}) {
        HalfedgeMesh h(m);
        CHECK(h.halfedgeCount() == 3 * m.triangles.size());
        std::vector<std::uint32_t> corners(m.positions.size(), 0);
        for (const Triangle& t : m.triangles)
            for (VertexId v : t) ++corners[v];
        for (VertexId v = 0; v < h.vertexCount(); ++v) {
            std::set<FaceId> faces;
            h.forEachOutgoing(v, [&](HalfedgeId e) {
                CHECK(h.from(e) == v);
                faces.insert(HalfedgeMesh::face(e));
            });
            CHECK(faces.size() == corners[v]);
        }
        for (HalfedgeId e = 0; e < h.halfedgeCount(); ++e) {
            CHECK(HalfedgeMesh::next(HalfedgeMesh::next(HalfedgeMesh::next(e))) == e);
            if (!h.isBoundaryHalfedge(e)) {
                CHECK(h.opposite(h.opposite(e)) == e);
                CHECK(h.from(h.opposite(e)) == h.to(e));
            }
        }
    }
}

TEST_CASE("halfedgeBoundaryLoopsAgreeWithTopology") {
    TriangleMesh twoDisks = test::merged(test::disk(3, 8), test::translated(test::disk(2, 5), {5, 0, 0}));
    HalfedgeMesh h(twoDisks);
    auto loops = h.boundaryLoops();
    CHECK(loops.size() == analyzeTopology(twoDisks).boundaryLoops);
    REQUIRE(loops.size() == 2);
    CHECK(loops[0].size() == 8);
    CHECK(loops[1].size() == 5);
    for (const auto& loop : loops)
        for (std::size_t i = 0; i < loop.size(); ++i)
            CHECK(h.to(loop[i]) == h.from(loop[(i + 1) % loop.size()]));
    CHECK(h.componentCount() == 2);
    CHECK(h.valence(0) == 8);
    CHECK(h.isBoundaryVertex(17)); // first vertex of the outer ring (ring 3 of 3)
    CHECK(h.valence(17) == 4);     // three faces, four edges
    CHECK_FALSE(h.isBoundaryVertex(1));
    CHECK_FALSE(h.isBoundaryVertex(0));
}

TEST_CASE("halfedgeMeshRefusesNonManifoldInput") {
    CHECK_THROWS_AS(HalfedgeMesh(test::pinchedTetrahedra()), Error);
    TriangleMesh flipped = test::cube();
    std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
    CHECK_THROWS_AS(HalfedgeMesh{flipped}, Error);
}

TEST_CASE("halfedgeMeshAndTopologyHandleAVertexOfHugeValence") {
    // One fan of 200,000 triangles: quadratic neighbour searches at the hub would never finish.
    TriangleMesh fan = test::disk(1, 200000);
    HalfedgeMesh h(fan);
    CHECK(h.valence(0) == 200000);
    CHECK(h.boundaryLoops().size() == 1);
    MeshTopology t = analyzeTopology(fan);
    CHECK(t.manifold());
    CHECK(*t.genus == 0);
}

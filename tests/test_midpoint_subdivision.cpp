// Exact midpoint 4-to-1 subdivision for coarse inputs of the §5.1 tiling.
#include "codec/encode/remesh/tiles/MidpointSubdivision.h"
#include "codec/encode/remesh/tiles/RefinedTiling.h"
#include "mesh/HalfedgeMesh.h"
#include "mesh/Topology.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace mrmesh;

namespace {

double area(const TriangleMesh& m, const Triangle& t) {
    return 0.5 * norm(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
}

// Largest distance of p from the triangle's plane and barycentric coordinates of p (in the plane).
void barycentric(const TriangleMesh& m, const Triangle& t, const Vec3& p, double& offPlane, Vec3& bary) {
    Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    Vec3 n = cross(b - a, c - a);
    double n2 = dot(n, n);
    offPlane = std::abs(dot(p - a, n)) / std::sqrt(n2);
    bary = {dot(cross(c - b, p - b), n) / n2, dot(cross(a - c, p - c), n) / n2,
            dot(cross(b - a, p - a), n) / n2};
}

void checkExactRefinement(const TriangleMesh& m) {
    SubdividedMesh s = subdivideMidpoint(m);
    REQUIRE(s.mesh.triangles.size() == 4 * m.triangles.size());
    REQUIRE(s.originalFace.size() == s.mesh.triangles.size());
    const double scale = surfaceBoundingBox(m).diagonal();
    for (VertexId v = 0; v < m.positions.size(); ++v) CHECK(s.mesh.positions[v] == m.positions[v]);
    std::vector<double> childArea(m.triangles.size(), 0.0);
    for (FaceId f = 0; f < s.mesh.triangles.size(); ++f) {
        const Triangle& parent = m.triangles[s.originalFace[f]];
        for (VertexId v : s.mesh.triangles[f]) {
            double off;
            Vec3 bary;
            barycentric(m, parent, s.mesh.positions[v], off, bary);
            CHECK(off <= 1e-12 * scale);
            for (int k = 0; k < 3; ++k) CHECK(bary[k] >= -1e-12);
        }
        childArea[s.originalFace[f]] += area(s.mesh, s.mesh.triangles[f]);
    }
    for (FaceId f = 0; f < m.triangles.size(); ++f)
        CHECK(std::abs(childArea[f] - area(m, m.triangles[f])) <=
              1e-12 * std::max(1.0, area(m, m.triangles[f])));
    MeshTopology before = analyzeTopology(m), after = analyzeTopology(s.mesh);
    CHECK(after.eulerCharacteristic == before.eulerCharacteristic);
    CHECK(after.boundaryLoops == before.boundaryLoops);
    CHECK(after.components.size() == before.components.size());
    CHECK(after.genus == before.genus);
    CHECK(after.manifold());
    CHECK(after.orientable);
    // Orientation kept: the halfedge structure accepts it.
    CHECK_NOTHROW(HalfedgeMesh{s.mesh});
}

// Edge counts of the boundary loops, ascending.
std::vector<std::size_t> boundaryLoopLengths(const TriangleMesh& m) {
    std::vector<std::size_t> lengths;
    for (const std::vector<HalfedgeId>& loop : HalfedgeMesh(m).boundaryLoops())
        lengths.push_back(loop.size());
    std::sort(lengths.begin(), lengths.end());
    return lengths;
}

} // namespace

TEST_CASE("midpointSubdivisionKeepsTheSurfaceAndTopology") {
    checkExactRefinement(test::tetrahedron());
    checkExactRefinement(test::cube());
    checkExactRefinement(test::torus(8, 6));
    checkExactRefinement(test::disk(3, 8));
    checkExactRefinement(test::twoComponents());
}

TEST_CASE("midpointSubdivisionSharesEachEdgeMidpoint") {
    TriangleMesh m = test::icosphere(1);
    SubdividedMesh s = subdivideMidpoint(m);
    MeshTopology t = analyzeTopology(m);
    CHECK(s.mesh.positions.size() == m.positions.size() + t.edges);
}

TEST_CASE("refinementRuleAsksForLevelsOnlyForCoarseMeshes") {
    CHECK(refinementLevelsForTiling(test::tetrahedron()) > 0);
    CHECK(refinementLevelsForTiling(test::twoComponents()) > 0);
    CHECK(refinementLevelsForTiling(test::icosphere(3)) == 0);
    CHECK(minimumTilesForTopology(0, 0) == 4);
    CHECK(minimumTilesForTopology(1, 0) == 7);
    // A disk's smallest base complex is one triangle, an annulus's the six triangles between
    // two triangular loops: three boundary tiles per loop and nothing more.
    CHECK(minimumTilesForTopology(0, 1) == 3);
    CHECK(minimumTilesForTopology(0, 2) == 6);
    CHECK(minimumTilesForTopology(1, 1) > minimumTilesForTopology(1, 0));
    // After refining by the rule's levels, the rule asks for nothing more.
    TriangleMesh m = test::tetrahedron();
    std::uint32_t levels = refinementLevelsForTiling(m);
    for (std::uint32_t i = 0; i < levels; ++i) m = subdivideMidpoint(m).mesh;
    CHECK(refinementLevelsForTiling(m) == 0);
}

TEST_CASE("refinementRuleGivesShortBoundaryLoopsEnoughEdgesForThreeBoundaryTiles") {
    TriangleMesh triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.triangles = {{0, 1, 2}};
    CHECK(boundaryLoopLengths(triangle) == std::vector<std::size_t>{3});
    // Two levels are the least that give a triangle an interior vertex (where its three tiles
    // must meet) and a loop of 12 edges, four for each boundary tile.
    RefinementRule loopsOnly;
    loopsOnly.facesPerTile = 1;
    CHECK(refinementLevelsForTiling(triangle, loopsOnly) == 2);
    TriangleMesh m = triangle;
    for (int i = 0; i < 2; ++i) m = subdivideMidpoint(m).mesh;
    CHECK(boundaryLoopLengths(m) == std::vector<std::size_t>{12});
    CHECK(refinementLevelsForTiling(m, loopsOnly) == 0);
    // A fine disk with a long loop asks for nothing.
    CHECK(refinementLevelsForTiling(test::disk(16, 48)) == 0);
    CHECK(boundaryLoopLengths(test::disk(16, 48)) == std::vector<std::size_t>{48});
}

TEST_CASE("refinementStopsAtTheFaceBudget") {
    // A single triangle wants three or more levels (64+ faces); a budget of 20 faces allows
    // two: 1 -> 4 -> 16.
    TriangleMesh triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.triangles = {{0, 1, 2}};
    RefinementRule rule;
    rule.maxRefinedFaces = 20;
    RefinedTiling r = tileWithRefinement(triangle, VoronoiOptions{}, rule);
    CHECK(r.mesh.faceCount() == 16);
    CHECK(r.levels == 2);
    CHECK(refinementLevelsForTiling(triangle) > 2);
}

TEST_CASE("selectiveMidpointSubdivisionSplitsOnlyTheChosenComponent") {
    // twoComponents: a tetrahedron (faces 0-3) and a cube (faces 4-15).
    const TriangleMesh m = test::twoComponents();
    const HalfedgeMesh he(m);
    std::vector<std::uint8_t> split(m.faceCount(), 0);
    for (FaceId f = 0; f < m.faceCount(); ++f) split[f] = he.faceComponents()[f] == 0;
    const std::size_t splitCount = std::size_t(std::count(split.begin(), split.end(), 1));
    REQUIRE(splitCount > 0);
    REQUIRE(splitCount < m.faceCount());
    SubdividedMesh s = subdivideMidpoint(m, split);
    CHECK(s.mesh.faceCount() == m.faceCount() + 3 * splitCount);
    REQUIRE(s.originalFace.size() == s.mesh.faceCount());
    std::vector<double> childArea(m.faceCount(), 0.0);
    std::vector<int> children(m.faceCount(), 0);
    for (FaceId f = 0; f < s.mesh.faceCount(); ++f) {
        const FaceId parent = s.originalFace[f];
        ++children[parent];
        childArea[parent] += area(s.mesh, s.mesh.triangles[f]);
        if (!split[parent]) CHECK(s.mesh.triangles[f] == m.triangles[parent]);
    }
    for (FaceId f = 0; f < m.faceCount(); ++f) {
        CHECK(children[f] == (split[f] ? 4 : 1));
        CHECK(std::abs(childArea[f] - area(m, m.triangles[f])) <=
              1e-12 * std::max(1.0, area(m, m.triangles[f])));
    }
    // The kept component's vertices gain no midpoint; only the split one's edges do.
    const MeshTopology before = analyzeTopology(m), after = analyzeTopology(s.mesh);
    CHECK(after.eulerCharacteristic == before.eulerCharacteristic);
    CHECK(after.components.size() == before.components.size());
    CHECK(after.manifold());
    CHECK_NOTHROW(HalfedgeMesh{s.mesh});
}

TEST_CASE("localMidpointSubdivisionBisectsTheNeighboursSoThatNoTJunctionIsLeft") {
    const TriangleMesh m = test::icosphere(1);
    std::vector<std::uint8_t> split(m.faceCount(), 0);
    split[0] = 1;
    SubdividedMesh s = subdivideMidpoint(m, split);
    // Face 0 in four, each of its three neighbours in two, the rest kept.
    CHECK(s.facesSplit == 1);
    CHECK(s.facesBisected == 3);
    CHECK(s.mesh.faceCount() == m.faceCount() + 3 + 3);
    CHECK(s.mesh.vertexCount() == m.vertexCount() + 3);
    std::vector<double> childArea(m.faceCount(), 0.0);
    for (FaceId f = 0; f < s.mesh.faceCount(); ++f)
        childArea[s.originalFace[f]] += area(s.mesh, s.mesh.triangles[f]);
    for (FaceId f = 0; f < m.faceCount(); ++f)
        CHECK(std::abs(childArea[f] - area(m, m.triangles[f])) <= 1e-12 * area(m, m.triangles[f]));
    // A T-junction would leave the split edges' halves unmatched: boundary where there was none.
    const MeshTopology after = analyzeTopology(s.mesh);
    CHECK(after.boundaryLoops == 0);
    CHECK(after.manifold());
    CHECK(after.eulerCharacteristic == 2);
    CHECK_NOTHROW(HalfedgeMesh{s.mesh});
    CHECK_THROWS_AS(subdivideMidpoint(m, std::vector<std::uint8_t>(m.faceCount() + 1, 1)),
                    std::invalid_argument);
}

TEST_CASE("localMidpointSubdivisionSplitsAFaceWithTwoSplitEdgesWhole") {
    // Splitting two faces that share a neighbour through two of its edges: the closure splits
    // that neighbour 4-to-1 as well, then bisects the faces beyond.
    const TriangleMesh m = test::grid(4, 4);
    // Face 3 (the upper triangle of the second cell) shares an edge with face 0 (the lower
    // triangle of the first) and one with face 2 (the lower triangle of the second).
    std::vector<std::uint8_t> split(m.faceCount(), 0);
    split[0] = split[2] = 1;
    SubdividedMesh s = subdivideMidpoint(m, split);
    CHECK(s.facesSplit >= 3);
    std::vector<int> children(m.faceCount(), 0);
    for (FaceId f : s.originalFace) ++children[f];
    CHECK(children[3] == 4);
    for (int c : children) CHECK((c == 1 || c == 2 || c == 4));
    const MeshTopology before = analyzeTopology(m), after = analyzeTopology(s.mesh);
    CHECK(after.boundaryLoops == before.boundaryLoops);
    CHECK(after.eulerCharacteristic == before.eulerCharacteristic);
    CHECK_NOTHROW(HalfedgeMesh{s.mesh});
}

TEST_CASE("tilingLengthensASmallHoleByLocalRefinementOnly") {
    // A fine sheet with a hole of two triangles (a loop of 4 edges, short of the 12 its three
    // boundary tiles need): only the faces at the hole are refined, not the sheet.
    TriangleMesh m = test::grid(80, 80);
    // Remove the two triangles of one cell in the middle.
    const std::size_t cell = 2 * (40 * 80 + 40);
    m.triangles.erase(m.triangles.begin() + std::ptrdiff_t(cell),
                      m.triangles.begin() + std::ptrdiff_t(cell + 2));
    REQUIRE(analyzeTopology(m).boundaryLoops == 2);
    RefinedTiling r = tileWithRefinement(m);
    REQUIRE_FALSE(r.useOriginalAsBase);
    CHECK(r.loopsLengthened >= 1);
    CHECK(r.mesh.faceCount() < m.faceCount() + 400); // a whole level would add 3 faces per face
    for (const std::size_t n : boundaryLoopLengths(r.mesh)) CHECK(n >= RefinementRule{}.minLoopEdges);
    // The refined sheet covers each input face exactly.
    std::vector<double> childArea(m.faceCount(), 0.0);
    for (FaceId f = 0; f < r.mesh.faceCount(); ++f)
        childArea[r.originalFace[f]] += area(r.mesh, r.mesh.triangles[f]);
    for (FaceId f = 0; f < m.faceCount(); ++f)
        CHECK(std::abs(childArea[f] - area(m, m.triangles[f])) <= 1e-12 * area(m, m.triangles[f]));
    CHECK(analyzeTopology(r.mesh).eulerCharacteristic == analyzeTopology(m).eulerCharacteristic);
}

TEST_CASE("refinementForTilingRefinesOnlyTheComponentsThatAreTooCoarse") {
    // A fine sphere beside a stray tetrahedron: before, the whole mesh went through the
    // tetrahedron's levels, multiplying the sphere's faces by 4^levels.
    const TriangleMesh sphere = test::icosphere(4);
    const TriangleMesh m = test::merged(sphere, test::translated(test::tetrahedron(), {5, 0, 0}));
    const std::vector<std::uint32_t> levels = refinementLevelsPerComponent(HalfedgeMesh(m));
    REQUIRE(levels.size() == 2);
    CHECK(levels[0] == 0);
    CHECK(levels[1] > 0);
    RefinedTiling r = tileWithRefinement(m);
    REQUIRE_FALSE(r.useOriginalAsBase);
    CHECK(r.levels == levels[1]);
    std::size_t sphereFaces = 0;
    for (FaceId f : r.originalFace) sphereFaces += f < sphere.faceCount();
    CHECK(sphereFaces == sphere.faceCount());
    CHECK(r.mesh.faceCount() ==
          sphere.faceCount() + test::tetrahedron().faceCount() * (std::size_t(1) << (2 * levels[1])));
}

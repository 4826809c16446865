// Voronoi-like tiles (Eck et al. §5.1): the tilings are checked against properties computed
// here from the faces alone, independently of the library's own condition checks.
#include "codec/encode/remesh/tiles/DualGraph.h"
#include "codec/encode/remesh/tiles/RefinedTiling.h"
#include "codec/encode/remesh/tiles/SiteSelection.h"
#include "codec/encode/remesh/tiles/VoronoiTiles.h"
#include "mesh/HalfedgeMesh.h"
#include "mesh/Topology.h"
#include "support/ReadForTests.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <utility>

using namespace mrmesh;

namespace {

using Edge = std::pair<VertexId, VertexId>;
Edge undirected(VertexId a, VertexId b) {
    return std::minmax(a, b);
}

struct FaceTopology {
    std::map<Edge, std::vector<FaceId>> edgeFaces;
    std::vector<std::set<FaceId>> vertexFaces;
    std::set<VertexId> boundaryVertices;
};

FaceTopology faceTopology(const TriangleMesh& m) {
    FaceTopology t;
    t.vertexFaces.resize(m.positions.size());
    for (FaceId f = 0; f < m.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            t.edgeFaces[undirected(m.triangles[f][k], m.triangles[f][(k + 1) % 3])].push_back(f);
            t.vertexFaces[m.triangles[f][k]].insert(f);
        }
    for (const auto& [e, faces] : t.edgeFaces)
        if (faces.size() == 1) {
            t.boundaryVertices.insert(e.first);
            t.boundaryVertices.insert(e.second);
        }
    return t;
}

constexpr std::uint32_t kOut = std::numeric_limits<std::uint32_t>::max();

// Tiles of the faces around v, plus kOut on the boundary.
std::set<std::uint32_t> tilesAt(const FaceTopology& ft, const VoronoiTiling& vt, VertexId v) {
    std::set<std::uint32_t> s;
    for (FaceId f : ft.vertexFaces[v]) s.insert(vt.tileOfFace[f]);
    if (ft.boundaryVertices.count(v)) s.insert(kOut);
    return s;
}

void checkTileIsDisk(const TriangleMesh& m, const VoronoiTiling& vt, std::uint32_t t,
                     const std::vector<FaceId>& faces) {
    std::set<VertexId> verts;
    std::map<Edge, int> edgeUse;
    std::map<VertexId, std::vector<VertexId>> boundaryOut; // directed boundary edges of the tile
    for (FaceId f : faces)
        for (int k = 0; k < 3; ++k) {
            verts.insert(m.triangles[f][k]);
            ++edgeUse[undirected(m.triangles[f][k], m.triangles[f][(k + 1) % 3])];
        }
    for (FaceId f : faces)
        for (int k = 0; k < 3; ++k) {
            VertexId a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
            if (edgeUse[undirected(a, b)] == 1) boundaryOut[a].push_back(b);
        }
    std::int64_t chi = std::int64_t(verts.size()) - std::int64_t(edgeUse.size()) + std::int64_t(faces.size());
    CHECK_MESSAGE(chi == 1, "tile " << t << " has Euler characteristic " << chi);
    // One boundary loop, and no vertex on it twice (a pinch).
    std::size_t boundaryEdges = 0;
    bool pinched = false;
    for (const auto& [v, outs] : boundaryOut) {
        boundaryEdges += outs.size();
        pinched |= outs.size() != 1;
    }
    CHECK_MESSAGE(!pinched, "tile " << t << " is pinched");
    REQUIRE(!boundaryOut.empty());
    std::size_t loopLength = 0;
    VertexId start = boundaryOut.begin()->first, v = start;
    do {
        v = boundaryOut[v].front();
        ++loopLength;
    } while (v != start && loopLength <= boundaryEdges);
    CHECK_MESSAGE(loopLength == boundaryEdges, "tile " << t << " has several boundary loops");
    // Connected through edges.
    std::set<FaceId> inTile(faces.begin(), faces.end()), seen{faces.front()};
    std::vector<FaceId> stack{faces.front()};
    FaceTopology ft; // local edge->faces for the tile
    std::map<Edge, std::vector<FaceId>> local;
    for (FaceId f : faces)
        for (int k = 0; k < 3; ++k)
            local[undirected(m.triangles[f][k], m.triangles[f][(k + 1) % 3])].push_back(f);
    while (!stack.empty()) {
        FaceId f = stack.back();
        stack.pop_back();
        for (int k = 0; k < 3; ++k)
            for (FaceId g : local[undirected(m.triangles[f][k], m.triangles[f][(k + 1) % 3])])
                if (seen.insert(g).second) stack.push_back(g);
    }
    CHECK_MESSAGE(seen.size() == faces.size(), "tile " << t << " is not connected");
    (void)vt;
}

// Every property of a satisfied tiling, computed from the faces.
void checkTiling(const TriangleMesh& m, const VoronoiTiling& vt) {
    REQUIRE_MESSAGE(vt.satisfied, vt.reason);
    const std::uint32_t nt = vt.tileCount();
    REQUIRE(vt.tileOfFace.size() == m.triangles.size());
    std::vector<std::vector<FaceId>> facesOfTile(nt);
    for (FaceId f = 0; f < m.triangles.size(); ++f) {
        REQUIRE(vt.tileOfFace[f] < nt);
        facesOfTile[vt.tileOfFace[f]].push_back(f);
    }
    for (std::uint32_t t = 0; t < nt; ++t) {
        REQUIRE(vt.tileOfFace[vt.siteFace[t]] == t);
        checkTileIsDisk(m, vt, t, facesOfTile[t]);
    }

    const FaceTopology ft = faceTopology(m);
    // Condition (3): at most three tiles at a vertex, the outside counted.
    std::vector<std::array<std::uint32_t, 3>> interiorCorners;
    std::set<VertexId> cornerVertices;
    for (VertexId v = 0; v < m.positions.size(); ++v) {
        if (ft.vertexFaces[v].empty()) continue;
        auto s = tilesAt(ft, vt, v);
        CHECK_MESSAGE(s.size() <= 3, "vertex " << v << " has " << s.size() << " tiles");
        if (s.size() == 3) {
            cornerVertices.insert(v);
            if (!s.count(kOut)) interiorCorners.push_back({*s.begin(), *std::next(s.begin()), *s.rbegin()});
        }
    }
    // Condition (2): the edges between two tiles form one chain (components of the edge graph).
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<Edge>> pairEdges;
    for (const auto& [e, faces] : ft.edgeFaces) {
        std::uint32_t a = vt.tileOfFace[faces[0]];
        std::uint32_t b = faces.size() > 1 ? vt.tileOfFace[faces[1]] : kOut;
        if (a != b) pairEdges[std::minmax(a, b)].push_back(e);
    }
    std::map<std::uint32_t, std::size_t> realCutsOfComponent;
    for (const auto& [pair, edges] : pairEdges) {
        std::map<VertexId, std::vector<std::size_t>> at;
        for (std::size_t i = 0; i < edges.size(); ++i) {
            at[edges[i].first].push_back(i);
            at[edges[i].second].push_back(i);
        }
        std::vector<bool> seen(edges.size(), false);
        std::vector<std::size_t> stack{0};
        seen[0] = true;
        std::size_t reached = 1;
        while (!stack.empty()) {
            std::size_t i = stack.back();
            stack.pop_back();
            for (VertexId v : {edges[i].first, edges[i].second})
                for (std::size_t j : at[v])
                    if (!seen[j]) {
                        seen[j] = true;
                        ++reached;
                        stack.push_back(j);
                    }
        }
        CHECK_MESSAGE(reached == edges.size(),
                      "tiles " << pair.first << " and " << pair.second << " share several cuts");
        // A chain, not a closed loop: it has ends, and they are corners.
        std::size_t ends = 0;
        for (const auto& [v, incident] : at)
            if (incident.size() == 1) {
                ++ends;
                CHECK(cornerVertices.count(v) == 1);
            }
        CHECK_MESSAGE(ends == 2, "cut between " << pair.first << " and " << pair.second << " is closed");
        if (pair.second != kOut) ++realCutsOfComponent[vt.componentOfTile[pair.first]];
    }
    // The library's cut list agrees with the independent count.
    std::size_t listed = 0;
    for (const TileCut& c : vt.cuts) {
        ++listed;
        std::uint32_t b = c.tileB == kOutsideTile ? kOut : c.tileB;
        CHECK(pairEdges.count(std::minmax(c.tileA, b)) == 1);
        CHECK(c.halfedges.size() == pairEdges[std::minmax(c.tileA, b)].size());
    }
    CHECK(listed == pairEdges.size());

    // Boundary tiles (those with a boundary edge) have their site on the boundary, with v_k
    // strictly inside their boundary chain; interior tiles have none.
    std::vector<bool> boundaryTile(nt, false);
    for (const auto& [e, faces] : ft.edgeFaces)
        if (faces.size() == 1) boundaryTile[vt.tileOfFace[faces[0]]] = true;
    for (std::uint32_t t = 0; t < nt; ++t) {
        if (!boundaryTile[t]) {
            CHECK(vt.boundarySiteVertex[t] == kInvalidId);
            continue;
        }
        VertexId vk = vt.boundarySiteVertex[t];
        REQUIRE(vk != kInvalidId);
        const Triangle& site = m.triangles[vt.siteFace[t]];
        CHECK(std::find(site.begin(), site.end(), vk) != site.end());
        CHECK(tilesAt(ft, vt, vk) == std::set<std::uint32_t>{t, kOut});
    }

    // The dual base complex (a vertex per tile, an edge per real-real cut, a face per interior
    // corner) has M's Euler characteristic, component by component.
    MeshTopology topo = analyzeTopology(m);
    std::map<std::uint32_t, std::int64_t> tilesOf, cornersOf;
    for (std::uint32_t t = 0; t < nt; ++t) ++tilesOf[vt.componentOfTile[t]];
    for (const auto& c : interiorCorners) ++cornersOf[vt.componentOfTile[c[0]]];
    REQUIRE(topo.components.size() == tilesOf.size());
    for (std::uint32_t c = 0; c < topo.components.size(); ++c) {
        std::int64_t chi = tilesOf[c] - std::int64_t(realCutsOfComponent[c]) + cornersOf[c];
        CHECK_MESSAGE(chi == topo.components[c].eulerCharacteristic, "component " << c);
    }
    // Simplicial: no two base faces on the same three tiles, every tile of degree >= 3 (cuts
    // with the outside counted), closed components with at least four tiles.
    std::set<std::array<std::uint32_t, 3>> distinctFaces(interiorCorners.begin(), interiorCorners.end());
    CHECK(distinctFaces.size() == interiorCorners.size());
    std::vector<int> degree(nt, 0);
    for (const auto& [pair, edges] : pairEdges) {
        ++degree[pair.first];
        if (pair.second != kOut) ++degree[pair.second];
    }
    for (std::uint32_t t = 0; t < nt; ++t) CHECK(degree[t] >= 3);
    for (std::uint32_t c = 0; c < topo.components.size(); ++c)
        if (topo.components[c].boundaryLoops == 0) CHECK(tilesOf[c] >= 4);
}

// Independent reference: a textbook multi-source Dijkstra (ordered set, no incremental
// updates) with the documented tie-break, smallest (distance, site face).
std::vector<std::uint32_t> referenceTiles(const DualGraph& g, const std::vector<FaceId>& sites) {
    const std::uint32_t n = g.nodeCount();
    std::vector<std::pair<double, FaceId>> key(n, {std::numeric_limits<double>::infinity(), kInvalidId});
    std::set<std::tuple<double, FaceId, FaceId>> open;
    for (FaceId s : sites) {
        key[s] = {0.0, s};
        open.insert({0.0, s, s});
    }
    while (!open.empty()) {
        auto [d, site, f] = *open.begin();
        open.erase(open.begin());
        for (int k = 0; k < 3; ++k) {
            FaceId h = g.neighbor(f, k);
            if (h == kInvalidId) continue;
            std::pair<double, FaceId> cand{d + g.cost(f, k), site};
            if (cand < key[h]) {
                open.erase({key[h].first, key[h].second, h});
                key[h] = cand;
                open.insert({cand.first, cand.second, h});
            }
        }
    }
    std::map<FaceId, std::uint32_t> tileOfSite;
    for (std::uint32_t t = 0; t < sites.size(); ++t) tileOfSite[sites[t]] = t;
    std::vector<std::uint32_t> tiles(n);
    for (FaceId f = 0; f < n; ++f) tiles[f] = tileOfSite.at(key[f].second);
    return tiles;
}

struct TiledMesh {
    TriangleMesh mesh;
    VoronoiTiling tiling;
    double seconds = 0;
};

TiledMesh tile(const TriangleMesh& m, const VoronoiOptions& options = {}) {
    TiledMesh r;
    r.mesh = m;
    HalfedgeMesh he(m);
    auto start = std::chrono::steady_clock::now();
    r.tiling = selectVoronoiTiles(he, m.positions, options);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

void report(const std::string& name, const TiledMesh& t) {
    const SiteCounters& c = t.tiling.sitesAdded;
    MESSAGE(name << ": " << t.mesh.triangles.size() << " faces, " << t.tiling.tileCount() << " tiles, "
                 << t.tiling.rounds << " rounds, " << t.seconds << " s; sites: initial " << c.initial
                 << ", growth disk " << c.growthDisk << ", growth boundary " << c.growthBoundary
                 << ", repairs " << (c.total() - c.initial - c.growthDisk - c.growthBoundary) << "; settled "
                 << t.tiling.settledFaces);
}

// Real meshes go through the documented caller path: tile, and after a failure refine with
// midpoint subdivision and retry. Both the direct attempt and the final result are reported.
// Returns the refined tiling (empty when the mesh is absent).
RefinedTiling checkSharedMesh(const std::string& file) {
    std::string path = test::requireSharedMesh(file);
    if (path.empty()) return {};
    TriangleMesh m = test::readCleanMesh(path);
    TiledMesh direct = tile(m);
    report(file, direct);
    if (!direct.tiling.satisfied) MESSAGE(file << " direct attempt: " << direct.tiling.reason);
    auto start = std::chrono::steady_clock::now();
    RefinedTiling r = tileWithRefinement(m);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    MESSAGE(file << " with refinement: " << r.levels << " levels, " << r.mesh.triangles.size() << " faces, "
                 << r.tiling.tileCount() << " tiles, " << r.attempts << " attempts, " << seconds << " s");
    REQUIRE_FALSE(r.useOriginalAsBase);
    checkTiling(r.mesh, r.tiling);
    return r;
}

} // namespace

TEST_CASE("voronoiTilesOfIcosphereAreDualToATriangulation") {
    TiledMesh t = tile(test::icosphere(3));
    report("icosphere(3)", t);
    checkTiling(t.mesh, t.tiling);
}

TEST_CASE("voronoiTilesOfTorusAreDualToATriangulation") {
    TiledMesh t = tile(test::torus(48, 24));
    report("torus(48,24)", t);
    checkTiling(t.mesh, t.tiling);
}

TEST_CASE("voronoiTilesOfDiskPutBoundaryTilesOnTheBoundary") {
    TiledMesh t = tile(test::disk(16, 48));
    report("disk(16,48)", t);
    checkTiling(t.mesh, t.tiling);
}

TEST_CASE("voronoiTilesOfGridPutBoundaryTilesOnTheBoundary") {
    TiledMesh t = tile(test::grid(30, 30));
    report("grid(30,30)", t);
    checkTiling(t.mesh, t.tiling);
}

TEST_CASE("voronoiTilesOfTwoComponentsAfterRefinementCoverBoth") {
    RefinedTiling r = tileWithRefinement(test::twoComponents());
    CHECK(r.levels >= 1);
    CHECK_FALSE(r.useOriginalAsBase);
    MESSAGE("twoComponents: " << r.levels << " levels, " << r.mesh.triangles.size() << " faces, "
                              << r.tiling.tileCount() << " tiles");
    checkTiling(r.mesh, r.tiling);
}

TEST_CASE("incrementalVoronoiEqualsFromScratchDijkstraWithTheFinalSites") {
    for (const TriangleMesh& m : {test::icosphere(3), test::torus(40, 20), test::disk(12, 40)}) {
        HalfedgeMesh he(m);
        VoronoiTiling vt = selectVoronoiTiles(he, m.positions);
        REQUIRE(vt.satisfied);
        DualGraph g(he, m.positions);
        CHECK(referenceTiles(g, vt.siteFace) == vt.tileOfFace);
        CHECK(computeVoronoiTiles(g, vt.siteFace) == vt.tileOfFace);
    }
}

TEST_CASE("incrementalVoronoiUpdateTouchesOnlyFacesThatGetCloser") {
    TriangleMesh m = test::icosphere(4);
    HalfedgeMesh he(m);
    DualGraph g(he, m.positions);
    IncrementalVoronoi v(g);
    v.addSite(0);
    v.grow();
    std::vector<double> before(m.triangles.size());
    for (FaceId f = 0; f < m.triangles.size(); ++f) before[f] = v.distance(f);
    std::uint64_t settledBefore = v.settleCount();
    CHECK(settledBefore == m.triangles.size());
    const FaceId second = FaceId(m.triangles.size() / 2);
    v.addSite(second);
    v.grow();
    std::uint64_t closer = 0;
    for (FaceId f = 0; f < m.triangles.size(); ++f) {
        CHECK(v.distance(f) <= before[f]);
        if (v.tileOfFace()[f] == 1) ++closer;
    }
    CHECK(v.settleCount() - settledBefore == closer);
    CHECK(referenceTiles(g, {0, second}) == v.tileOfFace());
}

TEST_CASE("voronoiTilingIsDeterministic") {
    TriangleMesh m = test::torus(40, 20);
    HalfedgeMesh he(m);
    VoronoiTiling a = selectVoronoiTiles(he, m.positions), b = selectVoronoiTiles(he, m.positions);
    CHECK(a.tileOfFace == b.tileOfFace);
    CHECK(a.siteFace == b.siteFace);
    CHECK(a.boundarySiteVertex == b.boundarySiteVertex);
    CHECK(a.cuts.size() == b.cuts.size());
    VoronoiOptions other;
    other.seed = 7;
    VoronoiTiling c = selectVoronoiTiles(he, m.positions, other);
    checkTiling(m, c);
}

TEST_CASE("voronoiTilesOfCoarseShapesRefineOrFailCleanly") {
    TriangleMesh triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.triangles = {{0, 1, 2}};
    TriangleMesh needles;
    needles.positions = {{0, 0, 0}, {1, 0, 0}, {2, 1e-9, 0}, {3, 0, 0}, {1.5, 1e-9, 1e-9}};
    needles.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}};
    for (const TriangleMesh& m : {test::tetrahedron(), triangle, needles, test::cube()}) {
        RefinedTiling r = tileWithRefinement(m);
        CHECK(r.attempts >= 1);
        if (r.useOriginalAsBase) {
            CHECK_FALSE(r.tiling.satisfied);
            CHECK_FALSE(r.tiling.reason.empty());
        } else {
            checkTiling(r.mesh, r.tiling);
        }
        // A tiling of the unrefined coarse mesh either succeeds or says why not.
        TiledMesh direct = tile(m);
        if (!direct.tiling.satisfied) CHECK_FALSE(direct.tiling.reason.empty());
    }
}

TEST_CASE("voronoiTilesOfCatHead") {
    checkSharedMesh("cat_head.obj");
}
TEST_CASE("voronoiTilesOfTorusObj") {
    checkSharedMesh("torus.obj");
}
TEST_CASE("voronoiTilesOfDoubleTorus") {
    checkSharedMesh("double_torus.obj");
}
TEST_CASE("voronoiTilesOfKitten") {
    checkSharedMesh("kitten.obj");
}
TEST_CASE("voronoiTilesOfSpot") {
    checkSharedMesh("spot.obj");
}
// 27 holes of 12 edges: three boundary tiles seeded on each up front, one refinement.
TEST_CASE("voronoiTilesOfPlaneWithHolesGiveEveryHoleItsBoundaryTiles") {
    checkSharedMesh("plane_holes.obj");
}
// 75k faces: the paper's bunny size. The time is reported, not asserted (machines differ).
TEST_CASE("voronoiTilesOfSubdividedKittenAtBunnySize") {
    std::string path = test::requireSharedMesh("kitten.obj");
    if (path.empty()) return;
    TriangleMesh m = subdivideMidpoint(test::readCleanMesh(path)).mesh;
    TiledMesh t = tile(m);
    report("kitten.obj subdivided", t);
    checkTiling(m, t.tiling);
}
TEST_CASE("voronoiTilesOfFace") {
    checkSharedMesh("face.obj");
}
TEST_CASE("voronoiTilesOfLowResolutionBunny") {
    checkSharedMesh("bunny_npm_lowres.obj");
}
// The paper's bunny (Table 2: 69,473 faces, 88 Voronoi tiles): tiled unrefined, with a tile
// count of the same order, i.e. a coarse base complex.
TEST_CASE("voronoiTilesOfScannedBunnyWithHolesNeedNoRefinement") {
    RefinedTiling r = checkSharedMesh("bunny.ply");
    if (r.mesh.triangles.empty()) return;
    CHECK(r.levels == 0);
    CHECK(r.tiling.tileCount() < 200);
}
TEST_CASE("voronoiTilesOfCamelHead") {
    checkSharedMesh("camelhead.off");
}
TEST_CASE("voronoiTilesOfAlligator") {
    checkSharedMesh("alligator.obj");
}
// Genus 1 with 16 round holes in a coarse CAD triangulation of sliver fans: needs the retries.
TEST_CASE("voronoiTilesOfFeatureTypeWithSixteenHoles") {
    checkSharedMesh("featuretype.stl");
}
TEST_CASE("tilingRetriesOnlyWhileTheMeshIsCoarse") {
    // featuretype.stl's direct attempt fails and its retries succeed; with the mesh above the
    // retry cap, no retry is made and the failure is the result.
    std::string path = test::requireSharedMesh("featuretype.stl");
    if (path.empty()) return;
    const TriangleMesh m = test::readCleanMesh(path);
    RefinementRule noRetry;
    noRetry.maxFacesToRetry = m.faceCount() - 1;
    RefinedTiling r = tileWithRefinement(m, {}, noRetry);
    CHECK(r.attempts == 1);
    CHECK(r.useOriginalAsBase);
    CHECK_FALSE(r.tiling.reason.empty());
    RefinedTiling retried = tileWithRefinement(m);
    CHECK(retried.attempts > 1);
    CHECK_FALSE(retried.useOriginalAsBase);
}
// Single triangles, each its own component with a loop of three edges: refined first.
TEST_CASE("voronoiTilesOfIsolatedTrianglesAfterRefinement") {
    checkSharedMesh("draco_isolated_triangles.obj");
}
TEST_CASE("voronoiTilesOfTriangleSoupAfterRefinement") {
    checkSharedMesh("soup.stl");
}
TEST_CASE("voronoiTilesOfCapsuleWithZeroAreaFacesRemoved") {
    checkSharedMesh("capsule_zero_area.obj");
}
TEST_CASE("voronoiTilesOfSeveralTetrahedra") {
    checkSharedMesh("draco_multiple_tetrahedrons.obj");
}
TEST_CASE("voronoiTilesOfTeapotComponents") {
    checkSharedMesh("teapot.obj");
}
TEST_CASE("voronoiTilesOfAvocadoComponents") {
    checkSharedMesh("gltf_Avocado/Avocado.gltf");
}

TEST_CASE("voronoiTilesSeedEveryBoundaryLoopWithThreeBoundarySites") {
    TriangleMesh m = test::disk(16, 48);
    HalfedgeMesh he(m);
    VoronoiTiling vt = selectVoronoiTiles(he, m.positions);
    checkTiling(m, vt);
    // No interior first site for a component with boundary: the loop's seeds are its start.
    CHECK(vt.sitesAdded.initial == 3);
    std::uint32_t boundaryTiles = 0;
    for (std::uint32_t t = 0; t < vt.tileCount(); ++t) boundaryTiles += vt.isBoundaryTile(t);
    CHECK(boundaryTiles >= 3);
}

TEST_CASE("voronoiTilingWithBoundaryIsDeterministic") {
    TriangleMesh m = test::grid(30, 30);
    HalfedgeMesh he(m);
    VoronoiTiling a = selectVoronoiTiles(he, m.positions), b = selectVoronoiTiles(he, m.positions);
    CHECK(a.tileOfFace == b.tileOfFace);
    CHECK(a.siteFace == b.siteFace);
    CHECK(a.boundarySiteVertex == b.boundarySiteVertex);
}

namespace {

// A unit sphere as a latitude-longitude grid whose north pole is a hub of `segments` faces
// reaching down to polar angle `fanAngle`, with `holes` gaps of two rings just below the fan.
TriangleMesh sphereWithPoleFanAndHoles(int segments, int rings, double fanAngle, int holes) {
    TriangleMesh m;
    m.positions.push_back({0, 0, 1});
    for (int i = 0; i < rings; ++i) {
        const double theta = fanAngle + (std::numbers::pi - fanAngle) * i / rings;
        for (int j = 0; j < segments; ++j) {
            const double phi = 2 * std::numbers::pi * j / segments;
            m.positions.push_back(
                {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
        }
    }
    m.positions.push_back({0, 0, -1});
    auto id = [&](int i, int j) { return VertexId(1 + i * segments + (j % segments)); };
    const VertexId south = VertexId(m.positions.size() - 1);
    std::set<std::pair<int, int>> gap;
    for (int h = 0; h < holes; ++h)
        for (int j = h * segments / holes; j < h * segments / holes + segments / (2 * holes); ++j) {
            gap.insert({1, j});
            gap.insert({2, j});
        }
    for (int j = 0; j < segments; ++j) m.triangles.push_back({0, id(0, j), id(0, j + 1)});
    for (int i = 0; i + 1 < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            if (gap.count({i, j})) continue;
            m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    for (int j = 0; j < segments; ++j) m.triangles.push_back({south, id(rings - 1, j + 1), id(rings - 1, j)});
    return m;
}

} // namespace

TEST_CASE("voronoiTilesPutTheWholeFanOfASmallHubInOneTile") {
    const TriangleMesh m = sphereWithPoleFanAndHoles(400, 40, 0.3, 12);
    REQUIRE(analyzeTopology(m).manifold());
    TiledMesh withRule = tile(m);
    VoronoiOptions off;
    off.hubValence = 0;
    TiledMesh without = tile(m, off);
    report("pole fan of 400 with the hub rule", withRule);
    report("pole fan of 400 without it", without);
    if (!without.tiling.satisfied) MESSAGE("without the rule: " << without.tiling.reason);
    REQUIRE(withRule.tiling.satisfied);
    checkTiling(m, withRule.tiling);
    // The pole (vertex 0) and the south pole (its fan of 400 faces is a small part of the
    // sphere too) are inside one tile each.
    for (VertexId hub : {VertexId(0), VertexId(m.positions.size() - 1)}) {
        std::set<std::uint32_t> tilesAtHub;
        for (FaceId f = 0; f < m.triangles.size(); ++f)
            if (std::find(m.triangles[f].begin(), m.triangles[f].end(), hub) != m.triangles[f].end())
                tilesAtHub.insert(withRule.tiling.tileOfFace[f]);
        CHECK(tilesAtHub.size() == 1);
    }
}

TEST_CASE("voronoiTilesShareAFanOfMoreThanAQuarterOfItsComponent") {
    // An open cone is one fan: the rule must not apply, or no tile could be a proper disk
    // with the apex inside; three wedges (the only valid tiling) must meet at the apex.
    const TriangleMesh m = test::cone(2000, false);
    TiledMesh t = tile(m);
    REQUIRE(t.tiling.satisfied);
    checkTiling(m, t.tiling);
    std::set<std::uint32_t> tilesAtApex(t.tiling.tileOfFace.begin(), t.tiling.tileOfFace.end());
    CHECK(tilesAtApex.size() == 3);
}

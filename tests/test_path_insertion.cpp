// Cutting planar lines into a disk patch (§5.2's refinement of M along the Delaunay paths)
// and the per-face retriangulation under it.
#include "codec/encode/remesh/paths/CutParts.h"
#include "codec/encode/remesh/paths/FaceRetriangulation.h"
#include "codec/encode/remesh/paths/PathInsertion.h"
#include "mesh/HalfedgeMesh.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_set>

using namespace mrmesh;

namespace {

double signedArea(const std::vector<Vec2>& uv, const Triangle& t) {
    return 0.5 * cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
}

// The refined patch covers the same region, keeps the orientation, has every new vertex in
// the plane z = 0 of the grid, and every path is a chain of its edges.
void checkInsertion(const DiskPatch& patch, const PathInsertion& ins, std::size_t lines) {
    REQUIRE_MESSAGE(ins.ok(), ins.problem);
    REQUIRE(ins.paths.size() == lines);
    double before = 0, after = 0;
    std::vector<Vec2> uvOld, uvNew;
    for (const Vec3& p : patch.positions) uvOld.push_back({p.x, p.y});
    for (const Vec3& p : ins.positions) {
        uvNew.push_back({p.x, p.y});
        CHECK(p.z == 0);
    }
    for (const Triangle& t : patch.triangles) before += signedArea(uvOld, t);
    for (const Triangle& t : ins.triangles) {
        const double a = signedArea(uvNew, t);
        CHECK(a > 0);
        after += a;
    }
    CHECK(std::abs(after - before) <= 1e-12 * before);
    std::set<std::pair<VertexId, VertexId>> edges;
    std::map<std::pair<VertexId, VertexId>, int> directed;
    for (const Triangle& t : ins.triangles)
        for (int k = 0; k < 3; ++k) {
            edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
            CHECK(++directed[{t[k], t[(k + 1) % 3]}] == 1);
        }
    for (const auto& path : ins.paths)
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            CHECK(edges.count(std::minmax(path[i], path[i + 1])));
}

DiskPatch gridPatch(int n) {
    return diskPatchFromMesh(test::grid(n, n));
}

std::vector<Vec2> planarUv(const DiskPatch& patch) {
    std::vector<Vec2> uv;
    for (const Vec3& p : patch.positions) uv.push_back({p.x, p.y});
    return uv;
}

} // namespace

TEST_CASE("faceRetriangulationSplitsEdgesExactlyAndKeepsSegments") {
    // Corners 0, 1, 2; a point on each edge, one inside, and segments from the inside point.
    const double s = dyadicEdgeParameter(0.3);
    std::vector<FramePoint> pts;
    for (int k = 0; k < 3; ++k) {
        auto xy = edgeFramePoint(k, s);
        pts.push_back({VertexId(3 + k), xy[0], xy[1]});
    }
    pts.push_back({6, 0.3, 0.3});
    std::vector<std::pair<VertexId, VertexId>> seg{{6, 3}, {6, 4}, {6, 5}};
    FaceRetriangulation r = retriangulateFace({0, 1, 2}, pts, seg);
    REQUIRE_MESSAGE(r.ok(), r.problem);
    // Euler: a triangulated polygon with h boundary and i interior vertices has h + 2i - 2 faces.
    CHECK(r.triangles.size() == 6 + 2 * 1 - 2);
    std::map<VertexId, std::array<double, 2>> xy{{0, {0, 0}}, {1, {1, 0}}, {2, {0, 1}}};
    for (const FramePoint& p : pts) xy[p.id] = {p.x, p.y};
    double area = 0;
    for (const Triangle& t : r.triangles) {
        auto a = xy[t[0]], b = xy[t[1]], c = xy[t[2]];
        const double w = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
        CHECK(w > 0);
        area += w;
    }
    CHECK(area == doctest::Approx(0.5).epsilon(1e-15));
}

TEST_CASE("faceRetriangulationRefusesCrossingSegments") {
    std::vector<FramePoint> pts;
    auto p0 = edgeFramePoint(0, 0.5), p1 = edgeFramePoint(1, 0.5), p2 = edgeFramePoint(2, 0.25),
         p3 = edgeFramePoint(2, 0.75);
    pts = {{3, p0[0], p0[1]}, {4, p1[0], p1[1]}, {5, p2[0], p2[1]}, {6, p3[0], p3[1]}};
    // 3-5 and 4-6... 3 (on edge 0) to 4 (edge 1) and 2's side points to corner 1 cross.
    std::vector<std::pair<VertexId, VertexId>> seg{{0, 4}, {3, 2}};
    FaceRetriangulation r = retriangulateFace({0, 1, 2}, pts, seg);
    CHECK_FALSE(r.ok());
}

TEST_CASE("dyadicEdgeParametersHaveExactComplements") {
    for (double t : {1e-20, 0.1, 0.3333333333333333, 0.5, 0.9999999999999999, 1.0}) {
        const double s = dyadicEdgeParameter(t);
        CHECK(s > 0);
        CHECK(s < 1);
        CHECK((1 - s) + s == 1);
        CHECK(1 - (1 - s) == s);
    }
}

TEST_CASE("linesFromOneCentreBecomeDisjointChainsOfEdges") {
    DiskPatch patch = gridPatch(9);
    std::vector<Vec2> uv = planarUv(patch);
    const Vec2 c{0.4321, 0.5123};
    std::vector<PlanarLine> lines{{c, {0.5, 0}}, {c, {1, 0.5}}, {c, {0.5, 1}}, {c, {0, 0.5}}, {c, {1, 1}}};
    PathInsertion ins = insertPlanarLines(patch, uv, lines);
    checkInsertion(patch, ins, lines.size());
    // They share their start and nothing else.
    std::map<VertexId, int> uses;
    for (const auto& path : ins.paths) {
        CHECK(path.front() == ins.paths[0].front());
        for (std::size_t i = 1; i < path.size(); ++i) ++uses[path[i]];
    }
    for (const auto& [v, n] : uses) CHECK(n == 1);
}

TEST_CASE("linesAlongMeshEdgesFollowTheEdges") {
    // Along grid lines from a grid vertex: every crossing is a vertex, nothing is added.
    DiskPatch patch = gridPatch(8);
    std::vector<Vec2> uv = planarUv(patch);
    std::vector<PlanarLine> lines{{{0.5, 0.5}, {0.5, 0}}, {{0.5, 0.5}, {1, 0.5}}, {{0.5, 0.5}, {0.5, 1}}};
    PathInsertion ins = insertPlanarLines(patch, uv, lines);
    checkInsertion(patch, ins, lines.size());
    CHECK(ins.positions.size() == patch.positions.size());
    for (const auto& path : ins.paths) CHECK(path.size() >= 5);
}

TEST_CASE("crossingsNearVerticesSnapOntoThemWithoutJoiningPaths") {
    DiskPatch patch = gridPatch(10);
    std::vector<Vec2> uv = planarUv(patch);
    // Two nearly parallel lines passing the same vertices within 1% of an edge: only one of
    // them may take each vertex.
    std::vector<PlanarLine> lines{{{0.0, 0.301}, {1.0, 0.302}}, {{0.0, 0.303}, {1.0, 0.304}}};
    PathInsertion snapped = insertPlanarLines(patch, uv, lines);
    checkInsertion(patch, snapped, lines.size());
    CHECK(snapped.snapped > 0);
    std::set<VertexId> first(snapped.paths[0].begin(), snapped.paths[0].end());
    for (VertexId v : snapped.paths[1]) CHECK_FALSE(first.count(v));
    PathInsertionOptions exact;
    exact.snapFraction = 0;
    PathInsertion plain = insertPlanarLines(patch, uv, lines, exact);
    checkInsertion(patch, plain, lines.size());
    CHECK(plain.snapped == 0);
    CHECK(snapped.positions.size() < plain.positions.size());
}

TEST_CASE("linesLeavingTheDomainAreRefused") {
    DiskPatch patch = gridPatch(4);
    std::vector<Vec2> uv = planarUv(patch);
    std::vector<PlanarLine> lines{{{0.5, 0.5}, {1.5, 0.5}}};
    CHECK_FALSE(insertPlanarLines(patch, uv, lines).ok());
}

TEST_CASE("facePartsApartFromSplitsAGridAlongACutAndNumbersPartsByTheirLowestFace") {
    // A 4 x 4 grid (vertex (i, j) is j * 5 + i) cut along the vertical line x = 2.
    const TriangleMesh grid = test::grid(4, 4);
    std::unordered_set<std::uint64_t> cut;
    for (VertexId j = 0; j < 4; ++j) cut.insert(undirectedEdgeKey(j * 5 + 2, (j + 1) * 5 + 2));
    const FaceParts parts = facePartsApartFrom(grid.triangles, cut);
    CHECK(parts.count == 2);
    REQUIRE(parts.partOfFace.size() == grid.triangles.size());
    for (FaceId f = 0; f < grid.triangles.size(); ++f) {
        double x = 0;
        for (VertexId v : grid.triangles[f]) x += grid.positions[v].x / 3;
        CHECK(parts.partOfFace[f] == (x < 0.5 ? 0u : 1u)); // face 0 is at the left
    }
    // The halfedge form answers the same.
    const FaceParts viaHalfedges = facePartsApartFrom(HalfedgeMesh(grid), cut);
    CHECK(viaHalfedges.count == parts.count);
    CHECK(viaHalfedges.partOfFace == parts.partOfFace);
    // Without the cut, one part; with every edge cut, one part per face.
    CHECK(facePartsApartFrom(grid.triangles, {}).count == 1);
    std::unordered_set<std::uint64_t> all;
    for (const Triangle& t : grid.triangles)
        for (int k = 0; k < 3; ++k) all.insert(undirectedEdgeKey(t[k], t[(k + 1) % 3]));
    CHECK(facePartsApartFrom(grid.triangles, all).count == grid.triangles.size());
}

// Slivers and needles (issue 13, point 3): near-zero-area triangles that cleaning keeps must not
// spoil the harmonic maps. The remedy is in the weights and checks, not in the mesh: cotangent
// weights first, an exact orientation test of every image triangle, and positive weights
// (mean-value, then uniform) for a chart whose cotangent map folds (maps/HarmonicMap.cpp).
#include "codec/encode/remesh/Remesher.h"
#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/HarmonicMap.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "mesh/Clean.h"
#include "support/BaseComplexChecks.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace mrmesh;

namespace {

// A wavy height field on an n × n grid whose every cell has its lower triangle split at a
// point 1e-7 of a cell off the diagonal (in 3D): a quarter of the triangles are slivers with
// an angle within about 1e-6 rad of π, not degenerate, so cleaning keeps them.
TriangleMesh sliverSheet(int n) {
    TriangleMesh m;
    auto height = [](double x, double y) { return 0.08 * std::sin(5 * x) * std::cos(4 * y); };
    auto vertex = [&](double x, double y) {
        m.positions.push_back({x, y, height(x, y)});
        return VertexId(m.positions.size() - 1);
    };
    std::vector<VertexId> grid;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) grid.push_back(vertex(double(i) / n, double(j) / n));
    auto at = [&](int i, int j) { return grid[std::size_t(j) * (n + 1) + i]; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const VertexId a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            // e lies 1e-7 of a cell off the 3D segment a-c, towards b, at a fraction t along it.
            const double t = 0.3 + 0.4 * double((i * 37 + j * 101) % 97) / 96;
            const Vec3 pa = m.positions[a], pc = m.positions[c], pb = m.positions[b];
            const Vec3 onDiagonal = pa + (pc - pa) * t;
            const Vec3 towardsB = pb - onDiagonal;
            m.positions.push_back(onDiagonal + towardsB * (1e-7 / (n * norm(towardsB))));
            const VertexId e = VertexId(m.positions.size() - 1);
            m.triangles.push_back({a, b, e});
            m.triangles.push_back({b, c, e});
            m.triangles.push_back({c, a, e}); // the sliver
            m.triangles.push_back({a, c, d});
        }
    return m;
}

double largestAngle(const TriangleMesh& m, const Triangle& t) {
    double best = 0;
    for (int k = 0; k < 3; ++k) {
        const Vec3 &p = m.positions[t[k]], &q = m.positions[t[(k + 1) % 3]], &r = m.positions[t[(k + 2) % 3]];
        const Vec3 u = q - p, v = r - p;
        best = std::max(best, std::atan2(norm(cross(u, v)), dot(u, v)));
    }
    return best;
}

const std::array<Vec2, 4> kSquare{Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}};

} // namespace

TEST_CASE("sliverSheetKeepsItsSliversThroughCleaning") {
    const TriangleMesh m = sliverSheet(24);
    CleanReport report;
    const TriangleMesh cleaned = cleanMesh(m, {}, report);
    CHECK(cleaned.faceCount() == m.faceCount());
    int slivers = 0;
    for (const Triangle& t : cleaned.triangles) slivers += largestAngle(cleaned, t) > M_PI - 1e-5;
    CHECK(slivers == 24 * 24);
}

TEST_CASE("harmonicMapOfASliverPatchIsAnEmbeddingWithExactOrientation") {
    // The whole sheet as one disk onto the unit square: the slivers' cotangent weights are of
    // order 10^6 in magnitude, of either sign; whatever weights the solver ends with, its map
    // must embed by the exact test.
    const TriangleMesh m = sliverSheet(12);
    const DiskPatch patch = diskPatchFromMesh(m);
    // The four grid corners, in the loop's order, onto the unit square's corners.
    std::vector<VertexId> corners;
    for (VertexId v : patch.boundary) {
        const Vec3& x = patch.positions[v];
        if ((x.x == 0 || x.x == 1) && (x.y == 0 || x.y == 1)) corners.push_back(v);
    }
    REQUIRE(corners.size() == 4);
    const BoundaryCondition bc = convexPolygonBoundary(patch, corners, kSquare);
    const HarmonicMapResult map = computeHarmonicMap(patch, bc);
    MESSAGE("weights used: " << std::string(springWeightsName(map.weightsUsed))
                             << (map.fallbackReason.empty() ? "" : "; " + map.fallbackReason));
    REQUIRE(map.embedding);
    CHECK(embeddingProblem(patch, bc, map.uv).empty());
}

TEST_CASE("remeshOfASliverSheetMeetsEps1WithAnIndependentlyCheckedBound") {
    // 60 × 60 cells: among its tiles one has a path ending at a sliver's apex that the trace
    // reaches only up to the sliver's long edge (path insertion then adds the missing crossings).
    CleanReport report;
    const TriangleMesh m = cleanMesh(sliverSheet(60), {}, report);
    const double diagonal = surfaceBoundingBox(m).diagonal();
    RemeshOptions o;
    o.epsilon1 = 0.005 * diagonal;
    const RemeshResult r = remeshMesh(m, o);
    MESSAGE("slivers at 0.5%: " << r.base.stats.baseFaces << " base faces, J = " << r.remesh.level() << ", "
                                << r.base.stats.weightFallbacks << " weight fallbacks of "
                                << r.base.stats.harmonicMaps << " harmonic maps; "
                                << r.base.stats.fallbackReason);
    CHECK_FALSE(r.base.stats.usedTrivial);
    CHECK(r.remesh.level() >= 2);
    CHECK(r.error.maxError <= o.epsilon1);
    CHECK(r.base.stats.baseFaces * 4 <= m.faceCount());
    CHECK_NOTHROW(validateParametrization(r.base.parametrization));
    test::checkRemeshBoundIndependently(m, r.remesh.mesh, r.error.maxError);
}

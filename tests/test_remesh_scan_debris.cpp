// A scan as scanners leave it (issue 13, points 1, 4 and 5): one fine surface with small holes,
// beside dozens of tiny fragments of debris. Each part is refined for the tiling only as much
// as it needs itself (whole fragments, the faces at the holes), so the scan is not multiplied
// by its coarsest fragment, and the remesh has a real base complex within its bound.
#include "codec/encode/remesh/Remesher.h"
#include "mesh/Clean.h"
#include "mesh/Topology.h"
#include "support/BaseComplexChecks.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace mrmesh;

namespace {

// icosphere(5) with the faces near `holes` points removed (disks of a few faces each), plus
// `fragments` small grids of 1 x 1 to 4 x 4 cells floating just off the surface.
TriangleMesh scanWithDebris(int holes, int fragments) {
    TriangleMesh sphere = test::icosphere(5);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Vec3> centres;
    while (int(centres.size()) < holes) {
        Vec3 p{unit(rng), unit(rng), unit(rng)};
        const double n = norm(p);
        if (n < 0.1 || n > 1) continue;
        p = p * (1 / n);
        bool apart = true;
        for (const Vec3& c : centres) apart = apart && distance(c, p) > 0.3;
        if (apart) centres.push_back(p);
    }
    std::vector<Triangle> kept;
    for (const Triangle& t : sphere.triangles) {
        const Vec3 c = (sphere.positions[t[0]] + sphere.positions[t[1]] + sphere.positions[t[2]]) * (1.0 / 3);
        bool inHole = false;
        for (const Vec3& h : centres) inHole = inHole || distance(c, h) < 0.035;
        if (!inHole) kept.push_back(t);
    }
    sphere.triangles = std::move(kept);
    TriangleMesh m = sphere;
    for (int i = 0; i < fragments; ++i) {
        const int n = 1 + i % 4;
        const Vec3 at{1.3 * std::cos(0.7 * i), 1.3 * std::sin(0.7 * i), 0.05 * (i % 7)};
        m = test::merged(m, test::translated(test::grid(n, n, 0.01 * n), at));
    }
    return m;
}

} // namespace

TEST_CASE("remeshOfAScanWithHolesAndDebrisRefinesOnlyWhatNeedsItAndMeetsEps1") {
    CleanReport report;
    const TriangleMesh m = cleanMesh(scanWithDebris(12, 30), {}, report);
    const MeshTopology topo = analyzeTopology(m);
    REQUIRE(topo.components.size() == 31);
    REQUIRE(topo.boundaryLoops == 12 + 30);
    std::uint64_t sphereFaces = 0;
    for (const ComponentTopology& c : topo.components) sphereFaces = std::max(sphereFaces, c.faces);
    const double diagonal = surfaceBoundingBox(m).diagonal();
    RemeshOptions o;
    o.epsilon1 = 0.005 * diagonal;
    const RemeshResult r = remeshMesh(m, o);
    const std::uint64_t tiled = r.base.tiling.mesh.faceCount();
    MESSAGE("scan with debris: " << m.faceCount() << " faces, tiled on " << tiled << ", "
                                 << r.base.stats.tiles << " tiles, " << r.base.stats.baseFaces
                                 << " base faces, J = " << r.remesh.level() << "; "
                                 << r.base.stats.fallbackReason);
    CHECK_FALSE(r.base.stats.usedTrivial);
    // The holes' faces and the fragments are refined, the sphere is not: one whole level of it
    // would add three faces per face.
    CHECK(tiled < m.faceCount() + sphereFaces / 2);
    CHECK(r.remesh.level() >= 2);
    CHECK(r.error.maxError <= o.epsilon1);
    CHECK(r.base.stats.baseFaces * 4 <= m.faceCount());
    test::checkRemeshBoundIndependently(m, r.remesh.mesh, r.error.maxError);
}

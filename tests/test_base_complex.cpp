// The Delaunay-like base complex of Eck et al. §5.2 built from real and synthetic meshes:
// topology, simpliciality and the paths, checked from the output (support/BaseComplexChecks).
#include "codec/encode/remesh/BuildParametrization.h"
#include "codec/encode/remesh/tiles/MidpointSubdivision.h"
#include "mesh/HalfedgeMesh.h"
#include "support/BaseComplexChecks.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <set>

using namespace mrmesh;

namespace {

void report(const std::string& name, const TriangleMesh& m, const BaseComplexBuild& b) {
    const BaseComplexStats& s = b.stats;
    MESSAGE(name << ": " << m.faceCount() << " faces, refined " << s.refinementLevels << "x, " << s.tiles
                 << " tiles, " << s.baseFaces << " base faces, " << s.baseEdges << " base edges ("
                 << s.boundaryBaseEdges << " on the boundary), M' " << s.meshFaces << " faces; "
                 << s.harmonicMaps << " harmonic maps, " << s.weightFallbacks << " weight fallbacks, "
                 << s.straightened << " straightened, " << s.straighteningSkipped
                 << " skipped; seconds: tiling " << s.secondsTiling << ", paths " << s.secondsInitialPaths
                 << ", straightening " << s.secondsStraightening << ", parametrization "
                 << s.secondsParametrization);
}

// Base edges marked as boundary edges run along M's boundary (every piece a boundary edge of
// M'), and every boundary edge of M' belongs to one of them.
void checkBoundaryEdges(const BaseComplexBuild& b) {
    const TriangleMesh& mp = b.parametrization.mesh;
    HalfedgeMesh he(mp);
    std::set<std::pair<VertexId, VertexId>> boundary, covered;
    for (HalfedgeId h = 0; h < he.halfedgeCount(); ++h)
        if (he.isBoundaryHalfedge(h)) boundary.insert(std::minmax(he.from(h), he.to(h)));
    for (const DelaunayEdge& e : b.baseEdges) {
        for (std::size_t k = 0; k + 1 < e.path.size(); ++k) {
            auto piece = std::minmax(e.path[k], e.path[k + 1]);
            CHECK(boundary.count(piece) == (e.onBoundary ? 1u : 0u));
            if (e.onBoundary) covered.insert(piece);
        }
    }
    CHECK(covered == boundary);
}

void checkShared(const std::string& name, bool hasBoundary) {
    std::string path = test::requireSharedMesh(name);
    if (path.empty()) return;
    TriangleMesh m = test::readCleanedSharedMesh(path);
    BaseComplexBuild b = test::buildOrFail(m);
    report(name, m, b);
    test::checkBaseComplex(m, b);
    if (hasBoundary) {
        CHECK(b.stats.boundaryBaseEdges > 0);
        checkBoundaryEdges(b);
    }
}

} // namespace

TEST_CASE("baseComplexOfIcosphereIsASimplicialSphere") {
    TriangleMesh m = test::icosphere(3);
    BaseComplexBuild b = test::buildOrFail(m);
    report("icosphere(3)", m, b);
    test::checkBaseComplex(m, b);
    // The base faces are dual to the tiles' corners: a closed triangulation has F = 2V - 4.
    CHECK(b.stats.baseFaces == 2 * b.stats.tiles - 4);
}

TEST_CASE("baseComplexOfTorusIsASimplicialTorus") {
    TriangleMesh m = test::torus(48, 16);
    BaseComplexBuild b = test::buildOrFail(m);
    report("torus(48,16)", m, b);
    test::checkBaseComplex(m, b);
    CHECK(b.stats.baseFaces == 2 * b.stats.tiles);
}

TEST_CASE("baseComplexOfSpotHasSpotsTopology") {
    checkShared("spot.obj", false);
}
TEST_CASE("baseComplexOfHoles3HasGenusThree") {
    checkShared("holes3.off", false);
}
TEST_CASE("baseComplexOfFertilityHasGenusFour") {
    checkShared("fertility.off", false);
}
TEST_CASE("baseComplexOfCatHeadFollowsTheBoundaryWithBoundaryEdges") {
    checkShared("cat_head.obj", true);
}
TEST_CASE("baseComplexOfFaceFollowsTheBoundaryWithBoundaryEdges") {
    checkShared("face.obj", true);
}
TEST_CASE("baseComplexOfCamelheadFollowsTheBoundaryWithBoundaryEdges") {
    checkShared("camelhead.off", true);
}

TEST_CASE("baseComplexOfTwoSubdividedComponentsCoversBoth") {
    TriangleMesh m = subdivideMidpoint(subdivideMidpoint(test::twoComponents()).mesh).mesh;
    BaseComplexBuild b = test::buildOrFail(m);
    report("twoComponents subdivided twice", m, b);
    test::checkBaseComplex(m, b);
}

TEST_CASE("baseComplexOfAGridHasBoundaryEdgesAlongItsBorder") {
    TriangleMesh m = test::grid(24, 24);
    BaseComplexBuild b = test::buildOrFail(m);
    report("grid(24,24)", m, b);
    test::checkBaseComplex(m, b);
    checkBoundaryEdges(b);
}

TEST_CASE("straighteningKeepsTheBaseComplexAndMovesOnlyThePaths") {
    TriangleMesh m = test::torus(48, 16);
    BaseComplexOptions plain;
    plain.straighten = false;
    BaseComplexBuild a = test::buildOrFail(m, plain), b = test::buildOrFail(m);
    test::checkBaseComplex(m, a);
    test::checkBaseComplex(m, b);
    CHECK(a.stats.straightened == 0);
    CHECK(b.stats.straightened + b.stats.straighteningSkipped ==
          b.stats.baseEdges - b.stats.boundaryBaseEdges);
    CHECK(a.parametrization.base.faces == b.parametrization.base.faces);
    CHECK(a.initialPaths == b.initialPaths);
    REQUIRE(b.straightenedPaths.size() == b.initialPaths.size());
    // Every path keeps its ends (the base vertices) whether or not it was straightened.
    for (std::size_t i = 0; i < b.initialPaths.size(); ++i) {
        CHECK(b.straightenedPaths[i].front() == b.initialPaths[i].front());
        CHECK(b.straightenedPaths[i].back() == b.initialPaths[i].back());
    }
    auto length = [](const std::vector<std::vector<Vec3>>& paths) {
        double l = 0;
        for (const auto& p : paths)
            for (std::size_t k = 0; k + 1 < p.size(); ++k) l += distance(p[k], p[k + 1]);
        return l;
    };
    MESSAGE("total path length: initial " << length(b.initialPaths) << ", straightened "
                                          << length(b.straightenedPaths));
}

TEST_CASE("baseComplexIsDeterministic") {
    TriangleMesh m = test::icosphere(3);
    BaseComplexBuild a = test::buildOrFail(m), b = test::buildOrFail(m);
    CHECK(a.parametrization.mesh.positions == b.parametrization.mesh.positions);
    CHECK(a.parametrization.mesh.triangles == b.parametrization.mesh.triangles);
    CHECK(a.parametrization.base.faces == b.parametrization.base.faces);
    CHECK(a.parametrization.cornerParams == b.parametrization.cornerParams);
}

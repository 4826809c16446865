// The parametrization of Eck et al. §6 built from meshes (buildParametrization): valid, on
// M's surface, and usable end to end by the §7 resampling and error bound.
#include "codec/encode/remesh/BuildParametrization.h"
#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "codec/encode/remesh/parametrization/RegionParametrization.h"
#include "codec/encode/remesh/paths/StraightenEdges.h"
#include "codec/encode/remesh/tiles/MidpointSubdivision.h"
#include "codec/encode/remesh/tiles/RefinedTiling.h"
#include "support/BaseComplexChecks.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

using namespace mrmesh;

namespace {

void checkShared(const std::string& name, bool endToEnd) {
    std::string path = test::requireSharedMesh(name);
    if (path.empty()) return;
    TriangleMesh m = test::readCleanedSharedMesh(path);
    BaseComplexBuild b = test::buildOrFail(m);
    MESSAGE(name << ": " << b.stats.baseFaces << " base faces, total " << b.stats.secondsTotal << " s");
    test::checkParametrizationOnSurface(m, b);
    if (endToEnd) test::checkRemeshEndToEnd(m, b);
}

} // namespace

TEST_CASE("parametrizationOfIcosphereIsValidOnTheSurfaceAndResamples") {
    TriangleMesh m = test::icosphere(3);
    BaseComplexBuild b = test::buildOrFail(m);
    test::checkParametrizationOnSurface(m, b);
    test::checkRemeshEndToEnd(m, b);
}

TEST_CASE("parametrizationOfTorusIsValidOnTheSurfaceAndResamples") {
    TriangleMesh m = test::torus(48, 16);
    BaseComplexBuild b = test::buildOrFail(m);
    test::checkParametrizationOnSurface(m, b);
    test::checkRemeshEndToEnd(m, b);
}

TEST_CASE("parametrizationWithoutStraighteningIsValid") {
    TriangleMesh m = test::torus(48, 16);
    BaseComplexOptions o;
    o.straighten = false;
    BaseComplexBuild b = test::buildOrFail(m, o);
    test::checkParametrizationOnSurface(m, b);
}

TEST_CASE("parametrizationOfSpotIsValidOnTheSurfaceAndResamples") {
    checkShared("spot.obj", true);
}
TEST_CASE("parametrizationOfHoles3IsValidOnTheSurfaceAndResamples") {
    checkShared("holes3.off", true);
}
TEST_CASE("parametrizationOfFertilityIsValidOnTheSurface") {
    checkShared("fertility.off", false);
}
TEST_CASE("parametrizationOfCatHeadIsValidOnTheSurfaceAndResamples") {
    checkShared("cat_head.obj", true);
}
TEST_CASE("parametrizationOfCamelheadIsValidOnTheSurface") {
    checkShared("camelhead.off", false);
}

TEST_CASE("parametrizationOfTwoSubdividedComponentsResamplesBoth") {
    TriangleMesh m = subdivideMidpoint(subdivideMidpoint(test::twoComponents()).mesh).mesh;
    BaseComplexBuild b = test::buildOrFail(m);
    test::checkParametrizationOnSurface(m, b);
    test::checkRemeshEndToEnd(m, b);
}

TEST_CASE("coarseShapesGetABaseComplexOrTheTrivialParametrization") {
    TriangleMesh triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.triangles = {{0, 1, 2}};
    for (const TriangleMesh& m : {test::tetrahedron(), test::cube(), triangle}) {
        BaseComplexBuild b = buildParametrization(m);
        CHECK(parametrizationProblem(b.parametrization).empty());
        if (b.stats.usedTrivial) {
            CHECK_FALSE(b.stats.fallbackReason.empty());
            CHECK(b.parametrization.base.faces == m.triangles);
        } else {
            test::checkParametrizationOnSurface(m, b);
            test::checkBaseComplex(m, b);
        }
    }
}

namespace {

// The initial Delaunay complex of a 12k-face torus: enough regions and edges for two workers.
DelaunayComplex initialComplexOfATorus() {
    const TriangleMesh m = test::torus(128, 48);
    const RefinedTiling tiling = tileWithRefinement(m);
    REQUIRE_FALSE(tiling.useOriginalAsBase);
    const HalfedgeMesh he(tiling.mesh);
    return buildInitialDelaunayComplex(tiling.mesh, he, tiling.tiling, DelaunayOptions{});
}

} // namespace

TEST_CASE("regionMapsSolvedSideBySideEqualTheSerialOnes") {
    // parametrizeRegions solves the charts on both cores and writes them back in region order;
    // the result must be the serial one, bit for bit, chord splits included.
    // 12k faces: enough for two workers.
    DelaunayComplex dc = initialComplexOfATorus();
    DelaunayComplex serial = dc;
    RegionParametrizationStats parallelStats, serialStats;
    const Parametrization p = parametrizeRegions(std::move(dc), HarmonicMapOptions{}, parallelStats);
    std::vector<Barycentric> params(3 * serial.mesh.triangles.size());
    for (std::uint32_t f = 0; f < serial.faces.size(); ++f)
        parametrizeRegion(serial.mesh, f, serial.faces[f], serial.vertexOnMesh, params, HarmonicMapOptions{},
                          serialStats);
    params.resize(3 * serial.mesh.triangles.size());
    MESSAGE(serial.faces.size() << " regions, " << serialStats.chordsSplit << " chords split");
    CHECK(parallelStats.harmonicMaps == serialStats.harmonicMaps);
    CHECK(parallelStats.chordsSplit == serialStats.chordsSplit);
    REQUIRE(p.mesh.triangles == serial.mesh.triangles);
    REQUIRE(p.mesh.positions.size() == serial.mesh.positions.size());
    for (std::size_t v = 0; v < p.mesh.positions.size(); ++v)
        CHECK(p.mesh.positions[v] == serial.mesh.positions[v]);
    REQUIRE(p.cornerParams.size() == params.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < params.size(); ++i) differing += !(p.cornerParams[i] == params[i]);
    CHECK(differing == 0);
}

TEST_CASE("straighteningComputedAheadEqualsTheSerialOne") {
    // straightenDelaunayEdges computes later edges on a helper thread while it commits earlier
    // ones; commits stay in edge order, so M', the paths and the counts must be the serial ones.
    DelaunayComplex ahead = initialComplexOfATorus();
    DelaunayComplex serial = ahead;
    StraightenOptions serialOptions;
    serialOptions.computeAhead = false;
    const StraightenStats a = straightenDelaunayEdges(ahead, StraightenOptions{});
    const StraightenStats s = straightenDelaunayEdges(serial, serialOptions);
    MESSAGE(ahead.edges.size() << " base edges, " << a.straightened << " straightened, " << a.skipped
                               << " skipped");
    CHECK(a.straightened > 32); // enough for the helper
    CHECK(a.straightened == s.straightened);
    CHECK(a.skipped == s.skipped);
    CHECK(a.harmonicMaps == s.harmonicMaps);
    CHECK(a.chordsSplit == s.chordsSplit);
    CHECK(a.snappedCrossings == s.snappedCrossings);
    CHECK(a.skipReasons == s.skipReasons);
    REQUIRE(ahead.mesh.triangles == serial.mesh.triangles);
    CHECK(ahead.mesh.label == serial.mesh.label);
    REQUIRE(ahead.mesh.positions.size() == serial.mesh.positions.size());
    std::size_t differing = 0;
    for (std::size_t v = 0; v < ahead.mesh.positions.size(); ++v)
        differing += !(ahead.mesh.positions[v] == serial.mesh.positions[v]);
    CHECK(differing == 0);
    REQUIRE(ahead.edges.size() == serial.edges.size());
    for (std::size_t e = 0; e < ahead.edges.size(); ++e) CHECK(ahead.edges[e].path == serial.edges[e].path);
}

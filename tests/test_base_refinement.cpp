// Local refinement of the base complex (BaseRefinement.h): edge bisection with the new base
// edges cut into M' and the changed charts re-mapped harmonically, and the remesher's use of
// it when no J of the tiled K⁰ meets ε1.
#include "codec/encode/remesh/Remesher.h"
#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "codec/encode/remesh/refinement/BaseRefinement.h"
#include "codec/encode/remesh/refinement/FeatureCorners.h"
#include "measure/DistanceToSurface.h"
#include "mesh/Topology.h"
#include "support/BaseComplexChecks.h"
#include "support/ReadForTests.h"
#include "support/RunCli.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

using namespace mrmesh;

namespace {

TriangleMesh baseMeshOf(const Parametrization& p) {
    TriangleMesh m;
    m.triangles = p.base.faces;
    for (VertexId v : p.base.vertexOnMesh) m.positions.push_back(p.mesh.positions[v]);
    return m;
}

std::size_t undirectedEdges(const std::vector<Triangle>& faces) {
    std::set<std::pair<VertexId, VertexId>> e;
    for (const Triangle& t : faces)
        for (int k = 0; k < 3; ++k) e.insert(std::minmax(t[k], t[(k + 1) % 3]));
    return e.size();
}

double meshArea(const TriangleMesh& m) {
    double a = 0;
    for (const Triangle& t : m.triangles)
        a += 0.5 * norm(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
    return a;
}

// Every vertex of `refined` on the surface of `original`, and the same total area: the split
// only adds vertices on M' and subdivides its faces.
void checkSameSurface(const TriangleMesh& original, const TriangleMesh& refined) {
    DistanceToSurface d(original, "original");
    const double diagonal = surfaceBoundingBox(original).diagonal();
    double worst = 0;
    for (const Vec3& p : refined.positions) worst = std::max(worst, d.distance(p));
    CHECK(worst <= 1e-12 * diagonal);
    CHECK(meshArea(refined) == doctest::Approx(meshArea(original)).epsilon(1e-9));
}

} // namespace

TEST_CASE("splitBaseEdgesKeepsAValidParametrizationOfTheSameSurface") {
    const TriangleMesh m = test::torus(64, 24);
    const BaseComplexBuild b = test::buildOrFail(m);
    const Parametrization& p = b.parametrization;
    const std::size_t r = p.base.faces.size(), v = p.base.vertexCount(), e = undirectedEdges(p.base.faces);
    REQUIRE(r >= 16);
    // Every edge of base face 0, then the longest edge of one more face.
    std::vector<BaseEdgeSplit> splits;
    for (int k = 0; k < 3; ++k) splits.push_back({p.base.faces[0][k], p.base.faces[0][(k + 1) % 3], 0.5});
    std::vector<std::uint32_t> more{std::uint32_t(r - 1)};
    for (const BaseEdgeSplit& s : longestEdgesOf(p, more)) splits.push_back(s);
    BaseRefinementStats stats;
    const Parametrization q = splitBaseEdges(p, splits, {}, stats);
    CHECK_NOTHROW(validateParametrization(q));
    // A closed surface: each split adds a vertex, three edges and two faces.
    const std::size_t n = stats.edgesSplit;
    CHECK(n >= 4);
    CHECK(q.base.faces.size() == r + 2 * n);
    CHECK(q.base.vertexCount() == v + n);
    CHECK(undirectedEdges(q.base.faces) == e + 3 * n);
    const MeshTopology before = analyzeTopology(baseMeshOf(p)), after = analyzeTopology(baseMeshOf(q));
    CHECK(after.manifold());
    CHECK(after.orientable);
    CHECK(after.eulerCharacteristic == before.eulerCharacteristic);
    checkSameSurface(m, q.mesh);
    // Faces of base faces that did not change keep their triangles and corner params bit for bit.
    std::size_t kept = 0;
    for (FaceId f = 0; f < p.mesh.faceCount(); ++f) {
        const std::uint32_t F = p.baseFaceOfFace[f];
        if (q.base.faces[F] != p.base.faces[F]) continue;
        ++kept;
        CHECK(q.mesh.triangles[f] == p.mesh.triangles[f]);
        for (int c = 0; c < 3; ++c) CHECK(q.cornerParams[3 * f + c] == p.cornerParams[3 * f + c]);
    }
    CHECK(kept > 0);
}

TEST_CASE("splitBaseEdgesOnTheMeshBoundaryAddsOneFacePerSplit") {
    const TriangleMesh m = test::disk(12, 48);
    const BaseComplexBuild b = test::buildOrFail(m);
    const Parametrization& p = b.parametrization;
    // A boundary base edge has one face beside it.
    std::map<std::pair<VertexId, VertexId>, int> uses;
    for (const Triangle& t : p.base.faces)
        for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
    std::vector<BaseEdgeSplit> splits;
    for (const auto& [edge, count] : uses)
        if (count == 1 && splits.size() < 2) splits.push_back({edge.first, edge.second, 0.5});
    REQUIRE(splits.size() == 2);
    BaseRefinementStats stats;
    const Parametrization q = splitBaseEdges(p, splits, {}, stats);
    CHECK_NOTHROW(validateParametrization(q));
    CHECK(stats.edgesSplit == 2);
    CHECK(q.base.faces.size() == p.base.faces.size() + 2);
    const MeshTopology after = analyzeTopology(baseMeshOf(q));
    CHECK(after.manifold());
    CHECK(after.boundaryLoops == 1);
    CHECK(after.eulerCharacteristic == 1);
    checkSameSurface(m, q.mesh);
}

TEST_CASE("splitBaseEdgesAtAnOffCentreFractionPutsTheNewBaseVertexThere") {
    const TriangleMesh m = test::icosphere(3);
    const BaseComplexBuild b = test::buildOrFail(m);
    const Parametrization& p = b.parametrization;
    const VertexId a = p.base.faces[0][0], c = p.base.faces[0][1];
    BaseRefinementStats stats;
    const Parametrization q = splitBaseEdges(p, std::vector<BaseEdgeSplit>{{a, c, 0.3}}, {}, stats);
    REQUIRE(stats.edgesSplit == 1);
    CHECK_NOTHROW(validateParametrization(q));
    // The new base vertex is ρ of the point 0.3 along the old edge, or the nearest path vertex
    // when it snapped to one.
    const ParametrizationQueries rho(p);
    Barycentric x{0, 0, 0};
    x[0] = 0.7, x[1] = 0.3;
    const Vec3 expected = rho.evaluate({0, x});
    const Vec3 got = q.mesh.positions[q.base.vertexOnMesh.back()];
    const double edge =
        distance(p.mesh.positions[p.base.vertexOnMesh[a]], p.mesh.positions[p.base.vertexOnMesh[c]]);
    if (stats.snappedSplits == 0)
        CHECK(distance(got, expected) <= 1e-9 * edge);
    else
        CHECK(distance(got, expected) <= 0.5 * edge);
}

TEST_CASE("remesherRefinesTheBaseComplexWhereTheErrorIsWhenNoLevelMeetsEps1") {
    // cat_head (248 faces) tiles into a handful of base faces that need more than level 7
    // at 0.5%: the refinement must meet it within the face budget, and the bound must hold.
    const TriangleMesh m = test::readCleanMesh((test::sourceDir() / "data" / "cat_head.obj").string());
    const double diagonal = surfaceBoundingBox(m).diagonal();
    RemeshOptions o;
    o.epsilon1 = 0.005 * diagonal;
    const RemeshResult r = remeshMesh(m, o);
    MESSAGE("cat_head at 0.5%: " << r.base.parametrization.base.faces.size() << " base faces (from "
                                 << r.refinement.baseFacesBefore << "), J = " << r.remesh.level() << ", "
                                 << r.remesh.mesh.faceCount() << " faces, " << r.refinement.rounds
                                 << " rounds");
    CHECK_FALSE(r.base.stats.usedTrivial);
    CHECK(r.remesh.level() >= 1);
    CHECK(r.error.maxError <= o.epsilon1);
    CHECK(r.remesh.mesh.faceCount() <= 100 * m.faceCount());
    CHECK(r.base.parametrization.base.faces.size() <= m.faceCount());
    CHECK_NOTHROW(validateParametrization(r.base.parametrization));
    // The independent measurement never exceeds the exact bound.
    test::checkRemeshBoundIndependently(m, r.remesh.mesh, r.error.maxError);
}

TEST_CASE("sharpCornersAreACubesEightCornersAndASquaresFourAndNoneOnASphere") {
    // A cube of 12 triangles: three feature edges (90° dihedral) meet at each corner; the face
    // diagonals are flat.
    const std::vector<FeatureCorner> cube = sharpCorners(test::cube(), 0.7853981633974483);
    CHECK(cube.size() == 8);
    // A square sheet: its four corners turn by 90°, the rest of its boundary is straight.
    const TriangleMesh sheet = test::grid(6, 6);
    const std::vector<FeatureCorner> square = sharpCorners(sheet, 0.7853981633974483);
    REQUIRE(square.size() == 4);
    for (const FeatureCorner& c : square) {
        const Vec3& p = sheet.positions[c.vertex];
        CHECK((p.x == 0 || p.x == 1));
        CHECK((p.y == 0 || p.y == 1));
        CHECK(c.sharpness == doctest::Approx(1.5707963267948966));
    }
    CHECK(sharpCorners(test::icosphere(3), 0.7853981633974483).empty());
    // Above the cube's 90°, nothing is a feature.
    CHECK(sharpCorners(test::cube(), 1.6).empty());
}

TEST_CASE("refineBaseComplexMakesAnInteriorMeshVertexABaseVertex") {
    const TriangleMesh m = test::torus(64, 24);
    const BaseComplexBuild b = test::buildOrFail(m);
    const Parametrization& p = b.parametrization;
    // An M' vertex strictly inside base face 0 (all three coordinates away from zero).
    VertexId inside = kInvalidId;
    for (FaceId f = 0; f < p.mesh.faceCount() && inside == kInvalidId; ++f) {
        if (p.baseFaceOfFace[f] != 0) continue;
        for (int c = 0; c < 3; ++c) {
            const Barycentric& x = p.cornerParams[3 * f + c];
            if (std::min({x[0], x[1], x[2]}) > 0.2) inside = p.mesh.triangles[f][c];
        }
    }
    REQUIRE(inside != kInvalidId);
    BaseRefinementStats stats;
    const std::vector<VertexId> corners{inside};
    const Parametrization q = refineBaseComplex(p, corners, {}, {}, stats);
    CHECK(stats.verticesInserted == 1);
    CHECK_NOTHROW(validateParametrization(q));
    CHECK(std::count(q.base.vertexOnMesh.begin(), q.base.vertexOnMesh.end(), inside) == 1);
    // Its position is unchanged (it is the same M' vertex) and every base face at it has it as
    // a corner with unit coordinates.
    CHECK(q.mesh.positions[inside] == p.mesh.positions[inside]);
    for (FaceId f = 0; f < q.mesh.faceCount(); ++f)
        for (int c = 0; c < 3; ++c)
            if (q.mesh.triangles[f][c] == inside) {
                const Barycentric& x = q.cornerParams[3 * f + c];
                CHECK(std::max({x[0], x[1], x[2]}) == 1.0);
            }
    checkSameSurface(m, q.mesh);
}

TEST_CASE("remeshFeatureAngleOptionTakesDegreesOrOffAndRefusesOtherValues") {
    const std::string cat = (test::sourceDir() / "data" / "cat_head.obj").string();
    const std::string out = (std::filesystem::temp_directory_path() / "mrmesh_feature_angle.ply").string();
    CHECK(test::runCli({"remesh", cat, out, "--eps1", "1%", "--feature-angle", "30", "--quiet"}).exitCode ==
          0);
    CHECK(test::runCli({"remesh", cat, out, "--eps1", "1%", "--feature-angle", "off", "--quiet"}).exitCode ==
          0);
    for (const char* bad : {"0", "180", "-5", "x", "45deg", "nan"}) {
        INFO(bad);
        const test::CliResult r = test::runCli({"remesh", cat, out, "--feature-angle", bad, "--quiet"});
        CHECK(r.exitCode == 2);
        CHECK(r.err.find("--feature-angle") != std::string::npos);
    }
}

TEST_CASE("splitsTowardsWorstPointsSplitTheLongestSideOfAFaceThatWouldOtherwiseThinOut") {
    // Off-centre splits of a torus's base complex make faces whose sides differ a lot on M.
    const BaseComplexBuild b = test::buildOrFail(test::torus(64, 24));
    std::vector<BaseEdgeSplit> thin;
    for (std::uint32_t f = 0; f < b.parametrization.base.faces.size(); f += 3)
        thin.push_back({b.parametrization.base.faces[f][0], b.parametrization.base.faces[f][1], 0.12});
    BaseRefinementStats stats;
    const Parametrization p = splitBaseEdges(b.parametrization, thin, {}, stats);
    REQUIRE(stats.edgesSplit > 0);
    std::vector<std::uint32_t> all(p.base.faces.size());
    for (std::uint32_t f = 0; f < all.size(); ++f) all[f] = f;
    const std::vector<std::array<double, 3>> side = baseSideLengthsOnMesh(p, all);
    auto edgeOf = [&](std::uint32_t f, int k) {
        const VertexId a = p.base.faces[f][k], c = p.base.faces[f][(k + 1) % 3];
        return std::make_pair(std::min(a, c), std::max(a, c));
    };
    int longSideTaken = 0, cornerRuleKept = 0;
    for (std::uint32_t f = 0; f < all.size(); ++f) {
        const int longest = int(std::max_element(side[f].begin(), side[f].end()) - side[f].begin());
        for (int corner = 0; corner < 3; ++corner) {
            Barycentric near{0.04, 0.04, 0.04};
            near[corner] = 0.92;
            const std::uint32_t one[1] = {f};
            const Barycentric where[1] = {near};
            const std::vector<BaseEdgeSplit> s = splitsTowardsWorstPoints(p, one, where);
            const double atCorner = std::max(side[f][corner], side[f][(corner + 2) % 3]);
            if (side[f][longest] > 1.5 * atCorner) {
                // The side opposite the corner is the longest: it is split, and only it.
                REQUIRE(s.size() == 1);
                CHECK(std::make_pair(std::min(s[0].from, s[0].to), std::max(s[0].from, s[0].to)) ==
                      edgeOf(f, longest));
                CHECK(s[0].fraction >= 0.25);
                CHECK(s[0].fraction <= 0.75);
                ++longSideTaken;
            } else {
                CHECK(s.size() == 2); // both sides at the corner
                ++cornerRuleKept;
            }
        }
    }
    MESSAGE(longSideTaken << " corner cases split the long side, " << cornerRuleKept
                          << " kept the corner rule");
    CHECK(longSideTaken > 0);
    CHECK(cornerRuleKept > 0);
}

TEST_CASE("remesherConvergesNearAFanOfNeedles" * doctest::test_suite("slow")) {
    // drc_car has triangles 170 times longer than wide meeting at a few vertices. Splits
    // towards the worst point alone once made ever thinner base faces there without lowering
    // the error (exit 1 after 11 rounds at 1,715 base faces).
    const std::string path = test::requireSharedMesh("drc_car.drc");
    if (path.empty()) return;
    const TriangleMesh m = test::readCleanMesh(path);
    const double diagonal = surfaceBoundingBox(m).diagonal();
    RemeshOptions o;
    o.epsilon1 = 0.005 * diagonal;
    const RemeshResult r = remeshMesh(m, o);
    MESSAGE("drc_car at 0.5%: " << r.base.parametrization.base.faces.size() << " base faces (from "
                                << r.refinement.baseFacesBefore << "), J = " << r.remesh.level() << ", "
                                << r.refinement.rounds << " rounds");
    CHECK_FALSE(r.base.stats.usedTrivial);
    CHECK(r.remesh.level() >= 2);
    CHECK(r.error.maxError <= o.epsilon1);
    CHECK(r.remesh.mesh.faceCount() <= 100 * m.faceCount());
    test::checkRemeshBoundIndependently(m, r.remesh.mesh, r.error.maxError);
}

TEST_CASE("remesherEndsWithTheFittedRemeshItsRefinementMetEps1With" * doctest::test_suite("slow")) {
    // With the refinement's rounds fitted, tray_bottom (genus 23) meets 0.5% at J* = 3 only with
    // fitted knots, 1.6 times below the interpolating error there: the level choice after the
    // refinement must keep that remesh rather than look for J* again within its own fitting
    // factor (which once ended in exit 1).
    const std::string path = test::requireSharedMesh("tray_bottom.stl");
    if (path.empty()) return;
    const TriangleMesh m = test::readCleanMesh(path);
    RemeshOptions o;
    o.epsilon1 = 0.005 * surfaceBoundingBox(m).diagonal();
    o.refinement.fitKnots = true;
    const RemeshResult r = remeshMesh(m, o);
    MESSAGE("tray_bottom at 0.5%: " << r.base.stats.baseFaces << " base faces, J = " << r.remesh.level()
                                    << ", " << r.knotFittingRounds << " fitting rounds");
    CHECK(r.refinement.used);
    CHECK(r.knotFittingRounds > 0);
    CHECK_FALSE(r.base.stats.usedTrivial);
    CHECK(r.remesh.level() >= 2);
    CHECK(r.error.maxError <= o.epsilon1);
    CHECK(r.base.stats.baseFaces <= m.faceCount() / 4);
    REQUIRE(r.errorPerLevel.size() == std::size_t(r.remesh.level() + 1));
    CHECK(r.errorPerLevel.back() == r.error.maxError);
    test::checkRemeshBoundIndependently(m, r.remesh.mesh, r.error.maxError);
}

TEST_CASE("remesherRaisesTheTargetLevelOnceRatherThanGrowTheBaseComplexPastItsPreferredSize") {
    // cat_head needs refinement at 0.5%. With no room for the base complex to grow (its
    // preferred size is the tiled one) and the small-input rule off, the first refinement
    // round goes a level up instead; the result still meets ε1 with a checked bound.
    const TriangleMesh m = test::readCleanMesh((test::sourceDir() / "data" / "cat_head.obj").string());
    const double diagonal = surfaceBoundingBox(m).diagonal();
    RemeshOptions o;
    o.epsilon1 = 0.005 * diagonal;
    o.refinement.maxTrivialFaces = 0;
    o.refinement.preferredBaseFacesPerInputFace = 1.0;
    const RemeshResult grown = remeshMesh(m, o);
    o.refinement.preferredBaseFacesPerInputFace = 0;
    const RemeshResult raised = remeshMesh(m, o);
    MESSAGE("cat_head at 0.5%: J* " << grown.refinement.targetLevel << " with " << grown.base.stats.baseFaces
                                    << " base faces, raised J* " << raised.refinement.targetLevel << " with "
                                    << raised.base.stats.baseFaces);
    REQUIRE(grown.refinement.used);
    REQUIRE(raised.refinement.used);
    CHECK_FALSE(grown.refinement.targetRaised);
    CHECK(raised.refinement.targetRaised);
    CHECK(raised.base.stats.baseFaces <= grown.base.stats.baseFaces);
    CHECK(raised.error.maxError <= o.epsilon1);
    CHECK(raised.remesh.mesh.faceCount() <= 100 * m.faceCount());
    test::checkRemeshBoundIndependently(m, raised.remesh.mesh, raised.error.maxError);
}

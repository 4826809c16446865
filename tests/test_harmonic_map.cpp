#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/HarmonicMap.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "mesh/Error.h"
#include "mesh/HalfedgeMesh.h"
#include "mesh/Topology.h"
#include "support/PatchShapes.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <set>

using namespace mrmesh;

namespace {

double signedArea(const Vec2& a, const Vec2& b, const Vec2& c) {
    return 0.5 * cross(b - a, c - a);
}

double polygonArea(const std::vector<Vec2>& poly) {
    double a = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) a += 0.5 * cross(poly[i], poly[(i + 1) % poly.size()]);
    return a;
}

// An embedding onto a convex polygon covers it exactly once: every image triangle is
// counter-clockwise and their areas add up to the polygon's.
void checkCoversPolygonOnce(const DiskPatch& patch, const BoundaryCondition& bc,
                            const std::vector<Vec2>& uv) {
    double total = 0, smallest = INFINITY;
    for (const Triangle& t : patch.triangles) {
        double a = signedArea(uv[t[0]], uv[t[1]], uv[t[2]]);
        smallest = std::min(smallest, a);
        total += a;
    }
    CHECK(smallest > 0);
    const double polygon = polygonArea(bc.polygon());
    CHECK(std::abs(total - polygon) <= 1e-9 * polygon);
}

// Boundary condition that keeps each boundary vertex at its own (x, y).
BoundaryCondition identityBoundary(const DiskPatch& patch) {
    std::vector<Vec2> loop;
    for (VertexId v : patch.boundary) loop.push_back({patch.positions[v].x, patch.positions[v].y});
    return explicitBoundary(loop);
}

double maxDisplacementFromIdentity(const DiskPatch& patch, const std::vector<Vec2>& uv) {
    double worst = 0;
    for (std::size_t v = 0; v < uv.size(); ++v)
        worst = std::max(worst, distance(uv[v], Vec2{patch.positions[v].x, patch.positions[v].y}));
    return worst;
}

std::vector<VertexId> cornersAt(const DiskPatch& patch, const std::vector<double>& fractions) {
    std::vector<VertexId> corners;
    for (double f : fractions)
        corners.push_back(patch.boundary[std::size_t(f * double(patch.boundary.size()))]);
    return corners;
}

void requirePlanarCounterClockwise(const DiskPatch& patch) {
    for (const Triangle& t : patch.triangles) {
        const Vec3 &a = patch.positions[t[0]], &b = patch.positions[t[1]], &c = patch.positions[t[2]];
        REQUIRE(signedArea({a.x, a.y}, {b.x, b.y}, {c.x, c.y}) > 0);
    }
}

// disk(2, 4) with its centre pushed down and one inner-ring vertex pulled up: the spoke
// between them is a long needle passing close to its two neighbours, so both triangles on it
// are very obtuse there and its cotangent spring is strongly negative.
DiskPatch obtuseNeedleFan() {
    TriangleMesh m = test::disk(2, 4);
    m.positions[0].z = -4;
    m.positions[1].z = 4;
    return diskPatchFromMesh(m);
}

} // namespace

TEST_CASE("cotangentMapOfPlanarMeshWithIdentityBoundaryIsTheIdentity") {
    // Figure 3: the harmonic map of a planar region with g = identity is the identity; uniform
    // springs (Kent et al.) are not.
    for (const TriangleMesh& mesh : {test::disk(6, 24), test::jitteredGrid(12, 0.2, 5)}) {
        const DiskPatch patch = diskPatchFromMesh(mesh);
        requirePlanarCounterClockwise(patch);
        const BoundaryCondition bc = identityBoundary(patch);
        REQUIRE(boundaryConditionProblem(bc).empty());

        const HarmonicMapResult cot = computeHarmonicMap(patch, bc);
        CHECK(cot.embedding);
        CHECK(cot.weightsUsed == SpringWeights::Cotangent);
        CHECK(maxDisplacementFromIdentity(patch, cot.uv) <= 1e-10);

        const HarmonicMapResult uniform = computeHarmonicMap(patch, bc, {SpringWeights::Uniform});
        CHECK(uniform.embedding);
        CHECK(maxDisplacementFromIdentity(patch, uniform.uv) > 1e-3);
    }
}

TEST_CASE("meanValueMapOfPlanarMeshWithIdentityBoundaryIsTheIdentity") {
    // Mean-value coordinates reproduce linear functions (Floater 2003), so the fallback keeps
    // Figure 3's property too.
    const DiskPatch patch = diskPatchFromMesh(test::jitteredGrid(10, 0.2, 9));
    const HarmonicMapResult mv =
        computeHarmonicMap(patch, identityBoundary(patch), {SpringWeights::MeanValue});
    CHECK(mv.embedding);
    CHECK(maxDisplacementFromIdentity(patch, mv.uv) <= 1e-10);
}

TEST_CASE("explicitBoundaryTreatsVerticesOnStraightSidesAsSideVertices") {
    const DiskPatch square = diskPatchFromMesh(test::jitteredGrid(6, 0.2, 1));
    const BoundaryCondition bc = identityBoundary(square);
    CHECK(bc.sideCount() == 4);
    const DiskPatch round = diskPatchFromMesh(test::disk(3, 16));
    CHECK(identityBoundary(round).sideCount() == round.boundary.size());
}

TEST_CASE("circleBoundarySubtendsAnglesProportionalToArcLength") {
    const DiskPatch patch = diskPatchFromMesh(test::bumpySurface(14, 3));
    const std::vector<VertexId> corners = cornersAt(patch, {0.05, 0.17, 0.4, 0.55, 0.8});
    const BoundaryCondition bc = circleBoundary(patch, corners);
    REQUIRE(boundaryConditionProblem(bc).empty());
    REQUIRE(bc.sideCount() == corners.size());

    // Arc lengths measured independently along the 3D boundary.
    const std::size_t nb = patch.boundary.size(), n = corners.size();
    auto arcFrom = [&](std::uint32_t i0, std::uint32_t i1) {
        double len = 0;
        for (std::uint32_t i = i0; i != i1; i = std::uint32_t((i + 1) % nb))
            len +=
                distance(patch.positions[patch.boundary[i]], patch.positions[patch.boundary[(i + 1) % nb]]);
        return len;
    };
    double total = 0;
    for (std::size_t s = 0; s < n; ++s) total += arcFrom(bc.corners[s], bc.corners[(s + 1) % n]);

    const std::vector<Vec2> poly = bc.polygon();
    for (std::size_t s = 0; s < n; ++s) {
        CHECK(norm(poly[s]) == doctest::Approx(1.0).epsilon(1e-12));
        const Vec2 &a = poly[s], &b = poly[(s + 1) % n];
        double angle = std::atan2(cross(a, b), dot(a, b));
        if (angle < 0) angle += 2 * std::numbers::pi;
        const double side = arcFrom(bc.corners[s], bc.corners[(s + 1) % n]);
        CHECK(angle == doctest::Approx(2 * std::numbers::pi * side / total).epsilon(1e-10));
        // Homothety: each boundary vertex sits at its arc-length fraction along the side.
        for (std::uint32_t i = bc.corners[s]; i != bc.corners[(s + 1) % n]; i = std::uint32_t((i + 1) % nb)) {
            const double f = arcFrom(bc.corners[s], i) / side;
            CHECK(distance(bc.positions[i], a * (1 - f) + b * f) <= 1e-12);
        }
    }
}

TEST_CASE("curvedPatchesMapToConsistentlyOrientedImages") {
    // Faces picked by centroid leave boundary ears (boundary vertices of degree 2, which §4
    // assumes away); as a caller would, split their chords first.
    for (DiskPatch patch :
         {test::icosphereCap(), test::torusPiece(), diskPatchFromMesh(test::bumpySurface(16, 11))}) {
        REQUIRE(patch.faceCount() > 50);
        const DiskPatch unsplit = patch;
        const bool hadChords = !splitBoundaryChords(patch).empty();
        for (const std::vector<double>& fractions : std::vector<std::vector<double>>{
                 {0.0, 0.3, 0.7}, {0.1, 0.35, 0.6, 0.85}, {0.0, 0.1, 0.3, 0.45, 0.6, 0.9}}) {
            const BoundaryCondition bc = circleBoundary(patch, cornersAt(patch, fractions));
            if (hadChords && !linearEmbeddingObstruction(unsplit, bc).empty())
                CHECK_FALSE(computeHarmonicMap(unsplit, bc).embedding);
            const HarmonicMapResult r = computeHarmonicMap(patch, bc);
            CHECK(r.embedding);
            CHECK(r.reason.empty());
            CHECK(embeddingProblem(patch, bc, r.uv).empty());
            checkCoversPolygonOnce(patch, bc, r.uv);
        }
    }
}

TEST_CASE("prescribedTriangleAndQuadrilateralBoundariesEmbed") {
    // §6 maps regions onto triangles, §5.2 straightening onto quadrilaterals.
    DiskPatch patch = test::icosphereCap();
    splitBoundaryChords(patch);
    const std::vector<Vec2> triangle{{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}};
    const std::vector<Vec2> quad{{0, 0}, {2, 0}, {2.5, 1}, {0.2, 1.5}};
    for (const std::vector<Vec2>& poly : {triangle, quad}) {
        std::vector<double> fractions;
        for (std::size_t i = 0; i < poly.size(); ++i) fractions.push_back(double(i) / double(poly.size()));
        const BoundaryCondition bc = convexPolygonBoundary(patch, cornersAt(patch, fractions), poly);
        for (std::size_t i = 0; i < poly.size(); ++i) CHECK(bc.positions[bc.corners[i]] == poly[i]);
        const HarmonicMapResult r = computeHarmonicMap(patch, bc);
        CHECK(r.embedding);
        checkCoversPolygonOnce(patch, bc, r.uv);
    }
}

TEST_CASE("badBoundaryPolygonsAreReported") {
    const DiskPatch patch = test::icosphereCap();
    const std::vector<VertexId> corners = cornersAt(patch, {0.0, 0.25, 0.5, 0.75});
    const std::vector<Vec2> reflex{{0, 0}, {2, 0}, {0.5, 0.5}, {0, 2}};
    const std::vector<Vec2> clockwise{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    for (const std::vector<Vec2>& poly : {reflex, clockwise}) {
        const BoundaryCondition bc = convexPolygonBoundary(patch, corners, poly);
        CHECK_FALSE(boundaryConditionProblem(bc).empty());
        const HarmonicMapResult r = computeHarmonicMap(patch, bc);
        CHECK_FALSE(r.embedding);
        CHECK_FALSE(r.reason.empty());
    }
    const std::vector<VertexId> outOfOrder{corners[0], corners[2], corners[1]};
    CHECK_THROWS_AS(circleBoundary(patch, outOfOrder), std::invalid_argument);
    CHECK_THROWS_AS(circleBoundary(patch, std::vector<VertexId>{corners[0], corners[1]}),
                    std::invalid_argument);
}

TEST_CASE("springWeightsFollowEquationOneAndFloatersFormula") {
    const DiskPatch patch = obtuseNeedleFan();
    const auto cot = springWeightMatrix(patch, SpringWeights::Cotangent);
    const auto mv = springWeightMatrix(patch, SpringWeights::MeanValue);
    const auto uni = springWeightMatrix(patch, SpringWeights::Uniform);
    auto angleAt = [&](VertexId at, VertexId a, VertexId b) {
        const Vec3 u = patch.positions[a] - patch.positions[at], w = patch.positions[b] - patch.positions[at];
        return std::acos(dot(u, w) / (norm(u) * norm(w)));
    };
    // Every edge as (i, j) with the corners opposite it.
    std::map<std::pair<VertexId, VertexId>, std::vector<VertexId>> opposite;
    for (const Triangle& t : patch.triangles)
        for (int k = 0; k < 3; ++k) opposite[std::minmax(t[k], t[(k + 1) % 3])].push_back(t[(k + 2) % 3]);
    for (const auto& [edge, others] : opposite) {
        const auto [i, j] = edge;
        double kappa = 0, mvIJ = 0, mvJI = 0;
        for (VertexId o : others) {
            kappa += 4 / std::tan(angleAt(o, i, j)); // (L_io^2 + L_jo^2 - L_ij^2) / Area = 4 cot
            mvIJ += std::tan(angleAt(i, j, o) / 2);
            mvJI += std::tan(angleAt(j, i, o) / 2);
        }
        const double length = distance(patch.positions[i], patch.positions[j]);
        CHECK(cot.coeff(i, j) == doctest::Approx(kappa).epsilon(1e-9));
        CHECK(cot.coeff(j, i) == cot.coeff(i, j));
        CHECK(mv.coeff(i, j) == doctest::Approx(mvIJ / length).epsilon(1e-9));
        CHECK(mv.coeff(j, i) == doctest::Approx(mvJI / length).epsilon(1e-9));
        CHECK(mv.coeff(i, j) > 0);
        CHECK(uni.coeff(i, j) == 1.0);
    }
    CHECK(cot.coeff(0, 1) < 0); // the needle's spring
}

TEST_CASE("foldingCotangentMapFallsBackToMeanValueEmbedding") {
    const DiskPatch patch = obtuseNeedleFan();
    const BoundaryCondition bc = circleBoundary(patch, patch.boundary);

    HarmonicMapSolver solver(patch);
    const std::vector<Vec2> cotUV = solver.solveWith(SpringWeights::Cotangent, bc.positions);
    REQUIRE(cotUV.size() == patch.vertexCount());
    std::size_t folded = 0;
    for (const Triangle& t : patch.triangles)
        folded += signedArea(cotUV[t[0]], cotUV[t[1]], cotUV[t[2]]) <= 0;
    REQUIRE(folded > 0);

    const HarmonicMapResult r = solver.solve(bc);
    CHECK(r.embedding);
    CHECK(r.weightsUsed == SpringWeights::MeanValue);
    CHECK_FALSE(r.fallbackReason.empty());
    checkCoversPolygonOnce(patch, bc, r.uv);

    const HarmonicMapResult noFallback = computeHarmonicMap(patch, bc, {SpringWeights::Cotangent, false});
    CHECK_FALSE(noFallback.embedding);
    CHECK(noFallback.weightsUsed == SpringWeights::Cotangent);
    CHECK_FALSE(noFallback.reason.empty());
}

TEST_CASE("chordOnOnePolygonSideIsReportedAndRemovedBySplitting") {
    // At two of grid(4,4)'s square corners a single triangle holds the corner, and its third
    // edge joins the corner's two boundary neighbours. With the polygon's corners at the side
    // midpoints, the square's corners lie inside polygon sides, so those edges are chords
    // with both ends on one side.
    const TriangleMesh g = test::grid(4, 4);
    DiskPatch patch = diskPatchFromMesh(g);
    auto vertexAt = [&](int i, int j) { return VertexId(j * 5 + i); };
    const std::vector<VertexId> sideMidpoints{vertexAt(2, 0), vertexAt(4, 2), vertexAt(2, 4), vertexAt(0, 2)};
    const std::vector<Vec2> diamond{{0, -1}, {1, 0}, {0, 1}, {-1, 0}};

    const BoundaryCondition bc = convexPolygonBoundary(patch, sideMidpoints, diamond);
    CHECK_FALSE(linearEmbeddingObstruction(patch, bc).empty());
    const HarmonicMapResult before = computeHarmonicMap(patch, bc);
    CHECK_FALSE(before.embedding);
    CHECK(before.reason.find("no linear map") != std::string::npos);

    // Corners at the square's own corners: the same chords cross corners and are harmless.
    const std::vector<VertexId> squareCorners{vertexAt(0, 0), vertexAt(4, 0), vertexAt(4, 4), vertexAt(0, 4)};
    const BoundaryCondition atCorners = convexPolygonBoundary(patch, squareCorners, diamond);
    CHECK(linearEmbeddingObstruction(patch, atCorners).empty());
    CHECK(computeHarmonicMap(patch, atCorners).embedding);

    const DiskPatch original = patch;
    const std::vector<ChordSplit> splits = splitBoundaryChords(patch);
    CHECK(splits.size() == 2);
    const std::vector<std::uint32_t> loop = original.boundaryIndices();
    for (const ChordSplit& s : splits) {
        CHECK(loop[s.a] != kInvalidId);
        CHECK(loop[s.b] != kInvalidId);
        CHECK(patch.positions[s.midpoint] == (original.positions[s.a] + original.positions[s.b]) * 0.5);
    }
    CHECK(patch.boundary == original.boundary);
    CHECK(patch.faceCount() == original.faceCount() + 2 * splits.size());
    // Still a consistently oriented disk, with the same area in the plane.
    const TriangleMesh split{patch.positions, patch.triangles};
    const DiskPatch reread = diskPatchFromMesh(split);
    CHECK(reread.boundary.size() == original.boundary.size());
    requirePlanarCounterClockwise(patch);
    CHECK(splitBoundaryChords(patch).empty());

    const BoundaryCondition bcAfter = convexPolygonBoundary(patch, sideMidpoints, diamond);
    CHECK(linearEmbeddingObstruction(patch, bcAfter).empty());
    const HarmonicMapResult after = computeHarmonicMap(patch, bcAfter);
    CHECK(after.embedding);
    checkCoversPolygonOnce(patch, bcAfter, after.uv);
}

TEST_CASE("reusedSolverGivesTheSameMapsAsTheOneCallFunction") {
    const DiskPatch patch = test::torusPiece();
    HarmonicMapSolver solver(patch);
    const BoundaryCondition three = circleBoundary(patch, cornersAt(patch, {0.0, 0.3, 0.6}));
    const BoundaryCondition five = circleBoundary(patch, cornersAt(patch, {0.1, 0.2, 0.5, 0.7, 0.9}));
    for (int round = 0; round < 2; ++round)
        for (const BoundaryCondition* bc : {&three, &five}) {
            const HarmonicMapResult reused = solver.solve(*bc);
            const HarmonicMapResult once = computeHarmonicMap(patch, *bc);
            CHECK(reused.embedding == once.embedding);
            CHECK(reused.weightsUsed == once.weightsUsed);
            CHECK(reused.uv == once.uv);
        }
}

TEST_CASE("extractedBoundaryLoopFollowsTheTrianglesBoundaryHalfedges") {
    const DiskPatch patch = test::torusPiece();
    std::set<std::pair<VertexId, VertexId>> halfedges;
    for (const Triangle& t : patch.triangles)
        for (int k = 0; k < 3; ++k) halfedges.insert({t[k], t[(k + 1) % 3]});
    const std::size_t nb = patch.boundary.size();
    for (std::size_t i = 0; i < nb; ++i) {
        const VertexId a = patch.boundary[i], b = patch.boundary[(i + 1) % nb];
        CHECK(halfedges.count({a, b}) == 1);
        CHECK(halfedges.count({b, a}) == 0);
    }
    const MeshTopology topo = analyzeTopology(TriangleMesh{patch.positions, patch.triangles});
    CHECK(topo.boundaryLoops == 1);
    CHECK(topo.eulerCharacteristic == 1);
}

TEST_CASE("nonDiskFaceSetsAreRejectedWithAReason") {
    const TriangleMesh t = test::torus(16, 8);
    const HalfedgeMesh he(t);
    std::vector<FaceId> band, all(t.faceCount());
    std::iota(all.begin(), all.end(), FaceId(0));
    for (FaceId f = 0; f < 2 * 8 * 4; ++f) band.push_back(f); // four rings around the tube: an annulus
    std::vector<FaceId> apart{0, FaceId(t.faceCount() / 2)};
    for (const std::vector<FaceId>* faces : {&band, &all, &apart}) {
        const DiskPatchExtraction e = tryExtractDiskPatch(he, t.positions, *faces);
        CHECK_FALSE(e.ok());
        CHECK_THROWS_AS(extractDiskPatch(he, t.positions, *faces), Error);
    }
    // Two triangles of a grid touching only at a vertex.
    const TriangleMesh g = test::grid(2, 2);
    const std::vector<FaceId> pinch{0, 7};
    CHECK_FALSE(tryExtractDiskPatch(HalfedgeMesh(g), g.positions, pinch).ok());

    const DiskPatchExtraction cap = tryExtractDiskPatch(he, t.positions, std::vector<FaceId>{0, 1, 2});
    CHECK(cap.ok());
    CHECK(cap.globalFace.size() == 3);
    for (std::size_t f = 0; f < 3; ++f)
        for (int k = 0; k < 3; ++k)
            CHECK(cap.globalVertex[cap.patch.triangles[f][k]] == t.triangles[cap.globalFace[f]][k]);
}

TEST_CASE("largeDiskPatchMaps") {
    // About 20k faces; meant to run in well under half a second (not asserted).
    const DiskPatch patch = diskPatchFromMesh(test::disk(50, 200));
    REQUIRE(patch.faceCount() > 19000);
    const BoundaryCondition bc = circleBoundary(patch, cornersAt(patch, {0.0, 0.25, 0.5, 0.75}));
    const HarmonicMapResult r = computeHarmonicMap(patch, bc);
    CHECK(r.embedding);
}

// Crease-aligned base complexes (codec/encode/remesh/creases/): M cut open along its creases,
// tiled and parametrized sheet by sheet, glued back so that base edges run along every crease.
#include "codec/encode/remesh/BuildParametrization.h"
#include "codec/encode/remesh/Remesher.h"
#include "codec/encode/remesh/creases/CreaseCut.h"
#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "codec/encode/remesh/tiles/MidpointSubdivision.h"
#include "mesh/HalfedgeMesh.h"
#include "mesh/Topology.h"
#include "support/BaseComplexChecks.h"
#include "support/RunCli.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

constexpr double kFortyDegrees = 40 * std::numbers::pi / 180;

// The unit cube with every face a 2^levels × 2^levels grid of flat triangles: its creases are
// its 12 edges, its corners the 8 vertices where three of them meet.
TriangleMesh fineCube(int levels) {
    TriangleMesh m = cube();
    for (int i = 0; i < levels; ++i) m = subdivideMidpoint(m).mesh;
    return m;
}

bool onCubeEdge(const Vec3& p) {
    auto atFace = [](double x) { return std::abs(x) < 1e-12 || std::abs(x - 1) < 1e-12; };
    return int(atFace(p.x)) + int(atFace(p.y)) + int(atFace(p.z)) >= 2;
}

// z = c·|x − ½|·y over the unit square: a crease along x = ½ whose dihedral angle grows
// from 0 at y = 0 to 2·atan(c) at y = 1, so it starts inside the surface.
TriangleMesh fadingCrease(int n, double c) {
    TriangleMesh m = grid(n, n);
    for (Vec3& p : m.positions) p.z = c * std::abs(p.x - 0.5) * p.y;
    return m;
}

TriangleMesh baseMeshOf(const Parametrization& p) {
    TriangleMesh base;
    base.triangles = p.base.faces;
    for (VertexId v : p.base.vertexOnMesh) base.positions.push_back(p.mesh.positions[v]);
    return base;
}

// buildParametrization at 40°, failing with its reason when the creases are not aligned.
BaseComplexBuild alignedBuild(const TriangleMesh& m, bool seams = false) {
    BaseComplexOptions o;
    o.creaseAngle = kFortyDegrees;
    o.creaseSeams = seams;
    o.fallbackToTrivial = false;
    BaseComplexBuild b = buildParametrization(m, o);
    REQUIRE_MESSAGE(b.stats.creasesAligned, b.stats.creaseFallbackReason);
    return b;
}

} // namespace

TEST_CASE("creaseCutGivesEachSectorOfACreaseVertexItsOwnCopy") {
    const TriangleMesh m = fineCube(3); // 8 segments per cube edge
    const CreaseCut cut = cutAlongCreases(m, kFortyDegrees);
    CHECK(cut.creaseEdges == 12 * 8);
    CHECK(cut.prunedEdges == 0);
    // Each of the 12 × 7 vertices inside a cube edge gets one more copy, each corner two.
    CHECK(cut.mesh.vertexCount() == m.vertexCount() + 12 * 7 + 8 * 2);
    CHECK(cut.mesh.faceCount() == m.faceCount());
    REQUIRE(cut.originalVertex.size() == cut.mesh.vertexCount());
    for (VertexId v = 0; v < cut.mesh.vertexCount(); ++v)
        CHECK(cut.mesh.positions[v] == m.positions[cut.originalVertex[v]]);
    for (FaceId f = 0; f < m.faceCount(); ++f)
        for (int k = 0; k < 3; ++k) CHECK(cut.originalVertex[cut.mesh.triangles[f][k]] == m.triangles[f][k]);
    // Six square sheets, each a disk.
    const MeshTopology t = analyzeTopology(cut.mesh);
    CHECK(t.manifold());
    REQUIRE(t.components.size() == 6);
    for (const ComponentTopology& c : t.components) {
        CHECK(c.eulerCharacteristic == 1);
        CHECK(c.boundaryLoops == 1);
    }
    // Every copy of the 8 corners.
    CHECK(cut.corners.size() == 24);
    for (VertexId c : cut.corners) {
        const Vec3& p = cut.mesh.positions[c];
        CHECK(onCubeEdge(p));
        CHECK((std::abs(p.x - 0.5) > 0.49 && std::abs(p.y - 0.5) > 0.49 && std::abs(p.z - 0.5) > 0.49));
    }
}

TEST_CASE("creaseCutPrunesACreaseThatStartsInsideTheSurface") {
    const TriangleMesh m = fadingCrease(16, 2.0);
    const CreaseCut cut = cutAlongCreases(m, kFortyDegrees);
    CHECK(cut.prunedEdges > 0);
    CHECK(cut.creaseEdges == 0);
    CHECK(cut.empty());
    CHECK(cut.mesh.vertexCount() == m.vertexCount());
}

TEST_CASE("creaseCutSeamsEveryAnnularSheetIntoADisk") {
    // A torus of square cross-section: four bands between four crease circles.
    const TriangleMesh m = subdivideMidpoint(torus(32, 4, 1.0, 0.35)).mesh;
    CHECK(cutAlongCreases(m, kFortyDegrees).seamEdges == 0); // seams are asked for
    const CreaseCut cut = cutAlongCreases(m, kFortyDegrees, true);
    CHECK(cut.creaseEdges == 4 * 64);
    CHECK(cut.seamEdges > 0);
    const MeshTopology t = analyzeTopology(cut.mesh);
    CHECK(t.manifold());
    REQUIRE(t.components.size() == 4);
    for (const ComponentTopology& c : t.components) {
        CHECK(c.eulerCharacteristic == 1);
        CHECK(c.boundaryLoops == 1);
    }
    // The seams' ends on the circles are corners (a crease meets a seam there).
    CHECK(cut.corners.size() >= 4 * 3);
}

TEST_CASE("creaseCutOfASmoothMeshIsEmpty") {
    const CreaseCut cut = cutAlongCreases(icosphere(3), kFortyDegrees);
    CHECK(cut.empty());
    CHECK(cut.corners.empty());
}

TEST_CASE("creaseAlignedBaseComplexRunsAlongEveryCreaseAndHasCornersAsBaseVertices") {
    const TriangleMesh m = fineCube(3);
    const BaseComplexBuild b = alignedBuild(m);
    CHECK(b.stats.creaseSheets == 6);
    // Each square is its own corner polygon, two triangles.
    CHECK(b.stats.creasePolygonSheets == 6);
    CHECK(b.stats.baseFaces == 12);
    const Parametrization& p = b.parametrization;
    validateParametrization(p);
    test::checkParametrizationOnSurface(m, b);

    const TriangleMesh base = baseMeshOf(p);
    const MeshTopology t = analyzeTopology(base);
    CHECK(t.manifold());
    CHECK(t.orientable);
    CHECK(t.eulerCharacteristic == 2);
    CHECK(t.boundaryLoops == 0);
    CHECK(b.stats.baseFaces == p.base.faces.size());

    // A crease lies on base edges exactly when the two M' faces at each M' edge along it are
    // in different base faces.
    const HalfedgeMesh he(p.mesh);
    std::size_t creaseHalfedges = 0;
    for (HalfedgeId h = 0; h < he.halfedgeCount(); ++h) {
        const Vec3 &a = p.mesh.positions[he.from(h)], &c = p.mesh.positions[he.to(h)];
        if (!onCubeEdge(a) || !onCubeEdge(c) || !onCubeEdge(0.5 * (a + c))) continue;
        REQUIRE(!he.isBoundaryHalfedge(h));
        ++creaseHalfedges;
        CHECK(p.baseFaceOfFace[HalfedgeMesh::face(h)] !=
              p.baseFaceOfFace[HalfedgeMesh::face(he.opposite(h))]);
    }
    CHECK(creaseHalfedges >= 2 * 12 * 8);
    // Every cube corner is a base vertex.
    std::size_t corners = 0;
    for (const Vec3& q : base.positions)
        corners += std::abs(q.x - 0.5) > 0.49 && std::abs(q.y - 0.5) > 0.49 && std::abs(q.z - 0.5) > 0.49;
    CHECK(corners == 8);
    // Every base face is flat: its corners lie in one face of the cube.
    for (const Triangle& f : base.triangles) {
        bool inOnePlane = false;
        for (int axis = 0; axis < 3; ++axis)
            for (double side : {0.0, 1.0}) {
                bool all = true;
                for (VertexId v : f) {
                    const Vec3& q = base.positions[v];
                    all = all && std::abs((axis == 0 ? q.x : axis == 1 ? q.y : q.z) - side) < 1e-12;
                }
                inOnePlane = inOnePlane || all;
            }
        CHECK(inOnePlane);
    }
}

TEST_CASE("creaseAlignedCubeIsExactAtLevelZero") {
    // Uncut, the cube's 12 edges cross its charts, and 0.5% needs J = 6 on 34 base faces.
    const TriangleMesh m = fineCube(3);
    RemeshOptions o;
    o.base.creaseAngle = kFortyDegrees;
    const double diagonal = surfaceBoundingBox(m).diagonal();
    o.epsilon1 = 0.001 * diagonal;
    const RemeshResult r = remeshMesh(m, o);
    REQUIRE(r.base.stats.creasesAligned);
    CHECK(r.remesh.level() == 0);
    CHECK(r.remesh.mesh.faceCount() == 12);
    CHECK(r.error.maxError <= 1e-12 * diagonal);
    const MeshTopology t = analyzeTopology(r.remesh.mesh);
    CHECK(t.manifold());
    CHECK(t.eulerCharacteristic == 2);
    test::checkRemeshBoundIndependently(m, r.remesh.mesh, 1e-9 * diagonal);
}

TEST_CASE("creaseAlignedAnnularSheetsGlueIntoOneComplexWhoseRemeshMeetsItsBound") {
    // A torus of square cross-section: four bands between four crease circles, no corners. A
    // band is no disk. Tiled, or seamed into a disk whose polygon has the seam's ends as
    // corners; either way the glue makes the four bands' base vertices agree across each circle.
    const TriangleMesh m = subdivideMidpoint(torus(32, 4, 1.0, 0.35)).mesh;
    const double diagonal = surfaceBoundingBox(m).diagonal();
    bool seams = false;
    SUBCASE("tiled") {
        seams = false;
    }
    SUBCASE("seamed") {
        seams = true;
    }
    CAPTURE(seams);
    BaseComplexOptions bo;
    bo.creaseAngle = kFortyDegrees;
    bo.creaseSeams = seams;
    bo.fallbackToTrivial = false;
    const BaseComplexBuild b = buildParametrization(m, bo);
    REQUIRE_MESSAGE(b.stats.creasesAligned, b.stats.creaseFallbackReason);
    CHECK(b.stats.creaseSheets == 4);
    CHECK((b.stats.creaseSeamEdges > 0) == seams);
    CHECK(b.stats.creasePolygonSheets == (seams ? 4u : 0u));
    CHECK(b.stats.creaseTrivialSheets == 0);
    CHECK(b.stats.creasePointsInserted + b.stats.creaseBaseVerticesAdded > 0);
    test::checkParametrizationOnSurface(m, b);
    const MeshTopology t = analyzeTopology(baseMeshOf(b.parametrization));
    CHECK(t.manifold());
    CHECK(t.eulerCharacteristic == 0);

    RemeshOptions o;
    o.base = bo;
    o.epsilon1 = 0.01 * diagonal;
    const RemeshResult r = remeshMesh(m, o);
    REQUIRE(r.base.stats.creasesAligned);
    CHECK(r.error.maxError <= o.epsilon1);
    CHECK(analyzeTopology(r.remesh.mesh).eulerCharacteristic == 0);
    test::checkRemeshBoundIndependently(m, r.remesh.mesh, r.error.maxError);
}

TEST_CASE("creaseAlignedComponentWithoutCreasesIsTiledBesideTheAlignedOnes") {
    const TriangleMesh m = merged(fineCube(2), translated(icosphere(2), {3, 0, 0}));
    const BaseComplexBuild b = alignedBuild(m);
    CHECK(b.stats.creaseSheets == 7);
    CHECK(b.stats.creasePolygonSheets == 6);
    CHECK(b.stats.creaseTrivialSheets == 0);
    CHECK(b.stats.tiles >= 4); // the sphere's
    CHECK(b.stats.baseFaces > 12);
    test::checkParametrizationOnSurface(m, b);
}

TEST_CASE("creaseAlignedBaseComplexOfALowPolyAssetIsReproducible") {
    // The Fox: tiled, polygon and one-face sheets side by side, and a glue that needs several
    // rounds; a glue reading past its per-vertex tables once made this vary from run to run.
    const std::string path = requireSharedMesh("gltf_Fox.glb");
    if (path.empty()) return;
    const TriangleMesh m = test::readCleanedSharedMesh(path);
    const BaseComplexBuild a = alignedBuild(m), b = alignedBuild(m);
    CHECK(a.stats.creasePolygonSheets > 0);
    CHECK(a.stats.creaseTrivialSheets > 0);
    CHECK(a.parametrization.base.faces == b.parametrization.base.faces);
    CHECK(a.parametrization.mesh.positions == b.parametrization.mesh.positions);
    CHECK(a.parametrization.cornerParams == b.parametrization.cornerParams);
    test::checkParametrizationOnSurface(m, a);
}

TEST_CASE("creaseAngleOnAMeshWithoutCreasesChangesNothing") {
    const TriangleMesh m = torus(24, 12);
    BaseComplexOptions aligned;
    aligned.creaseAngle = kFortyDegrees;
    const BaseComplexBuild a = buildParametrization(m, aligned), b = buildParametrization(m, {});
    CHECK(!a.stats.creasesAligned);
    CHECK(a.stats.creaseEdges == 0);
    CHECK(a.parametrization.base.faces == b.parametrization.base.faces);
    CHECK(a.parametrization.mesh.positions == b.parametrization.mesh.positions);
    CHECK(a.parametrization.cornerParams == b.parametrization.cornerParams);
}

TEST_CASE("remeshCliCreaseAngleReportsTheAlignmentInItsStats") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "mrmesh_crease_cli";
    fs::create_directories(dir);
    const TriangleMesh m = fineCube(2);
    {
        std::ofstream f(dir / "cube.obj");
        for (const Vec3& p : m.positions) f << "v " << p.x << " " << p.y << " " << p.z << "\n";
        for (const Triangle& t : m.triangles)
            f << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    }
    const std::string in = (dir / "cube.obj").string(), out = (dir / "out.obj").string(),
                      stats = (dir / "stats.json").string();
    test::CliResult r = test::runCli(
        {"remesh", in, out, "--eps1", "1%", "--crease-angle", "40", "--stats", stats, "--quiet"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    std::ifstream f(stats);
    const nlohmann::json j = nlohmann::json::parse(f);
    REQUIRE(j.contains("creases"));
    CHECK(j["creases"]["aligned"] == true);
    CHECK(j["creases"]["edges"] == 12 * 4);
    CHECK(j["creases"]["sheets"] == 6);

    r = test::runCli({"remesh", in, out, "--crease-angle", "180"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("--crease-angle") != std::string::npos);

    // encode: the cube is its own 12-face base complex, one level, exact.
    const std::string mrm = (dir / "cube.mrm").string();
    r = test::runCli({"encode", in, mrm, "--crease-angle", "40", "--stats", stats, "--quiet"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    std::ifstream g(stats);
    const nlohmann::json e = nlohmann::json::parse(g);
    CHECK(e["creases"]["aligned"] == true);
    CHECK(e["base_faces"] == 12);
    CHECK(e["level"] == 0);
    CHECK(e["eps1"].get<double>() <= 1e-12 * e["diagonal"].get<double>());
    fs::remove_all(dir);
}

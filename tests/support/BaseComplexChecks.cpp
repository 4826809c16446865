// Independent checks of base complexes and parametrizations built from meshes (§5.2-§7).
#include "support/BaseComplexChecks.h"

#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "codec/encode/remesh/resampling/RemeshError.h"
#include "convert/MeshIO.h"
#include "measure/DistanceToSurface.h"
#include "measure/SurfaceDistance.h"
#include "mesh/Clean.h"
#include "mesh/Topology.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace mrmesh::test {

namespace {

std::vector<std::pair<std::int64_t, std::uint64_t>> componentTypes(const TriangleMesh& m) {
    std::vector<std::pair<std::int64_t, std::uint64_t>> types;
    for (const ComponentTopology& c : analyzeTopology(m).components)
        types.emplace_back(c.eulerCharacteristic, c.boundaryLoops);
    std::sort(types.begin(), types.end());
    return types;
}

double area(const TriangleMesh& m) {
    double a = 0;
    for (const Triangle& t : m.triangles)
        a += 0.5 * norm(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
    return a;
}

} // namespace

TriangleMesh readCleanedSharedMesh(const std::string& path) {
    CleanReport report;
    TriangleMesh m = cleanMesh(readMeshFile(path).mesh, {}, report);
    REQUIRE_MESSAGE(report.refusal.empty(), report.refusal);
    return m;
}

BaseComplexBuild buildOrFail(const TriangleMesh& mesh, const BaseComplexOptions& options) {
    BaseComplexOptions o = options;
    o.fallbackToTrivial = false;
    return buildParametrization(mesh, o);
}

void checkBaseComplex(const TriangleMesh& mesh, const BaseComplexBuild& build) {
    REQUIRE_FALSE(build.stats.usedTrivial);
    const TriangleMesh& base = build.baseMesh;
    const MeshTopology topo = analyzeTopology(base);
    CHECK(topo.manifold());
    CHECK(topo.orientable);
    CHECK(topo.misorientedEdges == 0);
    CHECK(componentTypes(base) == componentTypes(mesh));
    CHECK(base.faceCount() == build.parametrization.base.faces.size());
    // Simplicial: no face repeats a vertex, no two faces share three vertices, and no edge is
    // used twice in one direction or by more than two faces.
    std::set<std::array<VertexId, 3>> vertexSets;
    std::map<std::pair<VertexId, VertexId>, int> directed, undirected;
    for (const Triangle& t : base.triangles) {
        CHECK((t[0] != t[1] && t[1] != t[2] && t[0] != t[2]));
        std::array<VertexId, 3> s = t;
        std::sort(s.begin(), s.end());
        CHECK_MESSAGE(vertexSets.insert(s).second,
                      "two base faces on vertices " << s[0] << " " << s[1] << " " << s[2]);
        for (int k = 0; k < 3; ++k) {
            ++directed[{t[k], t[(k + 1) % 3]}];
            ++undirected[std::minmax(t[k], t[(k + 1) % 3])];
        }
    }
    for (const auto& [e, n] : directed) CHECK(n == 1);
    for (const auto& [e, n] : undirected) CHECK(n <= 2);
    CHECK(undirected.size() == build.stats.baseEdges);

    // Paths: one per base edge, a chain of M' edges; interior vertices belong to one path only
    // and are no base vertex.
    const Parametrization& p = build.parametrization;
    std::set<std::pair<VertexId, VertexId>> meshEdges;
    for (const Triangle& t : p.mesh.triangles)
        for (int k = 0; k < 3; ++k) meshEdges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    std::map<VertexId, std::size_t> pathOf;
    std::set<VertexId> baseVertices(p.base.vertexOnMesh.begin(), p.base.vertexOnMesh.end());
    CHECK(baseVertices.size() == p.base.vertexOnMesh.size());
    REQUIRE(build.baseEdges.size() == build.stats.baseEdges);
    for (std::size_t i = 0; i < build.baseEdges.size(); ++i) {
        const DelaunayEdge& e = build.baseEdges[i];
        REQUIRE(e.path.size() >= 2);
        CHECK(e.path.front() == p.base.vertexOnMesh[e.from]);
        CHECK(e.path.back() == p.base.vertexOnMesh[e.to]);
        CHECK(undirected.count(std::minmax(e.from, e.to)) == 1);
        for (std::size_t k = 0; k + 1 < e.path.size(); ++k)
            CHECK_MESSAGE(meshEdges.count(std::minmax(e.path[k], e.path[k + 1])),
                          "path " << i << " leaves the edges");
        for (std::size_t k = 1; k + 1 < e.path.size(); ++k) {
            CHECK_MESSAGE(!baseVertices.count(e.path[k]), "path " << i << " passes a base vertex");
            auto [it, added] = pathOf.emplace(e.path[k], i);
            CHECK_MESSAGE(added,
                          "paths " << it->second << " and " << i << " meet at M' vertex " << e.path[k]);
        }
    }
}

void checkParametrizationOnSurface(const TriangleMesh& mesh, const BaseComplexBuild& build) {
    const Parametrization& p = build.parametrization;
    const std::string problem = parametrizationProblem(p);
    CHECK_MESSAGE(problem.empty(), problem);
    const double diagonal = surfaceBoundingBox(mesh).diagonal();
    DistanceToSurface onM(mesh, "M");
    double worst = 0;
    for (const Triangle& t : p.mesh.triangles)
        for (VertexId v : t) worst = std::max(worst, onM.distance(p.mesh.positions[v]));
    CHECK(worst <= 1e-12 * diagonal);
    CHECK(std::abs(area(p.mesh) - area(mesh)) <= 1e-9 * area(mesh));
    CHECK(p.base.faces.size() == build.stats.baseFaces);
}

void checkRemeshEndToEnd(const TriangleMesh& mesh, const BaseComplexBuild& build) {
    const Parametrization& p = build.parametrization;
    ParametrizationQueries rho(p);
    const double diagonal = surfaceBoundingBox(mesh).diagonal();
    LevelChoiceOptions lo;
    lo.maxLevel = 7;
    lo.resampling.strategy = SamplingStrategy::Hybrid;
    LevelChoice choice = chooseSubdivisionLevel(rho, 0.01 * diagonal, lo);
    const int J = choice.remesh.level();
    const TriangleMesh& mj = choice.remesh.mesh;
    CHECK(mj.faceCount() == p.base.faces.size() * (std::size_t(1) << (2 * J)));
    const MeshTopology topo = analyzeTopology(mj);
    CHECK(topo.manifold());
    CHECK(topo.orientable);
    CHECK(componentTypes(mj) == componentTypes(mesh));
    CHECK(choice.error.maxError <= 0.01 * diagonal);
    DistanceToSurface onM(mesh, "M");
    double sampled = 0;
    for (const Vec3& x : mj.positions) sampled = std::max(sampled, onM.distance(x));
    for (const Triangle& t : mj.triangles)
        for (int k = 0; k < 3; ++k)
            sampled =
                std::max(sampled, onM.distance(0.5 * (mj.positions[t[k]] + mj.positions[t[(k + 1) % 3]])));
    CHECK(choice.error.maxError >= sampled * (1 - 1e-9));
    MESSAGE("J = " << J << ", remesh faces " << mj.faceCount() << ", error bound "
                   << choice.error.maxError / diagonal << " of the diagonal, sampled " << sampled / diagonal);
}

void checkRemeshBoundIndependently(const TriangleMesh& mesh, const TriangleMesh& remesh, double bound) {
    SurfaceDistanceOptions so;
    so.samplesPerSurface = 200'000;
    const SurfaceDistance d = measureSurfaceDistance(mesh, remesh, so);
    CHECK(d.hausdorff <= bound * (1 + 1e-9) + 1e-12 * surfaceBoundingBox(mesh).diagonal());
}

} // namespace mrmesh::test

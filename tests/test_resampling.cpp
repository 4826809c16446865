#include "codec/encode/remesh/resampling/Resampling.h"
#include "mesh/Topology.h"
#include "support/Shapes.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

using namespace mrmesh;

namespace {

double meshArea(const TriangleMesh& m) {
    double a = 0;
    for (const Triangle& t : m.triangles)
        a += 0.5 * norm(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
    return a;
}

bool inTriangle(ParamPoint p, const ParamTriangle& t) {
    double a = orient(t[0], t[1], p), b = orient(t[1], t[2], p), c = orient(t[2], t[0], p);
    return (a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0);
}

} // namespace

TEST_CASE("trivialParametrizationAtLevelZeroReproducesTheMesh") {
    TriangleMesh m = test::torus(12, 8);
    Parametrization p = trivialParametrization(m);
    ParametrizationQueries rho(p);
    Remesh r = resample(rho, 0);
    CHECK(r.mesh.positions == m.positions);
    CHECK(r.mesh.triangles == m.triangles);
}

TEST_CASE("parametricResamplingAtTheSubdivisionLevelLandsOnTheFineVertices") {
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        Parametrization p = test::subdividedParametrization(c.base, {3, false, c.shape});
        ParametrizationQueries rho(p);
        Remesh r = resample(rho, 3, {SamplingStrategy::Parametric});
        REQUIRE(r.mesh.vertexCount() == p.mesh.vertexCount());
        // Every knot is a lattice point, so its image is an M' vertex: match them as sets.
        std::vector<Vec3> a = r.mesh.positions, b = p.mesh.positions;
        auto less = [](const Vec3& x, const Vec3& y) {
            return std::tie(x.x, x.y, x.z) < std::tie(y.x, y.y, y.z);
        };
        for (Vec3& x : a) {
            auto best = std::min_element(b.begin(), b.end(), [&](const Vec3& u, const Vec3& v) {
                return distance(u, x) < distance(v, x);
            });
            CHECK(distance(*best, x) < 1e-12);
            x = *best;
        }
        std::sort(a.begin(), a.end(), less);
        std::sort(b.begin(), b.end(), less);
        CHECK(std::unique(a.begin(), a.end()) == a.end());
        CHECK(a == b);
        CHECK(std::abs(meshArea(r.mesh) - meshArea(p.mesh)) < 1e-9 * meshArea(p.mesh));
    }
}

TEST_CASE("remeshIsWatertightWithTheTopologyOfTheMesh") {
    for (const test::CoarseCase& c : test::coarseCases())
        for (SamplingStrategy s :
             {SamplingStrategy::Parametric, SamplingStrategy::Geometric, SamplingStrategy::Hybrid}) {
            CAPTURE(c.name);
            CAPTURE(int(s));
            Parametrization p = test::subdividedParametrization(c.base, {3, true, c.shape});
            ParametrizationQueries rho(p);
            Remesh r = resample(rho, 3, {s});
            MeshTopology tm = analyzeTopology(p.mesh), tr = analyzeTopology(r.mesh);
            CHECK(tr.manifold());
            CHECK(tr.misorientedEdges == 0);
            CHECK(tr.eulerCharacteristic == tm.eulerCharacteristic);
            CHECK(tr.boundaryLoops == tm.boundaryLoops);
            CHECK(tr.components.size() == tm.components.size());
            // A knot on a base edge is one vertex; from both faces it is the same 3D point.
            const BaseComplexAdjacency& adj = rho.adjacency();
            for (VertexId v = 0; v < r.knots.size(); ++v) {
                const BasePoint& x = r.knots[v];
                for (std::uint32_t g = 0; g < adj.faceCount(); ++g) {
                    std::optional<Barycentric> there = adj.expressIn(x, g);
                    if (!there) continue;
                    // Base vertices take their M' vertex exactly; ρ gives it up to rounding.
                    if (v < r.connectivity.baseVertexCount)
                        CHECK(distance(rho.evaluate({g, *there}), r.mesh.positions[v]) < 1e-12);
                    else
                        CHECK(rho.evaluate({g, *there}) == r.mesh.positions[v]);
                }
            }
        }
}

TEST_CASE("geometricSplitGivesHalfRegionsOfEqualAreaOnTheMesh") {
    test::CoarseCase c = test::coarseCases()[0];
    Parametrization p = test::subdividedParametrization(c.base, {4, true, c.shape});
    ParametrizationQueries rho(p);
    Remesh r = resample(rho, 1, {SamplingStrategy::Geometric});
    const SubdivisionConnectivity& k = r.connectivity;

    // Independent estimate: area-uniform samples of M' mapped back by ρ⁻¹ and counted.
    std::vector<double> cumulative;
    double total = 0;
    for (const Triangle& t : p.mesh.triangles) {
        total += 0.5 * norm(cross(p.mesh.positions[t[1]] - p.mesh.positions[t[0]],
                                  p.mesh.positions[t[2]] - p.mesh.positions[t[0]]));
        cumulative.push_back(total);
    }
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<BasePoint> samples(400000);
    for (BasePoint& s : samples) {
        std::size_t f =
            std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total) - cumulative.begin();
        f = std::min(f, cumulative.size() - 1);
        double a = u(rng), b = u(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        s = rho.inverse({FaceId(f), {1 - a - b, a, b}});
    }

    int checked = 0;
    for (VertexId v = k.vertexCountAtLevel[0]; v < k.vertexCountAtLevel[1]; ++v) {
        CAPTURE(v);
        double lambda = r.splitParameter[v];
        CHECK(lambda >= 0.1);
        CHECK(lambda <= 0.9);
        if (lambda <= 0.1 + 1e-9 || lambda >= 0.9 - 1e-9) continue; // clamped: no equality to check
        // R = the two triangles (parent 0, knot, apex), S = (knot, parent 1, apex), per side.
        double exactR = 0, exactS = 0;
        std::uint64_t countR = 0, countS = 0;
        for (std::uint32_t side : k.parentEdgeSides[v]) {
            if (side == kInvalidId) continue;
            FaceId t = side / 3;
            std::array<Barycentric, 3> corners = faceKnots(r, rho, 0, t);
            int e = int(side % 3);
            bool forward = k.faces[0][t][e] == k.parents[v][0];
            Barycentric p0 = corners[forward ? e : (e + 1) % 3], p1 = corners[forward ? (e + 1) % 3 : e];
            Barycentric apex = corners[(e + 2) % 3];
            Barycentric x = *rho.adjacency().expressIn(r.knots[v], t);
            exactR += mappedArea(rho, t, {p0, x, apex});
            exactS += mappedArea(rho, t, {x, p1, apex});
            ParamTriangle tr{paramPoint(p0), paramPoint(x), paramPoint(apex)};
            ParamTriangle ts{paramPoint(x), paramPoint(p1), paramPoint(apex)};
            for (const BasePoint& s : samples) {
                if (s.baseFace != t) continue;
                if (inTriangle(paramPoint(s.bary), tr))
                    ++countR;
                else if (inTriangle(paramPoint(s.bary), ts))
                    ++countS;
            }
        }
        CHECK(std::abs(exactR - exactS) < 1e-9 * (exactR + exactS));
        CHECK(std::abs(double(countR) / double(countR + countS) - 0.5) < 0.01);
        ++checked;
    }
    CHECK(checked >= 6);
}

TEST_CASE("mappedAreaOfABaseFaceIsTheAreaOfItsMeshFaces") {
    test::CoarseCase c = test::coarseCases()[1];
    Parametrization p = test::subdividedParametrization(c.base, {3, true, c.shape});
    ParametrizationQueries rho(p);
    for (std::uint32_t f = 0; f < rho.baseFaceCount(); ++f) {
        double expected = 0;
        for (FaceId g : rho.facesOfBaseFace(f)) {
            const Triangle& t = p.mesh.triangles[g];
            expected += 0.5 * norm(cross(p.mesh.positions[t[1]] - p.mesh.positions[t[0]],
                                         p.mesh.positions[t[2]] - p.mesh.positions[t[0]]));
        }
        CHECK(mappedArea(rho, f, {Barycentric{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}) ==
              doctest::Approx(expected).epsilon(1e-12));
    }
}

TEST_CASE("geometricSamplingMakesRemeshTrianglesMoreUniformThanParametric") {
    for (int which : {0, 1}) {
        test::CoarseCase c = test::coarseCases()[which];
        CAPTURE(c.name);
        Parametrization p = test::subdividedParametrization(c.base, {4, true, c.shape});
        ParametrizationQueries rho(p);
        AreaSpread param = triangleAreaSpread(resample(rho, 3, {SamplingStrategy::Parametric}).mesh);
        AreaSpread geom = triangleAreaSpread(resample(rho, 3, {SamplingStrategy::Geometric}).mesh);
        MESSAGE(c.name << " area std/mean: parametric " << param.stddev << ", geometric " << geom.stddev
                       << "; max/min: " << param.max / param.min << " vs " << geom.max / geom.min);
        CHECK(geom.stddev < param.stddev);
        CHECK(geom.max / geom.min < param.max / param.min);
    }
}

TEST_CASE("hybridSamplingIsGeometricForTheFirstLevelsThenParametric") {
    test::CoarseCase c = test::coarseCases()[0];
    Parametrization p = test::subdividedParametrization(c.base, {4, true, c.shape});
    ParametrizationQueries rho(p);
    ResamplingOptions o{SamplingStrategy::Hybrid};
    o.geometricLevels = 2;
    Remesh hybrid = resample(rho, 4, o);
    Remesh geometric = resample(rho, 2, {SamplingStrategy::Geometric});
    const SubdivisionConnectivity& k = hybrid.connectivity;
    // The first levels coincide with pure geometric sampling, later splits are midpoints.
    for (VertexId v = 0; v < k.vertexCountAtLevel[2]; ++v)
        CHECK(hybrid.knots[v].bary == geometric.knots[v].bary);
    bool anyOffCentre = false;
    for (VertexId v = k.vertexCountAtLevel[0]; v < k.vertexCountAtLevel[2]; ++v)
        anyOffCentre |= std::abs(hybrid.splitParameter[v] - 0.5) > 1e-3;
    CHECK(anyOffCentre);
    for (VertexId v = k.vertexCountAtLevel[2]; v < k.vertexCount(); ++v)
        CHECK(hybrid.splitParameter[v] == 0.5);
}

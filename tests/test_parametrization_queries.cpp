#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "mesh/Error.h"
#include "support/Shapes.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <random>

using namespace mrmesh;

namespace {

Barycentric randomBary(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    return {1 - a - b, a, b};
}

} // namespace

TEST_CASE("trivialParametrizationIsValidAndMapsEachFaceOntoItself") {
    TriangleMesh m = test::icosphere(2);
    Parametrization p = trivialParametrization(m);
    CHECK(parametrizationProblem(p).empty());
    ParametrizationQueries rho(p);
    std::mt19937 rng(1);
    for (std::uint32_t f = 0; f < m.faceCount(); ++f) {
        Barycentric b = randomBary(rng);
        const Triangle& t = m.triangles[f];
        Vec3 expected = b[0] * m.positions[t[0]] + b[1] * m.positions[t[1]] + b[2] * m.positions[t[2]];
        CHECK(distance(rho.evaluate({f, b}), expected) < 1e-12);
    }
}

TEST_CASE("subdividedParametrizationsAreValidWithAndWithoutWarp") {
    for (const test::CoarseCase& c : test::coarseCases())
        for (bool warp : {false, true}) {
            CAPTURE(c.name);
            CAPTURE(warp);
            Parametrization p = test::subdividedParametrization(c.base, {3, warp, c.shape});
            CHECK(parametrizationProblem(p).empty());
            CHECK(p.mesh.faceCount() == c.base.faceCount() * 64);
        }
}

TEST_CASE("parametrizationProblemReportsBrokenData") {
    test::CoarseCase c = test::coarseCases()[0];
    const Parametrization good = test::subdividedParametrization(c.base, {2, true, c.shape});
    REQUIRE(parametrizationProblem(good).empty());

    Parametrization flipped = good; // one face reversed in param space
    std::swap(flipped.cornerParams[4], flipped.cornerParams[5]);
    CHECK(!parametrizationProblem(flipped).empty());

    Parametrization gap =
        good; // an interior lattice vertex moved: areas still sum, but its writings disagree
    bool moved = false;
    for (std::size_t i = 0; i < gap.cornerParams.size() && !moved; ++i) {
        Barycentric& b = gap.cornerParams[i];
        if (std::min({b[0], b[1], b[2]}) > 0.1) {
            b = {b[0] + 1e-4, b[1] - 1e-4, b[2]};
            moved = true;
        }
    }
    REQUIRE(moved);
    CHECK(!parametrizationProblem(gap).empty());

    Parametrization wrongBase = good;
    std::swap(wrongBase.base.vertexOnMesh[0], wrongBase.base.vertexOnMesh[1]);
    CHECK(!parametrizationProblem(wrongBase).empty());

    Parametrization missing = good;
    missing.baseFaceOfFace.pop_back();
    CHECK_THROWS_AS(validateParametrization(missing), Error);
}

TEST_CASE("inverseOfLocateReturnsThePointOfTheBaseComplex") {
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        Parametrization p = test::subdividedParametrization(c.base, {3, true, c.shape});
        ParametrizationQueries rho(p);
        std::mt19937 rng(7);
        for (int i = 0; i < 500; ++i) {
            BasePoint x{std::uint32_t(rng() % p.base.faces.size()), randomBary(rng)};
            MeshPoint y = rho.locateInFace(x);
            CHECK(p.baseFaceOfFace[y.face] == x.baseFace);
            CHECK(std::min({y.bary[0], y.bary[1], y.bary[2]}) >= 0);
            BasePoint back = rho.inverse(y);
            for (int k = 0; k < 3; ++k) CHECK(std::abs(back.bary[k] - x.bary[k]) < 1e-12);
        }
    }
}

TEST_CASE("pointsOnSharedBaseEdgesEvaluateIdenticallyFromBothFaces") {
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        Parametrization p = test::subdividedParametrization(c.base, {3, true, c.shape});
        ParametrizationQueries rho(p);
        const BaseComplexAdjacency& adj = rho.adjacency();
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(0, 1);
        for (std::uint32_t f = 0; f < adj.faceCount(); ++f)
            for (int k = 0; k < 3; ++k) {
                std::uint32_t other = adj.oppositeEdge(f, k);
                if (other == kInvalidId) continue;
                double s = u(rng);
                BasePoint x{f, {0, 0, 0}};
                x.bary[k] = 1 - s;
                x.bary[(k + 1) % 3] = s;
                std::optional<Barycentric> there = adj.expressIn(x, other / 3);
                REQUIRE(there.has_value());
                BasePoint y{other / 3, *there};
                // Same K⁰ point: the far corner of the other face has weight 0.
                CHECK(y.bary[(other % 3 + 2) % 3] == 0);
                CHECK(rho.evaluate(x) == rho.evaluate(y));
                // Located separately in each face, the two images agree up to rounding.
                CHECK(distance(rho.position(rho.locateInFace(x)), rho.position(rho.locateInFace(y))) < 1e-12);
            }
    }
}

#include "codec/encode/remesh/resampling/RemeshError.h"
#include "mesh/Error.h"
#include "support/Shapes.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <random>

using namespace mrmesh;

namespace {

// ρ^J by brute force: the K^J face of x's base face that contains x, searched exhaustively.
Vec3 bruteRhoJ(const ParametrizationQueries& rho, const Remesh& r, const BasePoint& x) {
    const int level = r.level();
    const std::uint32_t per = 1u << (2 * level);
    ParamPoint q = paramPoint(x.bary);
    double bestMin = -1e300;
    Vec3 best;
    for (FaceId t = x.baseFace * per; t < (x.baseFace + 1) * per; ++t) {
        std::array<Barycentric, 3> c = faceKnots(r, rho, level, t);
        Barycentric b = barycentricIn({paramPoint(c[0]), paramPoint(c[1]), paramPoint(c[2])}, q);
        double m = std::min({b[0], b[1], b[2]});
        if (m > bestMin) {
            bestMin = m;
            const Triangle& f = r.connectivity.faces[level][t];
            best =
                b[0] * r.mesh.positions[f[0]] + b[1] * r.mesh.positions[f[1]] + b[2] * r.mesh.positions[f[2]];
        }
    }
    return best;
}

double bruteError(const ParametrizationQueries& rho, const Remesh& r, const BasePoint& x) {
    return distance(rho.position(rho.locateInFace(x)), bruteRhoJ(rho, r, x));
}

// Dense lattice samples of every base face.
double denseError(const ParametrizationQueries& rho, const Remesh& r, int n) {
    double e = 0;
    for (std::uint32_t f = 0; f < rho.baseFaceCount(); ++f)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j)
                e = std::max(e,
                             bruteError(rho, r, {f, {double(n - i - j) / n, double(i) / n, double(j) / n}}));
    return e;
}

LevelChoiceOptions levels(int minLevel, int maxLevel) {
    LevelChoiceOptions o;
    o.minLevel = minLevel;
    o.maxLevel = maxLevel;
    return o;
}

} // namespace

TEST_CASE("trivialParametrizationAtLevelZeroHasNoRemeshError") {
    TriangleMesh m = test::icosphere(2);
    Parametrization p = trivialParametrization(m);
    ParametrizationQueries rho(p);
    RemeshErrorReport e = remeshError(rho, resample(rho, 0));
    CHECK(e.maxError < 1e-12);
    CHECK(e.meshVertices > 0);
    CHECK(e.pointsEvaluated >= e.meshVertices + e.knots);
}

TEST_CASE("parametricRemeshAtTheSubdivisionLevelHasNoError") {
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        Parametrization p = test::subdividedParametrization(c.base, {3, false, c.shape});
        ParametrizationQueries rho(p);
        RemeshErrorReport e = remeshError(rho, resample(rho, 3, {SamplingStrategy::Parametric}));
        CHECK(e.maxError < 1e-12);
    }
}

TEST_CASE("remeshErrorIsTheMaximumOverAllPointsOfTheBaseComplex") {
    for (int which : {0, 3, 4}) {
        test::CoarseCase c = test::coarseCases()[which];
        for (bool warp : {false, true})
            for (int level : {0, 1, 2}) {
                CAPTURE(c.name);
                CAPTURE(warp);
                CAPTURE(level);
                Parametrization p = test::subdividedParametrization(c.base, {3, warp, c.shape});
                ParametrizationQueries rho(p);
                Remesh r = resample(rho, level, {SamplingStrategy::Hybrid});
                RemeshErrorReport e = remeshError(rho, r);
                REQUIRE(e.maxError > 1e-6);
                // No sampled point exceeds the exact maximum ...
                double dense = denseError(rho, r, 24);
                CHECK(dense <= e.maxError + 1e-12);
                // ... the reported point attains it ...
                CHECK(bruteError(rho, r, e.whereParam) == doctest::Approx(e.maxError).epsilon(1e-9));
                CHECK(distance(rho.evaluate(e.whereParam), e.where) < 1e-12);
                // ... and it is a local maximum: nothing nearby is larger.
                std::mt19937 rng(5);
                std::normal_distribution<double> d(0, 1e-3);
                for (int i = 0; i < 200; ++i) {
                    Barycentric b = e.whereParam.bary;
                    double du = d(rng), dv = d(rng);
                    b = {b[0] - du - dv, b[1] + du, b[2] + dv};
                    if (std::min({b[0], b[1], b[2]}) < 0) continue;
                    CHECK(bruteError(rho, r, {e.whereParam.baseFace, b}) <= e.maxError + 1e-12);
                }
                if (warp && level > 0) CHECK(e.crossings > 0);
            }
    }
}

TEST_CASE("remeshErrorDecreasesToZeroAsTheLevelReachesTheSubdivision") {
    test::CoarseCase c = test::coarseCases()[1];
    Parametrization p = test::subdividedParametrization(c.base, {3, false, c.shape});
    ParametrizationQueries rho(p);
    double previous = 1e300;
    for (int j = 0; j <= 3; ++j) {
        double e = remeshError(rho, resample(rho, j, {SamplingStrategy::Parametric})).maxError;
        CHECK(e < previous);
        previous = e;
    }
    CHECK(previous < 1e-12);
}

TEST_CASE("chooseSubdivisionLevelPicksTheSmallestLevelMeetingTheTolerance") {
    test::CoarseCase c = test::coarseCases()[0];
    Parametrization p = test::subdividedParametrization(c.base, {4, true, c.shape});
    ParametrizationQueries rho(p);
    std::vector<double> errors;
    for (int j = 0; j <= 4; ++j) errors.push_back(remeshError(rho, resample(rho, j)).maxError);
    for (int target = 1; target <= 3; ++target) {
        double epsilon = 0.5 * (errors[target] + errors[target - 1]);
        int expected = 0;
        while (errors[expected] > epsilon) ++expected;
        LevelChoice choice = chooseSubdivisionLevel(rho, epsilon, levels(0, 6));
        CHECK(choice.remesh.level() == expected);
        CHECK(choice.error.maxError <= epsilon);
        CHECK(choice.error.maxError == errors[expected]);
        REQUIRE(choice.errorPerLevel.size() == std::size_t(expected + 1));
        for (int j = 0; j < expected; ++j) CHECK(choice.errorPerLevel[j] > epsilon);
    }
}

TEST_CASE("chooseSubdivisionLevelFailsCleanlyWhenTheMaximumLevelIsTooCoarse") {
    test::CoarseCase c = test::coarseCases()[0];
    Parametrization p = test::subdividedParametrization(c.base, {4, true, c.shape});
    ParametrizationQueries rho(p);
    try {
        chooseSubdivisionLevel(rho, 1e-9, levels(0, 2));
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Mesh);
        CHECK(std::string(e.what()).find("cannot be met by level J ≤ 2") != std::string::npos);
    }
}

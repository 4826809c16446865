#include "codec/encode/remesh/resampling/KnotFitting.h"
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

LevelChoiceOptions levels(int minLevel, int maxLevel, int fittingRounds = 0) {
    LevelChoiceOptions o;
    o.minLevel = minLevel;
    o.maxLevel = maxLevel;
    o.fitting.maxRounds = fittingRounds;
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
        // Interpolating knots only: the levels' errors are those measured above.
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

TEST_CASE("knotFittingLowersTheErrorOfASphereAndReportsTheExactBoundOfItsPositions") {
    // Every chord of a sphere lies inside it: the interpolant's error is one-sided, which
    // moving the knots outwards centres.
    for (int which : {0, 1}) {
        test::CoarseCase c = test::coarseCases()[which];
        Parametrization p = test::subdividedParametrization(c.base, {3, true, c.shape});
        ParametrizationQueries rho(p);
        for (int level : {1, 2}) {
            CAPTURE(c.name);
            CAPTURE(level);
            Remesh r = resample(rho, level);
            const RemeshErrorReport interpolating = remeshError(rho, r);
            const std::vector<Vec3> before = r.mesh.positions;
            KnotFittingReport how;
            const RemeshErrorReport fitted = fitKnotPositions(rho, r, {}, &how);
            MESSAGE(c.name << " level " << level << ": " << interpolating.maxError << " -> "
                           << fitted.maxError << " in " << how.roundsKept << " rounds");
            CHECK(how.roundsKept >= 1);
            CHECK(fitted.maxError < 0.9 * interpolating.maxError);
            CHECK(how.errorAfter == fitted.maxError);
            CHECK(r.mesh.positions != before);
            // The report is that of the positions left in the remesh ...
            CHECK(remeshError(rho, r).maxError == fitted.maxError);
            // ... and no densely sampled point exceeds it.
            CHECK(denseError(rho, r, 24) <= fitted.maxError + 1e-12);
        }
    }
}

TEST_CASE("knotFittingLeavesAnExactInterpolationAsItIs") {
    test::CoarseCase c = test::coarseCases()[3];
    Parametrization p = test::subdividedParametrization(c.base, {2, false, c.shape});
    ParametrizationQueries rho(p);
    Remesh r = resample(rho, 2, {SamplingStrategy::Parametric});
    const std::vector<Vec3> before = r.mesh.positions;
    KnotFittingReport how;
    const RemeshErrorReport fitted = fitKnotPositions(rho, r, {}, &how);
    CHECK(fitted.maxError < 1e-12);
    CHECK(how.roundsKept == 0);
    CHECK(r.mesh.positions == before);
}

TEST_CASE("chooseSubdivisionLevelTakesAFittedLevelThatMeetsTheToleranceInterpolationMisses") {
    test::CoarseCase c = test::coarseCases()[0];
    Parametrization p = test::subdividedParametrization(c.base, {4, true, c.shape});
    ParametrizationQueries rho(p);
    for (int level : {1, 2}) {
        CAPTURE(level);
        Remesh r = resample(rho, level);
        const RemeshErrorReport interpolating = remeshError(rho, r);
        const double fitted = fitKnotPositions(rho, r).maxError;
        REQUIRE(fitted < interpolating.maxError);
        // Between the fitted and the interpolating error of this level.
        const double epsilon = 0.5 * (fitted + interpolating.maxError);
        LevelChoice withFitting = chooseSubdivisionLevel(rho, epsilon, levels(0, 6, 2));
        CHECK(withFitting.remesh.level() == level);
        CHECK(withFitting.error.maxError <= epsilon);
        CHECK(withFitting.error.maxError == remeshError(rho, withFitting.remesh).maxError);
        LevelChoice without = chooseSubdivisionLevel(rho, epsilon, levels(0, 6, 0));
        CHECK(without.remesh.level() > level);
    }
}

TEST_CASE("chooseSubdivisionLevelRefinesFromInterpolatedKnotsAfterFittingALevel") {
    // A fitted level that still misses ε1 must not leak its moved positions into the next:
    // the next level's old vertices are ρ at their knots again, as resample gives them.
    test::CoarseCase c = test::coarseCases()[1];
    Parametrization p = test::subdividedParametrization(c.base, {4, true, c.shape});
    ParametrizationQueries rho(p);
    const double interpolating1 = remeshError(rho, resample(rho, 1)).maxError;
    Remesh level1 = resample(rho, 1);
    const double fitted1 = fitKnotPositions(rho, level1).maxError;
    // Within the fitting factor of level 1, so that level 1 is fitted, but below what fitting
    // reaches there, so that level 2 is resampled after it.
    const double epsilon = 0.97 * fitted1;
    LevelChoiceOptions o = levels(0, 6, 2);
    REQUIRE(interpolating1 <= o.fitting.withinFactor * epsilon);
    LevelChoice choice = chooseSubdivisionLevel(rho, epsilon, o);
    MESSAGE("level 1: " << interpolating1 << " interpolating, " << fitted1 << " fitted; ε1 " << epsilon
                        << " chose level " << choice.remesh.level());
    REQUIRE(choice.remesh.level() == 2);
    CHECK(choice.error.maxError <= epsilon);
    CHECK(choice.error.maxError == remeshError(rho, choice.remesh).maxError);
    // The chosen level is resampled from ρ and fitted, if at all, from there: the same positions
    // as fitting a fresh resample of it.
    Remesh fresh = resample(rho, choice.remesh.level());
    if (choice.fittingRounds > 0) {
        std::vector<std::vector<KnotResidual>> residuals;
        RemeshErrorReport e = remeshError(rho, fresh, &residuals);
        fitKnotPositions(rho, fresh, std::move(e), std::move(residuals), o.fitting, epsilon);
    }
    CHECK(choice.remesh.mesh.positions == fresh.mesh.positions);
}

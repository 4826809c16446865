#include "measure/DistanceToSurface.h"
#include "measure/SurfaceDistance.h"
#include "mesh/Error.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

using namespace mrmesh;

namespace {

TriangleMesh scaled(TriangleMesh mesh, double factor) {
    for (Vec3& p : mesh.positions) p *= factor;
    return mesh;
}

// The unit square of `grid(n, n)` with columns at x = (i/n)^2: triangles near x = 0 are much
// smaller than near x = 1, so only area-weighted sampling spreads samples uniformly.
TriangleMesh warpedSquare(int n) {
    TriangleMesh m = test::grid(n, n);
    for (Vec3& p : m.positions) p.x = p.x * p.x;
    return m;
}

SurfaceDistanceOptions withSamples(std::uint64_t samples, bool includeVertices = true) {
    SurfaceDistanceOptions o;
    o.samplesPerSurface = samples;
    o.includeVertices = includeVertices;
    return o;
}

bool closeRelative(double value, double expected, double relative) {
    return std::abs(value - expected) <= relative * std::abs(expected);
}

void checkDirectedIdentical(const DirectedSurfaceDistance& x, const DirectedSurfaceDistance& y) {
    CHECK(x.hausdorff == y.hausdorff);
    CHECK(x.mean == y.mean);
    CHECK(x.rms == y.rms);
    CHECK(x.samples == y.samples);
    CHECK(x.worstSample == y.worstSample);
}

void checkIdentical(const SurfaceDistance& x, const SurfaceDistance& y) {
    checkDirectedIdentical(x.aToB, y.aToB);
    checkDirectedIdentical(x.bToA, y.bToA);
    CHECK(x.hausdorff == y.hausdorff);
    CHECK(x.mean == y.mean);
    CHECK(x.rms == y.rms);
    CHECK(x.diagonal == y.diagonal);
    CHECK(x.psnr == y.psnr);
}

std::optional<ErrorKind> errorKindOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.kind();
    }
    return std::nullopt;
}

} // namespace

TEST_CASE("identicalFlatSurfacesAreAtZeroDistanceWithInfinitePsnr") {
    // Flat, axis-aligned faces make every sample and projection exact, so zero means zero.
    for (const TriangleMesh& m : {test::cube(), test::grid(8, 8)}) {
        const SurfaceDistance d = measureSurfaceDistance(m, m, withSamples(20000));
        CHECK(d.aToB.hausdorff == 0);
        CHECK(d.bToA.hausdorff == 0);
        CHECK(d.hausdorff == 0);
        CHECK(d.mean == 0);
        CHECK(d.rms == 0);
        CHECK(d.hausdorffFraction == 0);
        CHECK(d.rmsFraction == 0);
        CHECK(d.meanFraction == 0);
        CHECK(d.psnr == std::numeric_limits<double>::infinity());
    }
}

TEST_CASE("curvedSurfaceAgainstItselfIsAtRoundingLevelDistance") {
    const TriangleMesh m = test::icosphere(3);
    const SurfaceDistance d = measureSurfaceDistance(m, m, withSamples(20000));
    CHECK(d.hausdorff <= 1e-13 * d.diagonal);
    CHECK(d.psnr > 250);
}

TEST_CASE("gridTranslatedAlongItsNormalIsEverywhereAtTheOffset") {
    for (double offset : {0.25, 1e-3}) {
        const TriangleMesh a = test::grid(8, 8);
        const TriangleMesh b = test::translated(a, {0, 0, offset});
        const SurfaceDistance d = measureSurfaceDistance(a, b, withSamples(20000));
        for (const DirectedSurfaceDistance* s : {&d.aToB, &d.bToA}) {
            CHECK(closeRelative(s->hausdorff, offset, 1e-12));
            CHECK(closeRelative(s->mean, offset, 1e-12));
            CHECK(closeRelative(s->rms, offset, 1e-12));
        }
        CHECK(closeRelative(d.hausdorff, offset, 1e-12));
        CHECK(closeRelative(d.mean, offset, 1e-12));
        CHECK(closeRelative(d.rms, offset, 1e-12));
        const double diagonal = surfaceBoundingBox(a).diagonal();
        CHECK(d.diagonal == diagonal);
        CHECK(closeRelative(d.hausdorffFraction, offset / diagonal, 1e-12));
        CHECK(closeRelative(d.rmsFraction, offset / diagonal, 1e-12));
        CHECK(closeRelative(d.meanFraction, offset / diagonal, 1e-12));
        CHECK(closeRelative(d.psnr, 20 * std::log10(diagonal / offset), 1e-12));
    }
}

TEST_CASE("squareShiftedInItsPlaneHasHausdorffEqualToTheShift") {
    // A = unit square, B = unit square shifted by s in x. A point of A at x < s is s - x from
    // B and every other point is on B, so both one-sided Hausdorff distances are s (attained
    // at the vertices of the far edge), the mean is s^2/2 and the mean square s^3/3.
    const double s = 0.3;
    const TriangleMesh a = warpedSquare(16);
    const TriangleMesh b = test::translated(test::grid(16, 16), {s, 0, 0});

    const SurfaceDistance withVertices = measureSurfaceDistance(a, b, withSamples(20000));
    CHECK(closeRelative(withVertices.aToB.hausdorff, s, 1e-12));
    CHECK(closeRelative(withVertices.bToA.hausdorff, s, 1e-12));
    CHECK(withVertices.aToB.worstSample.x == 0);

    const std::uint64_t n = 200000;
    const SurfaceDistance d = measureSurfaceDistance(a, b, withSamples(n, false));
    // No sample lands within 1e-3 of the far edge with probability (1 - 1e-3)^n ~ e^-200.
    for (const DirectedSurfaceDistance* one : {&d.aToB, &d.bToA}) {
        CHECK(one->samples == n);
        CHECK(one->hausdorff <= s * (1 + 1e-12));
        CHECK(one->hausdorff >= s - 1e-3);
        // Six standard errors of the Monte Carlo estimates of E[d] and E[d^2].
        const double mean = s * s / 2, meanSquare = s * s * s / 3;
        const double sigma = std::sqrt(meanSquare - mean * mean);
        const double sigmaSquare = std::sqrt(std::pow(s, 5) / 5 - meanSquare * meanSquare);
        CHECK(std::abs(one->mean - mean) <= 6 * sigma / std::sqrt(double(n)));
        CHECK(std::abs(one->rms * one->rms - meanSquare) <= 6 * sigmaSquare / std::sqrt(double(n)));
    }
}

TEST_CASE("scaledIcosphereDistancesLieInTheRadialBracket" * doctest::test_suite("slow")) {
    // A has its vertices on the unit sphere, so its points have norms in [rIn, 1], rIn the
    // smallest distance from the centre to a face; B = 1.1 A has norms in [1.1 rIn, 1.1].
    // Every distance between them is therefore >= 1.1 rIn - 1, and <= 0.1 because p -> 1.1 p
    // maps A onto B and moves a point by 0.1 |p| <= 0.1 (and B's points by 0.1/1.1 |q|).
    const TriangleMesh a = test::icosphere(5);
    const TriangleMesh b = scaled(a, 1.1);
    double rIn = std::numeric_limits<double>::infinity();
    for (const Triangle& t : a.triangles) {
        const Vec3 &p = a.positions[t[0]], &q = a.positions[t[1]], &r = a.positions[t[2]];
        const Vec3 n = cross(q - p, r - p);
        rIn = std::min(rIn, std::abs(dot(n, p)) / norm(n)); // the plane's distance bounds the face's
    }
    const double lower = 1.1 * rIn - 1 - 1e-12, upper = 0.1 + 1e-12;
    CHECK(lower > 0.0995); // a fine sphere pins every distance close to 0.1

    const SurfaceDistance d = measureSurfaceDistance(a, b, withSamples(100000));
    for (const DirectedSurfaceDistance* one : {&d.aToB, &d.bToA})
        for (double value : {one->hausdorff, one->mean, one->rms}) {
            CHECK(value >= lower);
            CHECK(value <= upper);
        }
}

TEST_CASE("smallPatchOnALargePlaneIsCloseOneWayAndFarTheOther") {
    const TriangleMesh patch = test::translated(test::grid(4, 4, 0.1), {3, 3, 0});
    const TriangleMesh plane = test::grid(10, 10, 10.0);
    const SurfaceDistance d = measureSurfaceDistance(patch, plane, withSamples(50000));

    CHECK(d.aToB.hausdorff == 0); // the patch lies in the plane
    CHECK(d.aToB.mean == 0);
    // The plane's farthest point from the patch is its corner (10, 10) facing the patch's
    // corner (3.1, 3.1).
    const Vec3 far{10, 10, 0};
    const double farthest = distance(far, patch.positions.back());
    CHECK(closeRelative(d.bToA.hausdorff, farthest, 1e-12));
    CHECK(d.bToA.worstSample == far);
    CHECK(d.bToA.mean > 1);

    CHECK(d.hausdorff == d.bToA.hausdorff);
    CHECK(closeRelative(d.mean, (d.aToB.mean + d.bToA.mean) / 2, 1e-15));
    CHECK(closeRelative(d.rms, std::sqrt((d.aToB.rms * d.aToB.rms + d.bToA.rms * d.bToA.rms) / 2), 1e-15));
    // Fractions and PSNR are relative to A's diagonal, here the patch's.
    CHECK(d.diagonal == surfaceBoundingBox(patch).diagonal());
    CHECK(closeRelative(d.hausdorffFraction, d.hausdorff / d.diagonal, 1e-15));
    CHECK(closeRelative(d.psnr, 20 * std::log10(d.diagonal / d.rms), 1e-12));
}

TEST_CASE("resultsDoNotDependOnTheThreadCount") {
    const TriangleMesh a = test::torus(48, 24);
    const TriangleMesh b = scaled(a, 1.02);
    SurfaceDistanceOptions options = withSamples(30000);
    options.threads = 1;
    const SurfaceDistance single = measureSurfaceDistance(a, b, options);
    for (int threads : {2, 3, 8}) {
        options.threads = threads;
        checkIdentical(measureSurfaceDistance(a, b, options), single);
    }
}

TEST_CASE("sameSeedReproducesAndAnotherSeedDrawsOtherSamples") {
    const TriangleMesh a = test::torus(48, 24);
    const TriangleMesh b = scaled(a, 1.02);
    SurfaceDistanceOptions options = withSamples(30000);
    options.seed = 7;
    const SurfaceDistance first = measureSurfaceDistance(a, b, options);
    checkIdentical(measureSurfaceDistance(a, b, options), first);
    options.seed = 8;
    const SurfaceDistance other = measureSurfaceDistance(a, b, options);
    CHECK(other.aToB.mean != first.aToB.mean);
    CHECK(other.bToA.mean != first.bToA.mean);
}

TEST_CASE("anotherSeedAgreesWithinOnePercentAtTheDefaultSampleCount" * doctest::test_suite("slow")) {
    const TriangleMesh a = test::torus(64, 32);
    const TriangleMesh b = scaled(a, 1.02);
    SurfaceDistanceOptions options;
    const SurfaceDistance first = measureSurfaceDistance(a, b, options);
    options.seed = 2;
    const SurfaceDistance second = measureSurfaceDistance(a, b, options);
    CHECK(first.aToB.samples == options.samplesPerSurface + a.vertexCount());
    for (auto [x, y] :
         {std::pair{first.hausdorff, second.hausdorff}, std::pair{first.mean, second.mean},
          std::pair{first.rms, second.rms}, std::pair{first.aToB.mean, second.aToB.mean},
          std::pair{first.bToA.mean, second.bToA.mean}, std::pair{first.aToB.rms, second.aToB.rms},
          std::pair{first.bToA.rms, second.bToA.rms}, std::pair{first.aToB.hausdorff, second.aToB.hausdorff},
          std::pair{first.bToA.hausdorff, second.bToA.hausdorff}}) {
        CHECK(x > 0);
        CHECK(closeRelative(y, x, 0.01));
    }
}

TEST_CASE("zeroAreaTrianglesNeitherSampleNorAttract") {
    const TriangleMesh clean = test::icosphere(2);
    const TriangleMesh other = scaled(clean, 1.05);

    TriangleMesh dirty = clean;
    const VertexId base = VertexId(dirty.positions.size());
    // Exactly collinear points inside the sphere, and faces repeating a vertex.
    dirty.positions.insert(dirty.positions.end(), {{0, 0, 0.25}, {0, 0, 0.5}, {0, 0, 0.75}});
    dirty.triangles.insert(dirty.triangles.begin(), Triangle{base, base + 1, base + 2});
    dirty.triangles.push_back({0, 0, 1});
    dirty.triangles.push_back({2, 2, 2});

    const SurfaceDistanceOptions options = withSamples(20000);
    checkIdentical(measureSurfaceDistance(dirty, other, options),
                   measureSurfaceDistance(clean, other, options));
    checkIdentical(measureSurfaceDistance(other, dirty, options),
                   measureSurfaceDistance(other, clean, options));

    // A far spike made of one zero-area triangle is not surface: distances are unchanged
    // (only the diagonal, which counts every referenced vertex, grows).
    TriangleMesh spiky = clean;
    spiky.positions.push_back({50, 0, 0});
    spiky.triangles.push_back({0, base, base});
    const SurfaceDistance withSpike = measureSurfaceDistance(spiky, other, options);
    const SurfaceDistance without = measureSurfaceDistance(clean, other, options);
    checkDirectedIdentical(withSpike.aToB, without.aToB);
    checkDirectedIdentical(withSpike.bToA, without.bToA);
    CHECK(withSpike.diagonal > without.diagonal);
}

TEST_CASE("meshesWithoutAreaOrWithBadDataAreMeshErrors") {
    const TriangleMesh good = test::cube();
    TriangleMesh empty;
    TriangleMesh onlyDegenerate;
    onlyDegenerate.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    onlyDegenerate.triangles = {{0, 1, 2}, {0, 0, 1}};
    TriangleMesh badIndex = good;
    badIndex.triangles.push_back({0, 1, 99});
    TriangleMesh notFinite = good;
    notFinite.positions[3].y = std::numeric_limits<double>::quiet_NaN();

    for (const TriangleMesh* bad : {&empty, &onlyDegenerate, &badIndex, &notFinite}) {
        CHECK(errorKindOf([&] { measureSurfaceDistance(*bad, good, withSamples(100)); }) == ErrorKind::Mesh);
        CHECK(errorKindOf([&] { measureSurfaceDistance(good, *bad, withSamples(100)); }) == ErrorKind::Mesh);
    }
}

TEST_CASE("samplesAreTheAreaSamplesPlusTheReferencedVertices") {
    TriangleMesh m = test::cube();
    m.positions.push_back({100, 100, 100}); // unreferenced: neither sampled nor in the diagonal
    const SurfaceDistance d = measureSurfaceDistance(m, m, withSamples(5000));
    CHECK(d.aToB.samples == 5000 + 8);
    CHECK(d.bToA.samples == 5000 + 8);
    CHECK(d.diagonal == doctest::Approx(std::sqrt(3.0)));
    CHECK(measureSurfaceDistance(m, m, withSamples(5000, false)).aToB.samples == 5000);
    CHECK(measureSurfaceDistance(m, m, withSamples(0)).aToB.samples == 8);
    CHECK(errorKindOf([&] { measureSurfaceDistance(m, m, withSamples(0, false)); }) == ErrorKind::Usage);
}

TEST_CASE("distanceToSurfaceIsTheExactPointToTriangleDistance") {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
    m.triangles = {{0, 1, 3}, {0, 1, 2}}; // face 0 is a segment, face 1 the real triangle
    const DistanceToSurface surface(m, "m");
    CHECK(surface.faces() == std::vector<FaceId>{1});

    CHECK(surface.distance({0.2, 0.2, 0.5}) == doctest::Approx(0.5).epsilon(1e-15)); // above the inside
    CHECK(surface.distance({-1, -1, 0}) == doctest::Approx(std::sqrt(2.0)).epsilon(1e-15)); // off a corner
    CHECK(surface.distance({1, 1, 0}) ==
          doctest::Approx(std::sqrt(0.5)).epsilon(1e-15)); // off the hypotenuse
    CHECK(surface.distance({0.5, -2, 3}) == doctest::Approx(std::sqrt(13.0)).epsilon(1e-15)); // off an edge
    // The segment (1,0,0)-(2,0,0) is not surface: (2,0,0) is 1 from the triangle's corner.
    CHECK(surface.distance({2, 0, 0}) == doctest::Approx(1.0).epsilon(1e-15));
    const DistanceToSurface::Closest c = surface.closest({0.2, 0.3, -2});
    CHECK(c.face == 1);
    CHECK(c.point.x == doctest::Approx(0.2));
    CHECK(c.point.y == doctest::Approx(0.3));
    CHECK(c.point.z == doctest::Approx(0.0));
}

TEST_CASE("hausdorffInsideAFaceIsFoundToRoundingFromFewSamples") {
    // A is one large triangle; B is the plane around it with a hexagonal hole of circumradius
    // R centred at c. A point of A is on B unless it lies in the hole, where its distance to B
    // is its distance to the hexagon's sides: the maximum over A is R cos(pi/6), attained only
    // at c, inside A's face and far from its vertices. A few thousand samples put the nearest
    // one a hundredth away; the refinement must climb to c itself, whatever the seed.
    TriangleMesh a;
    a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    a.triangles = {{0, 1, 2}};
    const Vec3 c{0.3, 0.3, 0};
    const double R = 0.1, outer = 3.0;
    TriangleMesh b;
    for (int i = 0; i < 6; ++i) {
        const double angle = std::numbers::pi / 3 * i;
        b.positions.push_back(c + Vec3{R * std::cos(angle), R * std::sin(angle), 0});
        b.positions.push_back(c + Vec3{outer * std::cos(angle), outer * std::sin(angle), 0});
    }
    for (VertexId i = 0; i < 6; ++i) {
        const VertexId in0 = 2 * i, out0 = 2 * i + 1, in1 = 2 * ((i + 1) % 6), out1 = in1 + 1;
        b.triangles.push_back({in0, out0, out1});
        b.triangles.push_back({in0, out1, in1});
    }
    const double expected = R * std::cos(std::numbers::pi / 6);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        CAPTURE(seed);
        SurfaceDistanceOptions options = withSamples(3000);
        options.seed = seed;
        const SurfaceDistance d = measureSurfaceDistance(a, b, options);
        CHECK(d.aToB.sampledHausdorff < expected);
        CHECK(d.aToB.sampledHausdorff > 0.5 * expected);
        CHECK(closeRelative(d.aToB.hausdorff, expected, 1e-9));
        CHECK(distance(d.aToB.worstSample, c) < 1e-6);
        options.refinementStarts = 0;
        const SurfaceDistance plain = measureSurfaceDistance(a, b, options);
        CHECK(plain.aToB.hausdorff == d.aToB.sampledHausdorff);
        CHECK(plain.aToB.mean == d.aToB.mean);
        CHECK(plain.aToB.rms == d.aToB.rms);
    }
}

// L∞ compression (Eck et al. A.2 with rounding counted): the bound holds at every vertex of
// K^J when measured independently, and it is not vacuous (coefficients are removed).
#include "codec/encode/compress/LinfCompression.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace mrmesh;
using decode::Vec3d;

namespace {

struct Fixture {
    decode::SubdivisionHierarchy h;
    std::vector<Vec3d> positions;
};

// K^J of a coarse case pushed onto its smooth shape, plus a little noise: realistic
// coefficients (large at coarse levels, small and many at fine ones).
Fixture smoothSurface(const test::CoarseCase& c, int J, double noise) {
    Fixture f;
    std::vector<decode::Face> faces(c.base.triangles.begin(), c.base.triangles.end());
    format::Status s =
        decode::buildSubdivisionHierarchy(faces, std::uint32_t(c.base.positions.size()), J, 1ull << 28, f.h);
    REQUIRE_MESSAGE(s.ok(), s.message);
    std::vector<Vec3d> p;
    for (const Vec3& v : c.base.positions) p.push_back({v.x, v.y, v.z});
    std::vector<Vec3d> zero;
    for (int j = 0; j < J; ++j) {
        zero.assign(f.h.levels[j].edgeCount(), Vec3d{0, 0, 0});
        decode::synthesizeLevel(f.h, j, format::Wavelet::Lazy, zero, p);
    }
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0, noise);
    for (Vec3d& v : p) {
        Vec3 s = c.shape ? c.shape(Vec3{v[0], v[1], v[2]}) : Vec3{v[0], v[1], v[2]};
        v = {s.x + n(rng), s.y + n(rng), s.z + n(rng)};
    }
    f.positions = std::move(p);
    return f;
}

} // namespace

TEST_CASE("linfCompressionKeepsEveryVertexWithinEpsilonTwoMeasuredIndependently") {
    for (const test::CoarseCase& c : test::coarseCases())
        for (format::Wavelet wavelet : {format::Wavelet::Lazy, format::Wavelet::Lifted})
            for (double eps2 : {0.002, 0.02, 0.1}) {
                CAPTURE(c.name);
                CAPTURE(int(wavelet));
                CAPTURE(eps2);
                Fixture f = smoothSurface(c, 4, 0.001);
                WaveletDecomposition d = analyzeWavelets(f.h, wavelet, f.positions);
                LinfCompressionOptions o;
                o.epsilon2 = eps2;
                LinfCompression r = compressLinf(f.h, wavelet, f.positions, d, {-2, -2, -2}, o);
                CHECK(r.quantizationError <= o.quantizationShare * eps2);
                CHECK(r.removed + r.kept.size() == r.candidates);
                // Independent measurement: synthesize the kept coefficients from scratch here.
                std::vector<Vec3d> c0(r.baseQ.size());
                for (std::size_t i = 0; i < r.baseQ.size(); ++i)
                    for (int k = 0; k < 3; ++k) c0[i][k] = r.origin[k] + r.step * r.baseQ[i][k];
                for (int j = 0; j < f.h.finestLevel(); ++j) {
                    std::vector<Vec3d> w(f.h.levels[j].edgeCount(), Vec3d{0, 0, 0});
                    for (const KeptCoefficient& k : r.kept)
                        if (k.level == j)
                            for (int i = 0; i < 3; ++i) w[k.edge][i] = r.step * k.q[i];
                    decode::synthesizeLevel(f.h, j, wavelet, w, c0);
                }
                double worst = 0;
                for (std::size_t v = 0; v < c0.size(); ++v) {
                    const double dx = c0[v][0] - f.positions[v][0], dy = c0[v][1] - f.positions[v][1],
                                 dz = c0[v][2] - f.positions[v][2];
                    worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz));
                }
                CHECK(worst <= eps2 * (1 + 1e-9));
                CHECK(r.error == doctest::Approx(worst).epsilon(1e-12));
                std::uint64_t total = 0;
                for (const auto& level : d.coefficients) total += level.size();
                if (eps2 >= 0.02) CHECK(r.kept.size() < total);
                if (eps2 >= 0.1) CHECK(r.kept.size() < total / 2);
            }
}

TEST_CASE("aSixtyFourTimesLargerEpsilonTwoKeepsFewerCoefficients") {
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        Fixture f = smoothSurface(c, 4, 0.002);
        WaveletDecomposition d = analyzeWavelets(f.h, format::Wavelet::Lifted, f.positions);
        std::size_t kept[2];
        for (int i = 0; i < 2; ++i) {
            LinfCompressionOptions o;
            o.epsilon2 = i == 0 ? 0.001 : 0.064;
            kept[i] = compressLinf(f.h, format::Wavelet::Lifted, f.positions, d, {-2, -2, -2}, o).kept.size();
        }
        CHECK(kept[1] < kept[0]);
    }
}

TEST_CASE("linfCompressionRefusesANonPositiveEpsilonTwo") {
    const test::CoarseCase c = test::coarseCases().front();
    Fixture f = smoothSurface(c, 2, 0);
    WaveletDecomposition d = analyzeWavelets(f.h, format::Wavelet::Lifted, f.positions);
    LinfCompressionOptions o;
    o.epsilon2 = 0;
    CHECK_THROWS(compressLinf(f.h, format::Wavelet::Lifted, f.positions, d, {0, 0, 0}, o));
}

// Lifted piecewise-linear wavelets (spec/FORMAT.md §10): reconstruction, orthogonality of the
// lifting weights under the inner product of Eck et al. A.1, and the local wavelet support.
#include "codec/decode/Synthesis.h"
#include "codec/encode/compress/WaveletAnalysis.h"
#include "codec/encode/compress/WaveletSupport.h"
#include "codec/encode/remesh/Remesher.h"
#include "support/ReadForTests.h"
#include "support/Shapes.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace mrmesh;
using decode::Vec3d;

namespace {

decode::SubdivisionHierarchy hierarchyOf(const TriangleMesh& base, int levels) {
    decode::SubdivisionHierarchy h;
    std::vector<decode::Face> faces(base.triangles.begin(), base.triangles.end());
    format::Status s =
        decode::buildSubdivisionHierarchy(faces, std::uint32_t(base.positions.size()), levels, 1ull << 28, h);
    REQUIRE_MESSAGE(s.ok(), s.message);
    return h;
}

std::vector<Vec3d> randomPositions(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Vec3d> p(n);
    for (Vec3d& v : p) v = {u(rng), u(rng), u(rng)};
    return p;
}

// ∫ f g over K^{j} with every face of unit area: f, g given at the vertices of K^j.
double innerProduct(const decode::HierarchyLevel& level, const std::vector<double>& f,
                    const std::vector<double>& g) {
    double sum = 0;
    for (const decode::Face& t : level.faces)
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) sum += f[t[i]] * g[t[k]] * (i == k ? 1.0 / 6.0 : 1.0 / 12.0);
    return sum;
}

// One scalar function of K^{j+1} from level-j data, by synthesis with only x used.
std::vector<double> synthesizeScalar(const decode::SubdivisionHierarchy& h, int j, format::Wavelet wavelet,
                                     std::vector<double> coarse, std::uint32_t unitEdge) {
    std::vector<Vec3d> c(coarse.size()), w(h.levels[j].edgeCount(), Vec3d{0, 0, 0});
    for (std::size_t i = 0; i < coarse.size(); ++i) c[i] = {coarse[i], 0, 0};
    if (unitEdge != decode::kNone) w[unitEdge] = {1, 0, 0};
    decode::synthesizeLevel(h, j, wavelet, w, c);
    std::vector<double> out(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) out[i] = c[i][0];
    return out;
}

} // namespace

TEST_CASE("analysisThenSynthesisReconstructsEveryCoarseCaseToRoundOff") {
    for (const test::CoarseCase& c : test::coarseCases())
        for (format::Wavelet wavelet : {format::Wavelet::Lazy, format::Wavelet::Lifted}) {
            CAPTURE(c.name);
            CAPTURE(int(wavelet));
            decode::SubdivisionHierarchy h = hierarchyOf(c.base, 4);
            const std::vector<Vec3d> p = randomPositions(h.vertexCount(), 7);
            WaveletDecomposition d = analyzeWavelets(h, wavelet, p);
            REQUIRE(d.base.size() == c.base.positions.size());
            std::vector<Vec3d> back = synthesizeWavelets(h, wavelet, d, 4);
            REQUIRE(back.size() == p.size());
            double worst = 0;
            for (std::size_t v = 0; v < p.size(); ++v)
                for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(back[v][k] - p[v][k]));
            CHECK(worst < 1e-13);
        }
}

TEST_CASE("coarseLevelsOfALinearlyRefinedMeshHaveZeroCoefficients") {
    // Positions that are K⁰'s refined linearly lie in V⁰: every wavelet coefficient is zero
    // and analysis returns K⁰'s positions, for the lifted family too.
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        decode::SubdivisionHierarchy h = hierarchyOf(c.base, 3);
        std::vector<Vec3d> p;
        for (const Vec3& v : c.base.positions) p.push_back({v.x, v.y, v.z});
        std::vector<Vec3d> zero;
        for (int j = 0; j < 3; ++j) {
            zero.assign(h.levels[j].edgeCount(), Vec3d{0, 0, 0});
            decode::synthesizeLevel(h, j, format::Wavelet::Lifted, zero, p);
        }
        WaveletDecomposition d = analyzeWavelets(h, format::Wavelet::Lifted, p);
        for (const auto& level : d.coefficients)
            for (const Vec3d& w : level)
                for (double x : w) CHECK(std::abs(x) < 1e-14);
        for (std::size_t v = 0; v < c.base.positions.size(); ++v)
            CHECK(std::abs(d.base[v][0] - c.base.positions[v].x) < 1e-14);
    }
}

TEST_CASE("liftedWaveletsAreOrthogonalToTheHatsOfTheirEdgesEnds") {
    // Independent of the closed form: assemble the A.1 inner product on K^{j+1} (unit-area
    // faces) and check <ψ_e, φ^j_a> = <ψ_e, φ^j_b> = 0 for every edge at levels 0 and 1.
    for (const test::CoarseCase& c : test::coarseCases()) {
        CAPTURE(c.name);
        decode::SubdivisionHierarchy h = hierarchyOf(c.base, 2);
        for (int j = 0; j < 2; ++j) {
            const decode::HierarchyLevel& l = h.levels[j];
            for (std::uint32_t e = 0; e < l.edgeCount(); ++e) {
                const std::vector<double> psi = synthesizeScalar(h, j, format::Wavelet::Lifted,
                                                                 std::vector<double>(l.vertexCount, 0.0), e);
                for (std::uint32_t end : l.edges[e]) {
                    std::vector<double> hat(l.vertexCount, 0.0);
                    hat[end] = 1;
                    const std::vector<double> phi =
                        synthesizeScalar(h, j, format::Wavelet::Lifted, hat, decode::kNone);
                    CHECK(std::abs(innerProduct(h.levels[j + 1], psi, phi)) < 1e-12);
                }
                // The lazy wavelet is not orthogonal: the lifting does real work.
                const std::vector<double> lazy =
                    synthesizeScalar(h, j, format::Wavelet::Lazy, std::vector<double>(l.vertexCount, 0.0), e);
                std::vector<double> hat(l.vertexCount, 0.0);
                hat[l.edges[e][0]] = 1;
                CHECK(std::abs(innerProduct(
                          h.levels[j + 1], lazy,
                          synthesizeScalar(h, j, format::Wavelet::Lazy, hat, decode::kNone))) > 0.01);
            }
        }
    }
}

TEST_CASE("liftingWeightsOfTheRegularInteriorEdgeAreFiveTwentyEighths") {
    decode::LiftingWeights w = decode::liftingWeights(format::Wavelet::Lifted, 6, 6, 2);
    CHECK(w.a == doctest::Approx(5.0 / 28.0).epsilon(1e-15));
    CHECK(w.b == w.a);
    decode::LiftingWeights lazy = decode::liftingWeights(format::Wavelet::Lazy, 6, 6, 2);
    CHECK(lazy.a == 0);
    CHECK(lazy.b == 0);
}

TEST_CASE("waveletSupportEqualsTheSynthesisOfAUnitCoefficient") {
    for (const test::CoarseCase& c : test::coarseCases())
        for (format::Wavelet wavelet : {format::Wavelet::Lazy, format::Wavelet::Lifted}) {
            CAPTURE(c.name);
            const int J = 4;
            decode::SubdivisionHierarchy h = hierarchyOf(c.base, J);
            WaveletSupport support(h, wavelet);
            std::mt19937 rng(3);
            for (int j = 0; j < J; ++j)
                for (int trial = 0; trial < 6; ++trial) {
                    const std::uint32_t e =
                        std::uniform_int_distribution<std::uint32_t>(0, h.levels[j].edgeCount() - 1)(rng);
                    CAPTURE(j);
                    CAPTURE(e);
                    std::vector<Vec3d> cpos(h.levels[0].vertexCount, Vec3d{0, 0, 0}), w;
                    for (int l = 0; l < J; ++l) {
                        w.assign(h.levels[l].edgeCount(), Vec3d{0, 0, 0});
                        if (l == j) w[e] = {1, 0, 0};
                        decode::synthesizeLevel(h, l, wavelet, w, cpos);
                    }
                    std::vector<double> fromSupport(h.vertexCount(), 0.0);
                    std::vector<int> seen(h.vertexCount(), 0);
                    for (const WaveletSample& s : support.evaluate(j, e)) {
                        fromSupport[s.vertex] = s.value;
                        ++seen[s.vertex];
                    }
                    double worst = 0;
                    int repeated = 0;
                    for (std::uint32_t v = 0; v < h.vertexCount(); ++v) {
                        worst = std::max(worst, std::abs(fromSupport[v] - cpos[v][0]));
                        repeated += seen[v] > 1;
                    }
                    CHECK(worst < 1e-15);
                    CHECK(repeated == 0);
                }
        }
}

TEST_CASE("analysisThenSynthesisReconstructsRealRemeshesToRoundOff") {
    for (const char* name : {"spot.obj", "cat_head.obj"}) {
        CAPTURE(name);
        const TriangleMesh mesh = test::readCleanMesh(std::string(MRMESH_SOURCE_DIR) + "/data/" + name);
        RemeshOptions options;
        options.epsilon1 = 0.01 * surfaceBoundingBox(mesh).diagonal();
        const RemeshResult r = remeshMesh(mesh, options);
        const decode::SubdivisionHierarchy& h = r.remesh.connectivity.hierarchy;
        REQUIRE(h.finestLevel() == r.remesh.level());
        std::vector<Vec3d> p;
        for (const Vec3& v : r.remesh.mesh.positions) p.push_back({v.x, v.y, v.z});
        for (format::Wavelet wavelet : {format::Wavelet::Lazy, format::Wavelet::Lifted}) {
            const WaveletDecomposition d = analyzeWavelets(h, wavelet, p);
            const std::vector<Vec3d> back = synthesizeWavelets(h, wavelet, d, h.finestLevel());
            double worst = 0;
            for (std::size_t v = 0; v < p.size(); ++v)
                for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(back[v][k] - p[v][k]));
            CHECK(worst < 1e-12 * options.epsilon1 * 100);
        }
    }
}

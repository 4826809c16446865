// Eck et al. Appendix A.2 ("the principled approach"), with rounding included in δ.
#include "codec/encode/compress/LinfCompression.h"

#include "codec/encode/compress/WaveletSupport.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mrmesh {

namespace {

using decode::Vec3d;

double norm(const Vec3d& v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

std::int32_t quantize(double x, double step) {
    const double q = std::nearbyint(x / step);
    // 2^30 leaves room for the delta coding of base positions (spec §5) within int32.
    if (!(std::abs(q) <= double(1 << 30)))
        throwMeshError("a coefficient is " + std::to_string(std::abs(x) / step) +
                       " quantization steps long: eps2 is too small for this mesh's size");
    return std::int32_t(q);
}

struct Rounded {
    std::vector<format::QuantizedVec> baseQ;
    std::vector<std::vector<format::QuantizedVec>> q; // per level, per edge
    double error = 0;                                 // max ‖δ‖ over K^J with everything kept
    std::vector<Vec3d> delta;                         // δ at K^J's vertices
};

Rounded roundAll(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                 const WaveletDecomposition& d, const std::array<double, 3>& origin, double step) {
    Rounded r;
    const int J = h.finestLevel();
    // δ is the synthesis of the residuals: synthesis is linear.
    std::vector<Vec3d> c(d.base.size());
    r.baseQ.resize(d.base.size());
    for (std::size_t i = 0; i < d.base.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            r.baseQ[i][k] = quantize(d.base[i][k] - origin[k], step);
            c[i][k] = d.base[i][k] - (origin[k] + step * double(r.baseQ[i][k]));
        }
    r.q.resize(J);
    std::vector<Vec3d> residual;
    for (int j = 0; j < J; ++j) {
        const std::vector<Vec3d>& w = d.coefficients[j];
        r.q[j].resize(w.size());
        residual.resize(w.size());
        for (std::size_t e = 0; e < w.size(); ++e)
            for (int k = 0; k < 3; ++k) {
                r.q[j][e][k] = quantize(w[e][k], step);
                residual[e][k] = w[e][k] - step * double(r.q[j][e][k]);
            }
        decode::synthesizeLevel(h, j, wavelet, residual, c);
    }
    for (const Vec3d& v : c) r.error = std::max(r.error, norm(v));
    r.delta = std::move(c);
    return r;
}

} // namespace

double maxDistance(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = norm({a[i][0] - b[i][0], a[i][1] - b[i][1], a[i][2] - b[i][2]});
        if (!(d <= m)) m = d; // NaN wins, so it cannot hide in the maximum
    }
    return m;
}

std::vector<Vec3d> decodedPositions(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                                    double step, const std::array<double, 3>& origin,
                                    const std::vector<format::QuantizedVec>& baseQ,
                                    const std::vector<KeptCoefficient>& coefficients) {
    const int J = h.finestLevel();
    std::vector<Vec3d> c(baseQ.size());
    for (std::size_t i = 0; i < baseQ.size(); ++i)
        for (int k = 0; k < 3; ++k) c[i][k] = origin[k] + step * double(baseQ[i][k]);
    std::vector<std::vector<Vec3d>> w(J);
    for (int j = 0; j < J; ++j) w[j].assign(h.levels[j].edgeCount(), Vec3d{0, 0, 0});
    for (const KeptCoefficient& k : coefficients)
        for (int i = 0; i < 3; ++i) w[k.level][k.edge][i] = step * double(k.q[i]);
    for (int j = 0; j < J; ++j) decode::synthesizeLevel(h, j, wavelet, w[j], c);
    return c;
}

LinfCompression compressLinf(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                             const std::vector<Vec3d>& positions, const WaveletDecomposition& d,
                             const std::array<double, 3>& origin, const LinfCompressionOptions& options) {
    const double eps2 = options.epsilon2;
    if (!(eps2 > 0) || !std::isfinite(eps2)) throwMeshError("eps2 must be a positive length");
    const int J = h.finestLevel();

    // The largest step 2^-k·ε2 whose rounding alone stays within the share of ε2.
    double step = eps2;
    Rounded rounded = roundAll(h, wavelet, d, origin, step);
    for (int halvings = 0; !(rounded.error <= options.quantizationShare * eps2); ++halvings) {
        if (halvings == 60) throwMeshError("no quantization step meets eps2 (the positions are not finite?)");
        step *= 0.5;
        rounded = roundAll(h, wavelet, d, origin, step);
    }

    LinfCompression out;
    out.step = step;
    out.origin = origin;
    out.baseQ = rounded.baseQ;
    out.quantizationError = rounded.error;

    std::vector<KeptCoefficient> candidates;
    for (int j = 0; j < J; ++j)
        for (std::uint32_t e = 0; e < rounded.q[j].size(); ++e) {
            const format::QuantizedVec& q = rounded.q[j][e];
            if (q[0] == 0 && q[1] == 0 && q[2] == 0) continue;
            const double psi = decode::waveletMaxNorm(decode::edgeLiftingWeights(h, j, e, wavelet));
            const Vec3d w{step * double(q[0]), step * double(q[1]), step * double(q[2])};
            candidates.push_back({std::uint8_t(j), e, q, norm(w) * psi});
        }
    out.candidates = candidates.size();
    std::vector<std::uint32_t> order(candidates.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
        return candidates[x].magnitude < candidates[y].magnitude;
    });

    // δ(v) + W ψ(v) for every vertex of ψ's support; removal keeps δ within ε2 everywhere.
    std::vector<Vec3d>& delta = rounded.delta;
    const double limit = eps2 * eps2;
    WaveletSupport support(h, wavelet);
    std::vector<char> removed(candidates.size(), 0);
    for (std::uint32_t i : order) {
        const KeptCoefficient& c = candidates[i];
        const Vec3d W{step * double(c.q[0]), step * double(c.q[1]), step * double(c.q[2])};
        const std::vector<WaveletSample>& samples = support.evaluate(c.level, c.edge);
        bool fits = true;
        for (const WaveletSample& s : samples) {
            const Vec3d& dv = delta[s.vertex];
            const double x = dv[0] + W[0] * s.value, y = dv[1] + W[1] * s.value, z = dv[2] + W[2] * s.value;
            if (!(x * x + y * y + z * z <= limit)) {
                fits = false;
                break;
            }
        }
        if (!fits) continue;
        for (const WaveletSample& s : samples)
            for (int k = 0; k < 3; ++k) delta[s.vertex][k] += W[k] * s.value;
        removed[i] = 1;
        ++out.removed;
    }
    for (std::size_t i = 0; i < candidates.size(); ++i)
        if (!removed[i]) out.kept.push_back(candidates[i]);
    out.error = maxDistance(positions, decodedPositions(h, wavelet, step, origin, out.baseQ, out.kept));
    return out;
}

} // namespace mrmesh

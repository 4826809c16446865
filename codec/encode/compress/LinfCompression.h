// L∞ wavelet compression (Eck et al. Appendix A.2) in the exact form the paper planned, with
// the quantization counted in the bound.
//
// δ = ρ^J − (decoded surface) is piecewise linear on K^J, so it is tracked exactly as its
// values at K^J's vertices. Quantization comes first: δ starts as the synthesis of every
// rounding residual. Coefficients are then considered by increasing magnitude ‖w‖·‖ψ‖∞; one
// is removed only if adding its term to δ keeps every vertex within ε2. The bound reported is
// measured afterwards on the positions the decoder computes (spec §10, §12).
#pragma once

#include "codec/encode/compress/WaveletAnalysis.h"
#include "format/MrmFile.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

struct LinfCompressionOptions {
    double epsilon2 = 0; // absolute; must be > 0
    // Part of ε2 the rounding of kept coefficients may use; the rest is for removals. The
    // step is the largest power-of-two fraction of ε2 whose rounding error stays within it.
    double quantizationShare = 0.125;
};

struct KeptCoefficient {
    std::uint8_t level = 0;
    std::uint32_t edge = 0;
    format::QuantizedVec q{};
    double magnitude = 0; // ‖step·q‖ · ‖ψ‖∞: the removal order, and the progressive order
};

struct LinfCompression {
    double step = 0;                         // one quantization step for base and every level
    std::array<double, 3> origin{};          // of the base positions' lattice
    std::vector<format::QuantizedVec> baseQ; // quantized base positions
    std::vector<KeptCoefficient> kept;       // in no particular order
    double quantizationError = 0;            // max ‖δ‖ with every coefficient kept (rounded)
    double error = 0;                        // max ‖ρ^J − decoded‖ over K^J, measured
    std::uint64_t candidates = 0;            // coefficients non-zero after rounding
    std::uint64_t removed = 0;               // of those, removed by the greedy pass
};

// `positions`: M^J on K^J (h built to J); `d`: their analysis; `origin`: any point near the
// mesh (the box corner), so quantized base positions stay small.
LinfCompression compressLinf(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                             const std::vector<decode::Vec3d>& positions, const WaveletDecomposition& d,
                             const std::array<double, 3>& origin, const LinfCompressionOptions& options);

// What a decoder computes (spec §10) for the given base and coefficients, refined to K^J.
std::vector<decode::Vec3d> decodedPositions(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                                            double step, const std::array<double, 3>& origin,
                                            const std::vector<format::QuantizedVec>& baseQ,
                                            const std::vector<KeptCoefficient>& coefficients);

// max over the vertices of ‖a − b‖.
double maxDistance(const std::vector<decode::Vec3d>& a, const std::vector<decode::Vec3d>& b);

} // namespace mrmesh

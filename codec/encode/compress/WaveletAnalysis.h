// Filterbank analysis of the remesh (Eck et al. Appendix A.1, eq. 3): the positions of M^J
// on K^J become base positions v⁰ and wavelet coefficients w⁰ … w^{J−1}, with the lifted
// piecewise-linear wavelets of spec/FORMAT.md §10.
#pragma once

#include "codec/decode/Synthesis.h"

#include <vector>

namespace mrmesh {

struct WaveletDecomposition {
    std::vector<decode::Vec3d> base;                      // v⁰: one per vertex of K⁰
    std::vector<std::vector<decode::Vec3d>> coefficients; // w^j: one per edge of K^j, j < J
};

// `positions` are those of K^J's vertices, `h` built to level J.
WaveletDecomposition analyzeWavelets(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                                     std::vector<decode::Vec3d> positions);

// The inverse, to any level L ≤ J (coefficients of levels ≥ L are ignored): K^L's positions.
std::vector<decode::Vec3d> synthesizeWavelets(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                                              const WaveletDecomposition& d, int level);

} // namespace mrmesh

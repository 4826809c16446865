// Filterbank synthesis and analysis of the lifted piecewise-linear wavelets of spec/FORMAT.md
// §10 (Eck et al. Appendix A after Lounsbery et al.): one level at a time, linear time.
// Analysis lives here beside synthesis, not in the encoder, so that the two stay exact
// inverses of each other by construction; the decoder core only calls synthesis.
#pragma once

#include "codec/decode/SubdivisionHierarchy.h"
#include "format/MrmFile.h"

#include <array>
#include <vector>

namespace mrmesh::decode {

using Vec3d = std::array<double, 3>;

struct LiftingWeights {
    double a = 0, b = 0; // alpha_a, alpha_b of the edge (a, b)
};

// §10: orthogonality of ψ_e to φ_a and φ_b with every face of K^j of equal area.
LiftingWeights liftingWeights(format::Wavelet wavelet, std::uint32_t fanA, std::uint32_t fanB,
                              std::uint32_t sides);
LiftingWeights edgeLiftingWeights(const SubdivisionHierarchy& h, int level, std::uint32_t edge,
                                  format::Wavelet wavelet);

// c: positions of K^level's vertices (at least V_level of them); w: one coefficient per edge of
// K^level. Resizes c to V_{level+1} and writes K^{level+1}'s positions.
void synthesizeLevel(const SubdivisionHierarchy& h, int level, format::Wavelet wavelet,
                     const std::vector<Vec3d>& w, std::vector<Vec3d>& c);
// The inverse: c holds K^{level+1}'s positions; returns the coefficients of level `level` in w
// and leaves K^level's positions in c (resized to V_level).
void analyzeLevel(const SubdivisionHierarchy& h, int level, format::Wavelet wavelet, std::vector<Vec3d>& c,
                  std::vector<Vec3d>& w);

// max |ψ_e| over K^J: the wavelet is 1 − (alpha_a + alpha_b)/2 at m_e, −alpha at a and b, and
// linear in between.
double waveletMaxNorm(const LiftingWeights& alpha);

} // namespace mrmesh::decode

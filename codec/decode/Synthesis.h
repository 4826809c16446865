// Filterbank synthesis and analysis of the lifted piecewise-linear wavelets of spec/FORMAT.md
// §10 (Eck et al. Appendix A after Lounsbery et al.): one level at a time, linear time.
// Analysis lives here beside synthesis, not in the encoder, so that the two stay exact
// inverses of each other by construction; the decoder core only calls synthesis.
#pragma once

#include "codec/decode/SubdivisionHierarchy.h"
#include "format/MrmFile.h"
#include "format/Status.h"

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

// ---- Internal to the decoder --------------------------------------------------------------

struct SparseCoefficient {
    std::uint32_t edge;
    Vec3d w;
};

// liftingWeights() memoized for small fans: new vertices have fan 3 or 6 and base fans are
// small, so a whole decode needs a handful of divisions instead of one per coefficient. The
// values are those of liftingWeights() itself, so nothing changes bitwise.
class LiftingWeightCache {
  public:
    explicit LiftingWeightCache(format::Wavelet wavelet) : wavelet_(wavelet) {}
    LiftingWeights get(std::uint32_t fanA, std::uint32_t fanB, std::uint32_t sides) {
        if (fanA >= kFans || fanB >= kFans) return liftingWeights(wavelet_, fanA, fanB, sides);
        Entry& e = table_[sides - 1][fanA][fanB];
        if (!e.known) e = {liftingWeights(wavelet_, fanA, fanB, sides), true};
        return e.alpha;
    }

  private:
    static constexpr std::uint32_t kFans = 16;
    struct Entry {
        LiftingWeights alpha;
        bool known = false;
    };
    format::Wavelet wavelet_;
    Entry table_[2][kFans][kFans] = {};
};

// synthesizeLevel() on the lean hierarchy, in the same operation order: w holds the level's
// coefficients sorted by edge, each edge at most once; the others are 0. c must have room
// (capacity) for V_{level+1} positions; it is resized to that.
void synthesizeLeanLevel(const LeanHierarchy& h, int level, format::Wavelet wavelet,
                         const format::Vector<SparseCoefficient>& w, LiftingWeightCache& weights,
                         Buffer<Vec3d>& c);

// The coefficients of level j in the given segments of f (indices into f.segments), dequantized
// and sorted by edge, as synthesizeLeanLevel takes them. Invalid when an edge is in two of them.
format::Status gatherCoefficients(const format::MrmFile& f, int j,
                                  const format::Vector<std::uint32_t>& segments,
                                  format::Vector<SparseCoefficient>& w);

} // namespace mrmesh::decode

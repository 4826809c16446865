// Analysis runs the decoder's inverse step level by level, so encoder and decoder share the
// one definition of the transform (spec §10).
#include "codec/encode/compress/WaveletAnalysis.h"

namespace mrmesh {

WaveletDecomposition analyzeWavelets(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                                     std::vector<decode::Vec3d> positions) {
    WaveletDecomposition d;
    const int J = h.finestLevel();
    d.coefficients.resize(J);
    for (int j = J - 1; j >= 0; --j) decode::analyzeLevel(h, j, wavelet, positions, d.coefficients[j]);
    d.base = std::move(positions);
    return d;
}

std::vector<decode::Vec3d> synthesizeWavelets(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                                              const WaveletDecomposition& d, int level) {
    std::vector<decode::Vec3d> c = d.base;
    for (int j = 0; j < level; ++j) decode::synthesizeLevel(h, j, wavelet, d.coefficients[j], c);
    return c;
}

} // namespace mrmesh

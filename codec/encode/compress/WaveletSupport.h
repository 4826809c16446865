// The values of one wavelet ψ_e at the vertices of K^J (Eck et al. A.2: "the fine-level
// values of one wavelet are its synthesis from a single unit coefficient"), computed
// locally: ψ_e is piecewise linear on K^{j+1} and supported on the level-j fans of its
// edge's endpoints, so only that patch is refined down to level J.
#pragma once

#include "codec/decode/Synthesis.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

struct WaveletSample {
    std::uint32_t vertex; // of K^J
    double value;
};

class WaveletSupport {
  public:
    // h built to its finest level J; the evaluation is at that level.
    WaveletSupport(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet);

    // ψ_e of level j at every vertex of K^J where it may be non-zero, each vertex once.
    // The returned span is valid until the next call.
    const std::vector<WaveletSample>& evaluate(int level, std::uint32_t edge);

  private:
    void descend(int level, std::uint32_t face, double v0, double v1, double v2);

    const decode::SubdivisionHierarchy& h_;
    format::Wavelet wavelet_;
    // Faces of K^j around each vertex of K^j (CSR), for j < J.
    std::vector<std::vector<std::uint32_t>> fanStart_, fanFaces_;
    std::vector<std::uint32_t> stamp_; // per vertex of K^J: the last evaluation that saw it
    std::uint32_t evaluation_ = 0;
    std::vector<WaveletSample> samples_;
};

} // namespace mrmesh

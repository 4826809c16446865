// Support of a lifted wavelet (spec §10): ψ_e = φ^{j+1}_m − α_a φ^j_a − α_b φ^j_b.
#include "codec/encode/compress/WaveletSupport.h"

namespace mrmesh {

WaveletSupport::WaveletSupport(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet)
    : h_(h), wavelet_(wavelet) {
    const int J = h.finestLevel();
    fanStart_.resize(J);
    fanFaces_.resize(J);
    for (int j = 0; j < J; ++j) {
        const decode::HierarchyLevel& l = h.levels[j];
        std::vector<std::uint32_t>& start = fanStart_[j];
        start.assign(std::size_t(l.vertexCount) + 1, 0);
        for (const decode::Face& f : l.faces)
            for (std::uint32_t v : f) ++start[v + 1];
        for (std::size_t v = 0; v < l.vertexCount; ++v) start[v + 1] += start[v];
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        fanFaces_[j].resize(3 * l.faces.size());
        for (std::uint32_t t = 0; t < l.faces.size(); ++t)
            for (std::uint32_t v : l.faces[t]) fanFaces_[j][fill[v]++] = t;
    }
    stamp_.assign(h.vertexCount(), 0);
}

const std::vector<WaveletSample>& WaveletSupport::evaluate(int level, std::uint32_t edge) {
    samples_.clear();
    if (++evaluation_ == 0) { // wrapped: forget every stamp
        std::fill(stamp_.begin(), stamp_.end(), 0);
        evaluation_ = 1;
    }
    const decode::HierarchyLevel& l = h_.levels[level];
    const std::uint32_t a = l.edges[edge][0], b = l.edges[edge][1];
    const decode::LiftingWeights alpha = decode::edgeLiftingWeights(h_, level, edge, wavelet_);
    auto coarseValue = [&](std::uint32_t v) { return v == a ? -alpha.a : v == b ? -alpha.b : 0.0; };
    // Values at K^{j+1}'s vertices: coarse vertices keep theirs, a new vertex is the mean of
    // its edge's ends, plus 1 at m_e (the predict step applied to a unit coefficient).
    auto fineValue = [&](std::uint32_t v) {
        if (v < l.vertexCount) return coarseValue(v);
        const std::uint32_t e = v - l.vertexCount;
        return 0.5 * (coarseValue(l.edges[e][0]) + coarseValue(l.edges[e][1])) + (e == edge ? 1.0 : 0.0);
    };
    const decode::HierarchyLevel& fine = h_.levels[level + 1];
    for (std::uint32_t corner : {a, b})
        for (std::uint32_t i = fanStart_[level][corner]; i < fanStart_[level][corner + 1]; ++i) {
            const std::uint32_t t = fanFaces_[level][i];
            // A face in both fans is visited twice; the stamps keep each vertex once.
            for (std::uint32_t c = 4 * t; c < 4 * t + 4; ++c) {
                const decode::Face& f = fine.faces[c];
                descend(level + 1, c, fineValue(f[0]), fineValue(f[1]), fineValue(f[2]));
            }
        }
    return samples_;
}

void WaveletSupport::descend(int level, std::uint32_t face, double v0, double v1, double v2) {
    if (v0 == 0 && v1 == 0 && v2 == 0) return;
    if (level == h_.finestLevel()) {
        const decode::Face& f = h_.levels[level].faces[face];
        const double v[3] = {v0, v1, v2};
        for (int k = 0; k < 3; ++k)
            if (stamp_[f[k]] != evaluation_) {
                stamp_[f[k]] = evaluation_;
                samples_.push_back({f[k], v[k]});
            }
        return;
    }
    const double n0 = 0.5 * (v0 + v1), n1 = 0.5 * (v1 + v2), n2 = 0.5 * (v2 + v0);
    descend(level + 1, 4 * face + 0, v0, n0, n2);
    descend(level + 1, 4 * face + 1, n0, v1, n1);
    descend(level + 1, 4 * face + 2, n2, n1, v2);
    descend(level + 1, 4 * face + 3, n0, n1, n2);
}

} // namespace mrmesh

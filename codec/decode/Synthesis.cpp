// Lifting form of the transform: update (coarse vertices lose the lifted part of each
// wavelet), then predict (new vertices at their parents' midpoint plus the coefficient).
// The operation order is normative (spec §10): it makes decoders agree bit for bit.
#include "codec/decode/Synthesis.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace mrmesh::decode {

LiftingWeights liftingWeights(format::Wavelet wavelet, std::uint32_t fanA, std::uint32_t fanB,
                              std::uint32_t sides) {
    if (wavelet == format::Wavelet::Lazy) return {};
    const double s = sides, A = fanA, B = fanB;
    const double denominator = 4.0 * (4.0 * A * B - s * s);
    return {(5.0 * s * (2.0 * B - s)) / denominator, (5.0 * s * (2.0 * A - s)) / denominator};
}

LiftingWeights edgeLiftingWeights(const SubdivisionHierarchy& h, int level, std::uint32_t edge,
                                  format::Wavelet wavelet) {
    const HierarchyLevel& l = h.levels[level];
    return liftingWeights(wavelet, h.fan[l.edges[edge][0]], h.fan[l.edges[edge][1]], l.sidesOfEdge(edge));
}

void synthesizeLevel(const SubdivisionHierarchy& h, int level, format::Wavelet wavelet,
                     const std::vector<Vec3d>& w, std::vector<Vec3d>& c) {
    const HierarchyLevel& l = h.levels[level];
    const std::uint32_t E = l.edgeCount();
    c.resize(std::size_t(l.vertexCount) + E);
    if (wavelet != format::Wavelet::Lazy)
        for (std::uint32_t e = 0; e < E; ++e) {
            const Vec3d& we = w[e];
            if (we[0] == 0 && we[1] == 0 && we[2] == 0) continue;
            const LiftingWeights alpha = edgeLiftingWeights(h, level, e, wavelet);
            Vec3d& a = c[l.edges[e][0]];
            for (int k = 0; k < 3; ++k) a[k] = a[k] - alpha.a * we[k];
            Vec3d& b = c[l.edges[e][1]];
            for (int k = 0; k < 3; ++k) b[k] = b[k] - alpha.b * we[k];
        }
    for (std::uint32_t e = 0; e < E; ++e) {
        const Vec3d &a = c[l.edges[e][0]], &b = c[l.edges[e][1]];
        Vec3d& m = c[l.vertexCount + e];
        for (int k = 0; k < 3; ++k) m[k] = 0.5 * (a[k] + b[k]) + w[e][k];
    }
}

void analyzeLevel(const SubdivisionHierarchy& h, int level, format::Wavelet wavelet, std::vector<Vec3d>& c,
                  std::vector<Vec3d>& w) {
    const HierarchyLevel& l = h.levels[level];
    const std::uint32_t E = l.edgeCount();
    w.resize(E);
    for (std::uint32_t e = 0; e < E; ++e) {
        const Vec3d &a = c[l.edges[e][0]], &b = c[l.edges[e][1]], &m = c[l.vertexCount + e];
        for (int k = 0; k < 3; ++k) w[e][k] = m[k] - 0.5 * (a[k] + b[k]);
    }
    if (wavelet != format::Wavelet::Lazy)
        for (std::uint32_t e = E; e-- > 0;) {
            const LiftingWeights alpha = edgeLiftingWeights(h, level, e, wavelet);
            Vec3d& a = c[l.edges[e][0]];
            Vec3d& b = c[l.edges[e][1]];
            for (int k = 0; k < 3; ++k) {
                a[k] += alpha.a * w[e][k];
                b[k] += alpha.b * w[e][k];
            }
        }
    c.resize(l.vertexCount);
}

double waveletMaxNorm(const LiftingWeights& alpha) {
    return std::max({std::abs(1.0 - 0.5 * (alpha.a + alpha.b)), std::abs(alpha.a), std::abs(alpha.b)});
}

void synthesizeLeanLevel(const LeanHierarchy& h, int level, format::Wavelet wavelet,
                         const format::Vector<SparseCoefficient>& w, LiftingWeightCache& weights,
                         Buffer<Vec3d>& c) {
    const LeanLevel& l = h.levels[level];
    const std::uint32_t E = std::uint32_t(l.edges.size()), V = l.vertexCount;
    c.resize(std::size_t(V) + E);
    // Update, in increasing edge order as §10 says; zero coefficients do nothing.
    if (wavelet != format::Wavelet::Lazy)
        for (const SparseCoefficient& s : w) {
            const Vec3d& we = s.w;
            if (we[0] == 0 && we[1] == 0 && we[2] == 0) continue;
            const Edge& ab = l.edges[s.edge];
            const LiftingWeights alpha =
                weights.get(h.fan(ab[0]), h.fan(ab[1]), h.boundary(level, s.edge) ? 1 : 2);
            Vec3d& a = c[ab[0]];
            for (int k = 0; k < 3; ++k) a[k] = a[k] - alpha.a * we[k];
            Vec3d& b = c[ab[1]];
            for (int k = 0; k < 3; ++k) b[k] = b[k] - alpha.b * we[k];
        }
    // Predict. Each m_e reads only level-j positions, final after the update, so the edges
    // may run in any order; runs between coefficients add an explicit +0.0, which is what
    // `+ w_e` does there (it turns a −0 midpoint into +0), so the bits are those of §10.
    Vec3d* out = c.data() + V;
    const Vec3d* p = c.data();
    std::uint32_t e = 0;
    auto predictUpTo = [&](std::uint32_t end) {
        for (; e < end; ++e) {
            const Vec3d &a = p[l.edges[e][0]], &b = p[l.edges[e][1]];
            for (int k = 0; k < 3; ++k) out[e][k] = 0.5 * (a[k] + b[k]) + 0.0;
        }
    };
    for (const SparseCoefficient& s : w) {
        predictUpTo(s.edge);
        const Vec3d &a = p[l.edges[e][0]], &b = p[l.edges[e][1]];
        for (int k = 0; k < 3; ++k) out[e][k] = 0.5 * (a[k] + b[k]) + s.w[k];
        ++e;
    }
    predictUpTo(E);
}

// The coefficients of level j in segments `segments`, sorted by edge (each segment's edges
// increase; several segments interleave). An edge in two segments is Invalid, reported for
// the first repeat in segment order, as a dense scan would.
format::Status gatherCoefficients(const format::MrmFile& f, int j,
                                  const format::Vector<std::uint32_t>& segments,
                                  format::Vector<SparseCoefficient>& w) {
    w.clear();
    const double step = f.header.levelStep[j];
    for (std::uint32_t si : segments) {
        const format::Segment& s = f.segments[si];
        for (std::size_t i = 0; i < s.edges.size(); ++i) {
            SparseCoefficient c{s.edges[i], {}};
            for (int a = 0; a < 3; ++a) c.w[a] = step * double(s.values[i][a]);
            w.push_back(c);
        }
    }
    if (segments.size() < 2) return format::Status::success();
    // Stable: of two equal edges the later one in segment order follows.
    format::Vector<std::uint32_t> order(w.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return w[a].edge < w[b].edge; });
    std::uint32_t firstRepeat = kNone;
    for (std::size_t i = 1; i < order.size(); ++i)
        if (w[order[i]].edge == w[order[i - 1]].edge) firstRepeat = std::min(firstRepeat, order[i]);
    if (firstRepeat != kNone)
        return format::Status::failure(format::StatusCode::Invalid,
                                       "edge " + std::to_string(w[firstRepeat].edge) + " of level " +
                                           std::to_string(j) + " appears in two segments");
    format::Vector<SparseCoefficient> sorted(w.size());
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = w[order[i]];
    w.swap(sorted);
    return format::Status::success();
}

} // namespace mrmesh::decode

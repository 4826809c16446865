// Checkpoint bounds are measured, never estimated: each prefix is decoded with the decoder's
// synthesis and compared with M^J at every vertex of K^J (spec §12).
#include "codec/encode/compress/ProgressiveStream.h"

#include "codec/decode/AdaptiveTriangulation.h"

#include <algorithm>
#include <cmath>

namespace mrmesh {

double binary32Margin(const std::array<double, 3>& boxMin, const std::array<double, 3>& boxMax) {
    double m = 0;
    for (int k = 0; k < 3; ++k) m = std::max({m, std::abs(boxMin[k]), std::abs(boxMax[k])});
    return std::ldexp(m, -23);
}

format::MrmFile buildProgressiveFile(const decode::SubdivisionHierarchy& h,
                                     const std::vector<decode::Vec3d>& positions, const LinfCompression& c,
                                     const StreamDescription& description,
                                     const ProgressiveOptions& options) {
    const int J = h.finestLevel();
    format::MrmFile file;
    format::Header& head = file.header;
    head.wavelet = options.wavelet;
    head.levels = J;
    head.baseVertexCount = h.levels[0].vertexCount;
    head.baseFaceCount = std::uint32_t(h.levels[0].faces.size());
    head.boxMin = description.boxMin;
    head.boxMax = description.boxMax;
    head.epsilon1 = description.epsilon1;
    head.epsilon2 = description.epsilon2;
    head.origin = c.origin;
    head.baseStep = c.step;
    head.levelStep.assign(J, c.step);
    file.name = description.name;
    file.base.faces.assign(h.levels[0].faces.begin(), h.levels[0].faces.end());
    file.base.positions.assign(c.baseQ.begin(), c.baseQ.end());

    std::vector<std::vector<KeptCoefficient>> byLevel(J);
    for (const KeptCoefficient& k : c.kept) byLevel[k.level].push_back(k);
    for (int j = 0; j < J; ++j) {
        std::vector<KeptCoefficient>& level = byLevel[j];
        std::stable_sort(level.begin(), level.end(), [](const KeptCoefficient& x, const KeptCoefficient& y) {
            return x.magnitude != y.magnitude ? x.magnitude > y.magnitude : x.edge < y.edge;
        });
        const std::size_t n = level.size();
        const std::size_t pieces =
            std::clamp<std::size_t>(n / std::max<std::uint32_t>(options.minSegmentSize, 1), 1,
                                    std::size_t(std::max(options.segmentsPerLevel, 1)));
        for (std::size_t p = 0; p < pieces; ++p) {
            std::vector<KeptCoefficient> part(level.begin() + n * p / pieces,
                                              level.begin() + n * (p + 1) / pieces);
            std::sort(part.begin(), part.end(),
                      [](const KeptCoefficient& x, const KeptCoefficient& y) { return x.edge < y.edge; });
            format::Segment s;
            s.level = std::uint8_t(j);
            for (const KeptCoefficient& k : part) {
                s.edges.push_back(k.edge);
                s.values.push_back(k.q);
            }
            file.segments.push_back(std::move(s));
        }
    }

    const double margin = binary32Margin(description.boxMin, description.boxMax);
    std::vector<KeptCoefficient> prefix;
    decode::CoefficientFlags nonzero; // levels up to the deepest with a coefficient
    for (std::size_t k = 0; k <= file.segments.size(); ++k) {
        format::Checkpoint cp;
        if (k > 0) {
            // Segments go coarse to fine and hold no zero coefficients, so the levels in use
            // are those up to the last non-empty segment's.
            const format::Segment& s = file.segments[k - 1];
            cp.level = s.level;
            if (!s.edges.empty())
                while (int(nonzero.size()) <= s.level)
                    nonzero.emplace_back(h.levels[nonzero.size()].edgeCount(), 0);
            for (std::size_t i = 0; i < s.edges.size(); ++i) {
                prefix.push_back({s.level, s.edges[i], s.values[i], 0});
                nonzero[s.level][s.edges[i]] = 1;
            }
        }
        const double delta =
            maxDistance(positions, decodedPositions(h, options.wavelet, c.step, c.origin, c.baseQ, prefix));
        cp.errorBound = description.epsilon1 + delta + margin;
        const decode::AdaptiveTriangulation t =
            decode::buildAdaptiveTriangulation(h, options.wavelet, nonzero);
        cp.faces = t.triangles.size();
        cp.vertices = t.vertices.size();
        file.checkpoints.push_back(cp);
    }
    file.header.segmentCount = std::uint32_t(file.segments.size());
    file.header.coefficientCount = c.kept.size();
    return file;
}

} // namespace mrmesh

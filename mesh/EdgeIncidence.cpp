#include "mesh/EdgeIncidence.h"

#include <algorithm>
#include <utility>

namespace mrmesh {

EdgeIncidence::EdgeIncidence(const std::vector<Triangle>& triangles, std::size_t vertexCount) {
    const std::size_t halfEdgeCount = triangles.size() * 3;
    std::vector<std::uint32_t> bucketStart(vertexCount + 1, 0);
    for (const Triangle& t : triangles)
        for (int i = 0; i < 3; ++i) ++bucketStart[std::min(t[i], t[(i + 1) % 3]) + 1];
    for (std::size_t v = 0; v < vertexCount; ++v) bucketStart[v + 1] += bucketStart[v];

    // Bucket by the smaller endpoint, remembering the larger one beside each half-edge.
    // Filling in half-edge order keeps every bucket sorted by face.
    std::vector<std::pair<VertexId, std::uint32_t>> byLow(halfEdgeCount);
    {
        std::vector<std::uint32_t> next(bucketStart.begin(), bucketStart.end() - 1);
        std::uint32_t h = 0;
        for (const Triangle& t : triangles)
            for (int i = 0; i < 3; ++i, ++h) {
                const auto [low, high] = std::minmax(t[i], t[(i + 1) % 3]);
                byLow[next[low]++] = {high, h};
            }
    }

    halfEdges_.resize(halfEdgeCount);
    edgeOf_.resize(halfEdgeCount);
    groupStart_.reserve(halfEdgeCount / 2 + 2);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const std::uint32_t begin = bucketStart[v], end = bucketStart[v + 1];
        // A bucket holds one vertex's edges towards higher ids: about half its valence.
        std::sort(byLow.begin() + begin, byLow.begin() + end);
        for (std::uint32_t k = begin; k < end; ++k) {
            const auto [high, h] = byLow[k];
            if (k == begin || byLow[k - 1].first != high) groupStart_.push_back(k);
            halfEdges_[k] = h;
            edgeOf_[h] = std::uint32_t(groupStart_.size() - 1);
        }
    }
    groupStart_.push_back(std::uint32_t(halfEdgeCount));
}

} // namespace mrmesh

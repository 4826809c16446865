// The half-edges of a triangle list grouped by undirected edge, the adjacency every
// topological cleaning step works from. Half-edge 3f+i of face f runs from corner i to
// corner (i+1)%3. Built with a counting sort on the smaller endpoint, so it is linear in
// practice and the result depends only on the triangle list: groups are ordered by
// (smaller endpoint, larger endpoint) and the half-edges of a group by face index.
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace mrmesh {

class EdgeIncidence {
  public:
    EdgeIncidence(const std::vector<Triangle>& triangles, std::size_t vertexCount);

    std::size_t edgeCount() const { return groupStart_.size() - 1; }
    // The half-edges on undirected edge e, in increasing face order.
    std::span<const std::uint32_t> halfEdges(std::size_t e) const {
        return {halfEdges_.data() + groupStart_[e], groupStart_[e + 1] - groupStart_[e]};
    }
    std::uint32_t edgeOf(std::uint32_t halfEdge) const { return edgeOf_[halfEdge]; }

  private:
    std::vector<std::uint32_t> halfEdges_;
    std::vector<std::uint32_t> groupStart_;
    std::vector<std::uint32_t> edgeOf_;
};

inline VertexId halfEdgeFrom(const std::vector<Triangle>& t, std::uint32_t h) {
    return t[h / 3][h % 3];
}
inline VertexId halfEdgeTo(const std::vector<Triangle>& t, std::uint32_t h) {
    return t[h / 3][(h % 3 + 1) % 3];
}

} // namespace mrmesh

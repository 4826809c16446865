// The parts a set of paths cuts a triangulation into (Eck et al. §5.2): the regions of M'
// between the base edges' paths, and the two halves of a quadrilateral that a straightened
// edge splits.
#pragma once

#include "mesh/HalfedgeMesh.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <unordered_set>
#include <utility>
#include <vector>

namespace mrmesh {

// One key per undirected edge {a, b}.
inline std::uint64_t undirectedEdgeKey(VertexId a, VertexId b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
}

struct FaceParts {
    std::vector<std::uint32_t> partOfFace;
    std::uint32_t count = 0;
};

// Faces joined across every shared edge whose undirected key is not in `cut`. Parts are
// numbered in the order of their lowest face, so the numbering depends only on the faces.
FaceParts facePartsApartFrom(const std::vector<Triangle>& triangles,
                             const std::unordered_set<std::uint64_t>& cut);
// The same over a halfedge structure the caller already has (M' in §5.2): no adjacency built.
FaceParts facePartsApartFrom(const HalfedgeMesh& mesh, const std::unordered_set<std::uint64_t>& cut);

} // namespace mrmesh

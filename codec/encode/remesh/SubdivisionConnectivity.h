// K^J: J recursive 4-to-1 splits of the faces of K⁰ (Eck et al. §3 step 3, §7, Figure 1),
// with the canonical numbering of vertices and faces that the codec relies on.
//
// Vertices: base vertices first (0..m-1, the ids of K⁰), then the vertices new at level 1,
// then those new at level 2, and so on; K^j has vertices 0..vertexCountAtLevel[j]-1.
// The vertices new at level j split the edges of K^{j-1}, numbered in edge order: faces of
// K^{j-1} in order, for each its edges k = 0, 1, 2 (from corner k to corner k+1), an edge
// numbered when first met. Parents are the edge's endpoints in that first-met direction.
//
// Faces: K⁰'s faces are level 0. Face t = (a, b, c) of level j-1, with ab, bc, ca the
// vertices splitting its edges 0, 1, 2, has the level-j children
//     4t+0 = (a, ab, ca)   4t+1 = (ab, b, bc)   4t+2 = (ca, bc, c)   4t+3 = (ab, bc, ca)
// (child k < 3 keeps corner k of t at its corner k; the middle child's corner k splits edge
// k of t), so level j has r·4^j faces and face t of level j lies in base face t >> 2j.
#pragma once

#include "codec/encode/remesh/Parametrization.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mrmesh {

struct SubdivisionConnectivity {
    std::uint32_t baseVertexCount = 0;
    // Per vertex: the endpoints of the edge of the previous level it splits; kInvalidId for
    // base vertices.
    std::vector<std::array<VertexId, 2>> parents;
    std::vector<std::uint8_t> level; // per vertex: the level at which it appears
    // Per vertex: the sides of its parent edge as faces of the previous level, 3t + k for
    // edge k of face t; the first runs parents[0] → parents[1], the second (kInvalidId on
    // the boundary of K⁰) the other way. kInvalidId for base vertices.
    std::vector<std::array<std::uint32_t, 2>> parentEdgeSides;
    std::vector<std::vector<Triangle>> faces;      // faces[j]: the faces of K^j
    std::vector<std::uint32_t> vertexCountAtLevel; // vertices of K^j

    int levels() const { return int(faces.size()) - 1; }
    std::uint32_t vertexCount() const { return std::uint32_t(parents.size()); }
    static std::uint32_t baseFaceOf(FaceId t, int level) { return t >> (2 * level); }
};

// Throws Error(Mesh) when K⁰ is not a manifold simplicial surface (an edge with three faces).
SubdivisionConnectivity subdivisionConnectivity(const BaseComplex& base, int levels);
// Appends level J+1.
void addSubdivisionLevel(SubdivisionConnectivity& k);

} // namespace mrmesh

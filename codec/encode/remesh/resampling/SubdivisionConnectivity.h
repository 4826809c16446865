// K^J: J recursive 4-to-1 splits of the faces of K⁰ (Eck et al. §3 step 3, §7, Figure 1),
// with the canonical numbering of vertices and faces that the codec relies on.
//
// The numbering is spec/FORMAT.md §9, built by the decoder's SubdivisionHierarchy (one
// implementation for both sides); this struct adds the per-vertex views the remesher uses.
// Face t of level j lies in base face t >> 2j.
#pragma once

#include "codec/decode/SubdivisionHierarchy.h"
#include "codec/encode/remesh/parametrization/Parametrization.h"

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
    decode::SubdivisionHierarchy hierarchy;        // edges and face sides per level

    int levels() const { return int(faces.size()) - 1; }
    std::uint32_t vertexCount() const { return std::uint32_t(parents.size()); }
    static std::uint32_t baseFaceOf(FaceId t, int level) { return t >> (2 * level); }
};

// Throws Error(Mesh) when K⁰ is not a manifold simplicial surface (an edge with three faces).
SubdivisionConnectivity subdivisionConnectivity(const BaseComplex& base, int levels);
// Appends level J+1.
void addSubdivisionLevel(SubdivisionConnectivity& k);

} // namespace mrmesh

// K⁰ ⊂ K¹ ⊂ … ⊂ K^J by recursive 4-to-1 splits (Eck et al. §3 step 3, Figure 1), numbered
// exactly as spec/FORMAT.md §9 says: coefficients are addressed by this numbering, so the
// encoder builds its K^J with this code too. Level j+1 follows from level j by table
// lookups alone (no hashing), which is what makes synthesis linear-time and fast.
#pragma once

#include "format/BaseEdges.h"
#include "format/Status.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mrmesh::decode {

using Face = std::array<std::uint32_t, 3>;
inline constexpr std::uint32_t kNone = format::kNoFace;

struct HierarchyLevel {
    std::vector<Face> faces; // F_j = r·4^j
    // Per face side 3t + k (corner k → k+1): edge index << 1 | 1 when it runs against the edge.
    std::vector<std::uint32_t> faceSides;
    std::vector<std::array<std::uint32_t, 2>> edges; // endpoints (a, b) in the edge's direction
    // Face sides carrying each edge: [0] agrees with it, [1] runs against it or is kNone.
    std::vector<std::array<std::uint32_t, 2>> edgeSides;
    std::uint32_t vertexCount = 0; // V_j

    std::uint32_t edgeCount() const { return std::uint32_t(edges.size()); }
    std::uint32_t sidesOfEdge(std::uint32_t e) const { return edgeSides[e][1] == kNone ? 1u : 2u; }
    std::uint32_t newVertex(std::uint32_t e) const { return vertexCount + e; } // m_e in K^{j+1}
};

struct SubdivisionHierarchy {
    std::uint32_t baseVertexCount = 0;
    std::vector<HierarchyLevel> levels; // levels[j] is K^j
    // fan(v) of spec §9 for every vertex of the finest level built.
    std::vector<std::uint32_t> fan;

    int finestLevel() const { return int(levels.size()) - 1; }
    std::uint32_t vertexCount() const { return std::uint32_t(fan.size()); }
};

// Validates K⁰ (spec §5) and builds levels 0..levels. Fails with LimitExceeded when the
// finest level would have more than maxFaces faces (checked before allocating).
// `finestFacesOnly`: the finest level gets its faces (and vertex count) but no edge tables;
// a uniform decode needs nothing more there, and those tables are most of the memory.
format::Status buildSubdivisionHierarchy(const std::vector<Face>& baseFaces, std::uint32_t baseVertexCount,
                                         int levels, std::uint64_t maxFaces, SubdivisionHierarchy& out,
                                         bool finestFacesOnly = false);

// Appends level J+1 to a built hierarchy whose finest level has its edge tables (the caller
// checks the face budget).
void addHierarchyLevel(SubdivisionHierarchy& h, bool facesOnly = false);

// Face t of level j lies in face t >> 2(j - i) of level i ≤ j.
inline std::uint32_t ancestorFace(std::uint32_t t, int level, int ancestorLevel) {
    return t >> (2 * (level - ancestorLevel));
}

} // namespace mrmesh::decode

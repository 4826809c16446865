// K⁰ ⊂ K¹ ⊂ … ⊂ K^J by recursive 4-to-1 splits (Eck et al. §3 step 3, Figure 1), numbered
// exactly as spec/FORMAT.md §9 says: coefficients are addressed by this numbering, so the
// encoder builds its K^J with this code too. Level j+1 follows from level j by table
// lookups alone (no hashing), which is what makes synthesis linear-time and fast.
#pragma once

#include "format/Allocation.h"
#include "format/BaseEdges.h"
#include "format/Status.h"

#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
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
format::Status buildSubdivisionHierarchy(std::span<const Face> baseFaces, std::uint32_t baseVertexCount,
                                         int levels, std::uint64_t maxFaces, SubdivisionHierarchy& out);

// Appends level J+1 (the caller checks the face budget).
void addHierarchyLevel(SubdivisionHierarchy& h);

// Face t of level j lies in face t >> 2(j - i) of level i ≤ j.
inline std::uint32_t ancestorFace(std::uint32_t t, int level, int ancestorLevel) {
    return t >> (2 * (level - ancestorLevel));
}

// ---- Internal to the decoder: the lean hierarchy --------------------------------------------

// std::vector's resize() value-initializes; for arrays that are written in full right after,
// that is a wasted pass over memory. This allocator default-initializes instead (no zeroing
// for trivial types); explicit values (resize(n, value), assign) still work as usual.
template <class T> struct UninitializedAllocator : format::HookedAllocator<T> {
    template <class U> struct rebind { using other = UninitializedAllocator<U>; };
    UninitializedAllocator() = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>& other) noexcept
        : format::HookedAllocator<T>(other) {}
    template <class U> void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
template <class T> using Buffer = std::vector<T, UninitializedAllocator<T>>;
using Edge = std::array<std::uint32_t, 2>;

// What a decoder needs of K^j: the §9 edge endpoints and face-to-edge table. No faces (corner
// k of face t is where side k starts: edges[e][against]), no edge sides and no fan table:
// sides(e) and fan(v) follow from the numbering (LeanHierarchy::boundary, ::fan).
struct LeanLevel {
    Buffer<Edge> edges;
    Buffer<std::uint32_t> faceSides; // as HierarchyLevel::faceSides
    std::uint32_t vertexCount = 0;

    std::uint32_t faceCount() const { return std::uint32_t(faceSides.size() / 3); }
    std::uint32_t corner(std::uint32_t t, int k) const {
        const std::uint32_t s = faceSides[3 * t + k];
        return edges[s >> 1][s & 1u];
    }
};

struct LeanHierarchy {
    format::Vector<std::uint32_t> baseFan;      // fan(v) of the base vertices
    format::Vector<std::uint8_t> baseBoundary;  // sides(e) == 1, base edges
    format::Vector<std::uint32_t> vertexCounts; // V_j for j = 0..depth
    format::Vector<std::uint32_t> edgeCounts;   // E_j for j = 0..depth - 1 (and depth when it fits)
    format::Vector<LeanLevel> levels;           // levels[j] is K^j (callers may release old ones)

    // sides(e) == 1 of edge e of K^j. Halves 2e, 2e+1 have their parent's sides and the inner
    // edges of a face have 2 (§9), so the answer is the base edge's, found in ≤ j steps.
    bool boundary(int level, std::uint32_t e) const {
        for (; level > 0; --level) {
            if (e >= 2 * edgeCounts[level - 1]) return false;
            e >>= 1;
        }
        return baseBoundary[e] != 0;
    }
    // fan(v) of §9: the base fan, or 3/6 by the sides of the edge that made v.
    std::uint32_t fan(std::uint32_t v) const {
        if (v < vertexCounts[0]) return baseFan[v];
        int j = 0;
        while (v >= vertexCounts[j + 1]) ++j;
        return boundary(j, v - vertexCounts[j]) ? 3 : 6;
    }
};

// Validates K⁰ exactly like buildSubdivisionHierarchy (same failures) and builds level 0 and
// the counts up to `levels`.
format::Status buildLeanHierarchy(std::span<const Face> baseFaces, std::uint32_t baseVertexCount, int levels,
                                  std::uint64_t maxFaces, LeanHierarchy& out);
// Appends K^{J+1}'s tables, from K^J's (which must still be held).
void refineLeanLevel(LeanHierarchy& h);
// K^{j+1}'s faces in §9 order, from K^j's tables: children 4t..4t+3 of face t.
inline void childFaces(const LeanLevel& l, std::uint32_t t, Face* children) {
    const std::uint32_t s0 = l.faceSides[3 * t], s1 = l.faceSides[3 * t + 1], s2 = l.faceSides[3 * t + 2];
    const std::uint32_t c0 = l.edges[s0 >> 1][s0 & 1u], c1 = l.edges[s1 >> 1][s1 & 1u],
                        c2 = l.edges[s2 >> 1][s2 & 1u];
    const std::uint32_t n0 = l.vertexCount + (s0 >> 1), n1 = l.vertexCount + (s1 >> 1),
                        n2 = l.vertexCount + (s2 >> 1);
    children[0] = {c0, n0, n2};
    children[1] = {n0, c1, n1};
    children[2] = {n2, n1, c2};
    children[3] = {n0, n1, n2};
}

} // namespace mrmesh::decode

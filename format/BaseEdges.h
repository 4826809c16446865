// The edges of K⁰ in the first-met order of spec §9, with the §5 validity rules checked on
// the way: every later level's numbering is derived from this table without searching.
#pragma once

#include "format/Allocation.h"
#include "format/MrmFile.h"
#include "format/Status.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mrmesh::format {

inline constexpr std::uint32_t kNoFace = 0xFFFFFFFFu;

struct EdgeTable {
    Vector<std::array<std::uint32_t, 2>> endpoints; // (a, b): the direction first met
    // Face sides 3t + k carrying the edge: [0] agrees with (a, b), [1] runs b → a or is kNoFace.
    Vector<std::array<std::uint32_t, 2>> sides;
    // Per face side 3t + k: edge index << 1 | 1 when the side runs against the edge.
    Vector<std::uint32_t> faceSides;
};

// Fails with Invalid when a face repeats a corner or names a vertex ≥ vertexCount, an edge
// has three sides or two in the same direction, or a vertex is on no face.
Status buildBaseEdges(std::span<const std::array<std::uint32_t, 3>> faces, std::uint32_t vertexCount,
                      EdgeTable& out);

// E_j of spec §9 for j = 0..levels-1 from E_0, r and J; all fit u64 within the §13 limits.
std::vector<std::uint64_t> edgeCountsPerLevel(std::uint64_t baseEdges, std::uint64_t baseFaces, int levels);

// Connected components of K⁰ through shared vertices: HEAD does not store the count (§4), so
// the writer and the reader compute it alike.
std::uint32_t countBaseComponents(const BaseComplexChunk& base);

} // namespace mrmesh::format

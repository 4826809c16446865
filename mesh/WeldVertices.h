// Welding: vertices at the same place become one. Both functions only consider the
// vertices flagged in `referenced` (an unreferenced vertex is not part of the surface, so
// merging it would only blur the unreferenced count), rewrite the triangles to the
// representatives and leave the merged vertices in place, unreferenced, for the final
// compaction. Each returns how many vertices were merged into another.
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

// Bitwise-equal coordinates after mapping -0.0 to +0.0. The representative is the first
// occurrence (lowest id), so welding never moves a vertex.
std::uint64_t weldExactDuplicates(TriangleMesh& mesh, const std::vector<char>& referenced);

// Vertices at Euclidean distance <= tolerance (decided exactly, not in rounded doubles)
// are joined, transitively: a chain of close pairs becomes one vertex even when its ends are
// farther apart. The representative is the smallest id of each cluster and keeps its own
// position (no averaging), so the result does not depend on the order pairs are found in.
// Vertices merged by an earlier exact weld must be unflagged in `referenced`.
std::uint64_t weldWithinTolerance(TriangleMesh& mesh, const std::vector<char>& referenced, double tolerance);

} // namespace mrmesh

// Removing chords of a disk patch: interior edges whose two endpoints are boundary vertices.
// With both ends on one polygon side such an edge makes every linear map degenerate
// (Eck et al. §4 assumes boundary vertices of degree >= 3 for this reason); splitting it at
// its midpoint makes the midpoint an interior vertex, after which Tutte/Floater applies.
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"

#include <array>
#include <vector>

namespace mrmesh {

struct ChordSplit {
    VertexId a = kInvalidId, b = kInvalidId; // the split edge's endpoints (local ids)
    VertexId midpoint = kInvalidId;          // the new vertex, at (p_a + p_b) / 2
    // replaced[0] held a->b and is now (a, m, c), added[0] is (m, b, c); replaced[1] held
    // b->a and is now (b, m, d), added[1] is (m, a, d).
    std::array<FaceId, 2> replaced{kInvalidId, kInvalidId};
    std::array<FaceId, 2> added{kInvalidId, kInvalidId};
};

// Splits every chord, in order of first appearance in the triangles, leaving the geometry
// and the boundary loop unchanged and the orientation consistent. New vertices and faces are
// appended, so a caller can mirror each split on the full mesh in the order returned.
std::vector<ChordSplit> splitBoundaryChords(DiskPatch& patch);

} // namespace mrmesh

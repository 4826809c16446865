// Faces without area are not part of a surface: they are dropped, keeping the order of
// the others. Both return the number of faces removed.
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>

namespace mrmesh {

// A vertex id repeated within the face (typically the result of welding).
std::uint64_t removeRepeatedIndexFaces(TriangleMesh& mesh);

// Three distinct but exactly collinear corners (including two coincident positions, which
// welding leaves behind only when it is told not to merge them). Decided with CGAL's exact
// predicate: a thin sliver with a tiny but non-zero area is kept, since dropping it would
// tear a hole the rest of the pipeline would have to treat as boundary.
std::uint64_t removeZeroAreaFaces(TriangleMesh& mesh);

} // namespace mrmesh

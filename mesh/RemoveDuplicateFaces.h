// Faces over the same three vertices as an earlier face are dropped, whatever their corner
// order. An oppositely oriented copy goes too: the pair would be a two-sided sheet of zero
// thickness, the same surface counted twice, which no manifold can hold.
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>

namespace mrmesh {

// The first face of each vertex set is kept; returns the number dropped.
std::uint64_t removeDuplicateFaces(TriangleMesh& mesh);

} // namespace mrmesh

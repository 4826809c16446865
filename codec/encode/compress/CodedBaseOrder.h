// Renumbers the remesh into the order of the range-coded base complex (format/BaseComplexCoding.h,
// spec/FORMAT.md §15, spec/DESIGN-v2.md §2.4): K⁰'s vertices and faces as the traversal code meets them, and
// with them every level of the hierarchy (FORMAT.md §9 derives each level's numbering from K⁰'s) and the
// vertices of M^J. The surface is the same set of triangles; only names change, so the encoder runs it before
// analysis and every bound is measured on the numbering the file stores. Version 1 files gain from it too:
// consecutive base vertices are neighbours, so BASE's position deltas are short.
#pragma once

#include "codec/decode/SubdivisionHierarchy.h"
#include "codec/decode/Synthesis.h"

#include <vector>

namespace mrmesh {

struct RenumberedRemesh {
    decode::SubdivisionHierarchy hierarchy; // to the same level as the input's
    std::vector<decode::Vec3d> positions;   // one per vertex of its finest level
};

// `positions` holds one position per vertex of h's finest level. Throws Error(Mesh) when K⁰
// breaks the base-complex rules (the remesher never makes such a K⁰).
RenumberedRemesh renumberToCodedBaseOrder(const decode::SubdivisionHierarchy& h,
                                          const std::vector<decode::Vec3d>& positions);

} // namespace mrmesh

// The reference adaptive triangulation of spec/FORMAT.md §11: the faces of the hierarchy
// on which the decoded function is linear are kept whole, so the output represents the
// decoded surface exactly with far fewer faces than K^J.
#pragma once

#include "codec/decode/SubdivisionHierarchy.h"
#include "format/MrmFile.h"

#include <cstdint>
#include <vector>

namespace mrmesh::decode {

// flags[j][e]: whether edge e of K^j carries a non-zero coefficient.
using CoefficientFlags = format::Vector<format::Vector<std::uint8_t>>;

struct AdaptiveTriangulation {
    format::Vector<std::uint32_t> vertices;  // ids in the hierarchy's numbering, increasing
    format::Vector<Face> triangles;          // corners as hierarchy vertex ids, oriented like K⁰
    format::Vector<std::uint32_t> baseFaces; // per triangle: the face of K⁰ it lies in
    std::uint64_t leaves = 0;                // leaf faces of §11 (triangles = leaves + hanging vertices)
};

// nonzero[j][e]: whether edge e of K^j carries a non-zero coefficient, for j < nonzero.size();
// h must be built to level nonzero.size() at least. Pure function of connectivity and flags.
AdaptiveTriangulation buildAdaptiveTriangulation(const SubdivisionHierarchy& h, format::Wavelet wavelet,
                                                 const CoefficientFlags& nonzero);

// The same triangulation (same triangles, same order) on the lean hierarchy, which must hold
// levels 0..depth-1 with depth = nonzero.size() and the vertex counts to depth.
AdaptiveTriangulation buildAdaptiveTriangulation(const LeanHierarchy& h, format::Wavelet wavelet,
                                                 const CoefficientFlags& nonzero);

} // namespace mrmesh::decode

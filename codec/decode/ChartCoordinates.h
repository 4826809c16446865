// Where the output lies in the base complex. Every vertex of K^j is a dyadic point of K⁰
// (Eck et al. §3: K^J is parametrized over K⁰ by 4-to-1 splits, each new vertex the midpoint
// of an edge), and every output triangle lies in one base face; so each triangle corner has
// exact barycentric coordinates in its base face. This is what a texture atlas with one chart
// per base face needs (`--uv param`), and nothing else of the decoder uses it.
#pragma once

#include "codec/decode/SubdivisionHierarchy.h"

#include <array>
#include <cstdint>

namespace mrmesh::decode {

// A point of K⁰ as a convex combination of at most three base vertices (kNone pads). A base
// vertex has one term, a point inside a base edge two, a point inside a base face three.
struct BasePoint {
    std::array<std::uint32_t, 3> vertices{kNone, kNone, kNone};
    std::array<double, 3> weights{0, 0, 0};
};

// The base points of the vertices of K^0..K^depth; h must hold levels 0..depth-1. Weights are
// exact (dyadic with at most depth bits). Fails with Invalid if an edge joins points of no
// common base face, which a valid hierarchy never does (it cannot come from any input).
format::Status computeBasePoints(const LeanHierarchy& h, int depth, Buffer<BasePoint>& out);

// The barycentric coordinates (b1, b2) of p relative to corners 1 and 2 of base face f
// (b0 = 1 − b1 − b2 belongs to corner 0); false when p does not lie on f.
bool barycentricInFace(const BasePoint& p, const Face& f, double& b1, double& b2);

} // namespace mrmesh::decode

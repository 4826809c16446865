// Checks of a built base complex and parametrization (Eck et al. §5.2, §6) computed from the
// output alone, independently of the library's own validation where possible.
#pragma once

#include "codec/encode/remesh/BuildParametrization.h"
#include "mesh/TriangleMesh.h"

#include <string>

namespace mrmesh::test {

TriangleMesh readCleanedSharedMesh(const std::string& path);

// Builds with the trivial fallback disabled, so that a failure is reported with its reason.
BaseComplexBuild buildOrFail(const TriangleMesh& mesh, const BaseComplexOptions& options = {});

// The base mesh is a manifold, orientable, simplicial triangle complex with M's Euler
// characteristic and boundary loops per component; the base edge paths are chains of M'
// edges between their base vertices that meet only at shared ends.
void checkBaseComplex(const TriangleMesh& mesh, const BaseComplexBuild& build);

// validateParametrization passes, and M' has M's surface: every M' vertex on M (1e-12 of the
// diagonal) and the same total area (1e-9 relative).
void checkParametrizationOnSurface(const TriangleMesh& mesh, const BaseComplexBuild& build);

// Hybrid resampling at the level chooseSubdivisionLevel picks for ε1 = 1% of the diagonal:
// r·4^J faces, manifold with M's χ, and a remesh error bound at least the distance from the
// remesh's vertices and edge midpoints to M.
void checkRemeshEndToEnd(const TriangleMesh& mesh, const BaseComplexBuild& build);

// The remesh's exact bound holds against an independent measurement: the sampled Hausdorff
// distance (measure/, 200k samples per surface) between the input and M^J is at most it.
void checkRemeshBoundIndependently(const TriangleMesh& mesh, const TriangleMesh& remesh, double bound);

} // namespace mrmesh::test

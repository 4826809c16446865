// Cutting M open along its sharp creases, so that the tiles, paths and charts of Eck et al.
// §5–6 treat every crease as they treat the mesh boundary: base edges run along it, from
// base vertex to base vertex, and no chart is folded across it. A chart that a crease crosses
// is only C⁰ there, and its piecewise-linear resampling converges as h instead of h² (§7);
// along a base edge the crease is a seam of the remesh and costs nothing.
//
// Creases are the interior edges whose dihedral angle (between the two face normals) exceeds
// the feature angle. Faces of near-zero area make none: a sliver's normal says nothing about
// the surface. A crease chain that ends inside the surface (its end has one crease edge and is
// not on the boundary) is pruned back to where it branches or meets the boundary: cutting it
// would leave a slit, whose end only a base vertex could hold. Each vertex is then split into
// one copy per sector of its fan between crease edges (a boundary vertex: one more), so the
// cut mesh is again a manifold, its faces the faces of M in the same order.
//
// With seams, a sheet of genus 0 with several boundary loops (a flat face with holes, the wall
// of a drilled hole) is cut further, along seams: shortest paths over its interior edges that join
// its loops into a tree, so that it becomes a disk. The glue treats seams as creases.
//
// Corners are the vertices where three or more feature edges (creases and boundary edges)
// meet, and crease vertices where the crease turns by more than the feature angle: every copy
// of a corner must become a base vertex (CreaseGlue.h).
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

struct CreaseCut {
    TriangleMesh mesh;                    // M cut open: the faces of M, in order, over split vertices
    std::vector<VertexId> originalVertex; // per vertex of mesh: its vertex of M
    std::vector<VertexId> corners;        // vertices of mesh (every copy) that must be base vertices
    std::uint32_t creaseEdges = 0;        // edges cut
    std::uint32_t prunedEdges = 0;        // crease edges of chains that end inside the surface
    std::uint32_t seamEdges = 0;          // further edges cut so that sheets of genus 0 are disks
    bool empty() const { return creaseEdges == 0; }
};

// mesh must be a manifold, consistently oriented triangle mesh (HalfedgeMesh's precondition).
// featureAngle in radians, in (0, π).
// seams: cut sheets of genus 0 with several loops into disks (off by default: measured not to
// pay, docs/crease-alignment.md).
CreaseCut cutAlongCreases(const TriangleMesh& mesh, double featureAngle, bool seams = false);

} // namespace mrmesh

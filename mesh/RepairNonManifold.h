// Making the surface a 2-manifold (steps 7 and 8 of cleanMesh).
//
// Non-manifold edges (k > 2 faces on one undirected edge) are resolved by pairing their
// faces, orientation-aware (PairFacesAtEdges.h has the exact order of preference):
//   - faces are first grouped into sheets through the manifold edges, each face with a
//     parity saying whether it must be flipped to agree with its sheet;
//   - at each non-manifold edge, in a deterministic order, faces are paired so that no pair
//     contradicts the parities implied so far, preferring faces already in one sheet, then
//     the lowest faces (never the stored directions, so flipping input faces changes only the
//     output's orientation); every accepted pair joins the parities of its faces, so the
//     whole system stays consistent;
//   - each pair keeps its own copy of the edge ("one edge copy per pair of faces"), so a
//     book of four pages becomes two manifold edges, and every face whose partner exists
//     stays attached; a face left unpaired (an odd page, or one whose every partner would
//     contradict the parities) is cut loose from that edge only and keeps its adjacency
//     across its other edges.
// Hence the repair never turns an orientable surface non-orientable: a refusal afterwards
// means a sheet was non-orientable in itself (a Möbius strip), not that a pair was unlucky.
// The copies are realised by the vertex split below, which gives each pair and each cut
// face their own copies of the edge's endpoints. Where that cannot separate them (their
// corners are joined around both endpoints by other faces, so they would still land on one
// edge), the first pair there stays, later pairs there are unpaired, and unpaired faces
// there are cut off all their edges instead ("isolated"); both only remove adjacency.
//
// Non-manifold vertices: the faces around a vertex are grouped into fans, connected across
// the vertex's edges where two faces are paired (a manifold edge, or a kept pair of a
// non-manifold one). The fan containing the lowest-indexed face keeps the vertex; each other
// fan gets a new copy (same position) appended to the positions, in order of the fans'
// lowest faces, then of vertex id. Endpoints of cut and copied edges split by this rule.
#pragma once

#include "mesh/EdgeIncidence.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct NonManifoldRepair {
    std::uint64_t nonManifoldEdges = 0;    // edges with more than two faces
    std::uint64_t detachedFaces = 0;       // sum over those edges of the faces left unpaired
    std::uint64_t addedEdges = 0;          // sum over those edges of (kept pairs - 1), if positive
    std::uint64_t isolatedFaces = 0;       // faces that had to be cut off all edges
    std::uint64_t nonManifoldVertices = 0; // vertices with more than one fan (after pairing)
    std::uint64_t addedVertices = 0;       // one per fan beyond the first
    std::string firstProblem;              // the first non-manifold edge, else vertex; "" if none
};

// `inputId` maps each vertex to the input vertex it stands for; copies are appended to it.
// With repair = false the mesh is left alone and only the problems are counted (the counts
// of edges and vertices are what a repair would find; nothing is detached or added, and
// detachedFaces, addedEdges, isolatedFaces and addedVertices are 0).
// `edges` must describe mesh.triangles; it is stale afterwards when addedVertices > 0.
NonManifoldRepair repairNonManifold(TriangleMesh& mesh, const EdgeIncidence& edges,
                                    std::vector<VertexId>& inputId, bool repair);

} // namespace mrmesh

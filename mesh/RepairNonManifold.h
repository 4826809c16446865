// Making the surface a 2-manifold (steps 7 and 8 of cleanMesh).
//
// Non-manifold edges (k > 2 faces on one undirected edge): two faces stay on the edge —
// the first face (lowest index) and the first later face that runs the edge the other way,
// or simply the second face when all run it the same way (orientation then fixes or refuses
// them). The other k - 2 faces are cut loose from that edge only: they keep their
// adjacency across their other edges, so a third sheet through the edge stays one sheet.
// The cut is realised by the vertex split below, which gives the cut-off faces their own
// copies of the edge's endpoints. Where the cut alone cannot separate a face (its corners
// are joined to the kept pair's around both endpoints by other faces, so it would still
// land on the same edge), that face is cut off all its edges instead ("isolated").
//
// Non-manifold vertices: the faces around a vertex are grouped into fans, connected across
// the vertex's edges that have exactly two (uncut) faces. The fan containing the
// lowest-indexed face keeps the vertex; each other fan gets a new copy (same position)
// appended to the positions. Endpoints of cut edges are split by this same rule.
#pragma once

#include "mesh/EdgeIncidence.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct NonManifoldRepair {
    std::uint64_t nonManifoldEdges = 0;    // edges with more than two faces
    std::uint64_t detachedFaces = 0;       // sum over those edges of (faces - 2)
    std::uint64_t isolatedFaces = 0;       // detached faces that had to be cut off all edges
    std::uint64_t nonManifoldVertices = 0; // vertices with more than one fan (after the cut)
    std::uint64_t addedVertices = 0;       // one per fan beyond the first
    std::string firstProblem;              // the first non-manifold edge, else vertex; "" if none
};

// `inputId` maps each vertex to the input vertex it stands for; copies are appended to it.
// With repair = false the mesh is left alone and only the problems are counted (the counts
// of edges and vertices are what a repair would find; nothing is detached or added).
// `edges` must describe mesh.triangles; it is stale afterwards when addedVertices > 0.
NonManifoldRepair repairNonManifold(TriangleMesh& mesh, const EdgeIncidence& edges,
                                    std::vector<VertexId>& inputId, bool repair);

} // namespace mrmesh

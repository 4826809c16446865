// A topological disk cut out of a mesh, with its own compact vertex and face ids: the domain
// D of a harmonic map (Eck et al. §4). §5.2 builds one per Voronoi tile and per pair of
// Delaunay triangles, §6 one per triangular region.
#pragma once

#include "mesh/HalfedgeMesh.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrmesh {

struct DiskPatch {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles; // local vertex ids, consistently oriented
    // The single boundary loop as local vertex ids, in the direction of the triangles'
    // boundary halfedges (counter-clockwise when the triangles face the viewer).
    std::vector<VertexId> boundary;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t faceCount() const { return triangles.size(); }
    // Position of each vertex in the boundary loop, kInvalidId for interior vertices.
    std::vector<std::uint32_t> boundaryIndices() const;
    // Arc lengths along the loop: entry i is the length of the loop from boundary[0] to
    // boundary[i]; the extra last entry is the loop's total length.
    std::vector<double> boundaryArcLengths() const;
};

struct DiskPatchExtraction {
    DiskPatch patch;
    std::vector<VertexId> globalVertex; // local vertex -> mesh vertex
    std::vector<FaceId> globalFace;     // local face -> mesh face
    std::string problem;                // why the faces are not a disk; empty on success
    bool ok() const { return problem.empty(); }
};

// The faces must be distinct and form a topological disk: connected through shared edges,
// one boundary loop that visits each vertex once, Euler characteristic 1. Local vertex ids
// follow the first appearance in the faces, local face ids the order given. On failure the
// patch is left empty and `problem` says what is wrong.
DiskPatchExtraction tryExtractDiskPatch(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                                        std::span<const FaceId> faces);
// Same, throwing Error(Mesh) with the problem instead.
DiskPatchExtraction extractDiskPatch(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                                     std::span<const FaceId> faces);
// A whole mesh that is a disk (tests, and callers that already cut a disk out).
DiskPatch diskPatchFromMesh(const TriangleMesh& mesh);

} // namespace mrmesh

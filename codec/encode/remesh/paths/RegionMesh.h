// The mesh M' while Eck et al. §5.2 builds it: M refined step by step along the Delaunay
// paths, every face labelled with the region it lies in (a Voronoi tile while the initial
// paths are cut in, then a Delaunay triangle T_i). Each step cuts one region (or the union
// of two) out as a disk, refines it without touching its boundary, and writes it back, so
// the neighbouring regions never see a change.
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrmesh {

struct RegionMesh {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
    std::vector<std::uint32_t> label;              // per face: its region
    std::vector<std::vector<FaceId>> facesOfLabel; // per region: its faces

    TriangleMesh toTriangleMesh() const { return {positions, triangles}; }
    // Recomputes facesOfLabel from label (regions numbered 0..labelCount-1).
    void rebuildLabelLists(std::uint32_t labelCount);
};

// The faces cut out as a disk, with the mesh ids of its vertices and faces.
using RegionPatch = DiskPatchExtraction;

// The faces (distinct face ids of `mesh`) as a disk patch, with adjacency built from these
// faces alone: O(faces), independent of the mesh size.
RegionPatch extractRegionPatch(const RegionMesh& mesh, std::span<const FaceId> faces);

// Replaces the faces `oldFaces` by `triangles` (over patch-local vertex ids): local vertex i
// is globalVertex[i] for i < globalVertex.size(), and a new mesh vertex at positions[i]
// otherwise (appended in order). The old face slots are reused, further faces appended; each
// new face gets labels[j]. The old faces' labels' face lists are updated. Returns the mesh
// face id of every new triangle and extends globalVertex to all local vertices.
std::vector<FaceId> writeBackPatch(RegionMesh& mesh, std::span<const FaceId> oldFaces,
                                   std::vector<VertexId>& globalVertex, const std::vector<Vec3>& positions,
                                   const std::vector<Triangle>& triangles,
                                   const std::vector<std::uint32_t>& labels);

} // namespace mrmesh

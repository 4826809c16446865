// The cleaning pass every importer's output goes through before topology or encoding.
// Each step is counted in CleanReport. Order (each step sees the previous one's output):
//   1. refuse NaN or infinite coordinates of referenced vertices (Error(Mesh))
//   2. weld exactly coincident vertices (+0.0 and -0.0 are equal)
//   3. weld vertices within `weldTolerance` (absolute length; 0 = off)
//   4. drop degenerate faces (an index repeated after welding)
//   5. drop zero-area faces (three distinct but exactly collinear points, exact predicate)
//   6. drop duplicate faces (same three vertices in any order; the first one is kept)
//   7. repair non-manifold edges (more than two faces) by pairing their faces without ever
//      contradicting an orientation implied by the manifold edges or by earlier pairs; each
//      kept pair gets its own copy of the edge, unpaired faces are cut from that edge only
//      (see RepairNonManifold.h and PairFacesAtEdges.h for the rule)
//   8. split non-manifold vertices (more than one fan of faces) into one vertex per fan;
//      this also realises the edge copies and cuts of step 7
//   9. orient each component consistently; closed components outward (positive volume)
//  10. drop unreferenced vertices (vertex ids are compacted, order kept)
// A mesh that cannot be made a manifold orientable surface is reported through
// CleanReport::refusal (the cleaned mesh is still returned so that `check` can describe it).
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>

namespace mrmesh {

struct CleanOptions {
    double weldTolerance = 0.0;    // absolute; 0 welds exact duplicates only
    bool repairNonManifold = true; // false: refuse non-manifold edges and vertices instead
    bool orientOutward = true;     // flip closed components with negative signed volume
};

struct CleanReport {
    std::uint64_t weldedExact = 0;          // vertices merged into an identical one
    std::uint64_t weldedTolerance = 0;      // vertices merged within the tolerance
    std::uint64_t unreferencedVertices = 0; // dropped
    std::uint64_t degenerateFaces = 0;      // dropped: repeated index
    std::uint64_t zeroAreaFaces = 0;        // dropped: collinear corners
    std::uint64_t duplicateFaces = 0;       // dropped: same vertex set as an earlier face
    std::uint64_t nonManifoldEdges = 0;     // edges with more than two faces, repaired
    std::uint64_t detachedFaces = 0;        // faces left unpaired at a non-manifold edge (per edge)
    std::uint64_t addedEdges = 0;           // edge copies beyond the first, one per extra kept pair
    std::uint64_t isolatedFaces = 0;        // faces that had to be cut off all edges
    std::uint64_t nonManifoldVertices = 0;  // vertices with several fans, split
    std::uint64_t addedVertices = 0;        // vertex copies made by steps 7 and 8
    std::uint64_t flippedFaces = 0;         // faces reoriented to agree with their component
    std::uint64_t invertedComponents = 0;   // closed components reversed to face outward
    bool orientable = true;
    std::string refusal; // empty when the result is a manifold orientable non-empty mesh
};

// Throws Error(Mesh) only for non-finite coordinates and out-of-range indices; every other
// problem is repaired or reported in `report.refusal`. The counts add up: output vertices =
// input vertices - weldedExact - weldedTolerance - unreferencedVertices + addedVertices, and
// output faces = input faces - degenerateFaces - zeroAreaFaces - duplicateFaces.
TriangleMesh cleanMesh(const TriangleMesh& input, const CleanOptions& options, CleanReport& report);

} // namespace mrmesh

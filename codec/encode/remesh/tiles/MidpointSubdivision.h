// Exact 4-to-1 midpoint split of every face (the split of Eck et al. Figure 1, applied to M
// itself with no smoothing): the surface is unchanged, only its triangulation is finer. Used
// before the Voronoi-like tiling (§5.1) when M is too coarse to carry enough disk-shaped
// tiles: a tile is a set of faces, so a tetrahedron cannot hold the four tiles its base
// complex needs, and a few faces per tile give the site selection no room to repair.
//
// When to refine (refinementLevelsPerComponent): while a component has fewer than
// facesPerTile faces per tile it must at least have, where that minimum is the smallest
// triangulation of the component's type: 4 vertices for a sphere, ceil((7 + sqrt(1 + 48 g)) / 2)
// (Heawood) for genus g, plus 3 per boundary loop (only the 3 per loop for genus 0 with
// boundary: a disk is a single base triangle). And while some boundary loop has fewer than
// minLoopEdges edges: each of a loop's three boundary tiles needs a site vertex strictly inside
// its cut with the outside tile, so at least two edges of it, and a little slack so that the
// tiles have a choice; a single triangle (a loop of 3) thus gets two levels, which is also the
// least that gives it an interior vertex for the corner where its three tiles meet. Also
// refine once more after a failed site selection (RefinedTiling.h).
//
// The face-count rule is per component: components share no edge, so each one is refined to
// its own level with no T-junction, and a stray triangle beside a big scan costs the scan
// nothing. The loop rule is local: only the faces at a short loop are refined (red-green, so
// that the refinement stays conforming).
#pragma once

#include "mesh/HalfedgeMesh.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

struct SubdividedMesh {
    TriangleMesh mesh;
    // The face of the input that each new face lies in; a face's children are consecutive,
    // in input face order (faces 4f..4f+3 come from face f when every face is split).
    std::vector<FaceId> originalFace;
    std::uint32_t facesSplit = 0;    // split 4-to-1
    std::uint32_t facesBisected = 0; // split in two by the midpoint of their one split edge
};

// The original vertices keep their ids; each edge's midpoint is appended once, in order of
// first use by the faces. Orientation is kept. Works on any triangle mesh (edges are matched
// by their two vertex ids), so non-manifold input stays as non-manifold as it was.
SubdividedMesh subdivideMidpoint(const TriangleMesh& mesh);

// Local refinement with no T-junction (red-green): the faces with splitFace[f] != 0 are split
// 4-to-1, and so is every face that ends up with two or three split edges; a face with one
// split edge is bisected from its opposite corner. The surface is unchanged. Selecting whole
// components bisects nothing. Throws std::invalid_argument when splitFace is not one flag per
// face.
SubdividedMesh subdivideMidpoint(const TriangleMesh& mesh, const std::vector<std::uint8_t>& splitFace);

struct RefinementRule {
    std::uint32_t facesPerTile = 16;
    std::uint32_t minLoopEdges = 12; // four boundary edges for each of a loop's three tiles
    std::uint32_t maxLevels = 4;     // for coarse inputs; each level multiplies the face count by 4
    std::uint32_t retryLevels = 2;   // further levels tried after failed site selections
    // Retries are for coarse meshes, whose tiles lack faces to be repaired with; a mesh this
    // fine that fails has a cause refinement keeps (a hub keeps its valence), and a retry at
    // 4x its faces would cost minutes before the same failure.
    std::uint64_t maxFacesToRetry = 250'000;
    // Retries refine every component, and many coarse components add up: no level is taken
    // past this many faces (the tiling then tries as it is, and fails over to K⁰ = M rather
    // than exhausting memory).
    std::uint64_t maxRefinedFaces = 4'000'000;
};

// The smallest number of tiles a component of this topology can be tiled with (see above).
std::uint32_t minimumTilesForTopology(std::int64_t genus, std::uint64_t boundaryLoops);

// How many whole-component midpoint subdivisions the face-count rule asks for, per component
// of he (numbered as he.faceComponents()): 0 where the component has faces enough.
std::vector<std::uint32_t> refinementLevelsPerComponent(const HalfedgeMesh& he,
                                                        const RefinementRule& rule = {});

// The boundary loops with fewer than rule.minLoopEdges edges. They are lengthened by local
// refinement of the faces at their vertices (RefinedTiling.h), not of their whole component:
// a scan's small holes would otherwise refine the whole scan.
std::vector<std::vector<HalfedgeId>> shortBoundaryLoops(const HalfedgeMesh& he,
                                                        const RefinementRule& rule = {});

// The most levels any part of the mesh gets from either rule (mesh manifold and oriented).
std::uint32_t refinementLevelsForTiling(const TriangleMesh& mesh, const RefinementRule& rule = {});

} // namespace mrmesh

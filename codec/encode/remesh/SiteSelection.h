// Site selection for the Voronoi-like tiles of Eck et al. §5.1 (the outer loop): sites are
// added greedily until the tiles are dual to a triangulation, which the Delaunay-like base
// complex of §5.2 is then built from.
//
// Per connected component the loop starts from one pseudo-random site face (seeded, so runs
// are reproducible). During growth a face joins a tile only if the tile stays a disk (its
// intersection with the tile is one arc of one or two edges) and, when the face has a
// boundary edge, only if the tile's site is on the boundary; otherwise the face becomes a new
// site. After growth the tiles are checked globally (reassignments to new sites can break
// tiles that were disks) and then against conditions (2), (3), the boundary-site rule, the
// short-cut rule and the simplicial-dual conditions listed in TileConditions.h; each violation
// adds a site (at most one per tile and round) and growth resumes incrementally.
//
// Failure: when a repair has no non-site face left to use, or the site budget is spent, the
// result has satisfied = false and a reason. The caller's fallback (the paper's, extended):
// refine the mesh with subdivideMidpoint (MidpointSubdivision.h) and retry, and when even that
// fails use the original mesh as the base complex. tileWithRefinement (RefinedTiling.h) does
// exactly this.
#pragma once

#include "codec/encode/remesh/TileConditions.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct VoronoiOptions {
    std::uint64_t seed = 1;         // chooses the first site face of each component
    double shortCutFraction = 0.10; // §5.1: adjacent cuts shorter than this share of the perimeter
    bool applyShortCutRule = true;
    std::uint32_t maxSites = 0; // 0: the face count (every face a site is the hard limit)
};

// Why sites were added.
struct SiteCounters {
    std::uint32_t initial = 0;        // one per component
    std::uint32_t growthDisk = 0;     // refused during growth: joining would break the disk
    std::uint32_t growthBoundary = 0; // refused during growth: an interior tile reached the boundary
    std::array<std::uint32_t, kTileViolationKinds> repairs{}; // by TileViolationKind
    std::uint32_t total() const;
};

struct VoronoiTiling {
    std::vector<std::uint32_t> tileOfFace; // every face's tile
    std::vector<FaceId> siteFace;          // per tile
    // Per tile: the site's boundary vertex v_k that §5.2 starts boundary paths from, strictly
    // inside the tile's cut with the outside tile; kInvalidId for interior tiles.
    std::vector<VertexId> boundarySiteVertex;
    std::vector<double> distance; // per face: dual-graph distance to its site
    std::vector<std::uint32_t> componentOfTile;
    std::vector<TileCut> cuts;
    std::vector<std::vector<std::uint32_t>> tileCuts;      // per tile, counter-clockwise
    std::vector<std::vector<VertexId>> tileCorners;        // per tile, counter-clockwise (start of each cut)
    std::vector<std::vector<std::uint32_t>> tileNeighbors; // per tile, the tile across each of tileCuts
    std::vector<TileCorner> corners;                       // all vertices where three tiles meet
    SiteCounters sitesAdded;
    // Tiles left with adjacent short cuts: their repair would have put a site next to another
    // site. The short-cut rule is about the base triangles' shape, not the tiling's validity.
    std::uint32_t shortCutsLeft = 0;
    std::uint32_t rounds = 0;       // growth + check rounds of the outer loop
    std::uint64_t settledFaces = 0; // Dijkstra settlements, re-settlements included
    bool satisfied = false;
    std::string reason; // why not satisfied

    std::uint32_t tileCount() const { return std::uint32_t(siteFace.size()); }
    bool isBoundaryTile(std::uint32_t t) const { return boundarySiteVertex[t] != kInvalidId; }
};

// mesh must be manifold and oriented (HalfedgeMesh guarantees it); positions by vertex id.
VoronoiTiling selectVoronoiTiles(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                                 const VoronoiOptions& options = {});

} // namespace mrmesh

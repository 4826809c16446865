// Site selection for the Voronoi-like tiles of Eck et al. §5.1 (the outer loop): sites are
// added greedily until the tiles are dual to a triangulation, which the Delaunay-like base
// complex of §5.2 is then built from.
//
// A closed component starts from one pseudo-random site face (seeded, so runs are
// reproducible); a component with boundary starts from three to six boundary sites per loop,
// spaced by arc length (SiteSelection.cpp, seedBoundaryLoops), so that every loop has its
// three boundary tiles before growth and small holes are not left to whichever tiles reach
// them first. During growth a face joins a tile only if the tile stays a disk (its
// intersection with the tile is one arc of one or two edges), else it becomes a new site. A
// face with a boundary edge reached by an interior tile is deferred until nothing else can
// grow; it then becomes a boundary site, or a boundary neighbour does when the new tile could
// own no other boundary edge (its v_k would have to be a corner). After growth the tiles are
// checked globally (reassignments to new sites can break tiles that were disks) and then
// against conditions (2), (3), the boundary-site rule and the simplicial-dual conditions of
// TileConditions.h; once those hold, the short-cut rule. Each violation
// adds a site (at most one per tile and round) and growth resumes incrementally. When no new
// site can repair a violation (a boundary tile whose only boundary edge is its site's, or a
// vertex surrounded by sites), the site in the way is removed and the diagram rebuilt from the
// remaining sites. A removed face never becomes a site again, so removals are bounded by the
// face count. A vertex that has had many sites added for it and still has more than three
// tiles (a hub of huge valence: every new site there is one more wedge of its fan) is treated
// the same way; when removals for it do not help either, selectVoronoiTiles throws Error(Mesh)
// naming the vertex. The rounds are bounded (2 nf, and a work budget); past that the result is
// not satisfied.
//
// The short-cut rule only runs on valid tilings; when its repairs lead into an unrepairable
// tiling, or do not give a valid one again within a few rounds, the last valid tiling is the
// result (revertedShortCutRepairs). A vertex whose faces are all sites, or were, is repaired
// from a face one ring out before a site is removed.
//
// Failure: when a repair has no non-site face left to use, or the site budget is spent, the
// result has satisfied = false and a reason. The caller's fallback (the paper's, extended):
// refine the mesh with subdivideMidpoint (MidpointSubdivision.h) and retry, and when even that
// fails use the original mesh as the base complex. tileWithRefinement (RefinedTiling.h) does
// exactly this.
#pragma once

#include "codec/encode/remesh/tiles/TileConditions.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct VoronoiOptions {
    std::uint64_t seed = 1;         // chooses the first site face of each component or loop
    double shortCutFraction = 0.10; // §5.1: adjacent cuts shorter than this share of the perimeter
    bool applyShortCutRule = true;
    std::uint32_t maxSites = 0; // 0: the face count (every face a site is the hard limit)
    // The fan of a vertex with more faces than this, and at most a quarter of its component's,
    // is crossed at no cost (DualGraph.h): the first tile to reach it takes all of it, and the
    // hub is inside that tile. Otherwise every tile that reaches the hub's rim takes a wedge of
    // the fan, more than three tiles meet at the hub, and each repair only adds a wedge (a
    // latitude-longitude pole of 840 faces failed that way). A larger fan must be shared by the
    // few tiles its component has. 0 turns it off. 64 is also the number of repairs site
    // selection makes at one vertex before it stops adding sites there.
    std::uint32_t hubValence = 64;
};

// Why sites were added.
struct SiteCounters {
    std::uint32_t initial = 0;        // one per closed component, 3 to 6 per boundary loop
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
    // The short-cut repairs after the last valid tiling led nowhere (an unrepairable tiling, or
    // no end in a few rounds): the result is that valid tiling, with its short cuts left.
    bool revertedShortCutRepairs = false;
    std::uint32_t sitesRemoved = 0; // sites in the way of every repair, removed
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

// Checks of the conditions under which Voronoi-like tiles are dual to a triangulation (Eck et
// al. §5.1), and the cut structure of a tiling that the Delaunay-like base complex (§5.2) is
// built from.
//
// The fictitious tile outside M (kOutsideTile) touches every boundary edge, so conditions (2)
// and (3) also bound how tiles meet the boundary. The dual base complex has one vertex per
// real tile (a boundary tile's vertex is a boundary vertex of its site face), one edge per cut
// between two real tiles, and one face per corner where three real tiles meet; corners with
// the outside tile become the ends of boundary edges. Its Euler characteristic is therefore
// tiles - (real-real cuts) + (interior corners), which must equal χ of M per component.
//
// Beyond the paper's three conditions, a proper simplicial base complex also needs (checked
// here, each repaired by the site selection with a new site):
//  - every cut ends at corners: a cut that closes on itself would be a base edge with no ends;
//  - every tile has at least three cuts (the outside cut counted): an interior tile with two
//    would be a base vertex of degree 2, i.e. two base faces on the same three vertices;
//  - every boundary loop touches at least three tiles, so its base polygon is a proper cycle;
//  - every closed component has at least four tiles (the smallest triangulated sphere);
//  - no two interior corners have the same three tiles (no duplicate base faces);
//  - no cut between real tiles runs from boundary corner to boundary corner: its base edge
//    would have no incident base face.
// Duplicate base edges are condition (2) itself.
#pragma once

#include "mesh/HalfedgeMesh.h"
#include "mesh/Vec3.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mrmesh {

// The fictitious tile outside M; larger than every real tile id.
inline constexpr std::uint32_t kOutsideTile = kInvalidId - 1;

// A maximal chain of mesh edges along which the same two tiles touch, from corner to corner.
struct TileCut {
    std::uint32_t tileA = kInvalidId; // the real tile whose faces own the halfedges
    std::uint32_t tileB = kInvalidId; // the other tile, greater than tileA (kOutsideTile possibly)
    // Halfedges of tileA's faces in counter-clockwise order around tileA, from corner
    // from(front) to corner to(back). Seen from tileB the chain is the reversed opposites.
    std::vector<HalfedgeId> halfedges;
    VertexId startCorner = kInvalidId, endCorner = kInvalidId; // from(front), to(back)
    double length = 0;
};

// A vertex where three tiles meet (a base face when none of them is the outside tile).
struct TileCorner {
    VertexId vertex = kInvalidId;
    std::array<std::uint32_t, 3> tiles{}; // counter-clockwise around the vertex
    bool touchesOutside() const {
        return tiles[0] == kOutsideTile || tiles[1] == kOutsideTile || tiles[2] == kOutsideTile;
    }
};

// The distinct tiles around v counter-clockwise, kOutsideTile included for a boundary vertex;
// a tile that appears in several separate fans at v is listed once per fan.
void tileFansAroundVertex(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace, VertexId v,
                          std::vector<std::uint32_t>& fans);

struct TileTopology {
    // Per tile: V, E, F of the tile as a complex, its edge-connected parts, and a vertex where
    // its faces form several fans (kInvalidId if none).
    std::vector<std::uint32_t> vertices, edges, faces, parts;
    std::vector<VertexId> pinchVertex;
    // Per vertex: the number of distinct tiles around it, the outside tile counted (saturated at 255).
    std::vector<std::uint8_t> tilesAtVertex;

    std::int64_t euler(std::uint32_t t) const { return std::int64_t(vertices[t]) - edges[t] + faces[t]; }
    // Connected, no pinch, χ = 1: a compact orientable surface with boundary, hence a disk.
    bool isDisk(std::uint32_t t) const {
        return parts[t] == 1 && pinchVertex[t] == kInvalidId && euler(t) == 1;
    }
};

TileTopology analyzeTileTopology(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace,
                                 std::uint32_t tileCount);

struct CutStructure {
    std::vector<TileCut> cuts;
    std::vector<std::vector<std::uint32_t>> tileCuts; // per tile, counter-clockwise
    // Per tile, counter-clockwise: tileCorners[t][i] is where cut tileCuts[t][i] starts seen from t.
    std::vector<std::vector<VertexId>> tileCorners;
    std::vector<TileCorner> corners;           // ordered by vertex id
    std::vector<std::uint32_t> closedCutTiles; // tiles with a boundary loop that has no corner
};

// Requires tiles that are disks (analyzeTileTopology) for the result to be meaningful.
CutStructure buildCutStructure(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                               const std::vector<std::uint32_t>& tileOfFace, std::uint32_t tileCount,
                               const TileTopology& topology);

enum class TileViolationKind : std::uint8_t {
    NotDisk,             // condition (1)
    ClosedCut,           // a cut with no corner
    BoundarySite,        // a boundary tile whose site has no vertex inside its outside cut
    SharedCuts,          // condition (2): `cut` is one of several between the same two tiles
    VertexValence,       // condition (3): more than three tiles at `vertex`
    FewCuts,             // a tile with fewer than three cuts
    FewTilesOnLoop,      // boundary loop `index` touches fewer than three tiles
    FewTilesInComponent, // closed component `index` has fewer than four tiles
    DuplicateBaseFace,   // the interior corner at `vertex` repeats an earlier corner's three tiles
    BridgeCut,           // real-real `cut` between two boundary corners
    ShortCuts,           // adjacent cuts of `tile` meeting at `vertex` are short
};
inline constexpr int kTileViolationKinds = 11;
const char* tileViolationName(TileViolationKind kind);

struct TileViolation {
    TileViolationKind kind;
    std::uint32_t tile = kInvalidId;
    VertexId vertex = kInvalidId;
    std::uint32_t cut = kInvalidId;
    std::uint32_t index = kInvalidId;
};

// The boundary vertex of t's site face that §5.2 starts the tile's paths from: a vertex strictly
// inside t's cut with the outside tile (only t and the outside around it). kInvalidId if none.
VertexId boundarySiteVertex(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace,
                            const TileTopology& topology, FaceId siteFace, std::uint32_t t);

struct DualConditionInputs {
    const HalfedgeMesh& mesh;
    const std::vector<std::uint32_t>& tileOfFace;
    const std::vector<FaceId>& siteFace;
    const TileTopology& topology;
    const CutStructure& cuts;
    const std::vector<std::vector<HalfedgeId>>& boundaryLoops;
    double shortCutFraction = 0.10; // §5.1: adjacent cuts shorter than this share of the perimeter
};

// Every violation of the conditions after (1), for tilings whose tiles are disks and whose cuts
// all end at corners. Deterministic order: by kind, then by tile, vertex or cut id.
std::vector<TileViolation> findDualViolations(const DualConditionInputs& in);

} // namespace mrmesh

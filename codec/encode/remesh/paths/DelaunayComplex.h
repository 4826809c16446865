// The Delaunay-like triangulation dual to the Voronoi-like tiles (Eck et al. §5.2,
// "Constructing an initial Delaunay triangulation"), cut into M as paths of edges of M'.
//
// Per tile τ_i the harmonic map h_i onto its polygon P_i (circle boundary, one side per cut,
// arc-length-proportional sides, homothety along each side). The arc-length midpoint of every
// cut between real tiles is first made a vertex of M' (split into its edge, or the nearest
// vertex when within midpointSnapFraction of an edge's length), so it is the same intrinsic
// point of M, and mapped to the midpoint of its side, for both tiles. A line L_ij runs from the
// centroid of P_i (interior tiles) or from h_i(v_i) (boundary tiles, v_i the boundary site
// vertex) to that midpoint; its preimage is cut into M (PathInsertion.h). The path of the base
// edge between tiles i and j is h_i^-1(L_ij) ∪ h_j^-1(L_ji), except for two boundary tiles
// whose cut ends at the mesh boundary: they are joined along the boundary from v_i to v_j
// (a boundary edge of the base complex).
//
// Base vertices are the tiles (the image of the centroid, or v_i); base edges the cuts between
// real tiles; base faces the corners where three real tiles meet, oriented by the
// counter-clockwise order of the tiles around the corner (M's orientation). The paths cut M'
// into regions, each of which must contain exactly one such corner: the region is that base
// face's triangle T_i.
#pragma once

#include "codec/encode/remesh/maps/HarmonicMap.h"
#include "codec/encode/remesh/paths/PathInsertion.h"
#include "codec/encode/remesh/paths/RegionMesh.h"
#include "codec/encode/remesh/tiles/SiteSelection.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct DelaunayEdge {
    std::uint32_t cut = kInvalidId;                   // the tiling's cut this edge is dual to
    std::uint32_t from = kInvalidId, to = kInvalidId; // base vertices (tile ids): cut.tileA, cut.tileB
    bool onBoundary = false;                          // runs along the mesh boundary
    std::vector<VertexId> path;                       // M' vertices from from's vertex to to's
    // The base face holding the directed edge from -> to, and the one holding to -> from
    // (kInvalidId on the boundary).
    std::array<std::uint32_t, 2> faces{kInvalidId, kInvalidId};
};

struct DelaunayStats {
    std::uint32_t harmonicMaps = 0;
    std::uint32_t weightFallbacks = 0; // maps that needed other than the requested spring weights
    std::uint32_t chordsSplit = 0;
    std::uint32_t snappedCrossings = 0;
    std::uint32_t snappedMidpoints = 0;
    std::uint32_t unsnappedRetries = 0; // path insertions redone without snapping
};

struct DelaunayComplex {
    RegionMesh mesh;                    // M' so far; labels are base faces
    std::vector<VertexId> vertexOnMesh; // per base vertex (= tile)
    std::vector<Triangle> faces;        // base faces over base vertex ids
    std::vector<VertexId> cornerVertex; // per base face: the tile corner it is dual to
    std::vector<DelaunayEdge> edges;
    DelaunayStats stats;
};

struct DelaunayOptions {
    PathInsertionOptions paths;
    HarmonicMapOptions harmonic;
    double midpointSnapFraction = 0.05;
};

// mesh is the tiled mesh (RefinedTiling::mesh), he its halfedge structure, tiling satisfied.
// Throws Error(Mesh) naming the tile, cut or region that fails.
DelaunayComplex buildInitialDelaunayComplex(const TriangleMesh& mesh, const HalfedgeMesh& he,
                                            const VoronoiTiling& tiling, const DelaunayOptions& options = {});

// Why the faces labelled `face` are not the triangle T_face: not a disk, its three base
// vertices not on its boundary in the base face's (counter-clockwise) order, or another base
// vertex on its boundary. Empty when it is.
std::string regionProblem(const DelaunayComplex& complex, std::uint32_t face);

} // namespace mrmesh

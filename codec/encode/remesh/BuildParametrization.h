// The whole of Eck et al. §5-6 from a cleaned mesh: Voronoi-like tiles (§5.1, with the
// refinement fallback of RefinedTiling.h), the initial Delaunay paths (§5.2), their
// straightening (§5.2) and the harmonic parametrization over the base complex (§6).
//
// Fallback chain: the tiling refines and retries as tileWithRefinement does; when no tiling
// succeeds, or when a later stage fails on the tiling found, the result is
// trivialParametrization(M) (K⁰ = M, the paper's fallback) and stats.usedTrivial says why.
// Straightening skips (and counts) edges it cannot straighten. With a crease angle, all of
// this runs on M cut open along its creases, glued back after §6 (creases/CreaseGlue.h).
#pragma once

#include "codec/encode/remesh/parametrization/Parametrization.h"
#include "codec/encode/remesh/paths/StraightenEdges.h"
#include "codec/encode/remesh/tiles/RefinedTiling.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct BaseComplexOptions {
    VoronoiOptions voronoi;
    RefinementRule refinement;
    DelaunayOptions delaunay;
    bool straighten = true;
    std::uint32_t straightenPasses = 1;
    HarmonicMapOptions harmonic;   // §6 region maps (and §5.2 maps, via delaunay / straightening)
    bool fallbackToTrivial = true; // otherwise a failing stage throws its Error(Mesh)
    // Use M itself as K⁰ when it has no more faces than the tiled base complex.
    bool preferInputWhenCoarser = true;
    bool validate = true; // run validateParametrization on the result
    // Radians; 0 turns it off. M is cut open along the creases sharper than this, the cut mesh
    // tiled and parametrized, and the two sides glued back (creases/), so that base edges run
    // along every crease. When a stage fails on the cut mesh, M is tiled uncut and
    // stats.creaseFallbackReason says why.
    double creaseAngle = 0;
    // Sheets of genus 0 with several loops are cut into disks along seams, so that they take
    // their corner polygon instead of tiles. Off: it cost base faces on every shared mesh tried.
    bool creaseSeams = false;
};

struct BaseComplexStats {
    std::uint32_t tiles = 0, baseVertices = 0, baseEdges = 0, boundaryBaseEdges = 0, baseFaces = 0;
    std::uint32_t refinementLevels = 0, tilingAttempts = 0;
    std::uint32_t harmonicMaps = 0, weightFallbacks = 0, chordsSplit = 0, snappedCrossings = 0;
    std::uint32_t snappedMidpoints = 0, unsnappedRetries = 0;
    std::uint32_t straightened = 0, straighteningSkipped = 0;
    std::vector<std::string> straighteningSkipReasons;
    // Creases (BaseComplexOptions::creaseAngle): edges cut, crease chains pruned, corners, M'
    // points copied across and base vertices added by the glue.
    std::uint32_t creaseEdges = 0, creaseSeamEdges = 0, creaseEdgesPruned = 0, creaseCorners = 0,
                  creasePointsInserted = 0, creaseBaseVerticesAdded = 0;
    // Sheets of the cut mesh; those that are their own K⁰; disks whose K⁰ triangulates their
    // corner polygon (creases/SheetPolygon.h). The others are tiled.
    std::uint32_t creaseSheets = 0, creaseTrivialSheets = 0, creasePolygonSheets = 0;
    bool creasesAligned = false; // base edges run along every crease
    std::string creaseFallbackReason;
    std::size_t meshVertices = 0, meshFaces = 0; // of M'
    bool usedTrivial = false;
    std::string fallbackReason;
    double secondsTiling = 0, secondsInitialPaths = 0, secondsStraightening = 0, secondsParametrization = 0,
           secondsValidation = 0, secondsTotal = 0;
};

struct BaseComplexBuild {
    Parametrization parametrization;
    RefinedTiling tiling; // the tiled mesh (input or its midpoint refinement) and its tiles
    // Debug stages: tile id per face of tiling.mesh, the paths before and after
    // straightening as 3D polylines (one per base edge), and the base mesh: base vertices at
    // their M' positions with the base faces.
    std::vector<std::uint32_t> tileOfFace;
    std::vector<std::vector<Vec3>> initialPaths, straightenedPaths;
    TriangleMesh baseMesh;
    // The base edges with their final paths as chains of M' vertices (empty when trivial).
    std::vector<DelaunayEdge> baseEdges;
    BaseComplexStats stats;
};

BaseComplexBuild buildParametrization(const TriangleMesh& cleaned, const BaseComplexOptions& options = {});

} // namespace mrmesh

// Straightening the Delaunay edges (Eck et al. §5.2, "Straightening the Delaunay edges"):
// the initial paths kink where they cross from one Voronoi tile into the next. For every
// interior base edge, the two regions T_a, T_b beside it form a disk with four base vertices
// on its boundary; its harmonic map onto a quadrilateral (circle boundary, arc-length sides)
// is computed, and the edge is replaced by the preimage of the diagonal joining its two ends.
// M' is refined along the new path; the old path's vertices stay, they simply stop bounding
// regions. The quadrilateral's boundary (the other four paths) is never touched.
//
// Order: base edges by increasing index (cut order), one pass; each step sees the edges
// straightened before it. Deterministic, and the same with or without computeAhead. An edge
// whose quadrilateral is not a disk, whose map does not embed, or whose new path does not
// split the quadrilateral into two proper regions keeps its old path (counted in `skipped`, with the first
// reasons kept).
#pragma once

#include "codec/encode/remesh/paths/DelaunayComplex.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct StraightenOptions {
    PathInsertionOptions paths;
    HarmonicMapOptions harmonic;
    std::uint32_t passes = 1; // the paper straightens every edge once
    // A helper thread computes the maps and cuts of edges whose regions no pending edge
    // changes, while the caller's thread commits in edge order: the serial result, faster.
    bool computeAhead = true;
};

struct StraightenStats {
    std::uint32_t straightened = 0, skipped = 0;
    std::uint32_t harmonicMaps = 0, weightFallbacks = 0, chordsSplit = 0, snappedCrossings = 0;
    std::vector<std::string> skipReasons; // the first few
};

StraightenStats straightenDelaunayEdges(DelaunayComplex& complex, const StraightenOptions& options = {});

} // namespace mrmesh

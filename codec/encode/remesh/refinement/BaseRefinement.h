// Refining the base complex K⁰ where the remesh error is (issue: "never give up"), in the
// terms of Eck et al. §6: an edge {a, b} of K⁰ is bisected at a point m of its path, and each
// base face (a, b, c) beside it becomes (a, m, c) and (m, b, c). The new base edge c–m is the
// preimage under ρ of the straight segment from c to m in the face's parameter triangle, cut
// into M' (new M' vertices where it crosses M' edges, all on M's surface because ρ is affine
// on every M' face); every region that changed is then mapped harmonically onto its new base
// face again (§6, RegionParametrization.h), so the charts stay harmonic, not merely affine
// re-expressions of the old ones. Regions that did not change keep their maps.
//
// Refining K⁰ where ρ^J is far from ρ is local adaptivity that a uniform J cannot give: the
// worst chart gets smaller base faces, every other chart keeps its own, and the remesh grows
// only there. Every split keeps K⁰ a conforming triangulation of the same topology (an edge
// split never leaves a T-junction), and the resulting ρ is again a parametrization in the
// sense of ParametrizationQueries.h.
#pragma once

#include "codec/encode/remesh/maps/HarmonicMap.h"
#include "codec/encode/remesh/parametrization/Parametrization.h"

#include <cstdint>
#include <span>
#include <vector>

namespace mrmesh {

struct BaseEdgeSplit {
    VertexId from = kInvalidId, to = kInvalidId; // base vertices of an edge of K⁰
    double fraction = 0.5;                       // along from → to in the parametrization (arc length)
    bool snap = true;                            // move the split to a nearby M' vertex of the path
    VertexId atMeshVertex = kInvalidId; // split exactly at this M' vertex of the path (fraction unused)
};

struct BaseRefinementStats {
    std::uint32_t edgesSplit = 0, verticesInserted = 0;
    std::uint32_t splitsSkipped = 0; // asked for, but the edge was gone or the split point at an end
    std::uint32_t snappedSplits = 0; // split at an existing M' vertex of the path near the fraction
    std::uint32_t regionsRemapped = 0, weightFallbacks = 0, chordsSplit = 0;
    std::uint64_t meshVerticesAdded = 0;
};

// Splits the listed edges in order (an edge listed after one of its faces was split is looked
// up again by its end vertices; an edge that no longer exists is skipped), then re-maps every
// changed region. Throws Error(Mesh) when a region cannot be mapped; `p` is left unchanged.
Parametrization splitBaseEdges(const Parametrization& p, std::span<const BaseEdgeSplit> splits,
                               const HarmonicMapOptions& harmonic, BaseRefinementStats& stats);

// Makes each listed M' vertex a base vertex (sharp corners, BaseRefinement.cpp): one on a base
// edge splits that edge there; one inside a base face first splits the face by the straight
// parameter line from a corner through it, then that new edge at it. Vertices that already are
// base vertices are skipped. Then the listed edge splits, then the re-mapping, as
// splitBaseEdges.
Parametrization refineBaseComplex(const Parametrization& p, std::span<const VertexId> newBaseVertices,
                                  std::span<const BaseEdgeSplit> splits, const HarmonicMapOptions& harmonic,
                                  BaseRefinementStats& stats);

// For each listed base face, the length on M of its sides k = 0, 1, 2 (side k runs from
// corner k to corner k + 1); zeros for the faces not listed.
std::vector<std::array<double, 3>> baseSideLengthsOnMesh(const Parametrization& p,
                                                         std::span<const std::uint32_t> baseFaces);

// For each listed base face, the edge whose path on M is longest, at its midpoint (fraction
// 0.5); an edge shared by two listed faces is listed once.
std::vector<BaseEdgeSplit> longestEdgesOf(const Parametrization& p, std::span<const std::uint32_t> baseFaces);

// Splits that reduce the error of the listed base faces, given where in each face its worst
// point is (barycentrics): a worst point near a side is split off there (the side is split at
// the point's fraction along it, which lands on an M' vertex when one is near, so a corner of
// the boundary or of a crease becomes a base vertex); one near a corner shrinks both sides at
// that corner; one inside the face splits its longest side. When the face's longest side is
// 1.5 times as long on M as the side(s) so chosen, the longest is split instead (through the
// worst point's projection), so that faces never thin out around a long side. Each edge is
// listed once.
std::vector<BaseEdgeSplit> splitsTowardsWorstPoints(const Parametrization& p,
                                                    std::span<const std::uint32_t> baseFaces,
                                                    std::span<const Barycentric> worstPoint);

} // namespace mrmesh

// The parametrization of Eck et al. §6: every region T_i is mapped harmonically onto a
// triangle, its three sides by homothety (arc length) so that the two regions sharing a base
// edge put every vertex of it at the same fraction along the edge; composed with the affine
// map onto the base face F_i this gives ρ_i⁻¹, and the ρ_i agree on shared edges.
//
// The triangle is the reference triangle of the base face's barycentric coordinates,
// (b1, b2) ∈ {(0,0), (1,0), (0,1)}: a harmonic map onto any other triangle is an affine image
// of this one (affine maps keep harmonic functions harmonic and keep ratios along the sides),
// so the choice costs nothing and the corner params are read off directly.
#pragma once

#include "codec/encode/remesh/parametrization/Parametrization.h"
#include "codec/encode/remesh/paths/DelaunayComplex.h"

#include <cstdint>
#include <span>
#include <vector>

namespace mrmesh {

struct RegionParametrizationStats {
    std::uint32_t harmonicMaps = 0, weightFallbacks = 0, chordsSplit = 0;
};

// Maps region f (the faces labelled f, w.facesOfLabel[f]) harmonically onto the reference
// triangle with its corners at the M' vertices of baseFace, and writes the corner params of
// its faces into params (3 per face of w, grown as needed). Chords are split first (the
// region's boundary is unchanged; w gains the new faces). Throws Error(Mesh) when the region
// is not a disk holding its three base vertices, or its map does not embed.
void parametrizeRegion(RegionMesh& w, std::uint32_t f, const Triangle& baseFace,
                       const std::vector<VertexId>& vertexOnMesh, std::vector<Barycentric>& params,
                       const HarmonicMapOptions& harmonic, RegionParametrizationStats& stats);

// parametrizeRegion for each of `regions` (ids into baseFaces), on both cores: the maps are
// solved side by side, then written back in the given order, so the result is the serial one.
// The first region in that order that fails is the one whose Error(Mesh) is thrown.
void parametrizeRegionsOf(RegionMesh& w, std::span<const std::uint32_t> regions,
                          const std::vector<Triangle>& baseFaces, const std::vector<VertexId>& vertexOnMesh,
                          std::vector<Barycentric>& params, const HarmonicMapOptions& harmonic,
                          RegionParametrizationStats& stats);

// Consumes the complex's mesh (M' is moved into the result). Chords of the regions are split
// first (the boundary is unchanged). Throws Error(Mesh) when a region's map does not embed.
Parametrization parametrizeRegions(DelaunayComplex&& complex, const HarmonicMapOptions& harmonic,
                                   RegionParametrizationStats& stats);

} // namespace mrmesh

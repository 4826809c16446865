// Gluing the parametrization of the cut mesh (CreaseCut.h) back into one of M (Eck et al. §6):
// every crease is then a chain of base edges, and the charts on its two sides meet along it.
//
// Three steps, each of which keeps ρ a parametrization:
//  1. M' points. The two sides of a crease edge were refined independently (the tiling's
//     midpoint refinement, path insertion), so each side gets the other's points on that edge:
//     its M' face there is split at the point, with the params interpolated (ρ is affine on
//     each M' face, and the point lies on the face's boundary edge). Both sides then hold the
//     same points along every crease, at the same arc-length fractions.
//  2. Base vertices. A crease point that is a base vertex on one side, or a corner
//     (CreaseCut.h), becomes one on every side (refineBaseComplex: the base edge along the
//     crease is split there and the changed charts re-mapped). Along a base edge on the
//     boundary both sides' charts put every M' vertex at its arc-length fraction, so the two
//     sides agree on every point of the crease.
//     Two sheets may then hold an edge each between the same two crease points (chords between
//     corners), and a region may hold two copies of one point (a sheet that reaches a crease
//     from both sides): such edges, all but one, and such regions are bisected, and the
//     union repeated, until neither is left.
//  3. Identification. The copies of each point become one M' vertex, the copies of each base
//     vertex one base vertex; the boundary base edges of the two sides become one interior
//     base edge.
#pragma once

#include "codec/encode/remesh/creases/CreaseCut.h"
#include "codec/encode/remesh/maps/HarmonicMap.h"
#include "codec/encode/remesh/parametrization/Parametrization.h"
#include "codec/encode/remesh/refinement/BaseRefinement.h"

#include <cstdint>

namespace mrmesh {

struct CreaseGlueStats {
    std::uint32_t pointsInserted = 0;    // step 1: M' points copied to the other side of a crease
    std::uint32_t baseVerticesAdded = 0; // step 2: copies made base vertices
    std::uint32_t separatingSplits = 0;  // base edges bisected so that sheets meet only along creases
    BaseRefinementStats refinement;
};

// p parametrizes cut.mesh: its first cut.mesh.vertexCount() M' vertices are cut.mesh's
// (every stage of §5–6 only appends vertices). Throws Error(Mesh) when the two sides of a
// crease cannot be matched or a re-mapped chart does not embed.
Parametrization glueAlongCreases(const Parametrization& p, const CreaseCut& cut,
                                 const HarmonicMapOptions& harmonic, CreaseGlueStats& stats);

} // namespace mrmesh

// Which faces stay joined along each edge (step 7 of cleanMesh): the choice that decides
// how a non-manifold edge is repaired. See RepairNonManifold.h for the rule as a whole.
//
// Every face is given an orientation parity (flip it or not) in a ParityUnionFind. First the
// manifold edges (exactly two faces) join faces into sheets, each pair constraining the two
// parities so that the edge would be run once each way; a sheet whose constraints contradict
// each other is non-orientable whatever happens elsewhere. Then the non-manifold edges, in
// EdgeIncidence order, pair their faces. At each edge the faces are scanned as pairs (i, j)
// of positions in face order (i ascending, then j), twice, taking every pair whose faces are
// both still free and whose parities agree across the edge:
//   1. faces already in one set (closing pairs: e.g. the two halves of a closed shell), so
//      that faces which already belong together stay together rather than hinging to a fin;
//   2. then any two faces, possibly joining two sets.
// Each accepted pair is recorded in the parities, so later edges respect it. No accepted pair
// contradicts a consistent set, hence pairing never makes an orientable surface
// non-orientable: only a sheet non-orientable through its manifold edges alone is refused
// later. (So a Möbius band that runs through a non-manifold edge is cut open there.)
// The choice depends only on the connectivity and on the parities' relations, which do not
// change when faces are flipped; the stored orientation of faces plays no part. That makes
// a cleaned mesh a fixed point: cleaning it again makes the same pairs.
// A face left without a partner at an edge is detached from that edge only.
#pragma once

#include "mesh/EdgeIncidence.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

inline constexpr std::uint32_t kNoPartner = 0xffffffffu;

struct EdgePairing {
    // partner[h]: the half-edge that shares h's edge with it after the repair, or kNoPartner.
    std::vector<std::uint32_t> partner;
    std::vector<std::uint32_t> nonManifoldEdges; // ids of edges with more than two faces
};

EdgePairing pairFacesAtEdges(const std::vector<Triangle>& triangles, const EdgeIncidence& edges);

} // namespace mrmesh

// The caller's side of the §5.1 site selection (Eck et al.): refine coarse meshes first,
// retry on a finer mesh after a failure, and fall back to the original mesh as the base
// complex when every attempt fails (the paper's fallback).
#pragma once

#include "codec/encode/remesh/tiles/MidpointSubdivision.h"
#include "codec/encode/remesh/tiles/SiteSelection.h"

namespace mrmesh {

struct RefinedTiling {
    TriangleMesh mesh;                 // the mesh that was tiled: the input or a midpoint refinement
    std::vector<FaceId> originalFace;  // per face of mesh, the input face it lies in
    std::uint32_t levels = 0;          // refinement steps applied (the most any face went through)
    std::uint32_t loopsLengthened = 0; // short boundary loops refined locally, counted per step
    std::uint64_t facesBisected = 0;   // by the closure of the local refinement
    std::uint32_t attempts = 0;
    VoronoiTiling tiling;           // satisfied, or the last attempt's failure
    bool useOriginalAsBase = false; // no attempt succeeded: use the input itself as K^0
};

// Refines each component by refinementLevelsPerComponent and the faces at short boundary
// loops locally (MidpointSubdivision.h), then tiles; after a failure refines every face once
// more and retries, up to rule.retryLevels times (coarse sliver meshes with many holes,
// such as featuretype.stl, need two) and while the mesh has at most rule.maxFacesToRetry
// faces. Throws Error(Mesh) for a non-manifold input.
RefinedTiling tileWithRefinement(const TriangleMesh& mesh, const VoronoiOptions& options = {},
                                 const RefinementRule& rule = {});

} // namespace mrmesh

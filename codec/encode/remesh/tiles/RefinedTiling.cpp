// Eck et al. §5.1 fallback: midpoint refinement and retry, else the original mesh as base complex.
#include "codec/encode/remesh/tiles/RefinedTiling.h"

#include "mesh/HalfedgeMesh.h"

#include <numeric>

namespace mrmesh {

namespace {

void refineOnce(RefinedTiling& r) {
    SubdividedMesh s = subdivideMidpoint(r.mesh);
    for (FaceId& f : s.originalFace) f = r.originalFace[f];
    r.mesh = std::move(s.mesh);
    r.originalFace = std::move(s.originalFace);
    ++r.levels;
}

} // namespace

RefinedTiling tileWithRefinement(const TriangleMesh& mesh, const VoronoiOptions& options,
                                 const RefinementRule& rule) {
    RefinedTiling r;
    r.mesh = mesh;
    r.originalFace.resize(mesh.faceCount());
    std::iota(r.originalFace.begin(), r.originalFace.end(), FaceId(0));
    const std::uint32_t wanted = refinementLevelsForTiling(mesh, rule);
    auto mayRefine = [&] { return 4 * std::uint64_t(r.mesh.faceCount()) <= rule.maxRefinedFaces; };
    while (r.levels < wanted && mayRefine()) refineOnce(r);
    for (;;) {
        ++r.attempts;
        HalfedgeMesh he(r.mesh);
        r.tiling = selectVoronoiTiles(he, r.mesh.positions, options);
        if (r.tiling.satisfied) return r;
        if (r.levels >= wanted + rule.retryLevels || !mayRefine()) break;
        refineOnce(r);
    }
    r.useOriginalAsBase = true;
    return r;
}

} // namespace mrmesh

// Eck et al. §5.1 fallback: midpoint refinement and retry, else the original mesh as base complex.
#include "codec/encode/remesh/tiles/RefinedTiling.h"

#include "mesh/HalfedgeMesh.h"

#include <algorithm>
#include <numeric>

namespace mrmesh {

namespace {

// Splits the flagged faces (with the closure of subdivideMidpoint); components and the input
// face of each new face follow the children.
void refineFaces(RefinedTiling& r, std::vector<std::uint32_t>& componentOfFace,
                 const std::vector<std::uint8_t>& split) {
    SubdividedMesh s = subdivideMidpoint(r.mesh, split);
    std::vector<std::uint32_t> component(s.originalFace.size());
    for (FaceId f = 0; f < s.originalFace.size(); ++f) {
        component[f] = componentOfFace[s.originalFace[f]];
        s.originalFace[f] = r.originalFace[s.originalFace[f]];
    }
    r.mesh = std::move(s.mesh);
    r.originalFace = std::move(s.originalFace);
    componentOfFace = std::move(component);
    r.facesBisected += s.facesBisected;
}

} // namespace

RefinedTiling tileWithRefinement(const TriangleMesh& mesh, const VoronoiOptions& options,
                                 const RefinementRule& rule) {
    RefinedTiling r;
    r.mesh = mesh;
    r.originalFace.resize(mesh.faceCount());
    std::iota(r.originalFace.begin(), r.originalFace.end(), FaceId(0));
    // The halfedges of r.mesh as it is now: rebuilt after each refinement only.
    HalfedgeMesh he(mesh);
    std::vector<std::uint32_t> componentOfFace = he.faceComponents();
    const std::vector<std::uint32_t> wanted = refinementLevelsPerComponent(he, rule);
    const std::uint32_t components = std::uint32_t(wanted.size());
    // Refines the flagged faces once, unless that would take the mesh past the face cap (the
    // closure adds a few faces more; the cap is a guard against exhausting memory, not a
    // count to meet exactly).
    auto refine = [&](const std::vector<std::uint8_t>& split) {
        const std::uint64_t flagged = std::uint64_t(std::count(split.begin(), split.end(), 1));
        if (flagged == 0 || r.mesh.faceCount() + 3 * flagged > rule.maxRefinedFaces) return false;
        refineFaces(r, componentOfFace, split);
        he = HalfedgeMesh(r.mesh);
        ++r.levels;
        return true;
    };
    // Each step splits the components below their face-count level whole, and the faces at
    // the vertices of every loop still too short; the loop's edges are all split, so its
    // length doubles.
    std::vector<std::uint32_t> levelOf(components, 0);
    for (std::uint32_t step = 0; step < rule.maxLevels; ++step) {
        std::vector<std::uint8_t> wholeComponent(components, 0);
        for (std::uint32_t c = 0; c < components; ++c) wholeComponent[c] = levelOf[c] < wanted[c];
        std::vector<std::uint8_t> split(r.mesh.faceCount(), 0);
        for (FaceId f = 0; f < split.size(); ++f) split[f] = wholeComponent[componentOfFace[f]];
        for (const std::vector<HalfedgeId>& loop : shortBoundaryLoops(he, rule)) {
            if (wholeComponent[componentOfFace[HalfedgeMesh::face(loop.front())]]) continue;
            ++r.loopsLengthened;
            for (HalfedgeId h : loop)
                he.forEachOutgoing(he.from(h), [&](HalfedgeId o) { split[HalfedgeMesh::face(o)] = 1; });
        }
        if (!refine(split)) break;
        for (std::uint32_t c = 0; c < components; ++c) levelOf[c] += wholeComponent[c];
    }
    for (std::uint32_t retries = 0;; ++retries) {
        ++r.attempts;
        r.tiling = selectVoronoiTiles(he, r.mesh.positions, options);
        if (r.tiling.satisfied) return r;
        // The failure does not say which component it met: retry with every face refined.
        if (retries >= rule.retryLevels || r.mesh.faceCount() > rule.maxFacesToRetry ||
            !refine(std::vector<std::uint8_t>(r.mesh.faceCount(), 1)))
            break;
    }
    r.useOriginalAsBase = true;
    return r;
}

} // namespace mrmesh

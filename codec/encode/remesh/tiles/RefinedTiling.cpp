// Eck et al. §5.1 fallback: midpoint refinement and retry, else the original mesh as base complex.
#include "codec/encode/remesh/tiles/RefinedTiling.h"

#include "mesh/HalfedgeMesh.h"

#include <algorithm>
#include <numeric>

namespace mrmesh {

namespace {

// Splits the faces whose component is flagged; components and the input face of each new face
// follow the children.
void refineComponents(RefinedTiling& r, std::vector<std::uint32_t>& componentOfFace,
                      const std::vector<std::uint8_t>& refineComponent) {
    std::vector<std::uint8_t> split(r.mesh.faceCount());
    for (FaceId f = 0; f < split.size(); ++f) split[f] = refineComponent[componentOfFace[f]];
    SubdividedMesh s = subdivideMidpoint(r.mesh, split);
    std::vector<std::uint32_t> component(s.originalFace.size());
    for (FaceId f = 0; f < s.originalFace.size(); ++f) {
        component[f] = componentOfFace[s.originalFace[f]];
        s.originalFace[f] = r.originalFace[s.originalFace[f]];
    }
    r.mesh = std::move(s.mesh);
    r.originalFace = std::move(s.originalFace);
    componentOfFace = std::move(component);
}

} // namespace

RefinedTiling tileWithRefinement(const TriangleMesh& mesh, const VoronoiOptions& options,
                                 const RefinementRule& rule) {
    RefinedTiling r;
    r.mesh = mesh;
    r.originalFace.resize(mesh.faceCount());
    std::iota(r.originalFace.begin(), r.originalFace.end(), FaceId(0));
    std::vector<std::uint32_t> componentOfFace;
    std::vector<std::uint32_t> wanted;
    {
        const HalfedgeMesh he(mesh);
        componentOfFace = he.faceComponents();
        wanted = refinementLevelsPerComponent(he, rule);
    }
    const std::uint32_t components = std::uint32_t(wanted.size());
    std::vector<std::uint64_t> facesOf(components, 0);
    for (std::uint32_t c : componentOfFace) ++facesOf[c];
    std::vector<std::uint32_t> levelOf(components, 0);
    // Refines the flagged components once, unless that would take the mesh past the face cap.
    auto refine = [&](const std::vector<std::uint8_t>& flagged) {
        std::uint64_t after = r.mesh.faceCount();
        for (std::uint32_t c = 0; c < components; ++c) after += flagged[c] ? 3 * facesOf[c] : 0;
        if (after > rule.maxRefinedFaces) return false;
        refineComponents(r, componentOfFace, flagged);
        for (std::uint32_t c = 0; c < components; ++c)
            if (flagged[c]) {
                facesOf[c] *= 4;
                ++levelOf[c];
            }
        r.levels = std::max(r.levels, *std::max_element(levelOf.begin(), levelOf.end()));
        return true;
    };
    for (;;) {
        std::vector<std::uint8_t> flagged(components, 0);
        bool any = false;
        for (std::uint32_t c = 0; c < components; ++c) {
            flagged[c] = levelOf[c] < wanted[c];
            any = any || flagged[c];
        }
        if (!any || !refine(flagged)) break;
    }
    for (std::uint32_t retries = 0;; ++retries) {
        ++r.attempts;
        HalfedgeMesh he(r.mesh);
        r.tiling = selectVoronoiTiles(he, r.mesh.positions, options);
        if (r.tiling.satisfied) return r;
        // The failure does not say which component it met: retry with every one refined.
        if (retries >= rule.retryLevels || !refine(std::vector<std::uint8_t>(components, 1))) break;
    }
    r.useOriginalAsBase = true;
    return r;
}

} // namespace mrmesh

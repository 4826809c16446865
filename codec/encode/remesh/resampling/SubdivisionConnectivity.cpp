// Recursive 4-to-1 splitting (Eck et al. §3 step 3, §7, Figure 1) with the numbering of
// spec/FORMAT.md §9, taken from the decoder's hierarchy so that encoder and decoder agree.
#include "codec/encode/remesh/resampling/SubdivisionConnectivity.h"

#include "mesh/Error.h"

#include <string>

namespace mrmesh {

namespace {

void appendLevelViews(SubdivisionConnectivity& k) {
    const int level = k.hierarchy.finestLevel();
    const decode::HierarchyLevel& fine = k.hierarchy.levels[level];
    k.faces.push_back(fine.faces);
    k.vertexCountAtLevel.push_back(fine.vertexCount);
    if (level == 0) return;
    const decode::HierarchyLevel& coarse = k.hierarchy.levels[level - 1];
    for (std::uint32_t e = 0; e < coarse.edgeCount(); ++e) {
        k.parents.push_back(coarse.edges[e]);
        k.level.push_back(std::uint8_t(level));
        k.parentEdgeSides.push_back(coarse.edgeSides[e]);
    }
}

} // namespace

SubdivisionConnectivity subdivisionConnectivity(const BaseComplex& base, int levels) {
    SubdivisionConnectivity k;
    k.baseVertexCount = std::uint32_t(base.vertexCount());
    k.parents.assign(k.baseVertexCount, {kInvalidId, kInvalidId});
    k.level.assign(k.baseVertexCount, 0);
    k.parentEdgeSides.assign(k.baseVertexCount, {kInvalidId, kInvalidId});
    format::Status s =
        decode::buildSubdivisionHierarchy(base.faces, k.baseVertexCount, 0, ~0ull, k.hierarchy);
    if (!s.ok()) throwMeshError("the base complex is not a manifold simplicial surface: " + s.message);
    appendLevelViews(k);
    for (int j = 0; j < levels; ++j) addSubdivisionLevel(k);
    return k;
}

void addSubdivisionLevel(SubdivisionConnectivity& k) {
    const int level = k.levels() + 1;
    if (level > 15)
        throwMeshError("subdivision level " + std::to_string(level) + " exceeds the face id range");
    decode::addHierarchyLevel(k.hierarchy);
    appendLevelViews(k);
}

} // namespace mrmesh

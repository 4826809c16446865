// Recursive 4-to-1 splitting (Eck et al. §3 step 3, §7, Figure 1); the numbering is
// documented in the header because the codec's format copies it.
#include "codec/encode/remesh/SubdivisionConnectivity.h"

#include "mesh/Error.h"

#include <algorithm>
#include <string>
#include <unordered_map>

namespace mrmesh {

SubdivisionConnectivity subdivisionConnectivity(const BaseComplex& base, int levels) {
    SubdivisionConnectivity k;
    k.baseVertexCount = std::uint32_t(base.vertexCount());
    k.parents.assign(k.baseVertexCount, {kInvalidId, kInvalidId});
    k.level.assign(k.baseVertexCount, 0);
    k.parentEdgeSides.assign(k.baseVertexCount, {kInvalidId, kInvalidId});
    k.faces.push_back(base.faces);
    k.vertexCountAtLevel.push_back(k.baseVertexCount);
    for (int j = 0; j < levels; ++j) addSubdivisionLevel(k);
    return k;
}

void addSubdivisionLevel(SubdivisionConnectivity& k) {
    const std::vector<Triangle>& coarse = k.faces.back();
    const int level = k.levels() + 1;
    if (level > 15)
        throwMeshError("subdivision level " + std::to_string(level) + " exceeds the face id range");
    std::unordered_map<std::uint64_t, VertexId> split;
    split.reserve(coarse.size() * 2);
    std::vector<Triangle> fine(4 * coarse.size());
    for (FaceId t = 0; t < coarse.size(); ++t) {
        VertexId mid[3];
        for (int e = 0; e < 3; ++e) {
            VertexId a = coarse[t][e], b = coarse[t][(e + 1) % 3];
            std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
            auto [it, inserted] = split.emplace(key, k.vertexCount());
            if (inserted) {
                k.parents.push_back({a, b});
                k.level.push_back(std::uint8_t(level));
                k.parentEdgeSides.push_back({3 * t + e, kInvalidId});
            } else {
                std::array<std::uint32_t, 2>& sides = k.parentEdgeSides[it->second];
                if (sides[1] != kInvalidId || k.parents[it->second][0] != b)
                    throwMeshError("edge " + std::to_string(a) + "-" + std::to_string(b) + " of level " +
                                   std::to_string(level - 1) + " is not a manifold oriented edge");
                sides[1] = 3 * t + e;
            }
            mid[e] = it->second;
        }
        const Triangle& f = coarse[t];
        fine[4 * t + 0] = {f[0], mid[0], mid[2]};
        fine[4 * t + 1] = {mid[0], f[1], mid[1]};
        fine[4 * t + 2] = {mid[2], mid[1], f[2]};
        fine[4 * t + 3] = {mid[0], mid[1], mid[2]};
    }
    k.faces.push_back(std::move(fine));
    k.vertexCountAtLevel.push_back(k.vertexCount());
}

} // namespace mrmesh

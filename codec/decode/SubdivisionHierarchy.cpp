// The numbering of spec/FORMAT.md §9; the child side table there is the `childSides` code.
#include "codec/decode/SubdivisionHierarchy.h"

#include <algorithm>
#include <string>

namespace mrmesh::decode {

namespace {

// The limits both hierarchies check before allocating anything.
format::Status checkLevels(std::size_t baseFaceCount, int levels, std::uint64_t maxFaces) {
    if (levels < 0 || levels > 15)
        return format::Status::failure(format::StatusCode::LimitExceeded,
                                       "subdivision level " + std::to_string(levels) + " is outside 0..15");
    // Face and edge ids, shifted left once for the direction bit, must fit 32 bits.
    maxFaces = std::min<std::uint64_t>(maxFaces, 1ull << 30);
    if (std::uint64_t(baseFaceCount) << (2 * levels) > maxFaces)
        return format::Status::failure(format::StatusCode::LimitExceeded,
                                       "level " + std::to_string(levels) + " has " +
                                           std::to_string(std::uint64_t(baseFaceCount) << (2 * levels)) +
                                           " faces, above the limit of " + std::to_string(maxFaces));
    return format::Status::success();
}

} // namespace

format::Status buildSubdivisionHierarchy(std::span<const Face> baseFaces, std::uint32_t baseVertexCount,
                                         int levels, std::uint64_t maxFaces, SubdivisionHierarchy& out) {
    out = {};
    if (format::Status s = checkLevels(baseFaces.size(), levels, maxFaces); !s.ok()) return s;
    format::EdgeTable edges;
    if (format::Status s = format::buildBaseEdges(baseFaces, baseVertexCount, edges); !s.ok()) return s;
    HierarchyLevel base;
    base.faces.assign(baseFaces.begin(), baseFaces.end());
    base.faceSides.assign(edges.faceSides.begin(), edges.faceSides.end());
    base.edges.assign(edges.endpoints.begin(), edges.endpoints.end());
    base.edgeSides.assign(edges.sides.begin(), edges.sides.end());
    base.vertexCount = baseVertexCount;
    out.baseVertexCount = baseVertexCount;
    out.fan.assign(baseVertexCount, 0);
    for (const Face& f : baseFaces)
        for (std::uint32_t v : f) ++out.fan[v];
    out.levels.push_back(std::move(base));
    for (int j = 0; j < levels; ++j) addHierarchyLevel(out);
    return format::Status::success();
}

void addHierarchyLevel(SubdivisionHierarchy& h) {
    const HierarchyLevel& c = h.levels.back();
    HierarchyLevel f;
    const std::uint32_t E = c.edgeCount(), F = std::uint32_t(c.faces.size());
    f.vertexCount = c.vertexCount + E;

    f.faces.resize(4 * std::size_t(F));
    f.edges.resize(2 * std::size_t(E) + 3 * std::size_t(F));
    for (std::uint32_t e = 0; e < E; ++e) {
        const std::uint32_t m = c.vertexCount + e;
        f.edges[2 * e] = {c.edges[e][0], m};
        f.edges[2 * e + 1] = {m, c.edges[e][1]};
    }
    f.faceSides.resize(12 * std::size_t(F));
    for (std::uint32_t t = 0; t < F; ++t) {
        const Face& p = c.faces[t];
        std::uint32_t n[3], near[3], far[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t s = c.faceSides[3 * t + k], e = s >> 1, against = s & 1u;
            n[k] = c.vertexCount + e;
            // The halves of a side keep its direction relative to their edges.
            near[k] = ((against ? 2 * e + 1 : 2 * e) << 1) | against;
            far[k] = ((against ? 2 * e : 2 * e + 1) << 1) | against;
        }
        const std::uint32_t inner = 2 * E + 3 * t;
        f.edges[inner + 0] = {n[0], n[1]};
        f.edges[inner + 1] = {n[1], n[2]};
        f.edges[inner + 2] = {n[2], n[0]};
        const std::uint32_t in0 = (inner + 0) << 1, in1 = (inner + 1) << 1, in2 = (inner + 2) << 1;
        f.faces[4 * t + 0] = {p[0], n[0], n[2]};
        f.faces[4 * t + 1] = {n[0], p[1], n[1]};
        f.faces[4 * t + 2] = {n[2], n[1], p[2]};
        f.faces[4 * t + 3] = {n[0], n[1], n[2]};
        const std::uint32_t childSides[12] = {near[0],  in2 | 1u, far[2],  far[0], near[1], in0 | 1u,
                                              in1 | 1u, far[1],   near[2], in0,    in1,     in2};
        for (int i = 0; i < 12; ++i) f.faceSides[12 * std::size_t(t) + i] = childSides[i];
    }
    f.edgeSides.assign(f.edges.size(), {kNone, kNone});
    for (std::uint32_t s = 0; s < f.faceSides.size(); ++s)
        f.edgeSides[f.faceSides[s] >> 1][f.faceSides[s] & 1u] = s;

    h.fan.resize(f.vertexCount);
    for (std::uint32_t e = 0; e < E; ++e) h.fan[c.vertexCount + e] = c.sidesOfEdge(e) == 2 ? 6 : 3;
    h.levels.push_back(std::move(f));
}

format::Status buildLeanHierarchy(std::span<const Face> baseFaces, std::uint32_t baseVertexCount, int levels,
                                  std::uint64_t maxFaces, LeanHierarchy& out) {
    out = {};
    if (format::Status s = checkLevels(baseFaces.size(), levels, maxFaces); !s.ok()) return s;
    format::EdgeTable edges;
    if (format::Status s = format::buildBaseEdges(baseFaces, baseVertexCount, edges); !s.ok()) return s;
    LeanLevel base;
    base.edges.assign(edges.endpoints.begin(), edges.endpoints.end());
    base.faceSides.assign(edges.faceSides.begin(), edges.faceSides.end());
    base.vertexCount = baseVertexCount;
    out.baseBoundary.resize(edges.sides.size());
    for (std::size_t e = 0; e < edges.sides.size(); ++e) out.baseBoundary[e] = edges.sides[e][1] == kNone;
    out.baseFan.assign(baseVertexCount, 0);
    for (const Face& f : baseFaces)
        for (std::uint32_t v : f) ++out.baseFan[v];
    // V_{j+1} = V_j + E_j and E_{j+1} = 2E_j + 3F_j; the checked face limit keeps them in 32 bits.
    std::uint64_t V = baseVertexCount, E = edges.endpoints.size(), F = baseFaces.size();
    for (int j = 0; j <= levels; ++j) {
        out.vertexCounts.push_back(std::uint32_t(V));
        if (E >> 32) break;
        out.edgeCounts.push_back(std::uint32_t(E));
        V += E;
        E = 2 * E + 3 * F;
        F *= 4;
    }
    out.levels.push_back(std::move(base));
    return format::Status::success();
}

void refineLeanLevel(LeanHierarchy& h) {
    h.levels.emplace_back();
    const LeanLevel& c = h.levels[h.levels.size() - 2];
    LeanLevel& f = h.levels.back();
    const std::uint32_t V = c.vertexCount, E = std::uint32_t(c.edges.size()), F = c.faceCount();
    f.vertexCount = V + E;
    f.edges.resize(2 * std::size_t(E) + 3 * std::size_t(F));
    for (std::uint32_t e = 0; e < E; ++e) {
        f.edges[2 * e] = {c.edges[e][0], V + e};
        f.edges[2 * e + 1] = {V + e, c.edges[e][1]};
    }
    f.faceSides.resize(12 * std::size_t(F));
    Edge* inner = f.edges.data() + 2 * std::size_t(E);
    std::uint32_t* sides = f.faceSides.data();
    // The same child side table as addHierarchyLevel (spec §9).
    for (std::uint32_t t = 0; t < F; ++t, inner += 3, sides += 12) {
        std::uint32_t n[3], near[3], far[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t s = c.faceSides[3 * t + k], e = s >> 1, against = s & 1u;
            n[k] = V + e;
            near[k] = ((2 * e + against) << 1) | against;
            far[k] = ((2 * e + 1 - against) << 1) | against;
        }
        inner[0] = {n[0], n[1]};
        inner[1] = {n[1], n[2]};
        inner[2] = {n[2], n[0]};
        const std::uint32_t in0 = (2 * E + 3 * t) << 1, in1 = in0 + 2, in2 = in0 + 4;
        const std::uint32_t childSides[12] = {near[0],  in2 | 1u, far[2],  far[0], near[1], in0 | 1u,
                                              in1 | 1u, far[1],   near[2], in0,    in1,     in2};
        for (int i = 0; i < 12; ++i) sides[i] = childSides[i];
    }
}

} // namespace mrmesh::decode

// First-met edge numbering of K⁰ (spec §9) and the edge rules of §5.
#include "format/BaseEdges.h"

#include <algorithm>
#include <string>

namespace mrmesh::format {

Status buildBaseEdges(std::span<const std::array<std::uint32_t, 3>> faces, std::uint32_t vertexCount,
                      EdgeTable& out) {
    out = {};
    const std::size_t sideCount = 3 * faces.size();
    // Sort the sides by undirected key rather than hashing: deterministic, O(n log n), and
    // no allocation proportional to anything but the (already bounded) face count.
    Vector<std::uint64_t> keyed(sideCount);
    Vector<char> used(vertexCount, 0);
    for (std::size_t t = 0; t < faces.size(); ++t) {
        const auto& f = faces[t];
        for (int k = 0; k < 3; ++k) {
            if (f[k] >= vertexCount)
                return Status::failure(StatusCode::Invalid, "base face " + std::to_string(t) +
                                                                " names vertex " + std::to_string(f[k]) +
                                                                " of " + std::to_string(vertexCount));
            used[f[k]] = 1;
        }
        if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
            return Status::failure(StatusCode::Invalid,
                                   "base face " + std::to_string(t) + " repeats a corner");
    }
    for (std::uint32_t v = 0; v < vertexCount; ++v)
        if (!used[v])
            return Status::failure(StatusCode::Invalid,
                                   "base vertex " + std::to_string(v) + " is on no face");

    auto keyOf = [&](std::size_t side) {
        std::uint32_t a = faces[side / 3][side % 3], b = faces[side / 3][(side % 3 + 1) % 3];
        return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    };
    Vector<std::uint32_t> order(sideCount);
    for (std::size_t s = 0; s < sideCount; ++s) order[s] = std::uint32_t(s);
    std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
        std::uint64_t kx = keyOf(x), ky = keyOf(y);
        return kx != ky ? kx < ky : x < y; // within a key, the first-met side comes first
    });
    // Groups of equal keys; the group's first side (lowest 3t + k) is where it is first met.
    Vector<std::uint32_t> groupOfSide(sideCount), firstSideOfGroup;
    for (std::size_t i = 0; i < sideCount;) {
        std::size_t j = i;
        while (j < sideCount && keyOf(order[j]) == keyOf(order[i])) ++j;
        if (j - i > 2)
            return Status::failure(StatusCode::Invalid,
                                   "a base edge has " + std::to_string(j - i) + " faces");
        if (j - i == 2) {
            std::uint32_t s0 = order[i], s1 = order[i + 1];
            if (faces[s0 / 3][s0 % 3] == faces[s1 / 3][s1 % 3])
                return Status::failure(StatusCode::Invalid,
                                       "two base faces traverse an edge in the same direction");
        }
        for (std::size_t q = i; q < j; ++q) groupOfSide[order[q]] = std::uint32_t(firstSideOfGroup.size());
        firstSideOfGroup.push_back(order[i]);
        i = j;
    }
    // Number the groups by their first side: edges in first-met order.
    Vector<std::uint32_t> edgeOfGroup(firstSideOfGroup.size(), kNoFace);
    out.faceSides.resize(sideCount);
    for (std::size_t s = 0; s < sideCount; ++s) {
        std::uint32_t g = groupOfSide[s];
        if (edgeOfGroup[g] == kNoFace) {
            edgeOfGroup[g] = std::uint32_t(out.endpoints.size());
            out.endpoints.push_back({faces[s / 3][s % 3], faces[s / 3][(s % 3 + 1) % 3]});
            out.sides.push_back({std::uint32_t(s), kNoFace});
            out.faceSides[s] = edgeOfGroup[g] << 1;
        } else {
            std::uint32_t e = edgeOfGroup[g];
            out.sides[e][1] = std::uint32_t(s);
            out.faceSides[s] = (e << 1) | 1u;
        }
    }
    return Status::success();
}

std::vector<std::uint64_t> edgeCountsPerLevel(std::uint64_t baseEdges, std::uint64_t baseFaces, int levels) {
    std::vector<std::uint64_t> e;
    std::uint64_t edges = baseEdges, faces = baseFaces;
    for (int j = 0; j < levels; ++j) {
        e.push_back(edges);
        edges = 2 * edges + 3 * faces;
        faces *= 4;
    }
    return e;
}

std::uint32_t countBaseComponents(const BaseComplexChunk& base) {
    std::vector<std::uint32_t> parent(base.positions.size());
    for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
    auto find = [&](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& f : base.faces)
        for (int k = 0; k < 2; ++k) {
            const std::uint32_t a = find(f[k]), b = find(f[k + 1]);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    std::uint32_t n = 0;
    for (std::uint32_t v = 0; v < parent.size(); ++v) n += find(v) == v;
    return n;
}

} // namespace mrmesh::format

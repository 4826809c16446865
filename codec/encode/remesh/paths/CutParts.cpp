// Connected parts of a triangulation with some edges removed.
#include "codec/encode/remesh/paths/CutParts.h"

#include <algorithm>

namespace mrmesh {

namespace {

// Flood fill in face order; forEachJoined(f, visit) calls visit(g) for the faces joined to f.
template <class ForEachJoined> FaceParts floodParts(std::size_t faceCount, ForEachJoined&& forEachJoined) {
    FaceParts out;
    out.partOfFace.assign(faceCount, kInvalidId);
    std::vector<FaceId> stack;
    for (FaceId seed = 0; seed < faceCount; ++seed) {
        if (out.partOfFace[seed] != kInvalidId) continue;
        out.partOfFace[seed] = out.count;
        stack.push_back(seed);
        while (!stack.empty()) {
            const FaceId f = stack.back();
            stack.pop_back();
            forEachJoined(f, [&](FaceId g) {
                if (out.partOfFace[g] == kInvalidId) {
                    out.partOfFace[g] = out.count;
                    stack.push_back(g);
                }
            });
        }
        ++out.count;
    }
    return out;
}

} // namespace

FaceParts facePartsApartFrom(const std::vector<Triangle>& triangles,
                             const std::unordered_set<std::uint64_t>& cut) {
    // Sides sorted by edge: the faces of one edge are adjacent in the order.
    std::vector<std::pair<std::uint64_t, FaceId>> sides;
    sides.reserve(3 * triangles.size());
    for (FaceId f = 0; f < triangles.size(); ++f)
        for (int k = 0; k < 3; ++k)
            sides.push_back({undirectedEdgeKey(triangles[f][k], triangles[f][(k + 1) % 3]), f});
    std::sort(sides.begin(), sides.end());
    // Per face, its neighbours across uncut edges, in compressed rows.
    std::vector<std::uint32_t> degree(triangles.size() + 1, 0);
    std::vector<std::pair<FaceId, FaceId>> links;
    for (std::size_t i = 0; i < sides.size();) {
        std::size_t j = i + 1;
        while (j < sides.size() && sides[j].first == sides[i].first) ++j;
        if (!cut.count(sides[i].first))
            for (std::size_t a = i; a < j; ++a)
                for (std::size_t b = i; b < j; ++b)
                    if (a != b) links.push_back({sides[a].second, sides[b].second});
        i = j;
    }
    for (const auto& [f, g] : links) ++degree[f + 1];
    for (std::size_t f = 0; f < triangles.size(); ++f) degree[f + 1] += degree[f];
    std::vector<FaceId> neighbour(links.size());
    std::vector<std::uint32_t> fill(degree.begin(), degree.end() - 1);
    for (const auto& [f, g] : links) neighbour[fill[f]++] = g;

    return floodParts(triangles.size(), [&](FaceId f, auto&& visit) {
        for (std::uint32_t k = degree[f]; k < degree[f + 1]; ++k) visit(neighbour[k]);
    });
}

FaceParts facePartsApartFrom(const HalfedgeMesh& mesh, const std::unordered_set<std::uint64_t>& cut) {
    return floodParts(mesh.faceCount(), [&](FaceId f, auto&& visit) {
        for (int k = 0; k < 3; ++k) {
            const HalfedgeId h = HalfedgeMesh::faceHalfedge(f, k), o = mesh.opposite(h);
            if (o != kInvalidId && !cut.count(undirectedEdgeKey(mesh.from(h), mesh.to(h))))
                visit(HalfedgeMesh::face(o));
        }
    });
}

} // namespace mrmesh

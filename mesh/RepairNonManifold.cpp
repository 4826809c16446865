#include "mesh/RepairNonManifold.h"

#include "mesh/DescribeVertex.h"
#include "mesh/UnionFind.h"

#include <algorithm>
#include <utility>

namespace mrmesh {

namespace {

struct NonManifoldEdge {
    std::uint32_t edge;
    std::uint32_t kept[2]; // half-edges that stay on the edge
};

// The corners at the two ends of half-edge h, ordered (from, to).
inline std::uint32_t cornerFrom(std::uint32_t h) {
    return h;
}
inline std::uint32_t cornerTo(std::uint32_t h) {
    return h / 3 * 3 + (h % 3 + 1) % 3;
}

// Corners at the same vertex belong to one fan when their faces share an edge at that
// vertex that has exactly two uncut half-edges.
UnionFind fansOf(const std::vector<Triangle>& t, const EdgeIncidence& edges, const std::vector<char>& cut) {
    UnionFind fans(t.size() * 3);
    for (std::size_t e = 0; e < edges.edgeCount(); ++e) {
        std::uint32_t pair[2], found = 0;
        for (std::uint32_t h : edges.halfEdges(e)) {
            if (cut[h]) continue;
            if (found == 2) {
                found = 3;
                break;
            }
            pair[found++] = h;
        }
        if (found != 2) continue;
        const std::uint32_t a = pair[0], b = pair[1];
        if (halfEdgeFrom(t, a) == halfEdgeFrom(t, b)) {
            fans.unite(cornerFrom(a), cornerFrom(b));
            fans.unite(cornerTo(a), cornerTo(b));
        } else {
            fans.unite(cornerFrom(a), cornerTo(b));
            fans.unite(cornerTo(a), cornerFrom(b));
        }
    }
    return fans;
}

// Cuts every detached face that would still share the edge, after the split, with two or more
// other faces: their corners ended up in the same fans as the others' at both endpoints.
// Returns the number of faces isolated.
std::uint64_t isolateInseparable(const std::vector<Triangle>& t, const EdgeIncidence& edges,
                                 const std::vector<NonManifoldEdge>& nonManifold, UnionFind& fans,
                                 std::vector<char>& cut, std::vector<char>& isolated) {
    std::uint64_t count = 0;
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>> ends;
    for (const NonManifoldEdge& nm : nonManifold) {
        ends.clear();
        for (std::uint32_t h : edges.halfEdges(nm.edge)) {
            std::uint32_t a = fans.find(cornerFrom(h)), b = fans.find(cornerTo(h));
            if (halfEdgeFrom(t, h) > halfEdgeTo(t, h)) std::swap(a, b);
            ends.push_back({{a, b}, h});
        }
        std::sort(ends.begin(), ends.end());
        for (std::size_t i = 0; i < ends.size();) {
            std::size_t j = i;
            while (j < ends.size() && ends[j].first == ends[i].first) ++j;
            if (j - i > 2)
                for (std::size_t k = i; k < j; ++k) {
                    const std::uint32_t f = ends[k].second / 3;
                    if (!cut[ends[k].second] || isolated[f]) continue;
                    isolated[f] = 1;
                    cut[3 * f] = cut[3 * f + 1] = cut[3 * f + 2] = 1;
                    ++count;
                }
            i = j;
        }
    }
    return count;
}

} // namespace

NonManifoldRepair repairNonManifold(TriangleMesh& mesh, const EdgeIncidence& edges,
                                    std::vector<VertexId>& inputId, bool repair) {
    NonManifoldRepair result;
    std::vector<Triangle>& t = mesh.triangles;
    std::vector<char> cut(t.size() * 3, 0);
    std::vector<NonManifoldEdge> nonManifold;
    for (std::uint32_t e = 0; e < edges.edgeCount(); ++e) {
        auto hs = edges.halfEdges(e);
        if (hs.size() <= 2) continue;
        std::uint32_t partner = hs[1];
        for (std::uint32_t h : hs.subspan(1))
            if (halfEdgeFrom(t, h) != halfEdgeFrom(t, hs[0])) {
                partner = h;
                break;
            }
        for (std::uint32_t h : hs) cut[h] = h != hs[0] && h != partner;
        nonManifold.push_back({e, {hs[0], partner}});
        result.detachedFaces += hs.size() - 2;
        if (result.firstProblem.empty()) {
            const VertexId a = halfEdgeFrom(t, hs[0]), b = halfEdgeTo(t, hs[0]);
            result.firstProblem = "non-manifold edge (" + std::to_string(hs.size()) + " faces) between " +
                                  describeVertex(inputId[a], mesh.positions[a]) + " and " +
                                  describeVertex(inputId[b], mesh.positions[b]);
        }
    }
    result.nonManifoldEdges = nonManifold.size();

    UnionFind fans = fansOf(t, edges, cut);
    if (repair && !nonManifold.empty()) {
        std::vector<char> isolated(t.size(), 0);
        // Isolating only ever splits fans, so no new coincidence can appear; the loop ends
        // after one or two rounds.
        while (std::uint64_t n = isolateInseparable(t, edges, nonManifold, fans, cut, isolated)) {
            result.isolatedFaces += n;
            fans = fansOf(t, edges, cut);
        }
    }

    // Corners in face order: the first fan met at a vertex is the one with the lowest face.
    const std::size_t vertexCount = mesh.positions.size();
    std::vector<VertexId> fanVertex(t.size() * 3, kInvalidId);
    std::vector<char> used(vertexCount, 0), split(vertexCount, 0);
    std::vector<VertexId> firstSplit; // vertices with several fans, in order of discovery
    for (std::uint32_t c = 0; c < t.size() * 3; ++c) {
        const std::uint32_t root = fans.find(c);
        if (fanVertex[root] != kInvalidId) continue;
        const VertexId v = t[c / 3][c % 3];
        if (!used[v]) {
            used[v] = 1;
            fanVertex[root] = v;
            continue;
        }
        if (!split[v]) {
            split[v] = 1;
            ++result.nonManifoldVertices;
            firstSplit.push_back(v);
        }
        ++result.addedVertices;
        if (repair) {
            fanVertex[root] = VertexId(mesh.positions.size());
            mesh.positions.push_back(mesh.positions[v]);
            inputId.push_back(inputId[v]);
        } else {
            fanVertex[root] = v;
        }
    }
    if (result.firstProblem.empty() && !firstSplit.empty()) {
        const VertexId v = *std::min_element(firstSplit.begin(), firstSplit.end());
        result.firstProblem = "non-manifold " + describeVertex(inputId[v], mesh.positions[v]) +
                              " (faces around it form several fans)";
    }
    if (!repair) {
        result.detachedFaces = result.addedVertices = 0;
        return result;
    }
    for (std::uint32_t c = 0; c < t.size() * 3; ++c) t[c / 3][c % 3] = fanVertex[fans.find(c)];
    return result;
}

} // namespace mrmesh

// Exact midpoint 4-to-1 subdivision (Eck et al. Figure 1) for coarse inputs of the §5.1 tiling.
#include "codec/encode/remesh/tiles/MidpointSubdivision.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrmesh {

SubdividedMesh subdivideMidpoint(const TriangleMesh& mesh) {
    return subdivideMidpoint(mesh, std::vector<std::uint8_t>(mesh.triangles.size(), 1));
}

SubdividedMesh subdivideMidpoint(const TriangleMesh& mesh, const std::vector<std::uint8_t>& splitFace) {
    const std::size_t nf = mesh.triangles.size();
    if (splitFace.size() != nf) throw std::invalid_argument("subdivideMidpoint: one split flag per face");
    SubdividedMesh out;
    out.mesh.positions = mesh.positions;
    // Undirected edges sorted by their vertex pair, then numbered in order of first use, so the
    // new vertex ids depend on the face order only.
    std::vector<std::pair<std::pair<VertexId, VertexId>, std::uint32_t>> edges;
    edges.reserve(3 * nf);
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            VertexId a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
            edges.push_back({std::minmax(a, b), std::uint32_t(3 * f + k)});
        }
    std::sort(edges.begin(), edges.end());
    constexpr std::uint32_t kNoUse = ~std::uint32_t(0);
    std::vector<std::uint32_t> firstUseOf(3 * nf, kNoUse);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        std::uint32_t firstUse = edges[i].second;
        bool split = false, kept = false;
        for (; j < edges.size() && edges[j].first == edges[i].first; ++j) {
            firstUse = std::min(firstUse, edges[j].second);
            (splitFace[edges[j].second / 3] ? split : kept) = true;
        }
        if (split && kept)
            throw std::invalid_argument("subdivideMidpoint: a split face shares edge " +
                                        std::to_string(edges[i].first.first) + "-" +
                                        std::to_string(edges[i].first.second) + " with a kept face");
        if (split)
            for (std::size_t k = i; k < j; ++k) firstUseOf[edges[k].second] = firstUse;
        i = j;
    }
    std::vector<VertexId> midpointOfFirstUse(3 * nf, kInvalidId);
    for (std::uint32_t use = 0; use < 3 * nf; ++use) {
        const std::uint32_t first = firstUseOf[use];
        if (first == kNoUse || midpointOfFirstUse[first] != kInvalidId) continue;
        midpointOfFirstUse[first] = VertexId(out.mesh.positions.size());
        const Triangle& t = mesh.triangles[use / 3];
        const Vec3& a = mesh.positions[t[use % 3]];
        const Vec3& b = mesh.positions[t[(use % 3 + 1) % 3]];
        out.mesh.positions.push_back((a + b) * 0.5);
    }
    out.mesh.triangles.reserve(4 * nf);
    out.originalFace.reserve(4 * nf);
    for (std::size_t f = 0; f < nf; ++f) {
        const Triangle& t = mesh.triangles[f];
        if (!splitFace[f]) {
            out.mesh.triangles.push_back(t);
            out.originalFace.push_back(FaceId(f));
            continue;
        }
        VertexId m01 = midpointOfFirstUse[firstUseOf[3 * f]], m12 = midpointOfFirstUse[firstUseOf[3 * f + 1]],
                 m20 = midpointOfFirstUse[firstUseOf[3 * f + 2]];
        out.mesh.triangles.push_back({t[0], m01, m20});
        out.mesh.triangles.push_back({t[1], m12, m01});
        out.mesh.triangles.push_back({t[2], m20, m12});
        out.mesh.triangles.push_back({m01, m12, m20});
        for (int k = 0; k < 4; ++k) out.originalFace.push_back(FaceId(f));
    }
    return out;
}

std::vector<std::size_t> boundaryLoopLengths(const TriangleMesh& mesh) {
    // Boundary edges are the undirected edges used once; their connected components through
    // shared vertices are the loops (two loops pinched at a vertex count as one: a lower bound
    // on refinement, never more than needed).
    std::vector<std::pair<VertexId, VertexId>> edges;
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) edges.push_back(std::minmax(t[k], t[(k + 1) % 3]));
    std::sort(edges.begin(), edges.end());
    std::vector<std::pair<VertexId, VertexId>> boundary;
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        if (j - i == 1) boundary.push_back(edges[i]);
        i = j;
    }
    std::vector<VertexId> parent(mesh.positions.size());
    for (VertexId v = 0; v < parent.size(); ++v) parent[v] = v;
    auto root = [&](VertexId v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& [a, b] : boundary) {
        VertexId ra = root(a), rb = root(b);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
    std::vector<std::size_t> edgesAt(mesh.positions.size(), 0);
    for (const auto& e : boundary) ++edgesAt[root(e.first)];
    std::vector<std::size_t> lengths;
    for (std::size_t n : edgesAt)
        if (n > 0) lengths.push_back(n);
    std::sort(lengths.begin(), lengths.end());
    return lengths;
}

std::uint32_t minimumTilesForTopology(std::int64_t genus, std::uint64_t boundaryLoops) {
    // Each loop needs three boundary tiles of its own (a tile on two loops would share two cuts
    // with the outside tile); a genus-0 surface with boundary needs no more: a disk is one base
    // triangle, an annulus the six triangles between two triangular loops.
    const std::uint32_t boundaryTiles = 3 * std::uint32_t(boundaryLoops);
    if (genus <= 0) return boundaryLoops == 0 ? 4 : boundaryTiles;
    const auto closed = std::uint32_t(std::ceil((7.0 + std::sqrt(1.0 + 48.0 * double(genus))) / 2.0));
    return closed + boundaryTiles;
}

std::vector<std::uint32_t> refinementLevelsPerComponent(const HalfedgeMesh& he, const RefinementRule& rule) {
    const std::uint32_t nc = he.componentCount();
    const std::vector<std::uint32_t>& componentOf = he.faceComponents();
    std::vector<std::uint64_t> faces(nc, 0), vertices(nc, 0), boundaryHalfedges(nc, 0), loops(nc, 0);
    for (FaceId f = 0; f < he.faceCount(); ++f) ++faces[componentOf[f]];
    for (VertexId v = 0; v < he.vertexCount(); ++v)
        if (!he.isIsolated(v)) ++vertices[componentOf[HalfedgeMesh::face(he.vertexHalfedge(v))]];
    std::vector<std::uint32_t> levels(nc, 0);
    auto atLeast = [&](std::uint32_t c, std::uint32_t l) { levels[c] = std::max(levels[c], l); };
    for (const std::vector<HalfedgeId>& loop : he.boundaryLoops()) {
        const std::uint32_t c = componentOf[HalfedgeMesh::face(loop.front())];
        ++loops[c];
        boundaryHalfedges[c] += loop.size();
        // Every level doubles each loop's edge count.
        std::uint32_t l = 0;
        for (std::size_t e = loop.size(); e < rule.minLoopEdges && l < rule.maxLevels; e *= 2) ++l;
        atLeast(c, l);
    }
    for (std::uint32_t c = 0; c < nc; ++c) {
        const std::uint64_t edges = (3 * faces[c] + boundaryHalfedges[c]) / 2;
        const std::int64_t chi = std::int64_t(vertices[c]) - std::int64_t(edges) + std::int64_t(faces[c]);
        const std::int64_t genus = (2 - chi - std::int64_t(loops[c])) / 2;
        const std::uint64_t need =
            std::uint64_t(rule.facesPerTile) * minimumTilesForTopology(genus, loops[c]);
        std::uint64_t n = faces[c];
        std::uint32_t l = 0;
        for (; n < need && l < rule.maxLevels; n *= 4) ++l;
        atLeast(c, l);
    }
    return levels;
}

std::uint32_t refinementLevelsForTiling(const TriangleMesh& mesh, const RefinementRule& rule) {
    const std::vector<std::uint32_t> levels = refinementLevelsPerComponent(HalfedgeMesh(mesh), rule);
    return levels.empty() ? 0 : *std::max_element(levels.begin(), levels.end());
}

} // namespace mrmesh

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
    // Undirected edges sorted by their vertex pair; the uses (3f + k) of one edge are adjacent.
    std::vector<std::pair<std::pair<VertexId, VertexId>, std::uint32_t>> uses;
    uses.reserve(3 * nf);
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            VertexId a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
            uses.push_back({std::minmax(a, b), std::uint32_t(3 * f + k)});
        }
    std::sort(uses.begin(), uses.end());
    std::vector<std::uint32_t> edgeOfUse(3 * nf), firstOfEdge; // firstOfEdge: index into uses
    for (std::size_t i = 0; i < uses.size(); ++i) {
        if (i == 0 || uses[i].first != uses[i - 1].first) firstOfEdge.push_back(std::uint32_t(i));
        edgeOfUse[uses[i].second] = std::uint32_t(firstOfEdge.size() - 1);
    }
    firstOfEdge.push_back(std::uint32_t(uses.size()));
    // Closure: a face with two or three split edges is split 4-to-1 as well, until none is
    // left; the faces with one split edge are then bisected, so no T-junction remains.
    std::vector<std::uint8_t> red(splitFace), edgeSplit(firstOfEdge.size() - 1, 0);
    std::vector<FaceId> work;
    auto splitEdgesOf = [&](FaceId f) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t e = edgeOfUse[3 * f + k];
            if (edgeSplit[e]) continue;
            edgeSplit[e] = 1;
            for (std::uint32_t i = firstOfEdge[e]; i < firstOfEdge[e + 1]; ++i)
                work.push_back(uses[i].second / 3);
        }
    };
    for (FaceId f = 0; f < nf; ++f)
        if (red[f]) splitEdgesOf(f);
    while (!work.empty()) {
        const FaceId f = work.back();
        work.pop_back();
        if (red[f]) continue;
        int split = 0;
        for (int k = 0; k < 3; ++k) split += edgeSplit[edgeOfUse[3 * f + k]];
        if (split >= 2) {
            red[f] = 1;
            splitEdgesOf(f);
        }
    }
    // Midpoints numbered in order of first use by the faces, so ids depend on face order only.
    std::vector<VertexId> midpointOfEdge(edgeSplit.size(), kInvalidId);
    for (std::uint32_t use = 0; use < 3 * nf; ++use) {
        const std::uint32_t e = edgeOfUse[use];
        if (!edgeSplit[e] || midpointOfEdge[e] != kInvalidId) continue;
        midpointOfEdge[e] = VertexId(out.mesh.positions.size());
        const Triangle& t = mesh.triangles[use / 3];
        const Vec3& a = mesh.positions[t[use % 3]];
        const Vec3& b = mesh.positions[t[(use % 3 + 1) % 3]];
        out.mesh.positions.push_back((a + b) * 0.5);
    }
    out.mesh.triangles.reserve(nf + 3 * std::size_t(std::count(red.begin(), red.end(), 1)));
    for (std::size_t f = 0; f < nf; ++f) {
        const Triangle& t = mesh.triangles[f];
        const VertexId m[3] = {midpointOfEdge[edgeOfUse[3 * f]], midpointOfEdge[edgeOfUse[3 * f + 1]],
                               midpointOfEdge[edgeOfUse[3 * f + 2]]};
        const std::size_t before = out.mesh.triangles.size();
        if (red[f]) {
            ++out.facesSplit;
            out.mesh.triangles.push_back({t[0], m[0], m[2]});
            out.mesh.triangles.push_back({t[1], m[1], m[0]});
            out.mesh.triangles.push_back({t[2], m[2], m[1]});
            out.mesh.triangles.push_back({m[0], m[1], m[2]});
        } else if (const int k = m[0] != kInvalidId   ? 0
                                 : m[1] != kInvalidId ? 1
                                 : m[2] != kInvalidId ? 2
                                                      : -1;
                   k >= 0) {
            // Edge k runs from corner k to corner k + 1: both halves see the opposite corner.
            ++out.facesBisected;
            out.mesh.triangles.push_back({t[k], m[k], t[(k + 2) % 3]});
            out.mesh.triangles.push_back({m[k], t[(k + 1) % 3], t[(k + 2) % 3]});
        } else {
            out.mesh.triangles.push_back(t);
        }
        out.originalFace.insert(out.originalFace.end(), out.mesh.triangles.size() - before, FaceId(f));
    }
    return out;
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

namespace {

std::uint32_t levelsToLengthen(std::size_t loopEdges, const RefinementRule& rule) {
    // Every level doubles the loop's edge count.
    std::uint32_t l = 0;
    for (std::size_t e = loopEdges; e < rule.minLoopEdges && l < rule.maxLevels; e *= 2) ++l;
    return l;
}

} // namespace

std::vector<std::uint32_t> refinementLevelsPerComponent(const HalfedgeMesh& he, const RefinementRule& rule) {
    const std::uint32_t nc = he.componentCount();
    const std::vector<std::uint32_t>& componentOf = he.faceComponents();
    std::vector<std::uint64_t> faces(nc, 0), vertices(nc, 0), boundaryHalfedges(nc, 0), loops(nc, 0);
    for (FaceId f = 0; f < he.faceCount(); ++f) ++faces[componentOf[f]];
    for (VertexId v = 0; v < he.vertexCount(); ++v)
        if (!he.isIsolated(v)) ++vertices[componentOf[HalfedgeMesh::face(he.vertexHalfedge(v))]];
    for (const std::vector<HalfedgeId>& loop : he.boundaryLoops()) {
        const std::uint32_t c = componentOf[HalfedgeMesh::face(loop.front())];
        ++loops[c];
        boundaryHalfedges[c] += loop.size();
    }
    std::vector<std::uint32_t> levels(nc, 0);
    for (std::uint32_t c = 0; c < nc; ++c) {
        const std::uint64_t edges = (3 * faces[c] + boundaryHalfedges[c]) / 2;
        const std::int64_t chi = std::int64_t(vertices[c]) - std::int64_t(edges) + std::int64_t(faces[c]);
        const std::int64_t genus = (2 - chi - std::int64_t(loops[c])) / 2;
        const std::uint64_t need =
            std::uint64_t(rule.facesPerTile) * minimumTilesForTopology(genus, loops[c]);
        std::uint64_t n = faces[c];
        for (; n < need && levels[c] < rule.maxLevels; n *= 4) ++levels[c];
    }
    return levels;
}

std::vector<std::vector<HalfedgeId>> shortBoundaryLoops(const HalfedgeMesh& he, const RefinementRule& rule) {
    std::vector<std::vector<HalfedgeId>> out;
    for (std::vector<HalfedgeId>& loop : he.boundaryLoops())
        if (levelsToLengthen(loop.size(), rule) > 0) out.push_back(std::move(loop));
    return out;
}

std::uint32_t refinementLevelsForTiling(const TriangleMesh& mesh, const RefinementRule& rule) {
    const HalfedgeMesh he(mesh);
    std::uint32_t levels = 0;
    for (std::uint32_t l : refinementLevelsPerComponent(he, rule)) levels = std::max(levels, l);
    for (const std::vector<HalfedgeId>& loop : he.boundaryLoops())
        levels = std::max(levels, levelsToLengthen(loop.size(), rule));
    return levels;
}

} // namespace mrmesh

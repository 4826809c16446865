// Eck et al. §5.1: conditions (1)-(3) for Voronoi-like tiles, with the fictitious outside tile
// for boundaries, the short-cut rule, and the extra conditions of a simplicial dual (header).
#include "codec/encode/remesh/tiles/TileConditions.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace mrmesh {

namespace {

std::uint32_t tileAcross(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace,
                         HalfedgeId h) {
    HalfedgeId o = mesh.opposite(h);
    return o == kInvalidId ? kOutsideTile : tileOfFace[HalfedgeMesh::face(o)];
}

bool isTileBoundary(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace, HalfedgeId h) {
    return tileAcross(mesh, tileOfFace, h) != tileOfFace[HalfedgeMesh::face(h)];
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t x) {
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

} // namespace

void tileFansAroundVertex(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace, VertexId v,
                          std::vector<std::uint32_t>& fans) {
    fans.clear();
    std::vector<std::uint32_t> seq;
    mesh.forEachOutgoing(v, [&](HalfedgeId h) { seq.push_back(tileOfFace[HalfedgeMesh::face(h)]); });
    if (seq.empty()) return;
    if (mesh.isBoundaryVertex(v)) seq.push_back(kOutsideTile);
    const std::size_t n = seq.size();
    std::size_t start = n;
    for (std::size_t i = 0; i < n; ++i)
        if (seq[i] != seq[(i + n - 1) % n]) {
            start = i;
            break;
        }
    if (start == n) {
        fans.push_back(seq[0]);
        return;
    }
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t i = (start + k) % n;
        if (seq[i] != seq[(i + n - 1) % n]) fans.push_back(seq[i]);
    }
}

TileTopology analyzeTileTopology(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace,
                                 std::uint32_t tileCount) {
    TileTopology r;
    r.vertices.assign(tileCount, 0);
    r.edges.assign(tileCount, 0);
    r.faces.assign(tileCount, 0);
    r.parts.assign(tileCount, 0);
    r.pinchVertex.assign(tileCount, kInvalidId);
    r.tilesAtVertex.assign(mesh.vertexCount(), 0);

    const std::uint32_t nf = mesh.faceCount();
    std::vector<std::uint32_t> parent(nf);
    std::iota(parent.begin(), parent.end(), 0u);
    for (FaceId f = 0; f < nf; ++f) {
        const std::uint32_t t = tileOfFace[f];
        ++r.faces[t];
        for (int k = 0; k < 3; ++k) {
            HalfedgeId h = HalfedgeMesh::faceHalfedge(f, k), o = mesh.opposite(h);
            if (o == kInvalidId || tileOfFace[HalfedgeMesh::face(o)] != t) {
                ++r.edges[t];
            } else if (h < o) {
                ++r.edges[t];
                std::uint32_t a = findRoot(parent, f), b = findRoot(parent, HalfedgeMesh::face(o));
                if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
        }
    }
    for (FaceId f = 0; f < nf; ++f)
        if (findRoot(parent, f) == f) ++r.parts[tileOfFace[f]];

    std::vector<std::uint32_t> fans, distinct;
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
        if (mesh.isIsolated(v)) continue;
        tileFansAroundVertex(mesh, tileOfFace, v, fans);
        distinct = fans;
        std::sort(distinct.begin(), distinct.end());
        distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
        r.tilesAtVertex[v] = std::uint8_t(std::min<std::size_t>(distinct.size(), 255));
        if (distinct.size() != fans.size())
            for (std::uint32_t t : distinct)
                if (t != kOutsideTile && std::count(fans.begin(), fans.end(), t) > 1 &&
                    r.pinchVertex[t] == kInvalidId)
                    r.pinchVertex[t] = v;
        for (std::uint32_t t : distinct)
            if (t != kOutsideTile) ++r.vertices[t];
    }
    return r;
}

CutStructure buildCutStructure(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                               const std::vector<std::uint32_t>& tileOfFace, std::uint32_t tileCount,
                               const TileTopology& topology) {
    CutStructure cs;
    cs.tileCuts.resize(tileCount);
    cs.tileCorners.resize(tileCount);
    const std::uint32_t nh = mesh.halfedgeCount();
    auto isCorner = [&](VertexId v) { return topology.tilesAtVertex[v] >= 3; };

    struct Segment {
        std::uint32_t tile, neighbor;
        std::vector<HalfedgeId> halfedges;
    };
    std::vector<std::vector<Segment>> segments(tileCount);
    std::vector<bool> visited(nh, false);
    std::vector<HalfedgeId> loop;
    for (HalfedgeId h0 = 0; h0 < nh; ++h0) {
        if (visited[h0] || !isTileBoundary(mesh, tileOfFace, h0)) continue;
        const std::uint32_t t = tileOfFace[HalfedgeMesh::face(h0)];
        loop.clear();
        HalfedgeId h = h0;
        do {
            visited[h] = true;
            loop.push_back(h);
            // Turn clockwise around to(h) across t's own faces to the next halfedge on t's boundary.
            HalfedgeId g = HalfedgeMesh::next(h);
            for (std::uint32_t steps = 0; !isTileBoundary(mesh, tileOfFace, g) && steps < nh; ++steps)
                g = HalfedgeMesh::next(mesh.opposite(g));
            h = g;
        } while (h != h0 && !visited[h] && loop.size() < nh);

        std::size_t first = loop.size();
        for (std::size_t i = 0; i < loop.size(); ++i)
            if (isCorner(mesh.from(loop[i]))) {
                first = i;
                break;
            }
        if (first == loop.size()) {
            if (std::find(cs.closedCutTiles.begin(), cs.closedCutTiles.end(), t) == cs.closedCutTiles.end())
                cs.closedCutTiles.push_back(t);
            continue;
        }
        std::rotate(loop.begin(), loop.begin() + std::ptrdiff_t(first), loop.end());
        for (std::size_t i = 0; i < loop.size(); ++i) {
            if (i == 0 || isCorner(mesh.from(loop[i])))
                segments[t].push_back(Segment{t, tileAcross(mesh, tileOfFace, loop[i]), {}});
            segments[t].back().halfedges.push_back(loop[i]);
        }
    }
    std::sort(cs.closedCutTiles.begin(), cs.closedCutTiles.end());

    // Each cut is stored once, from the side of its lower tile; the other side finds it through
    // the opposite of its first halfedge, which is the last halfedge of the stored chain.
    std::vector<std::uint32_t> cutOfHalfedge(nh, kInvalidId);
    for (std::uint32_t t = 0; t < tileCount; ++t)
        for (const Segment& s : segments[t]) {
            if (s.neighbor < t) continue;
            TileCut c;
            c.tileA = t;
            c.tileB = s.neighbor;
            c.halfedges = s.halfedges;
            c.startCorner = mesh.from(s.halfedges.front());
            c.endCorner = mesh.to(s.halfedges.back());
            for (HalfedgeId h : s.halfedges) {
                c.length += distance(positions[mesh.from(h)], positions[mesh.to(h)]);
                cutOfHalfedge[h] = std::uint32_t(cs.cuts.size());
            }
            cs.cuts.push_back(std::move(c));
        }
    for (std::uint32_t t = 0; t < tileCount; ++t)
        for (const Segment& s : segments[t]) {
            std::uint32_t id = kInvalidId;
            if (s.neighbor > t) {
                id = cutOfHalfedge[s.halfedges.front()];
            } else {
                HalfedgeId o = mesh.opposite(s.halfedges.front());
                id = cutOfHalfedge[o];
                // The two sides must see the same chain; otherwise the tiles are not disks.
                if (id != kInvalidId && cs.cuts[id].halfedges.size() != s.halfedges.size()) id = kInvalidId;
            }
            if (id == kInvalidId) {
                if (std::find(cs.closedCutTiles.begin(), cs.closedCutTiles.end(), t) ==
                    cs.closedCutTiles.end())
                    cs.closedCutTiles.push_back(t);
                continue;
            }
            cs.tileCuts[t].push_back(id);
            cs.tileCorners[t].push_back(mesh.from(s.halfedges.front()));
        }
    std::sort(cs.closedCutTiles.begin(), cs.closedCutTiles.end());

    std::vector<std::uint32_t> fans;
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
        if (topology.tilesAtVertex[v] != 3) continue;
        tileFansAroundVertex(mesh, tileOfFace, v, fans);
        if (fans.size() != 3) continue;
        cs.corners.push_back(TileCorner{v, {fans[0], fans[1], fans[2]}});
    }
    return cs;
}

const char* tileViolationName(TileViolationKind kind) {
    switch (kind) {
    case TileViolationKind::NotDisk:
        return "tile is not a disk";
    case TileViolationKind::ClosedCut:
        return "cut without corners";
    case TileViolationKind::BoundarySite:
        return "boundary tile without a boundary site";
    case TileViolationKind::SharedCuts:
        return "two tiles share several cuts";
    case TileViolationKind::VertexValence:
        return "more than three tiles at a vertex";
    case TileViolationKind::FewCuts:
        return "tile with fewer than three cuts";
    case TileViolationKind::FewTilesOnLoop:
        return "boundary loop with fewer than three tiles";
    case TileViolationKind::FewTilesInComponent:
        return "closed component with fewer than four tiles";
    case TileViolationKind::DuplicateBaseFace:
        return "two corners with the same three tiles";
    case TileViolationKind::BridgeCut:
        return "cut between two boundary corners";
    case TileViolationKind::ShortCuts:
        return "adjacent short cuts";
    }
    return "unknown";
}

VertexId boundarySiteVertex(const HalfedgeMesh& mesh, const std::vector<std::uint32_t>& tileOfFace,
                            const TileTopology& topology, FaceId siteFace, std::uint32_t t) {
    std::vector<std::uint32_t> fans;
    for (VertexId v : mesh.triangles()[siteFace]) {
        if (!mesh.isBoundaryVertex(v) || topology.tilesAtVertex[v] != 2) continue;
        tileFansAroundVertex(mesh, tileOfFace, v, fans);
        if (fans.size() == 2 && std::find(fans.begin(), fans.end(), t) != fans.end()) return v;
    }
    return kInvalidId;
}

std::vector<TileViolation> findDualViolations(const DualConditionInputs& in) {
    const HalfedgeMesh& mesh = in.mesh;
    const CutStructure& cs = in.cuts;
    const std::uint32_t tileCount = std::uint32_t(in.siteFace.size());
    std::vector<TileViolation> out;

    for (std::uint32_t t = 0; t < tileCount; ++t) {
        bool boundaryTile = false;
        for (std::uint32_t c : cs.tileCuts[t]) boundaryTile |= cs.cuts[c].tileB == kOutsideTile;
        if (boundaryTile &&
            boundarySiteVertex(mesh, in.tileOfFace, in.topology, in.siteFace[t], t) == kInvalidId)
            out.push_back({TileViolationKind::BoundarySite, t});
    }

    {
        std::vector<std::tuple<std::uint32_t, std::uint32_t, double, std::uint32_t>> pairs;
        for (std::uint32_t c = 0; c < cs.cuts.size(); ++c)
            pairs.emplace_back(cs.cuts[c].tileA, cs.cuts[c].tileB, cs.cuts[c].length, c);
        std::sort(pairs.begin(), pairs.end());
        for (std::size_t i = 0; i < pairs.size();) {
            std::size_t j = i;
            while (j < pairs.size() && std::get<0>(pairs[j]) == std::get<0>(pairs[i]) &&
                   std::get<1>(pairs[j]) == std::get<1>(pairs[i]))
                ++j;
            // The shortest of the shared cuts: splitting it disturbs the tiling least.
            if (j - i > 1)
                out.push_back({TileViolationKind::SharedCuts, std::get<0>(pairs[i]), kInvalidId,
                               std::get<3>(pairs[i])});
            i = j;
        }
    }

    for (VertexId v = 0; v < mesh.vertexCount(); ++v)
        if (in.topology.tilesAtVertex[v] > 3)
            out.push_back({TileViolationKind::VertexValence, kInvalidId, v});

    for (std::uint32_t t = 0; t < tileCount; ++t)
        if (cs.tileCuts[t].size() < 3) out.push_back({TileViolationKind::FewCuts, t});

    std::vector<std::uint32_t> tiles;
    for (std::uint32_t l = 0; l < in.boundaryLoops.size(); ++l) {
        tiles.clear();
        for (HalfedgeId h : in.boundaryLoops[l]) tiles.push_back(in.tileOfFace[HalfedgeMesh::face(h)]);
        std::sort(tiles.begin(), tiles.end());
        if (std::unique(tiles.begin(), tiles.end()) - tiles.begin() < 3)
            out.push_back({TileViolationKind::FewTilesOnLoop, kInvalidId, kInvalidId, kInvalidId, l});
    }

    {
        const auto& comp = mesh.faceComponents();
        std::vector<bool> hasBoundary(mesh.componentCount(), false);
        for (const auto& loop : in.boundaryLoops) hasBoundary[comp[HalfedgeMesh::face(loop.front())]] = true;
        std::vector<std::uint32_t> tilesIn(mesh.componentCount(), 0);
        for (FaceId s : in.siteFace) ++tilesIn[comp[s]];
        for (std::uint32_t c = 0; c < mesh.componentCount(); ++c)
            if (!hasBoundary[c] && tilesIn[c] < 4)
                out.push_back(
                    {TileViolationKind::FewTilesInComponent, kInvalidId, kInvalidId, kInvalidId, c});
    }

    {
        std::vector<std::tuple<std::array<std::uint32_t, 3>, VertexId>> triples;
        for (const TileCorner& c : cs.corners) {
            if (c.touchesOutside()) continue;
            std::array<std::uint32_t, 3> key = c.tiles;
            std::sort(key.begin(), key.end());
            triples.emplace_back(key, c.vertex);
        }
        std::sort(triples.begin(), triples.end());
        for (std::size_t i = 1; i < triples.size(); ++i)
            if (std::get<0>(triples[i]) == std::get<0>(triples[i - 1]))
                out.push_back({TileViolationKind::DuplicateBaseFace, kInvalidId, std::get<1>(triples[i])});
    }

    for (std::uint32_t c = 0; c < cs.cuts.size(); ++c) {
        const TileCut& cut = cs.cuts[c];
        if (cut.tileB == kOutsideTile) continue;
        if (mesh.isBoundaryVertex(cut.startCorner) && mesh.isBoundaryVertex(cut.endCorner))
            out.push_back({TileViolationKind::BridgeCut, cut.tileA, kInvalidId, c});
    }

    for (std::uint32_t t = 0; t < tileCount; ++t) {
        const auto& tc = cs.tileCuts[t];
        const std::size_t n = tc.size();
        if (n < 3) continue;
        double perimeter = 0;
        for (std::uint32_t c : tc) perimeter += cs.cuts[c].length;
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t j = (i + 1) % n;
            if (cs.cuts[tc[i]].length + cs.cuts[tc[j]].length < in.shortCutFraction * perimeter) {
                out.push_back({TileViolationKind::ShortCuts, t, cs.tileCorners[t][j]});
                break; // one repair per tile and round is enough
            }
        }
    }
    return out;
}

} // namespace mrmesh

// Eck et al. §5.1, "Selecting the site faces": the outer loop that adds sites until the
// Voronoi-like tiles are dual to a triangulation (boundaries through the fictitious outside tile).
#include "codec/encode/remesh/SiteSelection.h"

#include "codec/encode/remesh/DualGraph.h"
#include "codec/encode/remesh/VoronoiTiles.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

namespace mrmesh {

std::uint32_t SiteCounters::total() const {
    std::uint32_t n = initial + growthDisk + growthBoundary;
    for (std::uint32_t r : repairs) n += r;
    return n;
}

namespace {

class SiteSelector {
  public:
    SiteSelector(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions, const VoronoiOptions& options)
        : mesh_(mesh), positions_(positions), options_(options), graph_(mesh, positions), voronoi_(graph_),
          loops_(mesh.boundaryLoops()) {
        const std::uint32_t nf = mesh.faceCount();
        maxSites_ = options.maxSites == 0 ? nf : std::min(options.maxSites, nf);
        faceOnBoundaryEdge_.assign(nf, false);
        faceOnBoundaryVertex_.assign(nf, false);
        for (FaceId f = 0; f < nf; ++f)
            for (int k = 0; k < 3; ++k) {
                HalfedgeId h = HalfedgeMesh::faceHalfedge(f, k);
                if (mesh.isBoundaryHalfedge(h)) faceOnBoundaryEdge_[f] = true;
                if (mesh.isBoundaryVertex(mesh.from(h))) faceOnBoundaryVertex_[f] = true;
            }
    }

    VoronoiTiling run();

  private:
    IncrementalVoronoi::Join canJoin(FaceId f, std::uint32_t t);
    FaceId resolveBoundaryContact(FaceId f, std::uint32_t t) const;
    HalfedgeId previousBoundaryHalfedge(HalfedgeId h) const;
    double fanPathCost(VertexId v, FaceId from, FaceId to) const;
    bool touches(VertexId v, std::uint32_t t, FaceId except) const;
    void addSite(FaceId f) {
        voronoi_.addSite(f);
        siteOnBoundary_.push_back(faceOnBoundaryVertex_[f]);
    }
    FaceId farthestAround(VertexId v, std::uint32_t tile) const;
    bool isBlocked(FaceId f) const {
        const Triangle& t = mesh_.triangles()[f];
        return blockedVertex_[t[0]] || blockedVertex_[t[1]] || blockedVertex_[t[2]];
    }
    // Blocks the vertices of every face that shares a vertex with f.
    void block(FaceId f) {
        for (VertexId v : mesh_.triangles()[f])
            mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
                for (VertexId w : mesh_.triangles()[HalfedgeMesh::face(h)]) blockedVertex_[w] = true;
            });
    }
    // A face sharing a vertex with a site would make a sliver tile next to it.
    bool nearSite(FaceId f) const {
        bool near = false;
        for (VertexId v : mesh_.triangles()[f])
            mesh_.forEachOutgoing(v, [&](HalfedgeId h) { near |= voronoi_.isSite(HalfedgeMesh::face(h)); });
        return near;
    }
    FaceId middleOfCut(const TileCut& cut) const;
    FaceId repairFace(const TileViolation& v, const CutStructure& cs) const;
    void computeFarthest();
    std::uint32_t countShortCuts(const TileTopology& topo, const CutStructure& cs) const {
        DualConditionInputs in{mesh_,  voronoi_.tileOfFace(),    voronoi_.siteFaces(), topo, cs,
                               loops_, options_.shortCutFraction};
        std::vector<TileViolation> v = findDualViolations(in);
        return std::uint32_t(std::count_if(v.begin(), v.end(), [](const TileViolation& x) {
            return x.kind == TileViolationKind::ShortCuts;
        }));
    }
    void fillResult(VoronoiTiling& r, const TileTopology* topo, const CutStructure* cs);

    const HalfedgeMesh& mesh_;
    const std::vector<Vec3>& positions_;
    const VoronoiOptions& options_;
    DualGraph graph_;
    IncrementalVoronoi voronoi_;
    std::vector<std::vector<HalfedgeId>> loops_;
    std::uint32_t maxSites_ = 0;
    std::vector<bool> faceOnBoundaryEdge_, faceOnBoundaryVertex_;
    std::vector<bool> siteOnBoundary_; // per tile
    std::vector<FaceId> farthestInTile_, farthestInComponent_;
    std::vector<bool> blockedVertex_;
    bool lastRefusalWasBoundary_ = false;
    SiteCounters counters_;
};

bool SiteSelector::touches(VertexId v, std::uint32_t t, FaceId except) const {
    bool found = false;
    const auto& tiles = voronoi_.tileOfFace();
    mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
        FaceId g = HalfedgeMesh::face(h);
        if (g != except && tiles[g] == t) found = true;
    });
    return found;
}

IncrementalVoronoi::Join SiteSelector::canJoin(FaceId f, std::uint32_t t) {
    using Join = IncrementalVoronoi::Join;
    // Past the budget no face may become a site; the final checks then report the failure.
    if (voronoi_.tileCount() >= maxSites_) return Join::Accept;
    // An interior tile reached the boundary. The new boundary site is chosen once the rest has
    // grown: a nearby boundary site may take this face by then, and otherwise the choice can
    // see which boundary neighbours the new tile would get (resolveBoundaryContact).
    if (faceOnBoundaryEdge_[f] && !siteOnBoundary_[t]) {
        lastRefusalWasBoundary_ = true;
        return Join::Defer;
    }
    lastRefusalWasBoundary_ = false;
    // A disk stays a disk when the new face meets it in one arc of one or two edges of the face.
    const auto& tiles = voronoi_.tileOfFace();
    int shared = 0, sharedCorner = 0;
    for (int k = 0; k < 3; ++k) {
        HalfedgeId o = mesh_.opposite(HalfedgeMesh::faceHalfedge(f, k));
        if (o != kInvalidId && tiles[HalfedgeMesh::face(o)] == t) {
            ++shared;
            sharedCorner = k;
        }
    }
    if (shared == 2) return Join::Accept;
    if (shared != 1) return Join::MakeSite;
    VertexId apex = mesh_.triangles()[f][(sharedCorner + 2) % 3];
    return touches(apex, t, f) ? Join::MakeSite : Join::Accept;
}

HalfedgeId SiteSelector::previousBoundaryHalfedge(HalfedgeId h) const {
    // Turn counter-clockwise around from(h) to the boundary halfedge that ends there.
    HalfedgeId g = HalfedgeMesh::prev(h);
    for (std::uint32_t steps = 0; mesh_.opposite(g) != kInvalidId && steps < mesh_.halfedgeCount(); ++steps)
        g = HalfedgeMesh::prev(mesh_.opposite(g));
    return g;
}

double SiteSelector::fanPathCost(VertexId v, FaceId from, FaceId to) const {
    // Length of the dual path from `from` to `to` through the faces around v, the shorter way:
    // an upper bound on their dual distance.
    std::vector<FaceId> fan;
    mesh_.forEachOutgoing(v, [&](HalfedgeId h) { fan.push_back(HalfedgeMesh::face(h)); });
    auto a = std::find(fan.begin(), fan.end(), from), b = std::find(fan.begin(), fan.end(), to);
    if (a == fan.end() || b == fan.end()) return std::numeric_limits<double>::infinity();
    std::size_t i = std::size_t(a - fan.begin()), j = std::size_t(b - fan.begin());
    if (i > j) std::swap(i, j);
    double cost = 0;
    for (std::size_t k = i; k < j; ++k)
        cost += distance(graph_.centroid(fan[k]), graph_.centroid(fan[k + 1]));
    return cost;
}

FaceId SiteSelector::resolveBoundaryContact(FaceId f, std::uint32_t) const {
    // f becomes a boundary site unless its tile could own no boundary edge besides f's own:
    // then no vertex of the site would lie strictly inside the tile's boundary chain, and the
    // tile could never be repaired. A non-site boundary neighbour along the boundary is the
    // site instead; being close to f, its tile takes f over.
    HalfedgeId h = kInvalidId;
    int boundaryEdges = 0;
    for (int k = 0; k < 3; ++k)
        if (mesh_.isBoundaryHalfedge(HalfedgeMesh::faceHalfedge(f, k))) {
            ++boundaryEdges;
            h = HalfedgeMesh::faceHalfedge(f, k);
        }
    if (boundaryEdges != 1) return f;
    FaceId best = kInvalidId;
    for (int side = 0; side < 2; ++side) {
        HalfedgeId g = side == 0 ? previousBoundaryHalfedge(h) : mesh_.nextBoundaryHalfedge(h);
        FaceId q = HalfedgeMesh::face(g);
        VertexId shared = side == 0 ? mesh_.from(h) : mesh_.to(h);
        if (q == f || voronoi_.tileOfFace()[q] == kInvalidId) return f;
        if (!voronoi_.isSite(q) && fanPathCost(shared, f, q) < voronoi_.distance(q))
            return f; // f's tile takes q
        if (!voronoi_.isSite(q) && (best == kInvalidId || voronoi_.distance(q) > voronoi_.distance(best)))
            best = q;
    }
    return best == kInvalidId ? f : best;
}

FaceId SiteSelector::farthestAround(VertexId v, std::uint32_t tile) const {
    FaceId best = kInvalidId;
    bool bestNearSite = true;
    const auto& tiles = voronoi_.tileOfFace();
    mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
        FaceId g = HalfedgeMesh::face(h);
        if (voronoi_.isSite(g) || (tile != kInvalidId && tiles[g] != tile)) return;
        bool near = nearSite(g);
        // Faces away from other sites first, then the farthest from its own site.
        if (best == kInvalidId || (bestNearSite && !near) ||
            (near == bestNearSite && voronoi_.distance(g) > voronoi_.distance(best))) {
            best = g;
            bestNearSite = near;
        }
    });
    return best;
}

FaceId SiteSelector::middleOfCut(const TileCut& cut) const {
    // Non-site faces on either side of the chain, tried outward from its arc-length middle.
    std::vector<double> along;
    double acc = 0;
    for (HalfedgeId h : cut.halfedges) {
        double len = distance(positions_[mesh_.from(h)], positions_[mesh_.to(h)]);
        along.push_back(acc + 0.5 * len);
        acc += len;
    }
    std::vector<std::size_t> order(cut.halfedges.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(along[a] - 0.5 * acc) < std::abs(along[b] - 0.5 * acc);
    });
    for (std::size_t i : order) {
        HalfedgeId h = cut.halfedges[i];
        if (!voronoi_.isSite(HalfedgeMesh::face(h))) return HalfedgeMesh::face(h);
        HalfedgeId o = mesh_.opposite(h);
        if (o != kInvalidId && !voronoi_.isSite(HalfedgeMesh::face(o))) return HalfedgeMesh::face(o);
    }
    return kInvalidId;
}

void SiteSelector::computeFarthest() {
    const auto& tiles = voronoi_.tileOfFace();
    const auto& comp = mesh_.faceComponents();
    farthestInTile_.assign(voronoi_.tileCount(), kInvalidId);
    farthestInComponent_.assign(mesh_.componentCount(), kInvalidId);
    auto better = [&](FaceId f, FaceId best) {
        return best == kInvalidId || voronoi_.distance(f) > voronoi_.distance(best);
    };
    for (FaceId f = 0; f < mesh_.faceCount(); ++f) {
        if (voronoi_.isSite(f)) continue;
        if (better(f, farthestInTile_[tiles[f]])) farthestInTile_[tiles[f]] = f;
        if (better(f, farthestInComponent_[comp[f]])) farthestInComponent_[comp[f]] = f;
    }
}

FaceId SiteSelector::repairFace(const TileViolation& v, const CutStructure& cs) const {
    switch (v.kind) {
    case TileViolationKind::NotDisk:
    case TileViolationKind::ClosedCut:
    case TileViolationKind::FewCuts:
        return farthestInTile_[v.tile];
    case TileViolationKind::BoundarySite:
        for (std::uint32_t c : cs.tileCuts[v.tile])
            if (cs.cuts[c].tileB == kOutsideTile) {
                // Only the tile's own faces on the boundary can carry its new boundary site.
                const TileCut& cut = cs.cuts[c];
                std::size_t n = cut.halfedges.size();
                for (std::size_t k = 0; k < n; ++k) {
                    std::size_t i = (k % 2 == 0) ? n / 2 + k / 2 : n / 2 - 1 - k / 2;
                    if (i >= n) continue;
                    FaceId f = HalfedgeMesh::face(cut.halfedges[i]);
                    if (!voronoi_.isSite(f)) return f;
                }
            }
        return kInvalidId;
    case TileViolationKind::SharedCuts:
    case TileViolationKind::BridgeCut:
        return middleOfCut(cs.cuts[v.cut]);
    case TileViolationKind::VertexValence:
    case TileViolationKind::DuplicateBaseFace:
        return farthestAround(v.vertex, kInvalidId);
    case TileViolationKind::ShortCuts:
        return farthestAround(v.vertex, v.tile);
    case TileViolationKind::FewTilesOnLoop: {
        FaceId best = kInvalidId;
        for (HalfedgeId h : loops_[v.index]) {
            FaceId f = HalfedgeMesh::face(h);
            if (!voronoi_.isSite(f) && (best == kInvalidId || voronoi_.distance(f) > voronoi_.distance(best)))
                best = f;
        }
        return best;
    }
    case TileViolationKind::FewTilesInComponent:
        return farthestInComponent_[v.index];
    }
    return kInvalidId;
}

void SiteSelector::fillResult(VoronoiTiling& r, const TileTopology* topo, const CutStructure* cs) {
    const std::uint32_t nt = voronoi_.tileCount();
    r.tileOfFace = voronoi_.tileOfFace();
    r.siteFace = voronoi_.siteFaces();
    r.distance.resize(mesh_.faceCount());
    for (FaceId f = 0; f < mesh_.faceCount(); ++f) r.distance[f] = voronoi_.distance(f);
    r.componentOfTile.resize(nt);
    for (std::uint32_t t = 0; t < nt; ++t) r.componentOfTile[t] = mesh_.faceComponents()[r.siteFace[t]];
    r.boundarySiteVertex.assign(nt, kInvalidId);
    r.sitesAdded = counters_;
    r.settledFaces = voronoi_.settleCount();
    if (!cs) return;
    r.cuts = cs->cuts;
    r.tileCuts = cs->tileCuts;
    r.tileCorners = cs->tileCorners;
    r.corners = cs->corners;
    r.tileNeighbors.resize(nt);
    for (std::uint32_t t = 0; t < nt; ++t) {
        bool boundaryTile = false;
        for (std::uint32_t c : r.tileCuts[t]) {
            const TileCut& cut = r.cuts[c];
            r.tileNeighbors[t].push_back(cut.tileA == t ? cut.tileB : cut.tileA);
            boundaryTile |= cut.tileB == kOutsideTile;
        }
        if (boundaryTile)
            r.boundarySiteVertex[t] = boundarySiteVertex(mesh_, r.tileOfFace, *topo, r.siteFace[t], t);
    }
}

VoronoiTiling SiteSelector::run() {
    VoronoiTiling result;
    const std::uint32_t nf = mesh_.faceCount();
    if (nf == 0) {
        result.satisfied = true;
        return result;
    }
    // One pseudo-random first site per component; mt19937_64's output sequence is specified by
    // the standard, so the choice is the same on every platform.
    std::mt19937_64 rng(options_.seed);
    std::vector<std::vector<FaceId>> facesOf(mesh_.componentCount());
    for (FaceId f = 0; f < nf; ++f) facesOf[mesh_.faceComponents()[f]].push_back(f);
    for (const auto& faces : facesOf) {
        addSite(faces[rng() % faces.size()]);
        ++counters_.initial;
    }

    auto fail = [&](const std::string& why, const TileTopology* topo, const CutStructure* cs) {
        fillResult(result, topo, cs);
        result.satisfied = false;
        result.reason = why;
        return result;
    };

    // Every round adds at least one site, and sites are faces: at most nf rounds.
    for (std::uint32_t round = 0; round <= nf; ++round) {
        result.rounds = round + 1;
        voronoi_.grow([&](FaceId f, std::uint32_t t) { return canJoin(f, t); },
                      [&](FaceId f, std::uint32_t t) {
                          lastRefusalWasBoundary_ = true;
                          return resolveBoundaryContact(f, t);
                      },
                      [&](FaceId f) {
                          siteOnBoundary_.push_back(faceOnBoundaryVertex_[f]);
                          if (getenv("VDEBUG"))
                              fprintf(stderr, "growth site f%u boundary %d round %u\n", f,
                                      int(lastRefusalWasBoundary_), round);
                          ++(lastRefusalWasBoundary_ ? counters_.growthBoundary : counters_.growthDisk);
                      });
        const std::uint32_t nt = voronoi_.tileCount();
        TileTopology topo = analyzeTileTopology(mesh_, voronoi_.tileOfFace(), nt);
        computeFarthest();

        std::vector<TileViolation> violations;
        for (std::uint32_t t = 0; t < nt; ++t)
            if (!topo.isDisk(t)) violations.push_back({TileViolationKind::NotDisk, t, topo.pinchVertex[t]});
        CutStructure cs;
        if (violations.empty()) {
            cs = buildCutStructure(mesh_, positions_, voronoi_.tileOfFace(), nt, topo);
            for (std::uint32_t t : cs.closedCutTiles) violations.push_back({TileViolationKind::ClosedCut, t});
        }
        // The cut-based conditions only mean something once tiles are disks with cornered cuts.
        if (violations.empty()) {
            DualConditionInputs in{mesh_,  voronoi_.tileOfFace(),    voronoi_.siteFaces(), topo, cs,
                                   loops_, options_.shortCutFraction};
            violations = findDualViolations(in);
        }
        // The short-cut rule is about quality: it waits until the tiling is valid, and a repair
        // that would put a site next to another site (growing a cluster of slivers) is skipped.
        bool shortCutRound = false;
        if (!violations.empty()) {
            bool onlyShortCuts =
                std::all_of(violations.begin(), violations.end(),
                            [](const TileViolation& v) { return v.kind == TileViolationKind::ShortCuts; });
            if (onlyShortCuts) {
                shortCutRound = true;
                std::erase_if(violations, [&](const TileViolation& v) {
                    if (!options_.applyShortCutRule) return true;
                    FaceId f = farthestAround(v.vertex, v.tile);
                    return f == kInvalidId || nearSite(f);
                });
            } else {
                std::erase_if(violations,
                              [](const TileViolation& v) { return v.kind == TileViolationKind::ShortCuts; });
            }
        }
        if (violations.empty()) {
            if (shortCutRound) result.shortCutsLeft = countShortCuts(topo, cs);
            fillResult(result, &topo, &cs);
            result.satisfied = true;
            return result;
        }

        std::vector<bool> tileRepaired(nt, false);
        blockedVertex_.assign(mesh_.vertexCount(), false);
        std::uint32_t added = 0;
        for (const TileViolation& v : violations) {
            FaceId f = v.kind == TileViolationKind::NotDisk && v.vertex != kInvalidId
                           ? farthestAround(v.vertex, v.tile)
                           : repairFace(v, cs);
            if (f == kInvalidId && v.kind == TileViolationKind::NotDisk) f = farthestInTile_[v.tile];
            if (f == kInvalidId) {
                if (getenv("VDEBUG")) {
                    fprintf(stderr, "fail kind %d tile %u vertex %u round %u\n", int(v.kind), v.tile,
                            v.vertex, round);
                    if (v.tile != kInvalidId) {
                        fprintf(stderr, " site %u faces %u\n", voronoi_.siteFaces()[v.tile],
                                topo.faces[v.tile]);
                        for (std::uint32_t c : cs.tileCuts[v.tile])
                            fprintf(stderr, "  cut %u-%u len %zu\n", cs.cuts[c].tileA, cs.cuts[c].tileB,
                                    cs.cuts[c].halfedges.size());
                    }
                    if (v.vertex != kInvalidId) {
                        std::vector<std::uint32_t> fans;
                        tileFansAroundVertex(mesh_, voronoi_.tileOfFace(), v.vertex, fans);
                        fprintf(stderr, " boundary %d fans:", int(mesh_.isBoundaryVertex(v.vertex)));
                        for (auto x : fans) fprintf(stderr, " %u", x);
                        mesh_.forEachOutgoing(v.vertex, [&](HalfedgeId h) {
                            fprintf(stderr, " [f%u t%u s%d]", HalfedgeMesh::face(h),
                                    voronoi_.tileOfFace()[HalfedgeMesh::face(h)],
                                    int(voronoi_.isSite(HalfedgeMesh::face(h))));
                        });
                        fprintf(stderr, "\n");
                    }
                }
                return fail(std::string(tileViolationName(v.kind)) +
                                ": every candidate face is already a site",
                            &topo, nullptr);
            }
            std::uint32_t t = voronoi_.tileOfFace()[f];
            // Repairs of one round near each other would each make a tiny tile around the same
            // spot (and could surround a vertex with sites); the later ones wait for the next
            // round, when the earlier repair may have fixed them.
            if (tileRepaired[t] || isBlocked(f)) continue;
            block(f);
            if (voronoi_.tileCount() >= maxSites_)
                return fail(std::string(tileViolationName(v.kind)) + ": site budget exhausted", &topo,
                            nullptr);
            tileRepaired[t] = true;
            addSite(f);
            if (getenv("VDEBUG"))
                fprintf(stderr, "repair site f%u kind %d round %u tile %u vertex %u\n", f, int(v.kind), round,
                        v.tile, v.vertex);
            ++counters_.repairs[std::size_t(v.kind)];
            ++added;
        }
        if (added == 0) return fail("no repair possible", &topo, nullptr);
    }
    return fail("site selection did not converge", nullptr, nullptr);
}

} // namespace

VoronoiTiling selectVoronoiTiles(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                                 const VoronoiOptions& options) {
    SiteSelector selector(mesh, positions, options);
    return selector.run();
}

} // namespace mrmesh

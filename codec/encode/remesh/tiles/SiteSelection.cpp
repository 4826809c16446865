// Eck et al. §5.1, "Selecting the site faces": the outer loop that adds sites until the
// Voronoi-like tiles are dual to a triangulation (boundaries through the fictitious outside tile).
#include "codec/encode/remesh/tiles/SiteSelection.h"

#include "codec/encode/remesh/tiles/DualGraph.h"
#include "codec/encode/remesh/tiles/VoronoiTiles.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <unordered_map>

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
        : mesh_(mesh), positions_(positions), options_(options), graph_(mesh, positions, options.hubValence),
          loops_(mesh.boundaryLoops()) {
        const std::uint32_t nf = mesh.faceCount();
        voronoi_.emplace(graph_);
        banned_.assign(mesh.faceCount(), false);
        maxSites_ = options.maxSites == 0 ? nf : std::min(options.maxSites, nf);
        faceOnBoundaryEdge_.assign(nf, false);
        faceOnBoundaryVertex_.assign(nf, false);
        for (FaceId f = 0; f < nf; ++f)
            for (int k = 0; k < 3; ++k) {
                HalfedgeId h = HalfedgeMesh::faceHalfedge(f, k);
                if (mesh.isBoundaryHalfedge(h)) faceOnBoundaryEdge_[f] = true;
                if (mesh.isBoundaryVertex(mesh.from(h))) faceOnBoundaryVertex_[f] = true;
            }
        sitesAround_.assign(mesh.vertexCount(), 0);
        isHub_.assign(mesh.vertexCount(), false);
        faceAtHub_.assign(nf, false);
        for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
            std::uint32_t faces = 0;
            mesh.forEachOutgoing(v, [&](HalfedgeId) { ++faces; });
            if (faces <= kHubValence) continue;
            isHub_[v] = true;
            mesh.forEachOutgoing(v, [&](HalfedgeId h) { faceAtHub_[HalfedgeMesh::face(h)] = true; });
        }
        countedTile_.assign(nf, kInvalidId);
        valenceRepairs_.assign(mesh.vertexCount(), 0);
        valenceRemovals_.assign(mesh.vertexCount(), 0);
    }

    VoronoiTiling run();

  private:
    IncrementalVoronoi::Join canJoin(FaceId f, std::uint32_t t) {
        IncrementalVoronoi::Join j = decideJoin(f, t);
        // Accepted, the face moves to t as soon as this returns.
        if (j == IncrementalVoronoi::Join::Accept && faceAtHub_[f]) moved_.push_back(f);
        return j;
    }
    IncrementalVoronoi::Join decideJoin(FaceId f, std::uint32_t t);
    FaceId resolveBoundaryContact(FaceId f, std::uint32_t t) const;
    HalfedgeId previousBoundaryHalfedge(HalfedgeId h) const;
    double fanPathCost(VertexId v, FaceId from, FaceId to) const;
    bool touches(VertexId v, std::uint32_t t, FaceId except);
    void removeSite(FaceId f);
    bool available(FaceId f) const { return !voronoi_->isSite(f) && !banned_[f]; }
    void addSite(FaceId f) {
        voronoi_->addSite(f);
        siteOnBoundary_.push_back(faceOnBoundaryVertex_[f]);
        noteSite(f);
    }
    // Every site, added here or by growth, passes through here once.
    void noteSite(FaceId f) {
        for (VertexId v : mesh_.triangles()[f]) ++sitesAround_[v];
        if (faceAtHub_[f]) moved_.push_back(f);
    }
    void syncHubCounts();
    void seedBoundaryLoops(std::mt19937_64& rng);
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
        const Triangle& t = mesh_.triangles()[f];
        return sitesAround_[t[0]] + sitesAround_[t[1]] + sitesAround_[t[2]] > 0;
    }
    FaceId middleOfCut(const TileCut& cut) const;
    FaceId repairFace(const TileViolation& v, const CutStructure& cs) const;
    FaceId removalFor(const TileViolation& v, const CutStructure& cs) const;
    void computeFarthest();
    std::uint32_t countShortCuts(const TileTopology& topo, const CutStructure& cs) const {
        DualConditionInputs in{mesh_,  voronoi_->tileOfFace(),   voronoi_->siteFaces(), topo, cs,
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
    std::optional<IncrementalVoronoi> voronoi_;
    std::vector<bool> banned_; // faces whose site was removed: never a site again
    std::uint64_t settledBefore_ = 0;
    std::vector<std::vector<HalfedgeId>> loops_;
    std::uint32_t maxSites_ = 0;
    std::vector<bool> faceOnBoundaryEdge_, faceOnBoundaryVertex_;
    std::vector<bool> siteOnBoundary_;  // per tile
    std::vector<bool> componentSeeded_; // per component: seeded along its boundary loops
    // Seeds per boundary loop: at least three, one more per kEdgesPerSeed edges, at most six.
    // Long loops of coarse CAD meshes (featuretype.stl: sliver fans around round holes) let
    // interior tiles reach the boundary between three seeds everywhere, each contact a new
    // boundary site squeezed between others; a few more seeds keep them apart. Short loops
    // keep three, the fewest tiles (a small hole's three seeds already crowd it).
    static constexpr std::uint32_t kMinSeedsPerLoop = 3, kMaxSeedsPerLoop = 6, kEdgesPerSeed = 24;
    // Rounds of short-cut repairs after the first valid tiling before settling for the last valid one.
    static constexpr std::uint32_t kQualityRounds = 4;
    static constexpr std::uint64_t kMinRoundCap = 4096, kRoundWork = 1'000'000'000;
    std::vector<FaceId> farthestInTile_, farthestInComponent_;
    std::vector<std::uint32_t> tileSize_;
    std::vector<bool> blockedVertex_;
    bool lastRefusalWasBoundary_ = false;
    // Around a hub vertex (one of huge valence, e.g. the apex of a fan), scanning the one-ring
    // for every face that joins a tile there is quadratic in the valence. Per (hub, tile) face
    // counts answer touches() instead. Growth moves faces between tiles without telling us, but
    // only through canJoin's Accept, resolveDeferred's kInvalidId and a new site settling into
    // its own tile: those faces are queued in moved_ and the counts catch up before each query.
    static constexpr std::uint32_t kHubValence = 32;
    std::vector<bool> isHub_, faceAtHub_;
    std::unordered_map<std::uint64_t, std::uint32_t> hubTileFaces_; // (hub << 32 | tile) -> faces
    std::vector<std::uint32_t> countedTile_;                        // per face at a hub: as counted
    std::vector<FaceId> moved_;
    std::vector<std::uint32_t> sitesAround_; // per vertex: site faces around it
    // Sites added to repair a vertex with more than three tiles, per vertex.
    std::vector<std::uint32_t> valenceRepairs_;
    // The test meshes need at most 16 at one vertex.
    static constexpr std::uint32_t kValenceRepairsPerVertex = 64;
    // Enough for a fan's surplus tiles (seeds plus repairs) to be removed down to three.
    static constexpr std::uint32_t kValenceRemovalsPerVertex = 2 * kValenceRepairsPerVertex;
    std::vector<std::uint32_t> valenceRemovals_;
    SiteCounters counters_;
    std::uint32_t removed_ = 0;
};

void SiteSelector::removeSite(FaceId f) {
    // Sites are only ever added incrementally; a removal (a tile that no added site can repair)
    // is rare and rebuilds the diagram from the remaining sites, which the next growth settles.
    std::vector<FaceId> sites = voronoi_->siteFaces();
    std::erase(sites, f);
    banned_[f] = true;
    settledBefore_ += voronoi_->settleCount();
    voronoi_.emplace(graph_);
    siteOnBoundary_.clear();
    std::fill(sitesAround_.begin(), sitesAround_.end(), 0);
    hubTileFaces_.clear();
    std::fill(countedTile_.begin(), countedTile_.end(), kInvalidId);
    moved_.clear();
    for (FaceId s : sites) addSite(s);
}

void SiteSelector::syncHubCounts() {
    const auto& tiles = voronoi_->tileOfFace();
    std::size_t kept = 0;
    for (FaceId f : moved_) {
        const std::uint32_t now = tiles[f];
        if (now != countedTile_[f]) {
            for (VertexId v : mesh_.triangles()[f]) {
                if (!isHub_[v]) continue;
                const std::uint64_t key = std::uint64_t(v) << 32;
                if (countedTile_[f] != kInvalidId) {
                    auto it = hubTileFaces_.find(key | countedTile_[f]);
                    if (--it->second == 0) hubTileFaces_.erase(it);
                }
                if (now != kInvalidId) ++hubTileFaces_[key | now];
            }
            countedTile_[f] = now;
        }
        // A new site settles into its own tile only when its entry is popped, maybe later.
        if (voronoi_->isSite(f) && now != voronoi_->tileOfSite(f)) moved_[kept++] = f;
    }
    moved_.resize(kept);
}

bool SiteSelector::touches(VertexId v, std::uint32_t t, FaceId except) {
    const auto& tiles = voronoi_->tileOfFace();
    if (isHub_[v]) {
        syncHubCounts();
        auto it = hubTileFaces_.find(std::uint64_t(v) << 32 | t);
        std::uint32_t n = it == hubTileFaces_.end() ? 0 : it->second;
        const Triangle& e = except == kInvalidId ? Triangle{} : mesh_.triangles()[except];
        if (except != kInvalidId && tiles[except] == t && (e[0] == v || e[1] == v || e[2] == v)) --n;
        return n > 0;
    }
    bool found = false;
    mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
        FaceId g = HalfedgeMesh::face(h);
        if (g != except && tiles[g] == t) found = true;
    });
    return found;
}

IncrementalVoronoi::Join SiteSelector::decideJoin(FaceId f, std::uint32_t t) {
    using Join = IncrementalVoronoi::Join;
    // Past the budget no face may become a site; the final checks then report the failure.
    if (voronoi_->tileCount() >= maxSites_ || banned_[f]) return Join::Accept;
    // An interior tile reached the boundary. The new boundary site is chosen once the rest has
    // grown: a nearby boundary site may take this face by then, and otherwise the choice can
    // see which boundary neighbours the new tile would get (resolveBoundaryContact).
    if (faceOnBoundaryEdge_[f] && !siteOnBoundary_[t]) {
        lastRefusalWasBoundary_ = true;
        return Join::Defer;
    }
    lastRefusalWasBoundary_ = false;
    // A disk stays a disk when the new face meets it in one arc of one or two edges of the face.
    const auto& tiles = voronoi_->tileOfFace();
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
    const FaceId self = banned_[f] ? kInvalidId : f; // a banned face joins the interior tile
    if (boundaryEdges != 1) return self;
    FaceId best = kInvalidId;
    for (int side = 0; side < 2; ++side) {
        HalfedgeId g = side == 0 ? previousBoundaryHalfedge(h) : mesh_.nextBoundaryHalfedge(h);
        FaceId q = HalfedgeMesh::face(g);
        VertexId shared = side == 0 ? mesh_.from(h) : mesh_.to(h);
        if (q == f || voronoi_->tileOfFace()[q] == kInvalidId) return self;
        if (available(q) && fanPathCost(shared, f, q) < voronoi_->distance(q))
            return self; // f's tile takes q
        if (available(q) && (best == kInvalidId || voronoi_->distance(q) > voronoi_->distance(best)))
            best = q;
    }
    return best == kInvalidId ? self : best;
}

void SiteSelector::seedBoundaryLoops(std::mt19937_64& rng) {
    // Every boundary loop needs at least three boundary tiles (its base polygon must be a proper
    // cycle), and a boundary tile's site must lie on the boundary (§5.1). Waiting for interior
    // tiles to reach the boundary leaves small holes to whichever tiles arrive first, often
    // several at one spot with no room left between them; seeding three sites along each loop
    // up front gives every loop its boundary tiles from the start.
    //
    // The seeds are spaced by arc length. Where the three tiles meet is near the circumcentre
    // of the seeds, which lies inside the loop only when their triangle is acute: an obtuse one
    // (e.g. seeds at the corners of an obtuse triangle, as in soup.stl) makes the middle tile
    // a strip between two boundary arcs. So of a few phases of the spacing (starting at a
    // pseudo-random place, like the first site of a closed component), the one whose seed
    // triangle (polygon, for longer loops) has the largest smallest angle is taken.
    componentSeeded_.assign(mesh_.componentCount(), false);
    constexpr std::uint32_t kPhases = 16;
    for (const auto& loop : loops_) {
        const std::size_t n = loop.size();
        std::vector<double> mid(n);
        double total = 0;
        for (std::size_t i = 0; i < n; ++i) {
            double len = distance(positions_[mesh_.from(loop[i])], positions_[mesh_.to(loop[i])]);
            mid[i] = total + 0.5 * len;
            total += len;
        }
        const double start = double(rng() % 1024) / 1024.0;
        // The loop face whose boundary edge's middle is first at or past arc length `at`.
        auto faceAt = [&](double at) {
            std::size_t i = std::size_t(std::lower_bound(mid.begin(), mid.end(), at) - mid.begin()) % n;
            return HalfedgeMesh::face(loop[i]);
        };
        const auto seedCount =
            std::uint32_t(std::clamp<std::size_t>(n / kEdgesPerSeed, kMinSeedsPerLoop, kMaxSeedsPerLoop));
        std::array<FaceId, kMaxSeedsPerLoop> best{};
        double bestScore = -1;
        for (std::uint32_t p = 0; p < kPhases; ++p) {
            const double phase = start + double(p) / double(kPhases * seedCount);
            std::array<FaceId, kMaxSeedsPerLoop> seeds{};
            for (std::uint32_t k = 0; k < seedCount; ++k)
                seeds[k] = faceAt(std::fmod((phase + double(k) / seedCount) * total, total));
            // The smallest angle has the largest cosine; coincident seeds count as angle 0.
            double score = 0;
            for (std::uint32_t k = 0; k < seedCount; ++k) {
                Vec3 a = graph_.centroid(seeds[k]);
                Vec3 u = graph_.centroid(seeds[(k + 1) % seedCount]) - a;
                Vec3 w = graph_.centroid(seeds[(k + seedCount - 1) % seedCount]) - a;
                double nu = norm(u), nw = norm(w);
                double cosine = nu > 0 && nw > 0 ? dot(u, w) / (nu * nw) : 1.0;
                score = std::max(score, cosine);
            }
            score = 1.0 - score; // larger is better
            if (score > bestScore) {
                bestScore = score;
                best = seeds;
            }
        }
        // A loop too short for distinct seeds repeats a face; the refinement rule is what gives
        // it room, the checks report what remains.
        for (std::uint32_t k = 0; k < seedCount; ++k) {
            if (!available(best[k])) continue;
            addSite(best[k]);
            ++counters_.initial;
        }
        componentSeeded_[mesh_.faceComponents()[HalfedgeMesh::face(loop.front())]] = true;
    }
}

FaceId SiteSelector::farthestAround(VertexId v, std::uint32_t tile) const {
    FaceId best = kInvalidId;
    bool bestNearSite = true;
    const auto& tiles = voronoi_->tileOfFace();
    mesh_.forEachOutgoing(v, [&](HalfedgeId h) {
        FaceId g = HalfedgeMesh::face(h);
        if (!available(g) || (tile != kInvalidId && tiles[g] != tile)) return;
        bool near = nearSite(g);
        // Faces away from other sites first, then the farthest from its own site.
        if (best == kInvalidId || (bestNearSite && !near) ||
            (near == bestNearSite && voronoi_->distance(g) > voronoi_->distance(best))) {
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
        if (available(HalfedgeMesh::face(h))) return HalfedgeMesh::face(h);
        HalfedgeId o = mesh_.opposite(h);
        if (o != kInvalidId && available(HalfedgeMesh::face(o))) return HalfedgeMesh::face(o);
    }
    return kInvalidId;
}

void SiteSelector::computeFarthest() {
    const auto& tiles = voronoi_->tileOfFace();
    const auto& comp = mesh_.faceComponents();
    farthestInTile_.assign(voronoi_->tileCount(), kInvalidId);
    tileSize_.assign(voronoi_->tileCount(), 0);
    for (FaceId f = 0; f < mesh_.faceCount(); ++f) ++tileSize_[tiles[f]];
    farthestInComponent_.assign(mesh_.componentCount(), kInvalidId);
    auto better = [&](FaceId f, FaceId best) {
        return best == kInvalidId || voronoi_->distance(f) > voronoi_->distance(best);
    };
    for (FaceId f = 0; f < mesh_.faceCount(); ++f) {
        if (!available(f)) continue;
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
                    if (available(f)) return f;
                }
            }
        return kInvalidId;
    case TileViolationKind::SharedCuts:
    case TileViolationKind::BridgeCut:
        return middleOfCut(cs.cuts[v.cut]);
    case TileViolationKind::VertexValence:
    case TileViolationKind::DuplicateBaseFace: {
        FaceId f = farthestAround(v.vertex, kInvalidId);
        // Every face at the vertex is a site or was one: a face one ring out still changes
        // which tiles reach the vertex, where the paper's rule would give up.
        if (f == kInvalidId)
            mesh_.forEachOutgoing(v.vertex, [&](HalfedgeId h) {
                FaceId g = farthestAround(mesh_.to(h), kInvalidId);
                if (g != kInvalidId && (f == kInvalidId || voronoi_->distance(g) > voronoi_->distance(f)))
                    f = g;
            });
        return f;
    }
    case TileViolationKind::ShortCuts:
        return farthestAround(v.vertex, v.tile);
    case TileViolationKind::FewTilesOnLoop: {
        FaceId best = kInvalidId;
        for (HalfedgeId h : loops_[v.index]) {
            FaceId f = HalfedgeMesh::face(h);
            if (available(f) && (best == kInvalidId || voronoi_->distance(f) > voronoi_->distance(best)))
                best = f;
        }
        return best;
    }
    case TileViolationKind::FewTilesInComponent:
        return farthestInComponent_[v.index];
    }
    return kInvalidId;
}

FaceId SiteSelector::removalFor(const TileViolation& v, const CutStructure& cs) const {
    // The tile in the way: the violating tile itself (for a boundary tile, its only boundary
    // edge is its site's own, which no later site can lengthen), the smaller tile of a cut, or
    // the smallest tile whose site touches the vertex.
    auto siteOf = [&](std::uint32_t t) {
        return t < voronoi_->tileCount() ? voronoi_->siteFaces()[t] : kInvalidId;
    };
    if (v.tile != kInvalidId && v.cut == kInvalidId) return siteOf(v.tile);
    if (v.cut != kInvalidId) {
        const TileCut& c = cs.cuts[v.cut];
        if (c.tileB == kOutsideTile || tileSize_[c.tileA] <= tileSize_[c.tileB]) return siteOf(c.tileA);
        return siteOf(c.tileB);
    }
    if (v.vertex != kInvalidId) {
        FaceId best = kInvalidId;
        std::uint32_t bestSize = 0;
        mesh_.forEachOutgoing(v.vertex, [&](HalfedgeId h) {
            FaceId g = HalfedgeMesh::face(h);
            if (!voronoi_->isSite(g) || banned_[g]) return;
            std::uint32_t size = tileSize_[voronoi_->tileOfSite(g)];
            if (best == kInvalidId || size < bestSize) {
                best = g;
                bestSize = size;
            }
        });
        return best;
    }
    return kInvalidId;
}

void SiteSelector::fillResult(VoronoiTiling& r, const TileTopology* topo, const CutStructure* cs) {
    const std::uint32_t nt = voronoi_->tileCount();
    r.tileOfFace = voronoi_->tileOfFace();
    r.siteFace = voronoi_->siteFaces();
    r.distance.resize(mesh_.faceCount());
    for (FaceId f = 0; f < mesh_.faceCount(); ++f) r.distance[f] = voronoi_->distance(f);
    r.componentOfTile.resize(nt);
    for (std::uint32_t t = 0; t < nt; ++t) r.componentOfTile[t] = mesh_.faceComponents()[r.siteFace[t]];
    r.boundarySiteVertex.assign(nt, kInvalidId);
    r.sitesAdded = counters_;
    r.settledFaces = settledBefore_ + voronoi_->settleCount();
    r.sitesRemoved = removed_;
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
    seedBoundaryLoops(rng);
    for (std::uint32_t c = 0; c < facesOf.size(); ++c) {
        // A component with boundary is already seeded along its loops; an extra interior site
        // would only add a tile that the boundary tiles must then make room for.
        if (componentSeeded_[c]) continue;
        addSite(facesOf[c][rng() % facesOf[c].size()]);
        ++counters_.initial;
    }

    // The last valid tiling seen, kept while short-cut repairs go on: those repairs are about the
    // base triangles' shape, and when they lead into an unrepairable configuration (a cascade
    // of valence repairs around a cluster of small tiles, e.g. on capsule_zero_area.obj) the
    // valid tiling before them is the better result than a failure.
    std::optional<VoronoiTiling> lastValid;
    std::uint32_t lastValidRound = 0;
    auto keepLastValid = [&]() {
        VoronoiTiling r = std::move(*lastValid);
        r.rounds = result.rounds;
        r.revertedShortCutRepairs = true;
        return r;
    };
    auto fail = [&](const std::string& why, const TileTopology* topo, const CutStructure* cs) {
        if (lastValid) return keepLastValid();
        fillResult(result, topo, cs);
        result.satisfied = false;
        result.reason = why;
        return result;
    };

    // Every round adds a site or removes one for good (then banned): at most 2 nf rounds. Each
    // round re-checks the whole tiling, so the rounds are also capped by a work budget of face
    // visits; the meshes seen so far need a few hundred rounds.
    const std::uint64_t maxRounds =
        std::min<std::uint64_t>(2 * std::uint64_t(nf) + 1, std::max(kMinRoundCap, kRoundWork / nf));
    for (std::uint32_t round = 0; round < maxRounds; ++round) {
        // Short-cut repairs get a few rounds to reach a valid tiling again, not an open end.
        if (lastValid && round - lastValidRound > kQualityRounds) return keepLastValid();
        result.rounds = round + 1;
        voronoi_->grow([&](FaceId f, std::uint32_t t) { return canJoin(f, t); },
                       [&](FaceId f, std::uint32_t t) {
                           lastRefusalWasBoundary_ = true;
                           FaceId s = resolveBoundaryContact(f, t);
                           if (s == kInvalidId && faceAtHub_[f]) moved_.push_back(f); // settles into t
                           return s;
                       },
                       [&](FaceId f) {
                           noteSite(f);
                           siteOnBoundary_.push_back(faceOnBoundaryVertex_[f]);
                           ++(lastRefusalWasBoundary_ ? counters_.growthBoundary : counters_.growthDisk);
                       });
        syncHubCounts(); // keeps moved_ short when no hub was asked about
        const std::uint32_t nt = voronoi_->tileCount();
        TileTopology topo = analyzeTileTopology(mesh_, voronoi_->tileOfFace(), nt);
        computeFarthest();

        std::vector<TileViolation> violations;
        for (std::uint32_t t = 0; t < nt; ++t)
            if (!topo.isDisk(t)) violations.push_back({TileViolationKind::NotDisk, t, topo.pinchVertex[t]});
        CutStructure cs;
        if (violations.empty()) {
            cs = buildCutStructure(mesh_, positions_, voronoi_->tileOfFace(), nt, topo);
            for (std::uint32_t t : cs.closedCutTiles) violations.push_back({TileViolationKind::ClosedCut, t});
        }
        // The cut-based conditions only mean something once tiles are disks with cornered cuts.
        if (violations.empty()) {
            DualConditionInputs in{mesh_,  voronoi_->tileOfFace(),   voronoi_->siteFaces(), topo, cs,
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
                lastValidRound = round;
                lastValid.emplace();
                fillResult(*lastValid, &topo, &cs);
                lastValid->satisfied = true;
                lastValid->shortCutsLeft = std::uint32_t(violations.size());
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
        bool removedThisRound = false;
        for (const TileViolation& v : violations) {
            FaceId f = v.kind == TileViolationKind::NotDisk && v.vertex != kInvalidId
                           ? farthestAround(v.vertex, v.tile)
                           : repairFace(v, cs);
            if (f == kInvalidId && v.kind == TileViolationKind::NotDisk) f = farthestInTile_[v.tile];
            // A vertex that keeps asking for sites is one where a new site only adds a tile: at a
            // hub every face touches the vertex, so each new tile is one more wedge of its fan.
            // Only removing sites helps there, and repairing first would take a round per face.
            const bool valenceRepair = v.kind == TileViolationKind::VertexValence;
            const bool hub = valenceRepair && valenceRepairs_[v.vertex] >= kValenceRepairsPerVertex;
            if (hub) {
                f = kInvalidId;
                // Removals at a hub that still never leave it with at most three tiles: the
                // tiling alternates between too few tiles elsewhere and one too many here (a
                // closed cone), each time banning a face. That would go on for about a round per
                // face, and midpoint refinement keeps the hub's valence, so give up clearly.
                if (++valenceRemovals_[v.vertex] > kValenceRemovalsPerVertex)
                    throwMeshError("site selection: vertex " + std::to_string(v.vertex) + " (" +
                                   std::to_string(mesh_.valence(v.vertex)) +
                                   " edges) still has more than three tiles after " +
                                   std::to_string(kValenceRepairsPerVertex) + " sites added and " +
                                   std::to_string(kValenceRemovalsPerVertex) +
                                   " removed for it; a hub of such valence cannot be tiled, split its fan");
            }
            if (f == kInvalidId) {
                // No new site can repair it: remove the site that is in the way, once per face.
                FaceId victim = removalFor(v, cs);
                // Every component keeps a site, so every face stays reachable.
                if (victim != kInvalidId) {
                    std::uint32_t c = mesh_.faceComponents()[victim], sitesInComponent = 0;
                    for (FaceId sf : voronoi_->siteFaces())
                        sitesInComponent += mesh_.faceComponents()[sf] == c;
                    if (sitesInComponent < 2) victim = kInvalidId;
                }
                if (victim != kInvalidId) {
                    removeSite(victim);
                    ++removed_;
                    removedThisRound = true;
                    break;
                }
                return fail(std::string(tileViolationName(v.kind)) +
                                ": every candidate face is already a site",
                            &topo, nullptr);
            }
            std::uint32_t t = voronoi_->tileOfFace()[f];
            // Repairs of one round near each other would each make a tiny tile around the same
            // spot (and could surround a vertex with sites); the later ones wait for the next
            // round, when the earlier repair may have fixed them.
            if (tileRepaired[t] || isBlocked(f)) continue;
            block(f);
            if (voronoi_->tileCount() >= maxSites_)
                return fail(std::string(tileViolationName(v.kind)) + ": site budget exhausted", &topo,
                            nullptr);
            tileRepaired[t] = true;
            if (valenceRepair) ++valenceRepairs_[v.vertex];
            addSite(f);
            ++counters_.repairs[std::size_t(v.kind)];
            ++added;
        }
        if (added == 0 && !removedThisRound) return fail("no repair possible", &topo, nullptr);
    }
    return fail("site selection did not converge within " + std::to_string(maxRounds) + " rounds", nullptr,
                nullptr);
}

} // namespace

VoronoiTiling selectVoronoiTiles(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                                 const VoronoiOptions& options) {
    SiteSelector selector(mesh, positions, options);
    return selector.run();
}

} // namespace mrmesh

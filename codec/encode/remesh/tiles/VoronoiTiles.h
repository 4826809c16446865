// Discrete Voronoi diagram over the dual graph (Eck et al. §5.1, "Constructing the Voronoi
// diagram for a given set of site faces"): an s-source Dijkstra whose tiles grow from their
// site faces, kept up to date incrementally as sites are added (the speed-up the paper notes
// instead of O(s n log n) reruns).
//
// Ties are broken so that the result is a function of the site set alone: a face's label is
// the lexicographically smallest (distance, site face id) over the dual paths from sites, so
// the incremental diagram equals a from-scratch run with the same sites, bit for bit.
#pragma once

#include "codec/encode/remesh/tiles/DualGraph.h"

#include <cstdint>
#include <queue>
#include <vector>

namespace mrmesh {

class IncrementalVoronoi {
  public:
    explicit IncrementalVoronoi(const DualGraph& graph);

    // Makes f a site (it becomes tile tileCount()) and queues it with distance 0; the faces
    // that it brings closer are reassigned by the next grow(). Returns the tile, or the tile f
    // already is the site of.
    std::uint32_t addSite(FaceId f);

    // What grow() does with a face about to be settled into (or moved to) a tile.
    enum class Join : std::uint8_t {
        Accept,
        MakeSite, // the face becomes a new site (the §5.1 inner loop) and growth resumes
        Defer,    // decided by resolveDeferred once nothing else is left to grow
    };
    // Runs Dijkstra until every reachable face is settled. canJoin(face, tile) -> Join is asked
    // before a non-site face is settled into a tile. Deferred faces are taken smallest key first
    // when the queue runs dry: resolveDeferred(face, tile) returns the face to make a site, the
    // deferred face itself or another one (the face is then re-examined, and made a site itself
    // if it is deferred again), or kInvalidId to settle it into the tile after all.
    // onNewSite(face) reports every site added by growth.
    template <class CanJoin, class ResolveDeferred, class OnNewSite>
    void grow(CanJoin&& canJoin, ResolveDeferred&& resolveDeferred, OnNewSite&& onNewSite);
    void grow() {
        grow([](FaceId, std::uint32_t) { return Join::Accept; }, [](FaceId f, std::uint32_t) { return f; },
             [](FaceId) {});
    }

    std::uint32_t tileCount() const { return std::uint32_t(siteFace_.size()); }
    // Current tile of f; kInvalidId until it is settled (or when unreachable from every site).
    const std::vector<std::uint32_t>& tileOfFace() const { return tile_; }
    const std::vector<FaceId>& siteFaces() const { return siteFace_; }
    // Tile whose site is f, or kInvalidId.
    std::uint32_t tileOfSite(FaceId f) const { return tileOfSite_[f]; }
    bool isSite(FaceId f) const { return tileOfSite_[f] != kInvalidId; }
    // Dual-graph distance from f to the site of its tile.
    double distance(FaceId f) const { return key_[f].distance; }
    const DualGraph& graph() const { return graph_; }
    // Faces settled so far, counting re-settlements: the work measure of the incremental update.
    std::uint64_t settleCount() const { return settleCount_; }

  private:
    struct Key {
        double distance;
        FaceId site;
        bool operator<(const Key& o) const {
            return distance < o.distance || (distance == o.distance && site < o.site);
        }
    };
    struct Entry {
        Key key;
        FaceId face;
        // std::priority_queue pops the largest, so "greater" means popped later.
        bool operator<(const Entry& o) const {
            if (o.key < key) return true;
            if (key < o.key) return false;
            return face > o.face;
        }
    };

    void relaxFrom(FaceId f);

    const DualGraph& graph_;
    std::vector<Key> key_;
    std::vector<std::uint32_t> tile_;
    std::vector<std::uint32_t> tileOfSite_;
    std::vector<FaceId> siteFace_;
    std::priority_queue<Entry> queue_, deferred_;
    std::vector<bool> deferredOnce_;
    std::uint64_t settleCount_ = 0;
};

// The plain s-source Dijkstra with the same tie-break, from scratch: the reference that the
// incremental diagram must reproduce. Returns the tile (index into sites) of every face.
std::vector<std::uint32_t> computeVoronoiTiles(const DualGraph& graph, const std::vector<FaceId>& sites);

template <class CanJoin, class ResolveDeferred, class OnNewSite>
void IncrementalVoronoi::grow(CanJoin&& canJoin, ResolveDeferred&& resolveDeferred, OnNewSite&& onNewSite) {
    auto current = [&](const Entry& e) {
        return key_[e.face].distance == e.key.distance && key_[e.face].site == e.key.site;
    };
    for (;;) {
        if (queue_.empty()) {
            // Lazy deletion here too: a deferred face that another site has taken is done.
            while (!deferred_.empty() &&
                   (!current(deferred_.top()) ||
                    tile_[deferred_.top().face] == tileOfSite_[deferred_.top().key.site]))
                deferred_.pop();
            if (deferred_.empty()) return;
            Entry e = deferred_.top();
            deferred_.pop();
            const std::uint32_t t = tileOfSite_[e.key.site];
            FaceId s = resolveDeferred(e.face, t);
            if (s != kInvalidId && isSite(s)) s = e.face;
            if (s == kInvalidId) { // settle it where it is after all
                tile_[e.face] = t;
                ++settleCount_;
                relaxFrom(e.face);
                continue;
            }
            addSite(s);
            onNewSite(s);
            if (s != e.face) {
                deferredOnce_[e.face] = true;
                queue_.push(e);
            }
            continue;
        }
        Entry e = queue_.top();
        queue_.pop();
        const FaceId f = e.face;
        // Lazy deletion: an entry is current only while the face still has that key.
        if (!current(e)) continue;
        std::uint32_t t = tileOfSite_[e.key.site];
        // A shorter path from the same site needs no new check, only its relaxation.
        if (tile_[f] != t && e.key.site != f) {
            Join j = canJoin(f, t);
            if (j == Join::Defer && deferredOnce_[f]) j = Join::MakeSite;
            if (j == Join::Defer) {
                deferred_.push(e);
                continue;
            }
            if (j == Join::MakeSite) {
                addSite(f);
                onNewSite(f);
                continue; // its own entry (distance 0) is popped next
            }
        }
        tile_[f] = t;
        ++settleCount_;
        relaxFrom(f);
    }
}

} // namespace mrmesh

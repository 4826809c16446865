// Eck et al. §5.1: multi-source Dijkstra over the dual graph, incremental in the site set.
#include "codec/encode/remesh/tiles/VoronoiTiles.h"

#include <limits>

namespace mrmesh {

IncrementalVoronoi::IncrementalVoronoi(const DualGraph& graph)
    : graph_(graph), key_(graph.nodeCount(), Key{std::numeric_limits<double>::infinity(), kInvalidId}),
      tile_(graph.nodeCount(), kInvalidId), tileOfSite_(graph.nodeCount(), kInvalidId),
      deferredOnce_(graph.nodeCount(), false) {}

std::uint32_t IncrementalVoronoi::addSite(FaceId f) {
    if (tileOfSite_[f] != kInvalidId) return tileOfSite_[f];
    std::uint32_t t = std::uint32_t(siteFace_.size());
    siteFace_.push_back(f);
    tileOfSite_[f] = t;
    key_[f] = Key{0.0, f};
    queue_.push(Entry{key_[f], f});
    return t;
}

void IncrementalVoronoi::relaxFrom(FaceId f) {
    const Key kf = key_[f];
    for (int k = 0; k < 3; ++k) {
        FaceId g = graph_.neighbor(f, k);
        if (g == kInvalidId) continue;
        Key candidate{kf.distance + graph_.cost(f, k), kf.site};
        if (candidate < key_[g]) {
            key_[g] = candidate;
            queue_.push(Entry{candidate, g});
        }
    }
}

std::vector<std::uint32_t> computeVoronoiTiles(const DualGraph& graph, const std::vector<FaceId>& sites) {
    IncrementalVoronoi v(graph);
    for (FaceId s : sites) v.addSite(s);
    v.grow();
    return v.tileOfFace();
}

} // namespace mrmesh

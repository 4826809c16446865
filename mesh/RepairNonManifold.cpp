#include "mesh/RepairNonManifold.h"

#include "mesh/DescribeVertex.h"
#include "mesh/Error.h"
#include "mesh/PairFacesAtEdges.h"
#include "mesh/UnionFind.h"

#include <algorithm>
#include <utility>

namespace mrmesh {

namespace {

// The corners at the two ends of half-edge h, ordered (from, to).
inline std::uint32_t cornerFrom(std::uint32_t h) {
    return h;
}
inline std::uint32_t cornerTo(std::uint32_t h) {
    return h / 3 * 3 + (h % 3 + 1) % 3;
}

// Corners at the same vertex belong to one fan when their faces are partners across an edge
// at that vertex.
UnionFind fansOf(const std::vector<Triangle>& t, const std::vector<std::uint32_t>& partner) {
    UnionFind fans(t.size() * 3);
    for (std::uint32_t a = 0; a < partner.size(); ++a) {
        const std::uint32_t b = partner[a];
        if (b == kNoPartner || b < a) continue;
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

void unpair(std::vector<std::uint32_t>& partner, std::uint32_t h) {
    if (partner[h] == kNoPartner) return;
    partner[partner[h]] = kNoPartner;
    partner[h] = kNoPartner;
}

// After the split a half-edge lands on the edge between the copies of its endpoints, which
// are named by their fans. At a non-manifold edge every such landing spot must hold exactly
// one pair or one unpaired face; anything else would be non-manifold again (or join faces
// the pairing kept apart, possibly against their orientation). Of a crowded spot the first
// pair stays (else the first face); the other pairs are unpaired, and the other unpaired
// faces, which no cut at this edge can separate, are cut off all their edges ("isolated").
// The fans at a vertex depend only on the pairs on its edges, so an edge is judged only when
// no change this round touched its endpoints; otherwise it waits for the recomputed fans
// rather than cutting on stale ones. Returns whether another round is needed.
class CoincidenceSeparator {
  public:
    CoincidenceSeparator(const std::vector<Triangle>& t, const EdgeIncidence& edges,
                         const std::vector<std::uint32_t>& nonManifold, std::size_t vertexCount)
        : t_(t), edges_(edges), nonManifold_(nonManifold), touched_(vertexCount, 0), isolated_(t.size(), 0) {}

    bool round(UnionFind& fans, std::vector<std::uint32_t>& partner, std::uint64_t& isolatedCount) {
        ++round_;
        bool again = false;
        for (std::uint32_t e : nonManifold_) {
            const auto hs = edges_.halfEdges(e);
            if (touched_[halfEdgeFrom(t_, hs[0])] == round_ || touched_[halfEdgeTo(t_, hs[0])] == round_) {
                again = true;
                continue;
            }
            spots_.clear();
            for (std::uint32_t h : hs) {
                std::uint32_t a = fans.find(cornerFrom(h)), b = fans.find(cornerTo(h));
                if (halfEdgeFrom(t_, h) > halfEdgeTo(t_, h)) std::swap(a, b);
                spots_.push_back({{a, b}, h}); // half-edges are in face order; sorting keeps it
            }
            std::sort(spots_.begin(), spots_.end());
            for (std::size_t i = 0; i < spots_.size();) {
                std::size_t j = i;
                while (j < spots_.size() && spots_[j].first == spots_[i].first) ++j;
                if (j - i > 2 || (j - i == 2 && partner[spots_[i].second] != spots_[i + 1].second)) {
                    separate(i, j, partner, isolatedCount);
                    again = true;
                }
                i = j;
            }
        }
        return again;
    }

  private:
    void separate(std::size_t begin, std::size_t end, std::vector<std::uint32_t>& partner,
                  std::uint64_t& isolatedCount) {
        std::uint32_t keep = kNoPartner;
        for (std::size_t k = begin; k < end && keep == kNoPartner; ++k)
            if (partner[spots_[k].second] != kNoPartner) keep = spots_[k].second;
        if (keep == kNoPartner) keep = spots_[begin].second;
        const std::uint32_t keepPartner = partner[keep];
        // Decided before any change: unpairing one half of a pair must not make the other
        // half look like an unpaired face.
        members_.clear();
        for (std::size_t k = begin; k < end; ++k)
            members_.push_back({spots_[k].second, partner[spots_[k].second] != kNoPartner});
        for (const auto& [h, paired] : members_) {
            if (h == keep || h == keepPartner) continue;
            if (paired) {
                touch(h);
                unpair(partner, h);
            } else if (!isolated_[h / 3]) {
                isolated_[h / 3] = 1;
                ++isolatedCount;
                for (std::uint32_t x = h / 3 * 3; x < h / 3 * 3 + 3; ++x) {
                    touch(x);
                    unpair(partner, x);
                }
            }
        }
    }

    void touch(std::uint32_t h) { touched_[halfEdgeFrom(t_, h)] = touched_[halfEdgeTo(t_, h)] = round_; }

    const std::vector<Triangle>& t_;
    const EdgeIncidence& edges_;
    const std::vector<std::uint32_t>& nonManifold_;
    std::vector<std::uint32_t> touched_; // the last round that changed a pair at the vertex
    std::vector<char> isolated_;
    std::uint32_t round_ = 0;
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>> spots_;
    std::vector<std::pair<std::uint32_t, bool>> members_;
};

} // namespace

NonManifoldRepair repairNonManifold(TriangleMesh& mesh, const EdgeIncidence& edges,
                                    std::vector<VertexId>& inputId, bool repair) {
    NonManifoldRepair result;
    std::vector<Triangle>& t = mesh.triangles;
    EdgePairing pairing = pairFacesAtEdges(t, edges);
    std::vector<std::uint32_t>& partner = pairing.partner;
    const std::vector<std::uint32_t>& nonManifold = pairing.nonManifoldEdges;
    result.nonManifoldEdges = nonManifold.size();
    if (!nonManifold.empty()) {
        const auto hs = edges.halfEdges(nonManifold[0]);
        const VertexId a = halfEdgeFrom(t, hs[0]), b = halfEdgeTo(t, hs[0]);
        result.firstProblem = "non-manifold edge (" + std::to_string(hs.size()) + " faces) between " +
                              describeVertex(inputId[a], mesh.positions[a]) + " and " +
                              describeVertex(inputId[b], mesh.positions[b]);
    }

    UnionFind fans = fansOf(t, partner);
    if (repair && !nonManifold.empty()) {
        // Every round that changes something removes pairs, so the loop ends; in practice
        // after one or two rounds. Each round recomputes the fans of the whole mesh, so the
        // bound (one round per half-edge at a non-manifold edge, and one more) is checked rather
        // than trusted: a bug would otherwise be a silent quadratic hang.
        std::uint64_t maxRounds = 1;
        for (std::uint32_t e : nonManifold) maxRounds += edges.halfEdges(e).size();
        CoincidenceSeparator separator(t, edges, nonManifold, mesh.positions.size());
        for (std::uint64_t rounds = 1; separator.round(fans, partner, result.isolatedFaces); ++rounds) {
            if (rounds >= maxRounds)
                throwMeshError("non-manifold repair did not settle within " + std::to_string(maxRounds) +
                               " rounds");
            fans = fansOf(t, partner);
        }
        for (std::uint32_t e : nonManifold) {
            std::uint64_t pairs = 0;
            for (std::uint32_t h : edges.halfEdges(e)) {
                if (partner[h] == kNoPartner)
                    ++result.detachedFaces;
                else if (partner[h] > h)
                    ++pairs;
            }
            if (pairs > 1) result.addedEdges += pairs - 1;
        }
    }

    // Corners in face order: the first fan met at a vertex is the one with the lowest face.
    // Within a face corners go by vertex id, not by position in the face, so that the copies
    // are numbered alike when the orientation pass has flipped the face (a cleaned mesh is
    // then a fixed point of cleaning).
    const std::size_t vertexCount = mesh.positions.size();
    std::vector<VertexId> fanVertex(t.size() * 3, kInvalidId);
    std::vector<char> used(vertexCount, 0), split(vertexCount, 0);
    std::vector<VertexId> firstSplit; // vertices with several fans, in order of discovery
    auto visit = [&](std::uint32_t c) {
        const std::uint32_t root = fans.find(c);
        if (fanVertex[root] != kInvalidId) return;
        const VertexId v = t[c / 3][c % 3];
        if (!used[v]) {
            used[v] = 1;
            fanVertex[root] = v;
            return;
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
    };
    for (std::uint32_t f = 0; f < t.size(); ++f) {
        std::uint32_t order[3] = {0, 1, 2};
        std::sort(order, order + 3, [&](std::uint32_t x, std::uint32_t y) { return t[f][x] < t[f][y]; });
        for (std::uint32_t i : order) visit(3 * f + i);
    }
    if (result.firstProblem.empty() && !firstSplit.empty()) {
        const VertexId v = *std::min_element(firstSplit.begin(), firstSplit.end());
        result.firstProblem = "non-manifold " + describeVertex(inputId[v], mesh.positions[v]) +
                              " (faces around it form several fans)";
    }
    if (!repair) {
        result.addedVertices = 0;
        return result;
    }
    for (std::uint32_t c = 0; c < t.size() * 3; ++c) t[c / 3][c % 3] = fanVertex[fans.find(c)];
    return result;
}

} // namespace mrmesh

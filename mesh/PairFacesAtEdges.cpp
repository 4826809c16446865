#include "mesh/PairFacesAtEdges.h"

#include "mesh/ParityUnionFind.h"

namespace mrmesh {

namespace {
// Each face looks for a partner among the next few faces of its edge only, so a hostile edge
// shared by k faces costs O(k) instead of O(k^2); real non-manifold edges have a handful.
constexpr std::size_t kPartnerCandidates = 32;
} // namespace

EdgePairing pairFacesAtEdges(const std::vector<Triangle>& t, const EdgeIncidence& edges) {
    EdgePairing result;
    result.partner.assign(t.size() * 3, kNoPartner);
    std::vector<std::uint32_t>& partner = result.partner;
    ParityUnionFind parity(t.size());
    // Two faces running an edge the same way need opposite flips to share it.
    auto sameWay = [&](std::uint32_t h, std::uint32_t g) { return halfEdgeFrom(t, h) == halfEdgeFrom(t, g); };

    for (std::uint32_t e = 0; e < edges.edgeCount(); ++e) {
        auto hs = edges.halfEdges(e);
        if (hs.size() > 2) {
            result.nonManifoldEdges.push_back(e);
        } else if (hs.size() == 2) {
            partner[hs[0]] = hs[1];
            partner[hs[1]] = hs[0];
            parity.relate(hs[0] / 3, hs[1] / 3, sameWay(hs[0], hs[1]));
        }
    }

    for (std::uint32_t e : result.nonManifoldEdges) {
        auto hs = edges.halfEdges(e);
        for (const bool closingOnly : {true, false})
            for (std::size_t i = 0; i < hs.size(); ++i) {
                if (partner[hs[i]] != kNoPartner) continue;
                for (std::size_t j = i + 1; j < hs.size() && j <= i + kPartnerCandidates; ++j) {
                    const std::uint32_t a = hs[i], b = hs[j];
                    if (partner[b] != kNoPartner) continue;
                    if (closingOnly && !parity.sameSet(a / 3, b / 3)) continue;
                    if (!parity.admits(a / 3, b / 3, sameWay(a, b))) continue;
                    partner[a] = b;
                    partner[b] = a;
                    parity.relate(a / 3, b / 3, sameWay(a, b));
                    break;
                }
            }
    }
    return result;
}

} // namespace mrmesh

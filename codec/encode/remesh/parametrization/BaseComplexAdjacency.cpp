// Adjacency of K⁰ (Eck et al. §3, §6: points of K⁰ as weights on the base vertices).
#include "codec/encode/remesh/parametrization/BaseComplexAdjacency.h"

#include "mesh/Error.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>

namespace mrmesh {

BaseComplexAdjacency::BaseComplexAdjacency(const BaseComplex& base) : faces_(base.faces) {
    const std::size_t n = base.vertexCount();
    opposite_.assign(3 * faces_.size(), kInvalidId);
    std::unordered_map<std::uint64_t, std::uint32_t> firstSide;
    firstSide.reserve(3 * faces_.size());
    vertexStart_.assign(n + 1, 0);
    for (std::uint32_t f = 0; f < faces_.size(); ++f) {
        const Triangle& t = faces_[f];
        for (int k = 0; k < 3; ++k) {
            if (t[k] >= n) throwMeshError("base face " + std::to_string(f) + " has an invalid vertex");
            if (t[k] == t[(k + 1) % 3])
                throwMeshError("base face " + std::to_string(f) + " repeats vertex " + std::to_string(t[k]));
            ++vertexStart_[t[k] + 1];
        }
    }
    for (std::uint32_t f = 0; f < faces_.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            VertexId a = faces_[f][k], b = faces_[f][(k + 1) % 3];
            std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
            auto [it, inserted] = firstSide.emplace(key, 3 * f + k);
            if (inserted) continue;
            std::uint32_t other = it->second;
            if (other == kInvalidId || opposite_[other] != kInvalidId)
                throwMeshError("base edge " + std::to_string(a) + "-" + std::to_string(b) +
                               " has more than two faces");
            opposite_[other] = 3 * f + k;
            opposite_[3 * f + k] = other;
            it->second = kInvalidId;
        }
    for (std::size_t v = 0; v < n; ++v) vertexStart_[v + 1] += vertexStart_[v];
    vertexFaces_.resize(vertexStart_[n]);
    std::vector<std::uint32_t> fill(vertexStart_.begin(), vertexStart_.end() - 1);
    // Faces in ascending order, so each vertex's list is sorted.
    for (std::uint32_t f = 0; f < faces_.size(); ++f)
        for (int k = 0; k < 3; ++k) vertexFaces_[fill[faces_[f][k]]++] = f;
}

std::optional<Barycentric> BaseComplexAdjacency::expressIn(const BasePoint& p, std::uint32_t g) const {
    const Triangle& from = faces_[p.baseFace];
    const Triangle& to = faces_[g];
    Barycentric out{0, 0, 0};
    double sum = 0;
    bool dropped = false;
    for (int k = 0; k < 3; ++k) {
        if (!(p.bary[k] > kSupportTolerance)) {
            dropped |= p.bary[k] != 0;
            continue;
        }
        auto it = std::find(to.begin(), to.end(), from[k]);
        if (it == to.end()) return std::nullopt;
        out[it - to.begin()] = p.bary[k];
        sum += p.bary[k];
    }
    if (!(sum > 0)) return std::nullopt;
    // Clean weights are copied bit for bit, so moving a point between faces round-trips.
    if (dropped)
        for (double& x : out) x /= sum;
    return out;
}

BasePoint BaseComplexAdjacency::canonical(const BasePoint& p) const {
    int support[3], count = 0;
    for (int k = 0; k < 3; ++k)
        if (p.bary[k] > kSupportTolerance) support[count++] = k;
    std::uint32_t best = p.baseFace;
    if (count == 1) {
        best = facesOfVertex(faces_[p.baseFace][support[0]])[0];
    } else if (count == 2) {
        // The edge between the two supporting corners is edge min(k) when they are adjacent
        // in corner order (0-1, 1-2) and edge 2 for corners 0 and 2.
        int k = (support[0] == 0 && support[1] == 2) ? 2 : support[0];
        std::uint32_t other = opposite_[3 * p.baseFace + k];
        if (other != kInvalidId) best = std::min(best, other / 3);
    }
    std::optional<Barycentric> expressed = expressIn(p, best);
    if (!expressed) throwMeshError("a point of K⁰ has no valid barycentric coordinates");
    return {best, *expressed};
}

} // namespace mrmesh

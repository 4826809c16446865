// Spec §11. The split flags are computed bottom-up in one pass per level over K^j (rule (c)
// needs the children first); the leaves are then found top-down, visiting only the tree of
// split faces, and each leaf is triangulated with the vertices its finer neighbours put on
// its sides. Everything is table lookups in the §9 numbering: no hashing, no geometry.
#include "codec/decode/AdaptiveTriangulation.h"

#include <algorithm>

namespace mrmesh::decode {

namespace {

using Flags = std::vector<std::uint8_t>;

struct Builder {
    const SubdivisionHierarchy& h;
    int depth;                // nonzero.size(): faces of K^depth are never split
    std::vector<Flags> split; // split[j][t] for j < depth
    std::vector<std::uint32_t> ring;
    AdaptiveTriangulation out;

    bool isSplit(int level, std::uint32_t face) const { return level < depth && split[level][face]; }

    // Vertices strictly inside edge g of K^level, in the direction of the leaf's side (against:
    // the side runs b → a). `other` selects the face across in edgeSides: the halves 2g, 2g+1
    // keep the side's agreement with their edges (§9), so the index is the same at every level.
    void appendHanging(int level, std::uint32_t g, int other, bool against) {
        const HierarchyLevel& l = h.levels[level];
        const std::uint32_t side = l.edgeSides[g][other];
        if (side == kNone || !isSplit(level, side / 3)) return;
        appendHanging(level + 1, against ? 2 * g + 1 : 2 * g, other, against);
        ring.push_back(l.newVertex(g));
        appendHanging(level + 1, against ? 2 * g : 2 * g + 1, other, against);
    }

    void emit(std::size_t start, std::size_t n, std::size_t a, std::size_t b, std::size_t c) {
        // Positions in increasing ring order keep the leaf's orientation: any three vertices
        // of a convex polygon, taken in boundary order, turn the same way as the polygon.
        out.triangles.push_back({ring[(start + a) % n], ring[(start + b) % n], ring[(start + c) % n]});
    }

    // The ring is the leaf's boundary: corner 0, hanging vertices of side 0, corner 1, ...
    // With h hanging vertices it gets h + 1 triangles. Three ring vertices are collinear only
    // if they lie on one side, so the zipper below walks two chains that meet at corners X
    // and Y: the side s from Y to X (backward) and the two other sides (forward, through the
    // third corner Z). Every triangle takes two consecutive vertices of one chain and one of
    // the other; the only way to get three on a line is to take a vertex of the far chain at
    // X or Y while the near chain still has vertices on a side through that corner. The apex
    // triangle at X moves both chains off X, and neither chain steps onto Y before the last
    // triangle; choosing s with a hanging vertex (when any side has one) makes the backward
    // chain leave X for a point other than Y.
    void triangulateLeaf(const HierarchyLevel& l, std::uint32_t t, int level) {
        ring.clear();
        std::size_t cornerAt[3], count[3];
        for (int k = 0; k < 3; ++k) {
            cornerAt[k] = ring.size();
            ring.push_back(l.faces[t][k]);
            const std::uint32_t s = l.faceSides[3 * t + k];
            const bool against = (s & 1u) != 0;
            appendHanging(level, s >> 1, against ? 0 : 1, against);
            count[k] = ring.size() - cornerAt[k] - 1;
        }
        ++out.leaves;
        const std::size_t n = ring.size();
        if (n == 3) {
            out.triangles.push_back({ring[0], ring[1], ring[2]});
            return;
        }
        const int s = int(std::max_element(count, count + 3) - count);
        const std::size_t start = cornerAt[(s + 1) % 3];     // X
        const std::size_t y = (cornerAt[s] + n - start) % n; // Y, relative to X
        emit(start, n, 0, 1, n - 1);
        std::size_t i = 1, k = n - 1; // the remaining polygon is i, i+1, ..., k
        while (k - i >= 3) {
            const bool forward = i + 1 < y, backward = k - 1 > y;
            // Advance the chain that is behind in proportion, for less slender triangles.
            const bool takeForward =
                forward && (!backward || std::uint64_t(i) * (n - y) <= std::uint64_t(n - k) * y);
            if (takeForward) {
                emit(start, n, i, i + 1, k);
                ++i;
            } else {
                emit(start, n, i, k - 1, k);
                --k;
            }
        }
        emit(start, n, i, i + 1, k);
    }
};

} // namespace

AdaptiveTriangulation buildAdaptiveTriangulation(const SubdivisionHierarchy& h, format::Wavelet wavelet,
                                                 const std::vector<std::vector<std::uint8_t>>& nonzero) {
    Builder b{h, int(nonzero.size()), {}, {}, {}};
    const int depth = b.depth;
    auto carries = [&](int j, std::uint32_t e) { return e < nonzero[j].size() && nonzero[j][e] != 0; };

    // D(v) of §11, only needed for rule (b). Levels fit a signed byte (J ≤ 15).
    std::vector<std::int8_t> highest;
    const bool lifted = wavelet == format::Wavelet::Lifted;
    if (lifted && depth > 0) {
        highest.assign(h.levels[depth].vertexCount, -1);
        for (int j = 0; j < depth; ++j) {
            const HierarchyLevel& l = h.levels[j];
            for (std::uint32_t e = 0; e < l.edgeCount(); ++e)
                if (carries(j, e))
                    for (std::uint32_t v : l.edges[e]) highest[v] = std::int8_t(j);
        }
    }

    b.split.resize(depth);
    for (int j = depth - 1; j >= 0; --j) {
        const HierarchyLevel& l = h.levels[j];
        const std::uint32_t F = std::uint32_t(l.faces.size());
        Flags& split = b.split[j];
        split.assign(F, 0);
        const Flags* children = j + 1 < depth ? &b.split[j + 1] : nullptr;
        for (std::uint32_t t = 0; t < F; ++t) {
            bool s = false;
            for (int k = 0; k < 3 && !s; ++k) s = carries(j, l.faceSides[3 * t + k] >> 1); // (a)
            if (lifted)                                                                    // (b)
                for (int k = 0; k < 3 && !s; ++k)
                    s = highest[l.faces[t][k]] > j || highest[l.newVertex(l.faceSides[3 * t + k] >> 1)] > j;
            if (children && !s) { // (c)
                const std::uint8_t* c = children->data() + 4 * std::size_t(t);
                s = (c[0] | c[1] | c[2] | c[3]) != 0;
            }
            split[t] = s;
        }
    }

    // Top-down through the split faces only: sparse coefficients visit few faces here.
    std::vector<std::uint32_t> frontier(h.levels[0].faces.size()), next;
    for (std::uint32_t t = 0; t < frontier.size(); ++t) frontier[t] = t;
    for (int j = 0; !frontier.empty(); ++j) {
        next.clear();
        const HierarchyLevel& l = h.levels[j];
        for (std::uint32_t t : frontier) {
            if (b.isSplit(j, t))
                for (std::uint32_t c = 0; c < 4; ++c) next.push_back(4 * t + c);
            else
                b.triangulateLeaf(l, t, j);
        }
        frontier.swap(next);
    }

    // Every vertex of the triangulation is a leaf corner; hanging vertices are corners of
    // finer leaves, so the triangles name them all.
    std::vector<std::uint8_t> used(h.levels[depth].vertexCount, 0);
    for (const Face& f : b.out.triangles)
        for (std::uint32_t v : f) used[v] = 1;
    for (std::uint32_t v = 0; v < used.size(); ++v)
        if (used[v]) b.out.vertices.push_back(v);
    return std::move(b.out);
}

} // namespace mrmesh::decode

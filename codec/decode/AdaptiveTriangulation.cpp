// Spec §11. The split flags are computed bottom-up in one pass per level over K^j (rule (c)
// needs the children first); the leaves are then found top-down, visiting only the tree of
// split faces, and each leaf is triangulated with the vertices its finer neighbours put on
// its sides. Everything is table lookups in the §9 numbering: no hashing, no geometry.
//
// One implementation serves both hierarchies: a `Levels` view gives face corners, face sides,
// edge endpoints and counts. Neither needs edge-to-face tables: whether the face across a
// leaf's side is split is read from per-edge flags set by the top-down pass.
#include "codec/decode/AdaptiveTriangulation.h"

#include <algorithm>

namespace mrmesh::decode {

namespace {

using Flags = format::Vector<std::uint8_t>;

// The view of SubdivisionHierarchy.
struct FullLevels {
    const SubdivisionHierarchy& h;
    std::uint32_t faceCount(int j) const { return std::uint32_t(h.levels[j].faces.size()); }
    std::uint32_t edgeCount(int j) const { return h.levels[j].edgeCount(); }
    std::uint32_t vertexCount(int j) const { return h.levels[j].vertexCount; }
    std::uint32_t side(int j, std::uint32_t t, int k) const { return h.levels[j].faceSides[3 * t + k]; }
    std::uint32_t corner(int j, std::uint32_t t, int k) const { return h.levels[j].faces[t][k]; }
    Face face(int j, std::uint32_t t) const { return h.levels[j].faces[t]; }
    const std::array<std::uint32_t, 2>& edge(int j, std::uint32_t e) const { return h.levels[j].edges[e]; }
};

// The view of LeanHierarchy.
struct LeanLevels {
    const LeanHierarchy& h;
    std::uint32_t faceCount(int j) const { return h.levels[j].faceCount(); }
    std::uint32_t edgeCount(int j) const { return std::uint32_t(h.levels[j].edges.size()); }
    std::uint32_t vertexCount(int j) const { return h.vertexCounts[j]; }
    std::uint32_t side(int j, std::uint32_t t, int k) const { return h.levels[j].faceSides[3 * t + k]; }
    std::uint32_t corner(int j, std::uint32_t t, int k) const { return h.levels[j].corner(t, k); }
    // Also for the faces of K^depth, whose level has no tables: children of K^{depth-1}'s.
    Face face(int j, std::uint32_t t) const {
        if (j < int(h.levels.size())) return {corner(j, t, 0), corner(j, t, 1), corner(j, t, 2)};
        Face children[4];
        childFaces(h.levels[j - 1], t >> 2, children);
        return children[t & 3u];
    }
    const Edge& edge(int j, std::uint32_t e) const { return h.levels[j].edges[e]; }
};

template <class Levels> struct Builder {
    const Levels& h;
    int depth;                       // nonzero.size(): faces of K^depth are never split
    format::Vector<Flags> split;     // split[j][t] for j < depth
    format::Vector<Flags> edgeSplit; // edgeSplit[j][e]: a face of K^j with side e is split
    format::Vector<std::uint32_t> ring;
    AdaptiveTriangulation out;

    // Vertices strictly inside edge g of K^level, in the direction of the leaf's side (against:
    // the side runs b → a). The leaf and all its descendants are unsplit (rule (c)), so edge g
    // or its halves are subdivided exactly when the face across is split: edgeSplit says so.
    // The halves 2g, 2g+1 keep the side's agreement with their edges (§9).
    void appendHanging(int level, std::uint32_t g, bool against) {
        if (level >= depth || !edgeSplit[level][g]) return;
        appendHanging(level + 1, against ? 2 * g + 1 : 2 * g, against);
        ring.push_back(h.vertexCount(level) + g);
        appendHanging(level + 1, against ? 2 * g : 2 * g + 1, against);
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
    void triangulateLeaf(std::uint32_t t, int level) {
        triangulateLeafCorners(t, level);
        out.baseFaces.resize(out.triangles.size(), ancestorFace(t, level, 0));
    }

    void triangulateLeafCorners(std::uint32_t t, int level) {
        const Face corners = h.face(level, t);
        if (level >= depth) { // K^depth: nothing finer, so no hanging vertices
            ++out.leaves;
            out.triangles.push_back(corners);
            return;
        }
        ring.clear();
        std::size_t cornerAt[3], count[3];
        for (int k = 0; k < 3; ++k) {
            cornerAt[k] = ring.size();
            ring.push_back(corners[k]);
            const std::uint32_t s = h.side(level, t, k);
            appendHanging(level, s >> 1, (s & 1u) != 0);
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

    void computeSplitFlags(bool lifted, const format::Vector<Flags>& nonzero) {
        auto carries = [&](int j, std::uint32_t e) { return e < nonzero[j].size() && nonzero[j][e] != 0; };
        // D(v) of §11, only needed for rule (b). Levels fit a signed byte (J ≤ 15).
        format::Vector<std::int8_t> highest;
        if (lifted && depth > 0) {
            highest.assign(h.vertexCount(depth), -1);
            for (int j = 0; j < depth; ++j)
                for (std::uint32_t e = 0; e < nonzero[j].size() && e < h.edgeCount(j); ++e)
                    if (nonzero[j][e])
                        for (std::uint32_t v : h.edge(j, e)) highest[v] = std::int8_t(j);
        }
        split.resize(depth);
        for (int j = depth - 1; j >= 0; --j) {
            const std::uint32_t F = h.faceCount(j), V = h.vertexCount(j);
            Flags& flags = split[j];
            flags.resize(F);
            const std::uint8_t* children = j + 1 < depth ? split[j + 1].data() : nullptr;
            for (std::uint32_t t = 0; t < F; ++t) {
                bool s = false;
                for (int k = 0; k < 3 && !s; ++k) s = carries(j, h.side(j, t, k) >> 1); // (a)
                if (lifted)                                                             // (b)
                    for (int k = 0; k < 3 && !s; ++k)
                        s = highest[h.corner(j, t, k)] > j || highest[V + (h.side(j, t, k) >> 1)] > j;
                if (children && !s) { // (c)
                    const std::uint8_t* c = children + 4 * std::size_t(t);
                    s = (c[0] | c[1] | c[2] | c[3]) != 0;
                }
                flags[t] = s;
            }
        }
    }

    void run(bool lifted, const format::Vector<Flags>& nonzero) {
        computeSplitFlags(lifted, nonzero);
        // Top-down through the split faces only: sparse coefficients visit few faces here.
        // First every level's faces with a split parent (increasing, as children 4t + c of an
        // increasing list are), marking the sides of the split ones; then the leaves, level
        // by level in that order, once every finer edge flag is known.
        format::Vector<format::Vector<std::uint32_t>> visited(1);
        visited[0].resize(h.faceCount(0));
        for (std::uint32_t t = 0; t < visited[0].size(); ++t) visited[0][t] = t;
        edgeSplit.resize(depth);
        for (int j = 0; j < depth; ++j) {
            edgeSplit[j].assign(h.edgeCount(j), 0);
            format::Vector<std::uint32_t> next;
            for (std::uint32_t t : visited[j])
                if (split[j][t]) {
                    for (int k = 0; k < 3; ++k) edgeSplit[j][h.side(j, t, k) >> 1] = 1;
                    for (std::uint32_t c = 0; c < 4; ++c) next.push_back(4 * t + c);
                }
            if (next.empty()) break;
            visited.push_back(std::move(next));
        }
        for (int j = 0; j < int(visited.size()); ++j)
            for (std::uint32_t t : visited[j])
                if (j >= depth || !split[j][t]) triangulateLeaf(t, j);

        // Every vertex of the triangulation is a leaf corner; hanging vertices are corners of
        // finer leaves, so the triangles name them all.
        format::Vector<std::uint8_t> used(h.vertexCount(depth), 0);
        for (const Face& f : out.triangles)
            for (std::uint32_t v : f) used[v] = 1;
        for (std::uint32_t v = 0; v < used.size(); ++v)
            if (used[v]) out.vertices.push_back(v);
    }
};

template <class Levels>
AdaptiveTriangulation triangulate(const Levels& levels, format::Wavelet wavelet,
                                  const format::Vector<Flags>& nonzero) {
    Builder<Levels> b{levels, int(nonzero.size()), {}, {}, {}, {}};
    b.run(wavelet == format::Wavelet::Lifted, nonzero);
    return std::move(b.out);
}

} // namespace

AdaptiveTriangulation buildAdaptiveTriangulation(const SubdivisionHierarchy& h, format::Wavelet wavelet,
                                                 const CoefficientFlags& nonzero) {
    return triangulate(FullLevels{h}, wavelet, nonzero);
}

AdaptiveTriangulation buildAdaptiveTriangulation(const LeanHierarchy& h, format::Wavelet wavelet,
                                                 const CoefficientFlags& nonzero) {
    return triangulate(LeanLevels{h}, wavelet, nonzero);
}

} // namespace mrmesh::decode

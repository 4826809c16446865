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

// The view of SubdivisionHierarchy. The encoder computes its checkpoints' face counts through
// it with the dense split flags, the decoder through LeanLevels with the sparse ones, so every
// decode of a file checks the two against each other (Decoder.cpp compares with CKPT).
struct FullLevels {
    static constexpr bool kSparseSplitFlags = false;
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
    static constexpr bool kSparseSplitFlags = true;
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

    // The same flags without visiting every face (the decoder's path, LeanLevels): a face is
    // split iff a face of its subtree meets rule (a) or (b) at its own level, so the faces
    // meeting them are found from the non-zero coefficients (the faces beside their edges; with
    // lifting, the faces having an endpoint as a corner or a side's new vertex, level by level
    // below that endpoint's D) and their ancestors t >> 2, t >> 4, ... are marked. The work is
    // about the coefficients times J; the only passes over whole levels are the byte scans of
    // the flags and the clearing of the arrays.
    struct Incidence { // faces of K⁰ beside each base edge and around each base vertex
        format::Vector<std::array<std::uint32_t, 2>> edgeFaces;
        format::Vector<std::uint32_t> vertexStart, vertexFaces;
    };

    Incidence baseIncidence() const {
        Incidence in;
        const std::uint32_t F = h.faceCount(0), V = h.vertexCount(0);
        in.edgeFaces.assign(h.edgeCount(0), {kNone, kNone});
        in.vertexStart.assign(V + 1, 0);
        for (std::uint32_t t = 0; t < F; ++t)
            for (int k = 0; k < 3; ++k) {
                auto& slot = in.edgeFaces[h.side(0, t, k) >> 1];
                (slot[0] == kNone ? slot[0] : slot[1]) = t;
                ++in.vertexStart[h.corner(0, t, k) + 1];
            }
        for (std::uint32_t v = 0; v < V; ++v) in.vertexStart[v + 1] += in.vertexStart[v];
        in.vertexFaces.resize(in.vertexStart[V]);
        format::Vector<std::uint32_t> fill(in.vertexStart.begin(), in.vertexStart.end() - 1);
        for (std::uint32_t t = 0; t < F; ++t)
            for (int k = 0; k < 3; ++k) in.vertexFaces[fill[h.corner(0, t, k)]++] = t;
        return in;
    }

    static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

    // The one or two faces of K^j having edge e as a side, by the §9 table: a half of edge p of
    // K^{j-1} lies in the corner child at the corner it touches of each face beside p; inner
    // edge k of face t lies in the middle child and in corner child k + 1.
    void facesOfEdge(const Incidence& in, int j, std::uint32_t e, std::uint32_t out[2]) const {
        if (j == 0) {
            out[0] = in.edgeFaces[e][0], out[1] = in.edgeFaces[e][1];
            return;
        }
        const std::uint32_t E = h.edgeCount(j - 1);
        if (e >= 2 * E) {
            const std::uint32_t t = (e - 2 * E) / 3, k = (e - 2 * E) % 3;
            out[0] = 4 * t + 3, out[1] = 4 * t + (k + 1) % 3;
            return;
        }
        std::uint32_t parents[2];
        facesOfEdge(in, j - 1, e >> 1, parents);
        for (int i = 0; i < 2; ++i) {
            out[i] = kNone;
            const std::uint32_t t = parents[i];
            if (t == kNone) continue;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t s = h.side(j - 1, t, k);
                if ((s >> 1) != (e >> 1)) continue;
                // The near half (touching corner k) is 2p when the side agrees with p, 2p+1 otherwise.
                const bool near = ((s & 1u) != 0) == ((e & 1u) != 0);
                out[i] = 4 * t + (near ? std::uint32_t(k) : std::uint32_t(k + 1) % 3);
                break;
            }
        }
    }

    void markWithAncestors(int j, std::uint32_t t) {
        for (; j >= 0 && !split[j][t]; --j, t >>= 2) split[j][t] = 1;
    }

    void computeSplitFlagsSparse(bool lifted, const format::Vector<Flags>& nonzero) {
        split.resize(depth);
        for (int j = 0; j < depth; ++j) split[j].assign(h.faceCount(j), 0);
        const Incidence in = baseIncidence();
        format::Vector<std::int8_t> highest;
        format::Vector<std::uint32_t> touched; // the endpoints of non-zero coefficients
        if (lifted) highest.assign(h.vertexCount(depth), -1);
        std::uint32_t faces[2];
        for (int j = 0; j < depth; ++j) {
            const std::uint32_t n = std::min<std::uint32_t>(std::uint32_t(nonzero[j].size()), h.edgeCount(j));
            const std::uint8_t* flags = nonzero[j].data();
            for (std::uint32_t e = 0; e < n; ++e) {
                if (!flags[e]) continue;
                facesOfEdge(in, j, e, faces); // (a)
                for (std::uint32_t t : faces)
                    if (t != kNone) markWithAncestors(j, t);
                if (lifted)
                    for (std::uint32_t v : h.edge(j, e)) {
                        if (highest[v] < 0) touched.push_back(v);
                        highest[v] = std::int8_t(j);
                    }
            }
        }
        if (!lifted) return;
        // (b): every face of K^j, j < D(v), with v as a corner or as its side's new vertex.
        format::Vector<std::uint32_t> fan, next;
        for (std::uint32_t v : touched) {
            const int d = highest[v];
            if (d <= 0) continue; // D(v) = 0 splits nothing coarser than K⁰'s own faces by (b)
            int born = 0;         // the level where v first is a vertex
            while (v >= h.vertexCount(born)) ++born;
            fan.clear();
            if (born == 0) {
                fan.assign(in.vertexFaces.begin() + in.vertexStart[v],
                           in.vertexFaces.begin() + in.vertexStart[v + 1]);
            } else {
                // v is the new vertex of edge p of K^{born-1}: the faces beside p have it on a side
                // (rule (b) at level born - 1), and their children touching it are its fan.
                const std::uint32_t p = v - h.vertexCount(born - 1);
                facesOfEdge(in, born - 1, p, faces);
                for (std::uint32_t t : faces) {
                    if (t == kNone) continue;
                    if (born - 1 < d) markWithAncestors(born - 1, t);
                    for (int k = 0; k < 3; ++k)
                        if ((h.side(born - 1, t, k) >> 1) == p) {
                            fan.push_back(4 * t + std::uint32_t(k));
                            fan.push_back(4 * t + std::uint32_t(k + 1) % 3);
                            fan.push_back(4 * t + 3);
                        }
                }
            }
            for (int j = born; j < d; ++j) {
                for (std::uint32_t t : fan) markWithAncestors(j, t);
                if (j + 1 >= d) break;
                next.clear();
                for (std::uint32_t t : fan)
                    for (int k = 0; k < 3; ++k)
                        if (h.corner(j, t, k) == v) next.push_back(4 * t + std::uint32_t(k));
                fan.swap(next);
            }
        }
    }

    void run(bool lifted, const format::Vector<Flags>& nonzero) {
        if constexpr (Levels::kSparseSplitFlags)
            computeSplitFlagsSparse(lifted, nonzero);
        else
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

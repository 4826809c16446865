// The optimized decoder against a straightforward reference decode, bit for bit: positions
// (double and float), indices and normals of the uniform K^L and of the adaptive output. The
// reference is the decoder as first written, kept here: the full SubdivisionHierarchy, dense
// per-level coefficients through synthesizeLevel(), the §11 triangulation with edge-to-face
// tables, and normals from materialized faces.
#include "codec/decode/Decoder.h"
#include "support/MrmFixtures.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace mrmesh;
using namespace mrmesh::decode;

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

AdaptiveTriangulation referenceTriangulation(const SubdivisionHierarchy& h, format::Wavelet wavelet,
                                             const CoefficientFlags& nonzero) {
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

struct Reference {
    std::vector<double> positions;
    std::vector<float> positionsF, normals;
    std::vector<std::uint32_t> indices;
};

// The reference decode of segments 1..k to level `depth`; adaptive: the §11 output.
Reference referenceDecode(const format::MrmFile& f, std::uint32_t k, int depth, bool adaptive) {
    std::vector<Face> faces(f.base.faces.begin(), f.base.faces.end());
    SubdivisionHierarchy h;
    REQUIRE(
        buildSubdivisionHierarchy(faces, std::uint32_t(f.base.positions.size()), depth, 1u << 30, h).ok());
    std::vector<Vec3d> c(f.base.positions.size());
    for (std::size_t i = 0; i < c.size(); ++i)
        for (int a = 0; a < 3; ++a)
            c[i][a] = f.header.origin[a] + f.header.baseStep * double(f.base.positions[i][a]);
    CoefficientFlags nonzero(depth);
    for (int j = 0; j < depth; ++j) {
        std::vector<Vec3d> w(h.levels[j].edgeCount(), Vec3d{0, 0, 0});
        nonzero[j].assign(h.levels[j].edgeCount(), 0);
        for (std::uint32_t s = 0; s < k; ++s)
            if (f.segments[s].level == j)
                for (std::size_t i = 0; i < f.segments[s].edges.size(); ++i) {
                    const std::uint32_t e = f.segments[s].edges[i];
                    for (int a = 0; a < 3; ++a)
                        w[e][a] = f.header.levelStep[j] * double(f.segments[s].values[i][a]);
                    nonzero[j][e] = f.segments[s].values[i] != format::QuantizedVec{0, 0, 0};
                }
        synthesizeLevel(h, j, f.header.wavelet, w, c);
    }
    std::vector<Vec3d> p;
    std::vector<Face> t;
    if (!adaptive) {
        p = c;
        t = h.levels[depth].faces;
    } else {
        const AdaptiveTriangulation at = referenceTriangulation(h, f.header.wavelet, nonzero);
        std::vector<std::uint32_t> compact(c.size(), kNone);
        for (std::uint32_t i = 0; i < at.vertices.size(); ++i) {
            compact[at.vertices[i]] = i;
            p.push_back(c[at.vertices[i]]);
        }
        for (Face x : at.triangles) {
            for (std::uint32_t& v : x) v = compact[v];
            t.push_back(x);
        }
    }
    std::vector<Vec3d> n(p.size(), Vec3d{0, 0, 0});
    for (const Face& x : t) {
        const Vec3d &a = p[x[0]], &b = p[x[1]], &d = p[x[2]];
        const Vec3d u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
        const Vec3d cr{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        for (std::uint32_t i : x)
            for (int a = 0; a < 3; ++a) n[i][a] += cr[a];
    }
    Reference r;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double length = std::sqrt(n[i][0] * n[i][0] + n[i][1] * n[i][1] + n[i][2] * n[i][2]);
        for (int a = 0; a < 3; ++a) {
            r.positions.push_back(p[i][a]);
            r.positionsF.push_back(float(p[i][a]));
            r.normals.push_back(length > 0 && std::isfinite(length) ? float(n[i][a] / length) : 0.0f);
        }
    }
    for (const Face& x : t)
        for (std::uint32_t v : x) r.indices.push_back(v);
    return r;
}

template <class T> bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void checkAgainstReference(const format::MrmFile& f, const LodRequest& request, bool adaptive,
                           std::uint32_t k, int depth) {
    LodDecoder d;
    DecodeOptions options;
    options.adaptive = adaptive;
    REQUIRE(d.prepare(f, request, options).ok());
    REQUIRE(d.checkpoint() == k);
    REQUIRE(d.level() == depth);
    const Reference r = referenceDecode(f, k, depth, adaptive && request.mode != LodMode::Level);
    Reference o;
    o.positions.resize(3 * d.vertexCount());
    o.positionsF.resize(3 * d.vertexCount());
    o.normals.resize(3 * d.vertexCount());
    o.indices.resize(3 * d.triangleCount());
    d.writePositions(o.positions.data());
    d.writePositions(o.positionsF.data());
    d.writeNormals(o.normals.data());
    d.writeIndices(o.indices.data());
    CHECK(sameBits(o.positions, r.positions));
    CHECK(sameBits(o.positionsF, r.positionsF));
    CHECK(sameBits(o.normals, r.normals));
    CHECK(o.indices == r.indices);
}

// A file over `mesh` with random sparse coefficients in two interleaved segments per level
// (every other coefficient in each), checkpoint counts from the reference triangulation.
format::MrmFile randomFile(const TriangleMesh& mesh, int J, format::Wavelet wavelet, double p,
                           std::uint32_t seed) {
    format::MrmFile f = test::fileWithBase(mesh, J, wavelet);
    format::Header& hd = f.header;
    std::vector<Face> faces(f.base.faces.begin(), f.base.faces.end());
    SubdivisionHierarchy h;
    REQUIRE(buildSubdivisionHierarchy(faces, hd.baseVertexCount, J, 1u << 30, h).ok());
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pick(0, 1);
    std::uniform_int_distribution<int> value(-300, 300);
    for (int j = 0; j < J; ++j) {
        format::Segment s[2];
        int n = 0;
        for (std::uint32_t e = 0; e < h.levels[j].edgeCount(); ++e)
            if (pick(rng) < p) {
                format::Segment& to = s[n++ % 2];
                to.level = std::uint8_t(j);
                to.edges.push_back(e);
                // Some zero components and explicit zero coefficients (§7 allows them).
                format::QuantizedVec q{value(rng), value(rng) % 3, value(rng)};
                if (n % 7 == 0) q = {0, 0, 0};
                to.values.push_back(q);
            }
        for (format::Segment& x : s) {
            x.level = std::uint8_t(j);
            f.segments.push_back(std::move(x));
        }
    }
    hd.segmentCount = std::uint32_t(f.segments.size());
    std::uint64_t coefficients = 0;
    for (std::uint32_t k = 0; k <= hd.segmentCount; ++k) {
        format::Checkpoint c;
        if (k > 0) {
            coefficients += f.segments[k - 1].edges.size();
            c.level = f.segments[k - 1].level;
        }
        c.coefficients = coefficients;
        c.endOffset = 1000 + k;
        c.errorBound = 1.0 / double(1 + k);
        f.checkpoints.push_back(c);
    }
    hd.coefficientCount = coefficients;
    f.reachedCheckpoint = hd.segmentCount;
    f.complete = true;
    // CKPT faces and vertices: what the reference triangulation gives.
    for (std::uint32_t k = 0; k <= hd.segmentCount; ++k) {
        int deepest = -1;
        for (std::uint32_t c = 0; c < k; ++c)
            for (const format::QuantizedVec& q : f.segments[c].values)
                if (q != format::QuantizedVec{0, 0, 0}) deepest = std::max<int>(deepest, f.segments[c].level);
        const Reference r = referenceDecode(f, k, deepest + 1, true);
        f.checkpoints[k].faces = r.indices.size() / 3;
        f.checkpoints[k].vertices = r.positions.size() / 3;
    }
    return f;
}

} // namespace

TEST_CASE("optimizedDecodesAreBitIdenticalToTheReferenceSynthesis") {
    const TriangleMesh meshes[] = {test::icosphere(0), test::grid(3, 2), test::disk(2, 7),
                                   test::merged(test::cube(), test::translated(test::grid(2, 2), {3, 0, 0}))};
    for (format::Wavelet wavelet : {format::Wavelet::Lazy, format::Wavelet::Lifted})
        for (int m = 0; m < 4; ++m)
            for (double p : {0.02, 0.3, 1.0}) {
                CAPTURE(int(wavelet));
                CAPTURE(m);
                CAPTURE(p);
                const int J = 4;
                const format::MrmFile f = randomFile(meshes[m], J, wavelet, p, 17 + m);
                for (std::uint32_t k : {0u, 1u, 3u, f.header.segmentCount}) {
                    CAPTURE(k);
                    format::MrmFile prefix = f;
                    prefix.segments.resize(k);
                    prefix.reachedCheckpoint = k;
                    prefix.complete = k == f.header.segmentCount;
                    int deepest = -1;
                    for (std::uint32_t c = 0; c < k; ++c)
                        for (const format::QuantizedVec& q : f.segments[c].values)
                            if (q != format::QuantizedVec{0, 0, 0})
                                deepest = std::max<int>(deepest, f.segments[c].level);
                    checkAgainstReference(prefix, {}, true, k, deepest + 1);  // adaptive
                    checkAgainstReference(prefix, {}, false, k, deepest + 1); // uniform, deepest level
                }
                // Uniform K^L with every coefficient below L, including levels past the deepest.
                for (int L = 0; L <= J; ++L) {
                    CAPTURE(L);
                    LodRequest level;
                    level.mode = LodMode::Level;
                    level.level = L;
                    checkAgainstReference(f, level, false, L == 0 ? 0 : 2 * L, L);
                }
            }
}

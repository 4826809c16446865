// The three steps of the glue (see the header).
#include "codec/encode/remesh/creases/CreaseGlue.h"

#include "codec/encode/remesh/paths/CutParts.h"
#include "mesh/Error.h"
#include "mesh/HalfedgeMesh.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace mrmesh {

namespace {

std::uint64_t directedKey(VertexId a, VertexId b) {
    return (std::uint64_t(a) << 32) | b;
}

// Two points of one crease edge at arc-length fractions closer than this are one point: both
// sides computed it from the same two end positions.
constexpr double kSameFraction = 1e-9;

struct UnionFind {
    std::vector<VertexId> parent;
    void grow(std::size_t n) {
        const std::size_t old = parent.size();
        parent.resize(n);
        std::iota(parent.begin() + std::ptrdiff_t(old), parent.end(), VertexId(old));
    }
    VertexId find(VertexId v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    }
    void unite(VertexId a, VertexId b) {
        a = find(a), b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

// One side of a crease edge of M: the M' boundary chain between the copies of its two ends.
struct Side {
    VertexId from = kInvalidId, to = kInvalidId; // along the boundary (M's orientation)
    std::vector<VertexId> inner;
};

class Glue {
  public:
    Glue(const Parametrization& p, const CreaseCut& cut) : q_(p), cut_(cut) {}

    void matchPoints(CreaseGlueStats& stats);
    void unifyBaseVertices(const HarmonicMapOptions& harmonic, CreaseGlueStats& stats);
    void separateSheets(const HarmonicMapOptions& harmonic, CreaseGlueStats& stats);
    Parametrization identify();

  private:
    VertexId original(VertexId v) const { return cut_.originalVertex[v]; }
    bool isAnchor(VertexId v) const { return v < cut_.mesh.vertexCount(); }
    // The chain of a side from the end with the lower vertex of M, with arc-length fractions.
    std::vector<std::pair<VertexId, double>> ordered(const Side& s) const;
    VertexId splitBoundaryEdge(VertexId u, VertexId w, const Vec3& at);

    Parametrization q_;
    const CreaseCut& cut_;
    std::unordered_map<std::uint64_t, FaceId> boundaryFace_; // directed boundary edge -> its face
    std::vector<std::uint8_t>
        onMeshBoundary_; // per M' vertex: its outgoing cut-boundary edge is M's boundary
    UnionFind same_;
};

std::vector<std::pair<VertexId, double>> Glue::ordered(const Side& s) const {
    std::vector<VertexId> chain{s.from};
    chain.insert(chain.end(), s.inner.begin(), s.inner.end());
    chain.push_back(s.to);
    if (original(s.from) > original(s.to)) std::reverse(chain.begin(), chain.end());
    const Vec3 &lo = q_.mesh.positions[chain.front()], &hi = q_.mesh.positions[chain.back()];
    const double length = distance(lo, hi);
    std::vector<std::pair<VertexId, double>> out;
    for (VertexId v : chain)
        out.emplace_back(v, length > 0 ? distance(q_.mesh.positions[v], lo) / length : 0.0);
    out.front().second = 0;
    out.back().second = 1;
    return out;
}

VertexId Glue::splitBoundaryEdge(VertexId u, VertexId w, const Vec3& at) {
    if (!boundaryFace_.count(directedKey(u, w))) std::swap(u, w);
    auto it = boundaryFace_.find(directedKey(u, w));
    if (it == boundaryFace_.end())
        throwMeshError("crease glue: a crease edge of M' is not on the cut boundary");
    const FaceId f = it->second;
    boundaryFace_.erase(it);
    Triangle& t = q_.mesh.triangles[f];
    int k = 0;
    while (k < 3 && !(t[k] == u && t[(k + 1) % 3] == w)) ++k;
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const Vec3 &pu = q_.mesh.positions[u], &pw = q_.mesh.positions[w];
    const double length = distance(pu, pw);
    const double mu = length > 0 ? std::clamp(distance(at, pu) / length, 0.0, 1.0) : 0.5;
    const VertexId m = VertexId(q_.mesh.positions.size());
    q_.mesh.positions.push_back(at);
    const Barycentric bu = q_.cornerParams[3 * f + k], bw = q_.cornerParams[3 * f + k1],
                      bz = q_.cornerParams[3 * f + k2];
    const Barycentric bm{(1 - mu) * bu[0] + mu * bw[0], (1 - mu) * bu[1] + mu * bw[1],
                         (1 - mu) * bu[2] + mu * bw[2]};
    const VertexId z = t[k2];
    t[k1] = m;
    q_.cornerParams[3 * f + k1] = bm;
    const FaceId g = FaceId(q_.mesh.triangles.size());
    q_.mesh.triangles.push_back({m, w, z});
    q_.cornerParams.insert(q_.cornerParams.end(), {bm, bw, bz});
    q_.baseFaceOfFace.push_back(q_.baseFaceOfFace[f]);
    boundaryFace_[directedKey(u, m)] = f;
    boundaryFace_[directedKey(m, w)] = g;
    // The face's edge w -> z moved to g with w.
    if (auto wz = boundaryFace_.find(directedKey(w, z)); wz != boundaryFace_.end()) wz->second = g;
    return m;
}

void Glue::matchPoints(CreaseGlueStats& stats) {
    const HalfedgeMesh he(q_.mesh);
    boundaryFace_.clear();
    for (HalfedgeId h = 0; h < he.halfedgeCount(); ++h)
        if (he.isBoundaryHalfedge(h))
            boundaryFace_[directedKey(he.from(h), he.to(h))] = HalfedgeMesh::face(h);

    // The sides of every edge of M on the cut boundary, by the edge's two vertices of M.
    std::unordered_map<std::uint64_t, std::vector<Side>> sides;
    for (const std::vector<HalfedgeId>& loop : he.boundaryLoops()) {
        std::size_t first = 0;
        while (first < loop.size() && !isAnchor(he.from(loop[first]))) ++first;
        if (first == loop.size()) throwMeshError("crease glue: a boundary loop of M' holds no vertex of M");
        Side s;
        s.from = he.from(loop[first]);
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const VertexId v = he.to(loop[(first + i) % loop.size()]);
            if (!isAnchor(v)) {
                s.inner.push_back(v);
                continue;
            }
            s.to = v;
            const VertexId a = original(s.from), b = original(s.to);
            sides[directedKey(std::min(a, b), std::max(a, b))].push_back(s);
            s = Side{};
            s.from = v;
        }
    }

    onMeshBoundary_.assign(q_.mesh.vertexCount(), 0);
    for (const auto& [key, list] : sides)
        if (list.size() == 1) {
            onMeshBoundary_[list[0].from] = 1;
            for (VertexId v : list[0].inner) onMeshBoundary_[v] = 1;
        }
    same_.grow(q_.mesh.vertexCount());
    std::vector<VertexId> firstCopy(cut_.mesh.vertexCount(), kInvalidId);
    for (VertexId v = 0; v < cut_.mesh.vertexCount(); ++v) {
        VertexId& c = firstCopy[original(v)];
        if (c == kInvalidId)
            c = v;
        else
            same_.unite(c, v);
    }

    // Deterministic order: by the edge of M.
    std::vector<std::uint64_t> keys;
    for (const auto& [key, list] : sides)
        if (list.size() > 1) keys.push_back(key);
    std::sort(keys.begin(), keys.end());
    std::vector<std::pair<VertexId, VertexId>> pairs;
    for (std::uint64_t key : keys) {
        const std::vector<Side>& list = sides[key];
        if (list.size() != 2 || original(list[0].from) != original(list[1].to))
            throwMeshError("crease glue: the edge " + std::to_string(key >> 32) + "-" +
                           std::to_string(key & 0xffffffffu) + " of M has " + std::to_string(list.size()) +
                           " sides on the cut boundary, not two opposite ones");
        const auto s = ordered(list[0]), t = ordered(list[1]);
        // Merge the two sorted chains; a point of one side missing on the other splits the
        // other side's edge between its last placed vertex and its next one.
        VertexId lastS = s.front().first, lastT = t.front().first;
        std::size_t i = 1, j = 1;
        while (i + 1 < s.size() || j + 1 < t.size()) {
            const double ls = i + 1 < s.size() ? s[i].second : 2.0, lt = j + 1 < t.size() ? t[j].second : 2.0;
            if (std::abs(ls - lt) <= kSameFraction) {
                pairs.emplace_back(s[i].first, t[j].first);
                lastS = s[i++].first;
                lastT = t[j++].first;
            } else if (ls < lt) {
                const VertexId m = splitBoundaryEdge(lastT, t[j].first, q_.mesh.positions[s[i].first]);
                pairs.emplace_back(s[i].first, m);
                lastS = s[i++].first;
                lastT = m;
                ++stats.pointsInserted;
            } else {
                const VertexId m = splitBoundaryEdge(lastS, s[i].first, q_.mesh.positions[t[j].first]);
                pairs.emplace_back(m, t[j].first);
                lastS = m;
                lastT = t[j++].first;
                ++stats.pointsInserted;
            }
        }
    }
    same_.grow(q_.mesh.vertexCount());
    for (const auto& [a, b] : pairs) same_.unite(a, b);
}

void Glue::unifyBaseVertices(const HarmonicMapOptions& harmonic, CreaseGlueStats& stats) {
    const std::size_t n = q_.mesh.vertexCount();
    std::vector<std::uint8_t> isBase(n, 0), wanted(n, 0);
    for (VertexId v : q_.base.vertexOnMesh) isBase[v] = 1;
    for (VertexId v = 0; v < n; ++v)
        if (isBase[v]) wanted[same_.find(v)] = 1;
    for (VertexId c : cut_.corners) wanted[same_.find(c)] = 1;
    std::vector<VertexId> missing;
    for (VertexId v = 0; v < n; ++v)
        if (wanted[same_.find(v)] && !isBase[v]) missing.push_back(v);
    if (missing.empty()) return;
    const std::uint32_t before = stats.refinement.verticesInserted;
    q_ = refineBaseComplex(q_, missing, {}, harmonic, stats.refinement);
    stats.baseVerticesAdded += stats.refinement.verticesInserted - before;
    if (stats.refinement.verticesInserted - before != missing.size())
        throwMeshError(
            "crease glue: " + std::to_string(missing.size() - (stats.refinement.verticesInserted - before)) +
            " points of creases could not be made base vertices");
    same_.grow(q_.mesh.vertexCount());
}

// Glued, an edge between two copies of one point would be a loop; two edges between the same
// two points (chords across two sheets between the same corners, or two arcs of one crease
// loop) would be a double edge, which K⁰ as a triangle mesh cannot hold; and a region holding
// two copies of one point (a sheet that reaches a crease from both sides) would be pinched
// there, no disk. Such edges, all but one, and the longest interior side of such regions are
// bisected; a split on a crease makes a point on one side, which the next round matches.
void Glue::separateSheets(const HarmonicMapOptions& harmonic, CreaseGlueStats& stats) {
    constexpr int kMaxRounds = 8;
    for (int round = 0;; ++round) {
        // A split of last round on a crease made a point on one side only.
        matchPoints(stats);
        unifyBaseVertices(harmonic, stats);
        // The union only adds vertices inside regions: none is on the boundary of M.
        onMeshBoundary_.resize(q_.mesh.vertexCount(), 0);
        const std::vector<VertexId>& onMesh = q_.base.vertexOnMesh;
        std::unordered_set<std::uint64_t> cutHalfedges;
        for (const Triangle& t : q_.base.faces)
            for (int k = 0; k < 3; ++k) cutHalfedges.insert(directedKey(t[k], t[(k + 1) % 3]));
        auto interior = [&](VertexId a, VertexId b) { return cutHalfedges.count(directedKey(b, a)) > 0; };
        std::vector<BaseEdgeSplit> splits;
        std::unordered_set<std::uint64_t> splitEdges;
        auto addSplit = [&](VertexId a, VertexId b) {
            if (splitEdges.insert(undirectedEdgeKey(a, b)).second)
                splits.push_back({a, b, 0.5, true, kInvalidId});
        };

        // The base halfedges by the glued points they join. An edge whose two ends are copies
        // of one point (a crease loop, a boundary loop or both sides of a seam spanned by a
        // single edge) would join that point to itself: it is split. Otherwise a glued pair of
        // points must be joined by one edge at most: one interior edge of a sheet (two
        // halfedges), one crease (a halfedge on each side) or one boundary edge of M.
        enum Kind : std::uint8_t { Interior, Crease, Boundary };
        struct Halfedge {
            VertexId a, b;
            Kind kind;
        };
        std::unordered_map<std::uint64_t, std::vector<Halfedge>> joining;
        for (const Triangle& t : q_.base.faces)
            for (int k = 0; k < 3; ++k) {
                const VertexId a = t[k], b = t[(k + 1) % 3];
                const VertexId ra = same_.find(onMesh[a]), rb = same_.find(onMesh[b]);
                if (ra == rb) {
                    addSplit(a, b);
                    continue;
                }
                const Kind kind =
                    interior(a, b) ? Interior : (onMeshBoundary_[onMesh[a]] ? Boundary : Crease);
                joining[undirectedEdgeKey(ra, rb)].push_back({a, b, kind});
            }
        std::vector<std::uint64_t> keys;
        for (const auto& [key, list] : joining)
            if (list.size() > 1) keys.push_back(key);
        std::sort(keys.begin(), keys.end());
        for (std::uint64_t key : keys) {
            std::vector<Halfedge>& list = joining[key];
            std::array<std::size_t, 3> count{};
            for (const Halfedge& h : list) ++count[h.kind];
            const std::size_t edges = (count[Interior] + 1) / 2 + (count[Crease] + 1) / 2 + count[Boundary];
            if (edges <= 1) continue;
            // Keep a crease first, then a boundary edge; split every other edge (a crease's
            // other side gets the new point from the next round's match).
            std::sort(list.begin(), list.end(), [](const Halfedge& x, const Halfedge& y) {
                return std::tie(x.kind, x.a, x.b) < std::tie(y.kind, y.a, y.b);
            });
            const Halfedge& front = list.front();
            bool partnerKept = false; // a crease's other side, in the opposite glued direction
            for (const Halfedge& h : list) {
                bool keep = &h == &front;
                if (front.kind == Interior)
                    keep = undirectedEdgeKey(h.a, h.b) == undirectedEdgeKey(front.a, front.b);
                if (front.kind == Crease && h.kind == Crease && !partnerKept && &h != &front &&
                    same_.find(onMesh[h.a]) != same_.find(onMesh[front.a])) {
                    keep = partnerKept = true;
                }
                if (!keep) addSplit(h.a, h.b);
            }
        }

        std::unordered_map<std::uint64_t, VertexId> copyInRegion;
        std::vector<std::uint32_t> pinched;
        for (FaceId f = 0; f < q_.mesh.faceCount(); ++f) {
            const std::uint32_t region = q_.baseFaceOfFace[f];
            for (VertexId v : q_.mesh.triangles[f]) {
                const auto [it, inserted] =
                    copyInRegion.emplace((std::uint64_t(region) << 32) | same_.find(v), v);
                if (!inserted && it->second != v) pinched.push_back(region);
            }
        }
        std::sort(pinched.begin(), pinched.end());
        pinched.erase(std::unique(pinched.begin(), pinched.end()), pinched.end());
        const std::vector<std::array<double, 3>> sides = baseSideLengthsOnMesh(q_, pinched);
        for (std::uint32_t region : pinched) {
            const Triangle& t = q_.base.faces[region];
            int best = -1;
            for (int pass = 0; pass < 2 && best < 0; ++pass)
                for (int k = 0; k < 3; ++k)
                    if ((pass == 1 || interior(t[k], t[(k + 1) % 3])) &&
                        (best < 0 || sides[region][k] > sides[region][best]))
                        best = k;
            addSplit(t[best], t[(best + 1) % 3]);
        }

        if (splits.empty()) return;
        if (round == kMaxRounds)
            throwMeshError("crease glue: sheets still meet in parallel edges or pinched regions after " +
                           std::to_string(kMaxRounds) + " rounds of bisection");
        q_ = splitBaseEdges(q_, splits, harmonic, stats.refinement);
        stats.separatingSplits += std::uint32_t(splits.size());
        same_.grow(q_.mesh.vertexCount());
    }
}

Parametrization Glue::identify() {
    const std::size_t n = q_.mesh.vertexCount();
    std::vector<VertexId> newId(n, kInvalidId);
    Parametrization out;
    for (VertexId v = 0; v < n; ++v) {
        const VertexId r = same_.find(v);
        if (newId[r] == kInvalidId) {
            newId[r] = VertexId(out.mesh.positions.size());
            out.mesh.positions.push_back(q_.mesh.positions[r]);
        }
        newId[v] = newId[r];
    }
    out.mesh.triangles = std::move(q_.mesh.triangles);
    for (Triangle& t : out.mesh.triangles) {
        for (VertexId& v : t) v = newId[v];
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
            throwMeshError("crease glue: identifying the two sides of a crease collapsed a face of M'");
    }
    out.baseFaceOfFace = std::move(q_.baseFaceOfFace);
    out.cornerParams = std::move(q_.cornerParams);
    std::unordered_map<VertexId, VertexId> baseOfMeshVertex;
    std::vector<VertexId> newBase(q_.base.vertexOnMesh.size());
    for (std::size_t b = 0; b < newBase.size(); ++b) {
        const VertexId m = newId[q_.base.vertexOnMesh[b]];
        auto [it, inserted] = baseOfMeshVertex.emplace(m, VertexId(out.base.vertexOnMesh.size()));
        if (inserted) out.base.vertexOnMesh.push_back(m);
        newBase[b] = it->second;
    }
    out.base.faces = std::move(q_.base.faces);
    for (Triangle& t : out.base.faces)
        for (VertexId& v : t) v = newBase[v];
    return out;
}

} // namespace

Parametrization glueAlongCreases(const Parametrization& p, const CreaseCut& cut,
                                 const HarmonicMapOptions& harmonic, CreaseGlueStats& stats) {
    Glue glue(p, cut);
    glue.separateSheets(harmonic, stats);
    return glue.identify();
}

} // namespace mrmesh

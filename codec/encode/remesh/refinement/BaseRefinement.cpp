// Bisection of base edges with harmonic re-mapping of the changed regions (Eck et al. §6;
// see the header for why the remesher refines K⁰ locally).
#include "codec/encode/remesh/refinement/BaseRefinement.h"

#include "codec/encode/remesh/parametrization/RegionParametrization.h"
#include "codec/encode/remesh/paths/RegionMesh.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace mrmesh {

namespace {

std::uint64_t directedKey(VertexId a, VertexId b) {
    return (std::uint64_t(a) << 32) | b;
}
std::uint64_t undirectedKey(VertexId a, VertexId b) {
    return directedKey(std::min(a, b), std::max(a, b));
}

Barycentric lerp(const Barycentric& x, const Barycentric& y, double t) {
    return {(1 - t) * x[0] + t * y[0], (1 - t) * x[1] + t * y[1], (1 - t) * x[2] + t * y[2]};
}

// |d| below this (d is linear in the barycentrics, of order 1 across a base face) puts an M'
// vertex on a cut line: a crossing that close to a vertex would only make a sliver.
constexpr double kOnLine = 1e-12;
// A split point within this share of an M' edge of the path from one of its ends moves to that
// end: an existing vertex is as good a base vertex and makes no sliver.
constexpr double kSnapShare = 0.2;

class BaseComplexEditor {
  public:
    explicit BaseComplexEditor(const Parametrization& p)
        : baseFaces_(p.base.faces), vertexOnMesh_(p.base.vertexOnMesh) {
        w_.positions = p.mesh.positions;
        w_.triangles = p.mesh.triangles;
        w_.label = p.baseFaceOfFace;
        w_.rebuildLabelLists(std::uint32_t(baseFaces_.size()));
        params_ = p.cornerParams;
        changed_.assign(baseFaces_.size(), false);
        for (std::uint32_t f = 0; f < baseFaces_.size(); ++f) indexFace(f);
    }

    bool split(const BaseEdgeSplit& s, BaseRefinementStats& stats);
    bool insertVertex(VertexId v, BaseRefinementStats& stats);
    Parametrization finish(const HarmonicMapOptions& harmonic, BaseRefinementStats& stats);

  private:
    void indexFace(std::uint32_t f) {
        for (int k = 0; k < 3; ++k)
            faceOfEdge_[directedKey(baseFaces_[f][k], baseFaces_[f][(k + 1) % 3])] = f;
    }
    void unindexFace(std::uint32_t f) {
        for (int k = 0; k < 3; ++k)
            faceOfEdge_.erase(directedKey(baseFaces_[f][k], baseFaces_[f][(k + 1) % 3]));
    }
    std::uint32_t faceOf(VertexId a, VertexId b) const {
        auto it = faceOfEdge_.find(directedKey(a, b));
        return it == faceOfEdge_.end() ? kInvalidId : it->second;
    }
    int cornerOf(std::uint32_t f, VertexId baseVertex) const {
        for (int k = 0; k < 3; ++k)
            if (baseFaces_[f][k] == baseVertex) return k;
        return -1;
    }
    // The M' vertices along the side of region f from corner k to corner k + 1, in order.
    std::vector<VertexId> sidePath(std::uint32_t f, int k) const;
    // Params of every M' vertex of region f, in f's frame.
    std::unordered_map<VertexId, Barycentric> vertexParams(std::uint32_t f) const;
    // Splits the M' edge u → w (in region f1; w → u in f2 unless invalid) at λ from u.
    VertexId splitMeshEdge(VertexId u, VertexId w, double lambda, std::uint32_t f1, std::uint32_t f2);
    FaceId faceWithHalfedge(std::uint32_t region, VertexId u, VertexId w) const;
    FaceId addFace(const Triangle& t, std::uint32_t region, const std::array<Barycentric, 3>& corner) {
        const FaceId id = FaceId(w_.triangles.size());
        w_.triangles.push_back(t);
        w_.label.push_back(region);
        w_.facesOfLabel[region].push_back(id);
        params_.insert(params_.end(), corner.begin(), corner.end());
        return id;
    }
    // Cuts region f along the segment from its corner k + 2 to the M' vertex m on side k → k + 1
    // at fraction t, and splits it into (corner k, m, corner k + 2), kept as f, and
    // (m, corner k + 1, corner k + 2), the new region g.
    void cutRegion(std::uint32_t f, int k, VertexId m, double t, VertexId newBaseVertex, std::uint32_t g);

    RegionMesh w_;
    std::vector<Barycentric> params_;
    std::vector<Triangle> baseFaces_;
    std::vector<VertexId> vertexOnMesh_;
    std::unordered_map<std::uint64_t, std::uint32_t> faceOfEdge_;
    std::vector<bool> changed_;
};

std::unordered_map<VertexId, Barycentric> BaseComplexEditor::vertexParams(std::uint32_t f) const {
    std::unordered_map<VertexId, Barycentric> out;
    out.reserve(2 * w_.facesOfLabel[f].size());
    for (FaceId face : w_.facesOfLabel[f])
        for (int c = 0; c < 3; ++c) out.emplace(w_.triangles[face][c], params_[3 * face + c]);
    return out;
}

std::vector<VertexId> BaseComplexEditor::sidePath(std::uint32_t f, int k) const {
    std::unordered_set<std::uint64_t> halfedges;
    for (FaceId face : w_.facesOfLabel[f])
        for (int c = 0; c < 3; ++c)
            halfedges.insert(directedKey(w_.triangles[face][c], w_.triangles[face][(c + 1) % 3]));
    std::unordered_map<VertexId, VertexId> next;
    for (std::uint64_t h : halfedges) {
        const VertexId u = VertexId(h >> 32), v = VertexId(h & 0xffffffffu);
        if (!halfedges.count(directedKey(v, u))) next[u] = v;
    }
    const VertexId from = vertexOnMesh_[baseFaces_[f][k]], to = vertexOnMesh_[baseFaces_[f][(k + 1) % 3]];
    std::vector<VertexId> path{from};
    while (path.back() != to) {
        auto it = next.find(path.back());
        if (it == next.end() || path.size() > next.size())
            throwMeshError("base refinement: region " + std::to_string(f) +
                           " has no boundary path between its corners");
        path.push_back(it->second);
    }
    return path;
}

FaceId BaseComplexEditor::faceWithHalfedge(std::uint32_t region, VertexId u, VertexId w) const {
    for (FaceId face : w_.facesOfLabel[region])
        for (int c = 0; c < 3; ++c)
            if (w_.triangles[face][c] == u && w_.triangles[face][(c + 1) % 3] == w) return face;
    return kInvalidId;
}

VertexId BaseComplexEditor::splitMeshEdge(VertexId u, VertexId w, double lambda, std::uint32_t f1,
                                          std::uint32_t f2) {
    const VertexId m = VertexId(w_.positions.size());
    w_.positions.push_back((1 - lambda) * w_.positions[u] + lambda * w_.positions[w]);
    // Face (x, y, z) holding x → y becomes (x, m, z) and (m, y, z); m at `at` from x.
    auto splitFace = [&](std::uint32_t region, VertexId x, VertexId y, double at) {
        const FaceId face = faceWithHalfedge(region, x, y);
        if (face == kInvalidId) throwMeshError("base refinement: the path edge is in no face of its region");
        int c = 0;
        while (w_.triangles[face][c] != x) ++c;
        const VertexId z = w_.triangles[face][(c + 2) % 3];
        const Barycentric px = params_[3 * face + c], py = params_[3 * face + (c + 1) % 3],
                          pz = params_[3 * face + (c + 2) % 3];
        const Barycentric pm = lerp(px, py, at);
        w_.triangles[face] = {x, m, z};
        params_[3 * face] = px;
        params_[3 * face + 1] = pm;
        params_[3 * face + 2] = pz;
        addFace({m, y, z}, region, {pm, py, pz});
    };
    splitFace(f1, u, w, lambda);
    if (f2 != kInvalidId) splitFace(f2, w, u, 1 - lambda);
    return m;
}

void BaseComplexEditor::cutRegion(std::uint32_t f, int k, VertexId m, double t, VertexId newBaseVertex,
                                  std::uint32_t g) {
    const int kb = (k + 1) % 3, kc = (k + 2) % 3;
    const VertexId cornerC = vertexOnMesh_[baseFaces_[f][kc]];
    // d > 0 on the side of corner k: the new face (k, m, kc) is where d ≥ 0.
    auto lineValue = [&](const Barycentric& b) { return b[k] * t - b[kb] * (1 - t); };
    std::unordered_map<VertexId, double> d;
    for (const auto& [v, b] : vertexParams(f)) {
        const double x = lineValue(b);
        d[v] = std::abs(x) < kOnLine ? 0.0 : x;
    }
    d[m] = 0;
    d[cornerC] = 0;
    std::unordered_map<std::uint64_t, std::pair<VertexId, Barycentric>> crossing; // by M' edge
    const std::vector<FaceId> faces = w_.facesOfLabel[f];
    for (FaceId face : faces) {
        Triangle tri = w_.triangles[face];
        std::array<Barycentric, 3> par{params_[3 * face], params_[3 * face + 1], params_[3 * face + 2]};
        std::array<double, 3> s{d[tri[0]], d[tri[1]], d[tri[2]]};
        auto sign = [](double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); };
        // The new vertex on edge (i, j) of this face where d changes sign.
        auto cross = [&](int i, int j) -> std::pair<VertexId, Barycentric> {
            const double lambda = s[i] / (s[i] - s[j]);
            const Barycentric b = lerp(par[i], par[j], lambda);
            auto [it, added] = crossing.try_emplace(undirectedKey(tri[i], tri[j]));
            if (added) {
                it->second.first = VertexId(w_.positions.size());
                w_.positions.push_back((1 - lambda) * w_.positions[tri[i]] + lambda * w_.positions[tri[j]]);
                d[it->second.first] = 0;
            }
            return {it->second.first, b};
        };
        int zeros = 0, zeroAt = -1;
        for (int c = 0; c < 3; ++c)
            if (sign(s[c]) == 0) ++zeros, zeroAt = c;
        auto put = [&](FaceId slot, const std::array<VertexId, 3>& v, const std::array<Barycentric, 3>& b) {
            if (slot == kInvalidId) {
                addFace({v[0], v[1], v[2]}, f, b);
                return;
            }
            w_.triangles[slot] = {v[0], v[1], v[2]};
            for (int c = 0; c < 3; ++c) params_[3 * slot + c] = b[c];
        };
        if (zeros == 1) {
            const int i = zeroAt, j = (i + 1) % 3, l = (i + 2) % 3;
            if (sign(s[j]) * sign(s[l]) >= 0) continue;
            auto [x, bx] = cross(j, l);
            put(face, {tri[i], tri[j], x}, {par[i], par[j], bx});
            put(kInvalidId, {tri[i], x, tri[l]}, {par[i], bx, par[l]});
        } else if (zeros == 0) {
            int odd = -1;
            for (int c = 0; c < 3; ++c)
                if (sign(s[c]) != sign(s[(c + 1) % 3]) && sign(s[c]) != sign(s[(c + 2) % 3])) odd = c;
            if (odd < 0) continue;
            const int i = odd, j = (i + 1) % 3, l = (i + 2) % 3;
            auto [x, bx] = cross(i, j);
            auto [y, by] = cross(l, i);
            put(face, {tri[i], x, y}, {par[i], bx, by});
            put(kInvalidId, {x, tri[j], tri[l]}, {bx, par[j], par[l]});
            put(kInvalidId, {x, tri[l], y}, {bx, par[l], by});
        }
    }
    // Relabel by side, and write each face's params in its new base face's frame:
    // f = (k, m, kc): b' = (α − β(1−t)/t, β/t, γ); g = (m, kb, kc): b' = (α/(1−t), β − αt/(1−t), γ).
    const Triangle old = baseFaces_[f];
    const std::vector<FaceId> all = w_.facesOfLabel[f];
    std::vector<FaceId> keep, moved;
    for (FaceId face : all) {
        double centre = 0;
        for (int c = 0; c < 3; ++c) centre += d[w_.triangles[face][c]];
        const bool inF = centre >= 0;
        for (int c = 0; c < 3; ++c) {
            const Barycentric b = params_[3 * face + c];
            const double a = b[k], be = b[kb], ga = b[kc];
            params_[3 * face + c] = inF ? Barycentric{a - be * (1 - t) / t, be / t, ga}
                                        : Barycentric{a / (1 - t), be - a * t / (1 - t), ga};
        }
        (inF ? keep : moved).push_back(face);
        w_.label[face] = inF ? f : g;
    }
    w_.facesOfLabel[f] = std::move(keep);
    w_.facesOfLabel[g] = std::move(moved);
    unindexFace(f);
    baseFaces_[f] = {old[k], newBaseVertex, old[kc]};
    baseFaces_[g] = {newBaseVertex, old[kb], old[kc]};
    indexFace(f);
    indexFace(g);
    changed_[f] = changed_[g] = true;
}

bool BaseComplexEditor::split(const BaseEdgeSplit& s, BaseRefinementStats& stats) {
    VertexId a = s.from, b = s.to;
    double t = s.fraction;
    std::uint32_t f1 = faceOf(a, b);
    if (f1 == kInvalidId) {
        std::swap(a, b);
        t = 1 - t;
        f1 = faceOf(a, b);
    }
    if (f1 == kInvalidId || !(t > 0 && t < 1)) return false;
    const std::uint32_t f2 = faceOf(b, a);
    const int k1 = cornerOf(f1, a);
    const std::vector<VertexId> path = sidePath(f1, k1);
    const std::unordered_map<VertexId, Barycentric> par = vertexParams(f1);
    std::vector<double> at(path.size());
    for (std::size_t i = 0; i < path.size(); ++i) at[i] = par.at(path[i])[(k1 + 1) % 3];
    at.front() = 0;
    at.back() = 1;
    std::size_t i = 0;
    while (i + 2 < path.size() && at[i + 1] <= t) ++i;
    const double length = at[i + 1] - at[i];
    VertexId m;
    double tm;
    if (s.atMeshVertex != kInvalidId) {
        const auto it = std::find(path.begin() + 1, path.end() - 1, s.atMeshVertex);
        if (it == path.end() - 1) return false;
        m = *it, tm = at[std::size_t(it - path.begin())];
    } else if (!s.snap) {
        const double lambda = std::clamp((t - at[i]) / length, 0.0, 1.0);
        if (lambda == 0 || lambda == 1) return false;
        m = splitMeshEdge(path[i], path[i + 1], lambda, f1, f2);
        tm = at[i] + lambda * length;
        ++stats.meshVerticesAdded;
    } else if (i > 0 && t - at[i] <= kSnapShare * length) {
        m = path[i], tm = at[i];
        ++stats.snappedSplits;
    } else if (i + 2 < path.size() && at[i + 1] - t <= kSnapShare * length) {
        m = path[i + 1], tm = at[i + 1];
        ++stats.snappedSplits;
    } else {
        const double lambda = std::clamp((t - at[i]) / length, 0.0, 1.0);
        m = splitMeshEdge(path[i], path[i + 1], lambda, f1, f2);
        tm = at[i] + lambda * length;
        ++stats.meshVerticesAdded;
    }
    if (!(tm > 0 && tm < 1)) return false;
    const VertexId nb = VertexId(vertexOnMesh_.size());
    vertexOnMesh_.push_back(m);
    auto newFace = [&] {
        const std::uint32_t g = std::uint32_t(baseFaces_.size());
        baseFaces_.push_back({});
        w_.facesOfLabel.emplace_back();
        changed_.push_back(true);
        return g;
    };
    const std::size_t before = w_.positions.size();
    cutRegion(f1, k1, m, tm, nb, newFace());
    if (f2 != kInvalidId) cutRegion(f2, cornerOf(f2, b), m, 1 - tm, nb, newFace());
    stats.meshVerticesAdded += w_.positions.size() - before;
    ++stats.edgesSplit;
    return true;
}

bool BaseComplexEditor::insertVertex(VertexId v, BaseRefinementStats& stats) {
    if (std::find(vertexOnMesh_.begin(), vertexOnMesh_.end(), v) != vertexOnMesh_.end()) return false;
    FaceId face = kInvalidId;
    int corner = 0;
    for (FaceId f = 0; f < w_.triangles.size() && face == kInvalidId; ++f)
        for (int c = 0; c < 3; ++c)
            if (w_.triangles[f][c] == v) face = f, corner = c;
    if (face == kInvalidId) return false;
    const std::uint32_t region = w_.label[face];
    const Barycentric b = params_[3 * face + corner];
    const Triangle corners = baseFaces_[region];
    const int far = int(std::min_element(b.begin(), b.end()) - b.begin());
    if (std::abs(b[far]) < 1e-9) {
        // On side k = far + 1 (from corner far + 1 to far + 2).
        const int k = (far + 1) % 3;
        BaseEdgeSplit s{corners[k], corners[(k + 1) % 3], 0.5, false, v};
        if (!split(s, stats)) return false;
        ++stats.verticesInserted;
        return true;
    }
    // The side whose cut through v is nearest its middle, then the new edge at v.
    int k = 0;
    double best = 2;
    for (int j = 0; j < 3; ++j) {
        const double t = b[(j + 1) % 3] / (b[j] + b[(j + 1) % 3]);
        if (std::abs(t - 0.5) < best) best = std::abs(t - 0.5), k = j;
    }
    const double t = b[(k + 1) % 3] / (b[k] + b[(k + 1) % 3]);
    const VertexId opposite = corners[(k + 2) % 3];
    if (!split({corners[k], corners[(k + 1) % 3], t, false, kInvalidId}, stats)) return false;
    const VertexId added = VertexId(vertexOnMesh_.size() - 1);
    if (!split({opposite, added, 0.5, false, v}, stats)) return false;
    ++stats.verticesInserted;
    return true;
}

Parametrization BaseComplexEditor::finish(const HarmonicMapOptions& harmonic, BaseRefinementStats& stats) {
    RegionParametrizationStats rs;
    std::vector<std::uint32_t> changed;
    for (std::uint32_t f = 0; f < baseFaces_.size(); ++f)
        if (changed_[f]) changed.push_back(f);
    parametrizeRegionsOf(w_, changed, baseFaces_, vertexOnMesh_, params_, harmonic, rs);
    stats.regionsRemapped += std::uint32_t(changed.size());
    stats.weightFallbacks += rs.weightFallbacks;
    stats.chordsSplit += rs.chordsSplit;
    Parametrization p;
    p.mesh.positions = std::move(w_.positions);
    p.mesh.triangles = std::move(w_.triangles);
    p.baseFaceOfFace = std::move(w_.label);
    params_.resize(3 * p.mesh.triangles.size());
    p.cornerParams = std::move(params_);
    p.base.faces = std::move(baseFaces_);
    p.base.vertexOnMesh = std::move(vertexOnMesh_);
    return p;
}

} // namespace

Parametrization splitBaseEdges(const Parametrization& p, std::span<const BaseEdgeSplit> splits,
                               const HarmonicMapOptions& harmonic, BaseRefinementStats& stats) {
    return refineBaseComplex(p, {}, splits, harmonic, stats);
}

Parametrization refineBaseComplex(const Parametrization& p, std::span<const VertexId> newBaseVertices,
                                  std::span<const BaseEdgeSplit> splits, const HarmonicMapOptions& harmonic,
                                  BaseRefinementStats& stats) {
    BaseComplexEditor editor(p);
    for (VertexId v : newBaseVertices) editor.insertVertex(v, stats);
    for (const BaseEdgeSplit& s : splits)
        if (!editor.split(s, stats)) ++stats.splitsSkipped;
    return editor.finish(harmonic, stats);
}

// Length on M of each side of each wanted base face: the M' edges on side k are the region's
// boundary edges whose two corners have a zero coordinate for the opposite corner k + 2.
std::vector<std::array<double, 3>> baseSideLengthsOnMesh(const Parametrization& p,
                                                         std::span<const std::uint32_t> baseFaces) {
    std::vector<bool> wanted(p.base.faces.size(), false);
    for (std::uint32_t f : baseFaces)
        if (f < wanted.size()) wanted[f] = true;
    std::vector<std::array<double, 3>> side(p.base.faces.size(), {0, 0, 0});
    for (FaceId face = 0; face < p.mesh.triangles.size(); ++face) {
        const std::uint32_t f = p.baseFaceOfFace[face];
        if (!wanted[f]) continue;
        for (int c = 0; c < 3; ++c) {
            const Barycentric &x = p.cornerParams[3 * face + c], &y = p.cornerParams[3 * face + (c + 1) % 3];
            for (int k = 0; k < 3; ++k) {
                const int opposite = (k + 2) % 3;
                if (std::abs(x[opposite]) < 1e-9 && std::abs(y[opposite]) < 1e-9)
                    side[f][k] += distance(p.mesh.positions[p.mesh.triangles[face][c]],
                                           p.mesh.positions[p.mesh.triangles[face][(c + 1) % 3]]);
            }
        }
    }
    return side;
}

namespace {

class SplitList {
  public:
    void add(const Parametrization& p, std::uint32_t f, int k, double t) {
        const VertexId a = p.base.faces[f][k], b = p.base.faces[f][(k + 1) % 3];
        if (listed_.insert(undirectedKey(a, b)).second) splits_.push_back({a, b, t});
    }
    std::vector<BaseEdgeSplit> take() { return std::move(splits_); }

  private:
    std::vector<BaseEdgeSplit> splits_;
    std::unordered_set<std::uint64_t> listed_;
};

int longestSide(const std::array<double, 3>& side) {
    return int(std::max_element(side.begin(), side.end()) - side.begin());
}

} // namespace

std::vector<BaseEdgeSplit> longestEdgesOf(const Parametrization& p,
                                          std::span<const std::uint32_t> baseFaces) {
    const std::vector<std::array<double, 3>> side = baseSideLengthsOnMesh(p, baseFaces);
    SplitList out;
    for (std::uint32_t f : baseFaces)
        if (f < side.size()) out.add(p, f, longestSide(side[f]), 0.5);
    return out.take();
}

std::vector<BaseEdgeSplit> splitsTowardsWorstPoints(const Parametrization& p,
                                                    std::span<const std::uint32_t> baseFaces,
                                                    std::span<const Barycentric> worstPoint) {
    // Within this share of the face of a corner (its coordinate at least 1 − this), the worst
    // point is the corner's; within this of a side, the side's.
    constexpr double kNearCorner = 0.25, kNearSide = 0.2;
    // A side that the rules below would choose is replaced by the face's longest side when that
    // is longer on M by this factor. Without it a worst point that stays near one corner or
    // one short side makes ever thinner faces that keep their long side, and the error, as
    // they are (longest-edge bisection, Rivara 1984, never lets faces degenerate so).
    constexpr double kLongerSide = 1.5;
    const std::vector<std::array<double, 3>> side = baseSideLengthsOnMesh(p, baseFaces);
    SplitList out;
    for (std::size_t i = 0; i < baseFaces.size(); ++i) {
        const std::uint32_t f = baseFaces[i];
        if (f >= side.size()) continue;
        const Barycentric& b = worstPoint[i];
        const int longest = longestSide(side[f]);
        // The fraction along side k of the worst point's projection from the opposite corner.
        auto fractionOn = [&](int k, double lo, double hi) {
            const double u = b[k], w = b[(k + 1) % 3];
            return u + w > 0 ? std::clamp(w / (u + w), lo, hi) : 0.5;
        };
        auto splitLongestInstead = [&](double chosen) {
            if (!(side[f][longest] > kLongerSide * chosen)) return false;
            out.add(p, f, longest, fractionOn(longest, 0.25, 0.75));
            return true;
        };
        const int corner = int(std::max_element(b.begin(), b.end()) - b.begin());
        if (b[corner] >= 1 - kNearCorner) {
            // Sides k = corner (corner → next) and k = corner + 2 (previous → corner).
            const int k1 = corner, k2 = (corner + 2) % 3;
            if (splitLongestInstead(std::max(side[f][k1], side[f][k2]))) continue;
            out.add(p, f, k1, 0.5);
            out.add(p, f, k2, 0.5);
            continue;
        }
        const int far = int(std::min_element(b.begin(), b.end()) - b.begin());
        if (b[far] <= kNearSide) {
            const int k = (far + 1) % 3; // side k runs from corner k to k + 1, opposite corner `far`
            if (splitLongestInstead(side[f][k])) continue;
            out.add(p, f, k, fractionOn(k, 0.1, 0.9));
            continue;
        }
        // Inside: the new base edge from the corner opposite the longest side runs through the
        // worst point, which a later round can then make a base vertex.
        out.add(p, f, longest, fractionOn(longest, 0.2, 0.8));
    }
    return out.take();
}

} // namespace mrmesh

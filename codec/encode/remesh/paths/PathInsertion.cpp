// Lines of a harmonic map's plane cut into the surface as chains of edges (Eck et al. §5.2).
#include "codec/encode/remesh/paths/PathInsertion.h"

#include "codec/encode/remesh/paths/CutParts.h"
#include "codec/encode/remesh/paths/FaceRetriangulation.h"
#include "codec/encode/remesh/paths/SegmentTracer.h"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace mrmesh {

namespace {

// A point of a path before it has a vertex id: an existing vertex, a point on the edge a < b
// at parameter t from a, or a point inside face f.
struct RawPoint {
    enum class Kind { Vertex, Edge, Face } kind = Kind::Vertex;
    VertexId v = kInvalidId;
    VertexId a = kInvalidId, b = kInvalidId;
    double t = 0;
    FaceId f = kInvalidId;
    std::array<double, 3> bary{};
    bool sameAs(const RawPoint& o) const {
        if (kind != o.kind) return false;
        switch (kind) {
        case Kind::Vertex:
            return v == o.v;
        case Kind::Edge:
            return a == o.a && b == o.b && t == o.t;
        default:
            return f == o.f && bary == o.bary;
        }
    }
};

RawPoint vertexPoint(VertexId v) {
    RawPoint p;
    p.kind = RawPoint::Kind::Vertex;
    p.v = v;
    return p;
}

struct Endpoint {
    Vec2 uv;
    RawPoint point;
};

} // namespace

PathInsertion insertPlanarLines(const DiskPatch& patch, const std::vector<Vec2>& uv,
                                std::span<const PlanarLine> lines, const PathInsertionOptions& options) {
    PathInsertion out;
    const std::size_t n = patch.vertexCount();
    const std::vector<Triangle>& tris = patch.triangles;
    std::vector<char> onBoundary(n, 0);
    for (VertexId v : patch.boundary) onBoundary[v] = 1;
    std::unordered_map<std::uint64_t, std::array<FaceId, 2>> edgeFaces;
    edgeFaces.reserve(tris.size() * 2);
    for (FaceId f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            auto [it, added] = edgeFaces.try_emplace(undirectedEdgeKey(tris[f][k], tris[f][(k + 1) % 3]),
                                                     std::array<FaceId, 2>{f, kInvalidId});
            if (!added) it->second[1] = f;
        }
    std::vector<std::vector<FaceId>> vertexFaces(n);
    for (FaceId f = 0; f < tris.size(); ++f)
        for (VertexId v : tris[f]) vertexFaces[v].push_back(f);

    SegmentTracer tracer(patch, uv);
    const double snap = options.snapFraction;

    // Ends: exact vertices stay, ends near an interior vertex snap to it, ends inside a face
    // near its edges move inwards. Cached so that lines with one start share one point.
    std::map<std::pair<double, double>, Endpoint> endpoints;
    auto endpoint = [&](const Vec2& p) -> const Endpoint* {
        auto found = endpoints.find({p.x, p.y});
        if (found != endpoints.end()) return &found->second;
        std::optional<PlanarLocation> loc = tracer.locator().locate(p);
        if (!loc) return nullptr;
        const Triangle& t = tris[loc->face];
        std::array<double, 3> b = loc->barycentric;
        int k = int(std::max_element(b.begin(), b.end()) - b.begin());
        Endpoint e;
        if (b[k] >= 1 - 1e-9 || (b[k] >= 1 - snap && !onBoundary[t[k]])) {
            e.uv = uv[t[k]];
            e.point = vertexPoint(t[k]);
        } else {
            if (*std::min_element(b.begin(), b.end()) < options.minEndBarycentric) {
                const double d = 3 * options.minEndBarycentric;
                for (double& x : b) x = (1 - d) * x + d / 3;
            }
            e.uv = uv[t[0]] * b[0] + uv[t[1]] * b[1] + uv[t[2]] * b[2];
            e.point.kind = RawPoint::Kind::Face;
            e.point.f = loc->face;
            e.point.bary = b;
        }
        return &endpoints.emplace(std::pair{p.x, p.y}, e).first->second;
    };

    // An end snapped to a vertex v that is a sliver's apex within the tracer's tolerance of the
    // sliver's long edge: the trace may end on an edge or in a face that v is not in, without
    // the last crossings. They are the edges of the shortest walk (a few faces) from the last
    // point's faces to a face of v, each crossed where the segment from the last point to v
    // meets it (the foot of v's perpendicular when rounding puts that outside the edge).
    auto previousUv = [&](const RawPoint& p) {
        switch (p.kind) {
        case RawPoint::Kind::Vertex:
            return uv[p.v];
        case RawPoint::Kind::Edge:
            return uv[p.a] * (1 - p.t) + uv[p.b] * p.t;
        default: {
            const Triangle& t = tris[p.f];
            return uv[t[0]] * p.bary[0] + uv[t[1]] * p.bary[1] + uv[t[2]] * p.bary[2];
        }
        }
    };
    auto crossingsBeforeEndVertex = [&](const RawPoint& previous, VertexId v) {
        std::vector<RawPoint> out;
        std::vector<FaceId> start;
        switch (previous.kind) {
        case RawPoint::Kind::Vertex:
            start = vertexFaces[previous.v];
            break;
        case RawPoint::Kind::Edge:
            for (FaceId f : edgeFaces.at(undirectedEdgeKey(previous.a, previous.b)))
                if (f != kInvalidId) start.push_back(f);
            break;
        default:
            start = {previous.f};
        }
        auto hasV = [&](FaceId f) { return std::find(tris[f].begin(), tris[f].end(), v) != tris[f].end(); };
        for (FaceId f : start)
            if (hasV(f)) return out;
        constexpr int kMaxWalk = 4;
        std::unordered_map<FaceId, std::pair<FaceId, std::uint64_t>> cameFrom; // face -> previous face, edge
        std::vector<FaceId> frontier = start;
        for (FaceId f : start) cameFrom[f] = {kInvalidId, 0};
        FaceId reached = kInvalidId;
        for (int depth = 0; depth < kMaxWalk && reached == kInvalidId && !frontier.empty(); ++depth) {
            std::vector<FaceId> next;
            for (FaceId f : frontier)
                for (int k = 0; k < 3 && reached == kInvalidId; ++k) {
                    const std::uint64_t key = undirectedEdgeKey(tris[f][k], tris[f][(k + 1) % 3]);
                    const std::array<FaceId, 2>& ef = edgeFaces.at(key);
                    const FaceId g = ef[0] == f ? ef[1] : ef[0];
                    if (g == kInvalidId || cameFrom.count(g)) continue;
                    cameFrom[g] = {f, key};
                    if (hasV(g)) reached = g;
                    next.push_back(g);
                }
            frontier = std::move(next);
        }
        if (reached == kInvalidId) return out;
        const Vec2 from = previousUv(previous), d = uv[v] - from;
        for (FaceId f = reached; cameFrom.at(f).first != kInvalidId; f = cameFrom.at(f).first) {
            const std::uint64_t key = cameFrom.at(f).second;
            const VertexId a = VertexId(key >> 32), b = VertexId(key & 0xffffffffu);
            const Vec2 ab = uv[b] - uv[a];
            const double den = cross(ab, d);
            double lambda = den != 0 ? cross(from - uv[a], d) / den : 0.5;
            if (!(lambda > 0 && lambda < 1)) lambda = dot(uv[v] - uv[a], ab) / squaredNorm(ab);
            RawPoint e;
            e.kind = RawPoint::Kind::Edge;
            e.a = a, e.b = b; // edgeKey orders them
            e.t = std::clamp(lambda, 1e-9, 1 - 1e-9);
            out.push_back(e);
        }
        std::reverse(out.begin(), out.end());
        return out;
    };

    // 1. Trace every line into raw points.
    std::vector<std::vector<RawPoint>> raw(lines.size());
    for (std::size_t l = 0; l < lines.size(); ++l) {
        const Endpoint* from = endpoint(lines[l].from);
        const Endpoint* to = endpoint(lines[l].to);
        if (!from || !to) {
            out.problem = "line " + std::to_string(l) + " ends outside the parameter domain";
            return out;
        }
        TracedSegment tr = tracer.trace(from->uv, to->uv);
        if (!tr.complete) {
            out.problem = "line " + std::to_string(l) + " leaves the parameter domain";
            return out;
        }
        std::vector<RawPoint>& pts = raw[l];
        pts.push_back(from->point);
        for (const PathCrossing& c : tr.crossings) {
            RawPoint p;
            if (c.kind == PathCrossing::Kind::Vertex) {
                p = vertexPoint(c.a);
            } else {
                p.kind = RawPoint::Kind::Edge;
                p.a = std::min(c.a, c.b);
                p.b = std::max(c.a, c.b);
                p.t = c.a < c.b ? c.edgeParameter : 1 - c.edgeParameter;
                if (p.t <= 0)
                    p = vertexPoint(p.a);
                else if (p.t >= 1)
                    p = vertexPoint(p.b);
            }
            if (!pts.back().sameAs(p)) pts.push_back(p);
        }
        if (to->point.kind == RawPoint::Kind::Vertex)
            for (const RawPoint& gap : crossingsBeforeEndVertex(pts.back(), to->point.v))
                if (!pts.back().sameAs(gap)) pts.push_back(gap);
        if (!pts.back().sameAs(to->point)) pts.push_back(to->point);
    }

    // 2. Vertices used by lines: a vertex on two lines must be an end of both.
    constexpr std::int64_t kShared = -2;
    std::vector<std::int64_t> owner(n, -1);
    for (std::size_t l = 0; l < raw.size(); ++l)
        for (std::size_t i = 0; i < raw[l].size(); ++i) {
            const RawPoint& p = raw[l][i];
            if (p.kind != RawPoint::Kind::Vertex) continue;
            const bool end = i == 0 || i + 1 == raw[l].size();
            if (owner[p.v] == -1)
                owner[p.v] = end ? kShared : std::int64_t(l);
            else if (owner[p.v] != std::int64_t(l) && !(end && owner[p.v] == kShared)) {
                out.problem = "two lines meet at vertex " + std::to_string(p.v);
                return out;
            }
        }

    // 3. Snap crossings near vertices (see the header for why this keeps paths disjoint).
    std::unordered_map<std::uint64_t, std::pair<double, double>> edgeRange; // min and max t per edge
    for (const auto& pts : raw)
        for (const RawPoint& p : pts)
            if (p.kind == RawPoint::Kind::Edge) {
                auto [it, added] = edgeRange.try_emplace(undirectedEdgeKey(p.a, p.b), std::pair{p.t, p.t});
                if (!added) {
                    it->second.first = std::min(it->second.first, p.t);
                    it->second.second = std::max(it->second.second, p.t);
                }
            }
    for (std::size_t l = 0; l < raw.size(); ++l) {
        std::vector<RawPoint> kept;
        for (RawPoint p : raw[l]) {
            if (p.kind == RawPoint::Kind::Edge) {
                const auto& range = edgeRange.at(undirectedEdgeKey(p.a, p.b));
                VertexId c = kInvalidId;
                if (p.t < snap && p.t == range.first)
                    c = p.a;
                else if (p.t > 1 - snap && p.t == range.second)
                    c = p.b;
                const bool previous =
                    !kept.empty() && kept.back().kind == RawPoint::Kind::Vertex && kept.back().v == c;
                if (c != kInvalidId && !onBoundary[c] &&
                    (owner[c] == -1 || (owner[c] == std::int64_t(l) && previous))) {
                    owner[c] = std::int64_t(l);
                    p = vertexPoint(c);
                    ++out.snapped;
                } else {
                    p.t = dyadicEdgeParameter(p.t, options.dyadicBits);
                }
            }
            if (kept.empty() || !kept.back().sameAs(p)) kept.push_back(p);
        }
        raw[l] = std::move(kept);
        std::unordered_set<VertexId> seen;
        for (const RawPoint& p : raw[l])
            if (p.kind == RawPoint::Kind::Vertex && !seen.insert(p.v).second) {
                out.problem =
                    "line " + std::to_string(l) + " passes vertex " + std::to_string(p.v) + " twice";
                return out;
            }
        if (raw[l].size() < 2) {
            out.problem = "line " + std::to_string(l) + " has no length on the surface";
            return out;
        }
    }

    // 4. Vertex ids and positions of the new points.
    out.positions = patch.positions;
    std::unordered_map<std::uint64_t, std::vector<std::pair<double, VertexId>>> edgePoints;
    std::map<std::tuple<FaceId, double, double, double>, VertexId> facePointId;
    std::vector<std::vector<std::pair<VertexId, std::array<double, 3>>>> facePoints(tris.size());
    auto idOf = [&](const RawPoint& p) -> VertexId {
        switch (p.kind) {
        case RawPoint::Kind::Vertex:
            return p.v;
        case RawPoint::Kind::Edge: {
            auto& list = edgePoints[undirectedEdgeKey(p.a, p.b)];
            for (const auto& [t, id] : list)
                if (t == p.t) return kInvalidId; // two lines through one point of an edge
            VertexId id = VertexId(out.positions.size());
            out.positions.push_back(patch.positions[p.a] * (1 - p.t) + patch.positions[p.b] * p.t);
            list.emplace_back(p.t, id);
            return id;
        }
        default: {
            auto key = std::tuple{p.f, p.bary[0], p.bary[1], p.bary[2]};
            auto it = facePointId.find(key);
            if (it != facePointId.end()) return it->second;
            VertexId id = VertexId(out.positions.size());
            const Triangle& t = tris[p.f];
            out.positions.push_back(patch.positions[t[0]] * p.bary[0] + patch.positions[t[1]] * p.bary[1] +
                                    patch.positions[t[2]] * p.bary[2]);
            facePointId.emplace(key, id);
            facePoints[p.f].emplace_back(id, p.bary);
            return id;
        }
        }
    };
    out.paths.resize(raw.size());
    for (std::size_t l = 0; l < raw.size(); ++l)
        for (const RawPoint& p : raw[l]) {
            VertexId id = idOf(p);
            if (id == kInvalidId) {
                out.problem = "two lines cross an edge at the same point";
                return out;
            }
            out.paths[l].push_back(id);
        }

    // 5. Each piece between consecutive points lies in one face, or along an edge.
    std::vector<std::vector<std::pair<VertexId, VertexId>>> segments(tris.size());
    auto facesOf = [&](const RawPoint& p) -> std::vector<FaceId> {
        switch (p.kind) {
        case RawPoint::Kind::Vertex:
            return vertexFaces[p.v];
        case RawPoint::Kind::Edge: {
            const auto& ef = edgeFaces.at(undirectedEdgeKey(p.a, p.b));
            std::vector<FaceId> r{ef[0]};
            if (ef[1] != kInvalidId) r.push_back(ef[1]);
            return r;
        }
        default:
            return {p.f};
        }
    };
    auto describe = [](const RawPoint& p) {
        switch (p.kind) {
        case RawPoint::Kind::Vertex:
            return "vertex " + std::to_string(p.v);
        case RawPoint::Kind::Edge:
            return "edge " + std::to_string(p.a) + "-" + std::to_string(p.b) + " at " + std::to_string(p.t);
        default:
            return "face " + std::to_string(p.f);
        }
    };
    for (std::size_t l = 0; l < raw.size(); ++l)
        for (std::size_t i = 0; i + 1 < raw[l].size(); ++i) {
            const RawPoint &p = raw[l][i], &q = raw[l][i + 1];
            auto onEdgeOf = [](const RawPoint& v, const RawPoint& e) {
                return v.kind == RawPoint::Kind::Vertex && e.kind == RawPoint::Kind::Edge &&
                       (v.v == e.a || v.v == e.b);
            };
            if (onEdgeOf(p, q) || onEdgeOf(q, p)) continue; // along an edge: checked with the result
            if (p.kind == RawPoint::Kind::Vertex && q.kind == RawPoint::Kind::Vertex &&
                edgeFaces.count(undirectedEdgeKey(p.v, q.v)))
                continue;
            std::vector<FaceId> fp = facesOf(p), fq = facesOf(q), common;
            std::sort(fp.begin(), fp.end());
            std::sort(fq.begin(), fq.end());
            std::set_intersection(fp.begin(), fp.end(), fq.begin(), fq.end(), std::back_inserter(common));
            if (common.size() != 1) {
                out.problem = "consecutive points of line " + std::to_string(l) + " (" + describe(p) + ", " +
                              describe(q) + ") share " + std::to_string(common.size()) + " faces";
                return out;
            }
            segments[common[0]].emplace_back(out.paths[l][i], out.paths[l][i + 1]);
        }

    // 6. Retriangulate the faces that received points or segments.
    for (FaceId f = 0; f < tris.size(); ++f) {
        const Triangle& t = tris[f];
        std::vector<FramePoint> points;
        for (int k = 0; k < 3; ++k) {
            auto it = edgePoints.find(undirectedEdgeKey(t[k], t[(k + 1) % 3]));
            if (it == edgePoints.end()) continue;
            for (const auto& [tp, id] : it->second) {
                const double s = t[k] < t[(k + 1) % 3] ? tp : 1 - tp;
                auto xy = edgeFramePoint(k, s);
                points.push_back({id, xy[0], xy[1]});
            }
        }
        for (const auto& [id, b] : facePoints[f]) points.push_back({id, b[1], b[2]});
        if (points.empty() && segments[f].empty()) {
            out.triangles.push_back(t);
            out.parentFace.push_back(f);
            continue;
        }
        FaceRetriangulation r = retriangulateFace({t[0], t[1], t[2]}, points, segments[f]);
        if (!r.ok()) {
            out.problem = "face " + std::to_string(f) + ": " + r.problem;
            return out;
        }
        ++out.retriangulatedFaces;
        for (const Triangle& nt : r.triangles) {
            out.triangles.push_back(nt);
            out.parentFace.push_back(f);
        }
    }

    // 7. Every piece of every path must be an edge of the result.
    std::unordered_set<std::uint64_t> edges;
    edges.reserve(out.triangles.size() * 2);
    for (const Triangle& t : out.triangles)
        for (int k = 0; k < 3; ++k) edges.insert(undirectedEdgeKey(t[k], t[(k + 1) % 3]));
    for (std::size_t l = 0; l < out.paths.size(); ++l)
        for (std::size_t i = 0; i + 1 < out.paths[l].size(); ++i)
            if (!edges.count(undirectedEdgeKey(out.paths[l][i], out.paths[l][i + 1]))) {
                out.problem = "line " + std::to_string(l) + " is not a chain of edges after refinement";
                return out;
            }
    return out;
}

} // namespace mrmesh

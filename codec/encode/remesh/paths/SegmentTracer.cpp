// Straight segments of the parameter plane mapped back onto the surface (Eck et al. §5.2).
//
// Robustness comes from classifying every vertex once as left of, right of, or on the
// segment's line (within the locator's tolerance): the line then meets a face through edges
// with strictly opposite signs and through vertices with sign zero, and neighbouring faces
// agree on what they share, so the walk can neither skip nor repeat a crossing.
#include "codec/encode/remesh/paths/SegmentTracer.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace mrmesh {

SegmentTracer::SegmentTracer(const DiskPatch& patch, std::vector<Vec2> uv, PlanarLocatorOptions options)
    : positions_(patch.positions), locator_(std::move(uv), patch.triangles, options) {
    const std::vector<Triangle>& tris = patch.triangles;
    std::unordered_map<std::uint64_t, FaceId> faceOf;
    faceOf.reserve(tris.size() * 3);
    auto key = [](VertexId a, VertexId b) { return (std::uint64_t(a) << 32) | b; };
    for (FaceId f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k) faceOf[key(tris[f][k], tris[f][(k + 1) % 3])] = f;
    neighbour_.resize(tris.size());
    for (FaceId f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            auto it = faceOf.find(key(tris[f][(k + 1) % 3], tris[f][k]));
            neighbour_[f][k] = it == faceOf.end() ? kInvalidId : it->second;
        }
    vertexFaceStart_.assign(positions_.size() + 1, 0);
    for (const Triangle& t : tris)
        for (VertexId v : t) ++vertexFaceStart_[v + 1];
    for (std::size_t v = 1; v < vertexFaceStart_.size(); ++v) vertexFaceStart_[v] += vertexFaceStart_[v - 1];
    vertexFaces_.resize(vertexFaceStart_.back());
    std::vector<std::uint32_t> fill(vertexFaceStart_.begin(), vertexFaceStart_.end() - 1);
    for (FaceId f = 0; f < tris.size(); ++f)
        for (VertexId v : tris[f]) vertexFaces_[fill[v]++] = f;
}

namespace {

// Where the walk stands: inside a face, on edge k of a face, or at a vertex.
struct Feature {
    enum class Kind { Face, Edge, Vertex } kind = Kind::Face;
    FaceId face = kInvalidId;
    int k = 0;
    VertexId vertex = kInvalidId;
};

} // namespace

TracedSegment SegmentTracer::trace(const Vec2& from, const Vec2& to) const {
    TracedSegment out;
    out.start = locator_.locate(from);
    out.end = locator_.locate(to);
    if (!out.start) return out;

    const std::vector<Vec2>& uv = locator_.uv();
    const std::vector<Triangle>& tris = locator_.triangles();
    const double tol = locator_.tolerance();
    const Vec2 d = to - from;
    const double length = norm(d);
    if (!(length > tol)) {
        out.complete = true;
        return out;
    }
    const double epsT = tol / length;
    auto lineDistance = [&](VertexId v) { return cross(d, uv[v] - from) / length; };
    auto sign = [&](VertexId v) {
        const double s = lineDistance(v);
        return std::abs(s) <= tol ? 0 : (s > 0 ? 1 : -1);
    };
    auto paramOf = [&](const Vec2& p) { return dot(p - from, d) / (length * length); };

    auto vertexCrossing = [&](VertexId v, double t) {
        return PathCrossing{PathCrossing::Kind::Vertex, v, kInvalidId, 0.0, t, uv[v], positions_[v]};
    };
    auto edgeCrossing = [&](VertexId a, VertexId b, double lambda, double t) {
        lambda = std::clamp(lambda, 0.0, 1.0);
        return PathCrossing{PathCrossing::Kind::Edge,
                            a,
                            b,
                            lambda,
                            t,
                            uv[a] * (1 - lambda) + uv[b] * lambda,
                            positions_[a] * (1 - lambda) + positions_[b] * lambda};
    };

    // Where the start stands.
    Feature at;
    {
        const FaceId f = out.start->face;
        const Triangle& t = tris[f];
        at = {Feature::Kind::Face, f, 0, kInvalidId};
        for (int k = 0; k < 3 && at.kind == Feature::Kind::Face; ++k)
            if (distance(uv[t[k]], from) <= tol) {
                at = {Feature::Kind::Vertex, f, k, t[k]};
                out.crossings.push_back(vertexCrossing(t[k], 0.0));
            }
        for (int k = 0; k < 3 && at.kind == Feature::Kind::Face; ++k) {
            const Vec2 &a = uv[t[k]], &b = uv[t[(k + 1) % 3]];
            const Vec2 ab = b - a;
            if (std::abs(cross(ab, from - a)) <= tol * norm(ab)) {
                at = {Feature::Kind::Edge, f, k, kInvalidId};
                out.crossings.push_back(
                    edgeCrossing(t[k], t[(k + 1) % 3], dot(from - a, ab) / squaredNorm(ab), 0.0));
            }
        }
    }

    double tNow = 0;
    const std::size_t maxSteps = 2 * (tris.size() + uv.size()) + 8;
    for (std::size_t step = 0; step < maxSteps; ++step) {
        FaceId single[2];
        const FaceId* begin = single;
        const FaceId* end = single;
        switch (at.kind) {
        case Feature::Kind::Face:
            single[0] = at.face, end = single + 1;
            break;
        case Feature::Kind::Edge:
            single[0] = at.face, end = single + 1;
            if (neighbour_[at.face][at.k] != kInvalidId)
                single[1] = neighbour_[at.face][at.k], end = single + 2;
            break;
        case Feature::Kind::Vertex:
            begin = vertexFaces_.data() + vertexFaceStart_[at.vertex];
            end = vertexFaces_.data() + vertexFaceStart_[at.vertex + 1];
            break;
        }

        // The face the segment enters next, with the event where it leaves it; or, when the
        // segment runs along an edge from the current vertex or edge, the vertex it reaches.
        bool through = false, along = false;
        FaceId face = kInvalidId;
        PathCrossing exit;
        Feature next;
        VertexId alongVertex = kInvalidId;
        double alongT = INFINITY;
        // A face is passed through when the segment leaves it more than epsT ahead. When no
        // face qualifies, the segment may still go on: from a sliver's apex within tol of its
        // long edge, the segment crosses that edge less than epsT ahead and goes on beyond it,
        // in a face the apex is not in. The search is then repeated accepting any advance.
        for (const double minAdvance : {epsT, 0.0}) {
            if (through || along) break;
            for (const FaceId* it = begin; it != end && !through; ++it) {
                const FaceId g = *it;
                const Triangle& t = tris[g];
                const std::array<int, 3> s{sign(t[0]), sign(t[1]), sign(t[2])};
                const bool pos = s[0] > 0 || s[1] > 0 || s[2] > 0, neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
                if (pos && neg) {
                    // Candidates are kept apart from exit/next: a face that is not passed through must
                    // not overwrite an along-edge step found in an earlier face.
                    double exitT = -INFINITY;
                    PathCrossing faceExit;
                    Feature faceNext;
                    for (int k = 0; k < 3; ++k) {
                        const VertexId a = t[k], b = t[(k + 1) % 3];
                        if (s[k] == 0) {
                            const double tv = paramOf(uv[a]);
                            if (tv > exitT)
                                exitT = tv, faceExit = vertexCrossing(a, tv),
                                faceNext = {Feature::Kind::Vertex, g, k, a};
                        } else if (s[(k + 1) % 3] == -s[k]) {
                            const double da = lineDistance(a), db = lineDistance(b);
                            PathCrossing c = edgeCrossing(a, b, da / (da - db), 0.0);
                            c.segmentParameter = paramOf(c.uv);
                            if (c.segmentParameter > exitT)
                                exitT = c.segmentParameter, faceExit = c,
                                faceNext = {Feature::Kind::Edge, g, k, kInvalidId};
                        }
                    }
                    if (exitT > tNow + minAdvance) through = true, face = g, exit = faceExit, next = faceNext;
                } else if (at.kind != Feature::Kind::Face) {
                    for (int k = 0; k < 3; ++k) {
                        if (s[k] != 0 || s[(k + 1) % 3] != 0) continue;
                        // Edge k lies on the line; it must contain the current point.
                        const bool containsHere = at.kind == Feature::Kind::Vertex
                                                      ? (t[k] == at.vertex || t[(k + 1) % 3] == at.vertex)
                                                      : (g == at.face && k == at.k);
                        if (!containsHere) continue;
                        for (VertexId v : {t[k], t[(k + 1) % 3]}) {
                            const double tv = paramOf(uv[v]);
                            if (v != at.vertex && tv > tNow + epsT && tv < alongT) {
                                along = true, alongT = tv, alongVertex = v;
                                next = {Feature::Kind::Vertex, g, k, v};
                            }
                        }
                    }
                }
            }
        }
        if (through) {
            out.faces.push_back(face);
            const double t = exit.segmentParameter;
            if (t > 1 + epsT) {
                out.complete = true;
                return out;
            }
            if (t >= 1 - epsT) {
                exit.segmentParameter = 1;
                out.crossings.push_back(exit);
                out.complete = true;
                return out;
            }
            out.crossings.push_back(exit);
            at = next;
            tNow = t;
        } else if (along) {
            if (alongT > 1 + epsT) {
                // The end lies inside the edge being followed.
                const Triangle& t = tris[next.face];
                const VertexId a = t[next.k], b = t[(next.k + 1) % 3];
                const Vec2 ab = uv[b] - uv[a];
                out.crossings.push_back(edgeCrossing(a, b, dot(to - uv[a], ab) / squaredNorm(ab), 1.0));
                out.complete = true;
                return out;
            }
            out.crossings.push_back(vertexCrossing(alongVertex, std::min(alongT, 1.0)));
            if (alongT >= 1 - epsT) {
                out.crossings.back().segmentParameter = 1;
                out.complete = true;
                return out;
            }
            at = next;
            tNow = alongT;
        } else {
            return out; // nothing ahead: the segment leaves the triangulation
        }
    }
    return out;
}

} // namespace mrmesh

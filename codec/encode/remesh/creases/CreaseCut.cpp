// Crease detection, pruning and the cut of M into sheets (see the header).
#include "codec/encode/remesh/creases/CreaseCut.h"

#include "codec/encode/remesh/paths/CutParts.h"
#include "mesh/HalfedgeMesh.h"
#include "mesh/Topology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace mrmesh {

namespace {

// Twice the area against the squared longest edge: below this a face's normal is decided by
// rounding and by how the face was cut, not by the surface (a sliver or a needle).
constexpr double kDegenerateShape = 1e-6;

std::vector<Vec3> reliableNormals(const TriangleMesh& mesh) {
    std::vector<Vec3> normal(mesh.faceCount());
    for (FaceId f = 0; f < mesh.faceCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
        const Vec3 n = cross(b - a, c - a);
        const double longest = std::max({squaredNorm(b - a), squaredNorm(c - b), squaredNorm(a - c)});
        normal[f] = norm(n) > kDegenerateShape * longest ? n : Vec3{};
    }
    return normal;
}

// Each sector of v's fan, counter-clockwise from a cut edge (or from the boundary), gets its
// own copy of v; the first keeps v's id.
void splitAlongCuts(const TriangleMesh& mesh, const HalfedgeMesh& he, const std::vector<std::uint8_t>& cut,
                    const std::vector<std::uint32_t>& cutDegree, CreaseCut& out) {
    const VertexId nv = he.vertexCount();
    out.mesh.positions = mesh.positions;
    out.mesh.triangles = mesh.triangles;
    out.originalVertex.resize(nv);
    std::iota(out.originalVertex.begin(), out.originalVertex.end(), VertexId(0));
    for (VertexId v = 0; v < nv; ++v) {
        if (cutDegree[v] == 0 || he.isIsolated(v)) continue;
        HalfedgeId start = he.vertexHalfedge(v);
        if (!he.isBoundaryVertex(v)) // an interior vertex on a cut has at least two cut edges
            he.forEachOutgoing(v, [&](HalfedgeId h) {
                if (cut[h]) start = h;
            });
        VertexId copy = v;
        bool first = true;
        HalfedgeId h = start;
        do {
            if (cut[h] && !first) {
                copy = VertexId(out.mesh.positions.size());
                out.mesh.positions.push_back(mesh.positions[v]);
                out.originalVertex.push_back(v);
            }
            first = false;
            out.mesh.triangles[HalfedgeMesh::face(h)][h % 3] = copy;
            h = he.ccwOutgoing(h);
        } while (h != kInvalidId && h != start);
    }
}

// Edges of M (undirected keys over M's vertex ids) that join the boundary loops of every sheet
// of genus 0 with more than one loop into a tree: from the loops joined so far, the shortest
// path over the sheet's interior edges to the nearest other loop, until all are joined.
std::vector<std::uint64_t> seamEdges(const CreaseCut& cut) {
    const HalfedgeMesh he(cut.mesh);
    const MeshTopology topology = analyzeTopology(cut.mesh);
    const std::vector<std::uint32_t>& componentOfFace = he.faceComponents();
    std::vector<std::uint32_t> componentOfVertex(he.vertexCount(), kInvalidId);
    for (FaceId f = 0; f < he.faceCount(); ++f)
        for (VertexId v : cut.mesh.triangles[f]) componentOfVertex[v] = componentOfFace[f];
    std::vector<std::vector<std::vector<HalfedgeId>>> loopsOf(he.componentCount());
    for (std::vector<HalfedgeId>& loop : he.boundaryLoops())
        loopsOf[componentOfFace[HalfedgeMesh::face(loop.front())]].push_back(std::move(loop));

    std::vector<std::uint64_t> out;
    std::vector<std::uint32_t> loopOf(he.vertexCount(), kInvalidId);
    std::vector<double> dist(he.vertexCount(), std::numeric_limits<double>::infinity());
    std::vector<VertexId> from(he.vertexCount(), kInvalidId);
    for (std::uint32_t c = 0; c < he.componentCount() && c < topology.components.size(); ++c) {
        const auto& loops = loopsOf[c];
        const ComponentTopology& t = topology.components[c];
        if (loops.size() < 2 || t.eulerCharacteristic != 2 - std::int64_t(loops.size())) continue;
        std::vector<VertexId> vertices;
        for (std::uint32_t l = 0; l < loops.size(); ++l)
            for (HalfedgeId h : loops[l]) loopOf[he.from(h)] = l;
        for (FaceId f = 0; f < he.faceCount(); ++f)
            if (componentOfFace[f] == c)
                for (VertexId v : cut.mesh.triangles[f]) vertices.push_back(v);
        std::vector<std::uint8_t> joined(loops.size(), 0);
        joined[0] = 1;
        for (std::size_t added = 1; added < loops.size(); ++added) {
            for (VertexId v : vertices)
                dist[v] = std::numeric_limits<double>::infinity(), from[v] = kInvalidId;
            using Entry = std::pair<double, VertexId>;
            std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
            for (std::uint32_t l = 0; l < loops.size(); ++l)
                if (joined[l])
                    for (HalfedgeId h : loops[l]) {
                        dist[he.from(h)] = 0;
                        queue.push({0.0, he.from(h)});
                    }
            VertexId reached = kInvalidId;
            while (!queue.empty()) {
                const auto [d, v] = queue.top();
                queue.pop();
                if (d > dist[v]) continue;
                if (loopOf[v] != kInvalidId && !joined[loopOf[v]]) {
                    reached = v;
                    break;
                }
                he.forEachOutgoing(v, [&](HalfedgeId h) {
                    if (he.isBoundaryHalfedge(h)) return; // along a loop: already cut
                    const VertexId w = he.to(h);
                    const double nd = d + distance(cut.mesh.positions[v], cut.mesh.positions[w]);
                    if (nd < dist[w]) dist[w] = nd, from[w] = v, queue.push({nd, w});
                });
            }
            if (reached == kInvalidId) break;
            joined[loopOf[reached]] = 1;
            for (VertexId v = reached; from[v] != kInvalidId; v = from[v])
                out.push_back(undirectedEdgeKey(cut.originalVertex[v], cut.originalVertex[from[v]]));
        }
        for (std::uint32_t l = 0; l < loops.size(); ++l)
            for (HalfedgeId h : loops[l]) loopOf[he.from(h)] = kInvalidId;
    }
    return out;
}

} // namespace

CreaseCut cutAlongCreases(const TriangleMesh& mesh, double featureAngle, bool seams) {
    CreaseCut out;
    const HalfedgeMesh he(mesh);
    const std::vector<Vec3> normal = reliableNormals(mesh);
    const std::uint32_t nh = he.halfedgeCount(), nv = he.vertexCount();

    std::vector<std::uint8_t> crease(nh, 0);
    std::vector<std::uint32_t> creaseDegree(nv, 0);
    for (HalfedgeId h = 0; h < nh; ++h) {
        const HalfedgeId o = he.opposite(h);
        if (o == kInvalidId || o < h) continue;
        const Vec3 &n0 = normal[HalfedgeMesh::face(h)], &n1 = normal[HalfedgeMesh::face(o)];
        if (!(norm(n0) > 0) || !(norm(n1) > 0) || !(angleBetween(n0, n1) > featureAngle)) continue;
        crease[h] = crease[o] = 1;
        ++creaseDegree[he.from(h)];
        ++creaseDegree[he.to(h)];
    }

    // Chains that end inside the surface are pruned from their end inwards.
    auto creaseOutgoing = [&](VertexId v) {
        HalfedgeId found = kInvalidId;
        he.forEachOutgoing(v, [&](HalfedgeId h) {
            if (crease[h]) found = h;
        });
        return found;
    };
    std::vector<VertexId> ends;
    for (VertexId v = 0; v < nv; ++v)
        if (creaseDegree[v] == 1 && !he.isBoundaryVertex(v)) ends.push_back(v);
    while (!ends.empty()) {
        const VertexId v = ends.back();
        ends.pop_back();
        if (creaseDegree[v] != 1) continue;
        const HalfedgeId h = creaseOutgoing(v);
        const VertexId w = he.to(h);
        crease[h] = crease[he.opposite(h)] = 0;
        --creaseDegree[v];
        --creaseDegree[w];
        ++out.prunedEdges;
        if (creaseDegree[w] == 1 && !he.isBoundaryVertex(w)) ends.push_back(w);
    }
    for (HalfedgeId h = 0; h < nh; ++h)
        if (crease[h] && he.opposite(h) > h) ++out.creaseEdges;
    if (out.creaseEdges == 0) {
        out.mesh = mesh;
        out.originalVertex.resize(nv);
        std::iota(out.originalVertex.begin(), out.originalVertex.end(), VertexId(0));
        return out;
    }

    splitAlongCuts(mesh, he, crease, creaseDegree, out);
    if (out.creaseEdges == 0) return out;

    // Seams: sheets of genus 0 with several boundary loops are cut into disks, so that every
    // such sheet can take the polygon of its corners (SheetPolygon.h).
    const std::vector<std::uint64_t> seamKeys = seams ? seamEdges(out) : std::vector<std::uint64_t>{};
    if (!seamKeys.empty()) {
        std::unordered_map<std::uint64_t, HalfedgeId> halfedgeOf;
        for (HalfedgeId h = 0; h < nh; ++h)
            if (he.opposite(h) != kInvalidId) halfedgeOf[undirectedEdgeKey(he.from(h), he.to(h))] = h;
        for (std::uint64_t key : seamKeys) {
            const auto it = halfedgeOf.find(key);
            if (it == halfedgeOf.end() || crease[it->second]) continue;
            const HalfedgeId h = it->second;
            crease[h] = crease[he.opposite(h)] = 1;
            ++creaseDegree[he.from(h)];
            ++creaseDegree[he.to(h)];
            ++out.seamEdges;
        }
        splitAlongCuts(mesh, he, crease, creaseDegree, out);
    }

    // Feature edges per vertex of M: the creases left and the boundary edges.
    std::vector<std::vector<VertexId>> featureNeighbours(nv);
    for (HalfedgeId h = 0; h < nh; ++h) {
        const HalfedgeId o = he.opposite(h);
        if ((o == kInvalidId) || (crease[h] && o > h)) {
            featureNeighbours[he.from(h)].push_back(he.to(h));
            featureNeighbours[he.to(h)].push_back(he.from(h));
        }
    }
    std::vector<std::uint8_t> isCorner(nv, 0);
    for (VertexId v = 0; v < nv; ++v) {
        const std::vector<VertexId>& n = featureNeighbours[v];
        if (creaseDegree[v] == 0) continue; // the boundary alone is the remesher's own business
        if (n.size() >= 3) {
            isCorner[v] = 1;
        } else if (n.size() == 2) {
            const Vec3& p = mesh.positions[v];
            isCorner[v] = angleBetween(p - mesh.positions[n[0]], mesh.positions[n[1]] - p) > featureAngle;
        }
    }
    for (VertexId c = 0; c < out.mesh.vertexCount(); ++c)
        if (isCorner[out.originalVertex[c]]) out.corners.push_back(c);
    return out;
}

} // namespace mrmesh

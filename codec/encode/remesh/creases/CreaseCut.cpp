// Crease detection, pruning and the cut of M into sheets (see the header).
#include "codec/encode/remesh/creases/CreaseCut.h"

#include "mesh/HalfedgeMesh.h"

#include <algorithm>
#include <cmath>

namespace mrmesh {

namespace {

double angleBetween(const Vec3& a, const Vec3& b) {
    const double la = norm(a), lb = norm(b);
    if (!(la > 0) || !(lb > 0)) return 0;
    return std::acos(std::clamp(dot(a, b) / (la * lb), -1.0, 1.0));
}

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

} // namespace

CreaseCut cutAlongCreases(const TriangleMesh& mesh, double featureAngle) {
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

    out.mesh.positions = mesh.positions;
    out.mesh.triangles = mesh.triangles;
    out.originalVertex.resize(nv);
    for (VertexId v = 0; v < nv; ++v) out.originalVertex[v] = v;
    if (out.creaseEdges == 0) return out;

    // Each sector of v's fan, counter-clockwise from a crease edge (or from the boundary), gets
    // its own copy of v; the first keeps v's id.
    for (VertexId v = 0; v < nv; ++v) {
        if (creaseDegree[v] == 0 || he.isIsolated(v)) continue;
        HalfedgeId start = he.vertexHalfedge(v);
        if (!he.isBoundaryVertex(v)) start = creaseOutgoing(v); // an interior crease vertex has at least two
        VertexId copy = v;
        bool first = true;
        HalfedgeId h = start;
        do {
            if (crease[h] && !first) {
                copy = VertexId(out.mesh.positions.size());
                out.mesh.positions.push_back(mesh.positions[v]);
                out.originalVertex.push_back(v);
            }
            first = false;
            out.mesh.triangles[HalfedgeMesh::face(h)][h % 3] = copy;
            h = he.ccwOutgoing(h);
        } while (h != kInvalidId && h != start);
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

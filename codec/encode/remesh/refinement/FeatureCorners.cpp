// Sharp corners from feature edges and angle deficits (see the header).
#include "codec/encode/remesh/refinement/FeatureCorners.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mrmesh {

namespace {} // namespace

std::vector<FeatureCorner> sharpCorners(const TriangleMesh& mesh, double featureAngle) {
    const std::size_t nv = mesh.vertexCount(), nf = mesh.faceCount();
    std::vector<Vec3> normal(nf);
    for (FaceId f = 0; f < nf; ++f) {
        const Triangle& t = mesh.triangles[f];
        const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
        normal[f] = cross(b - a, c - a);
    }
    // Undirected edges with their one or two faces, by sorting (manifold input).
    struct Side {
        VertexId a, b;
        FaceId face;
    };
    std::vector<Side> sides;
    sides.reserve(3 * nf);
    for (FaceId f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            VertexId a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
            if (a > b) std::swap(a, b);
            sides.push_back({a, b, f});
        }
    std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
        return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.face < y.face);
    });
    std::vector<std::vector<VertexId>> featureNeighbours(nv);
    for (std::size_t i = 0; i < sides.size();) {
        std::size_t j = i + 1;
        while (j < sides.size() && sides[j].a == sides[i].a && sides[j].b == sides[i].b) ++j;
        bool feature = false;
        if (j - i == 1) {
            feature = true;
        } else if (j - i == 2) {
            const Vec3 &n0 = normal[sides[i].face], &n1 = normal[sides[i + 1].face];
            feature = norm(n0) > 0 && norm(n1) > 0 && angleBetween(n0, n1) > featureAngle;
        }
        if (feature) {
            featureNeighbours[sides[i].a].push_back(sides[i].b);
            featureNeighbours[sides[i].b].push_back(sides[i].a);
        }
        i = j;
    }
    std::vector<FeatureCorner> out;
    for (VertexId v = 0; v < nv; ++v) {
        const std::vector<VertexId>& n = featureNeighbours[v];
        double sharpness = 0;
        if (n.size() == 1 || n.size() >= 3) {
            sharpness = std::numbers::pi;
        } else if (n.size() == 2) {
            const Vec3& p = mesh.positions[v];
            const double turn = angleBetween(p - mesh.positions[n[0]], mesh.positions[n[1]] - p);
            if (turn > featureAngle) sharpness = turn;
        }
        if (sharpness > 0) out.push_back({v, sharpness});
    }
    std::stable_sort(out.begin(), out.end(), [](const FeatureCorner& x, const FeatureCorner& y) {
        return x.sharpness > y.sharpness;
    });
    return out;
}

} // namespace mrmesh

// Eck et al. §5.1: the dual graph with centroid-distance costs.
#include "codec/encode/remesh/tiles/DualGraph.h"

namespace mrmesh {

DualGraph::DualGraph(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions) {
    const std::uint32_t nf = mesh.faceCount();
    centroid_.resize(nf);
    for (FaceId f = 0; f < nf; ++f) {
        const Triangle& t = mesh.triangles()[f];
        centroid_[f] = (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
    }
    neighbor_.assign(3 * std::size_t(nf), kInvalidId);
    cost_.assign(3 * std::size_t(nf), 0.0);
    for (HalfedgeId h = 0; h < 3 * nf; ++h) {
        HalfedgeId o = mesh.opposite(h);
        if (o == kInvalidId) continue;
        neighbor_[h] = HalfedgeMesh::face(o);
        if (h < o) {
            double c = distance(centroid_[HalfedgeMesh::face(h)], centroid_[HalfedgeMesh::face(o)]);
            cost_[h] = c;
            cost_[o] = c;
        }
    }
}

} // namespace mrmesh

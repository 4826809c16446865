// Eck et al. §5.1: the dual graph with centroid-distance costs.
#include "codec/encode/remesh/tiles/DualGraph.h"

namespace mrmesh {

DualGraph::DualGraph(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions, std::uint32_t hubValence) {
    const std::uint32_t nf = mesh.faceCount();
    centroid_.resize(nf);
    for (FaceId f = 0; f < nf; ++f) {
        const Triangle& t = mesh.triangles()[f];
        centroid_[f] = (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
    }
    neighbor_.assign(3 * std::size_t(nf), kInvalidId);
    cost_.assign(3 * std::size_t(nf), 0.0);
    // A fan of more than a quarter of its component is not one tile's worth: the fewest tiles
    // a component can have (a disk's three, a sphere's four) must then share it as wedges.
    std::vector<bool> freeFan(mesh.vertexCount(), false);
    if (hubValence > 0) {
        std::vector<std::uint64_t> componentFaces(mesh.componentCount(), 0);
        for (FaceId f = 0; f < nf; ++f) ++componentFaces[mesh.faceComponents()[f]];
        for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
            std::uint32_t faces = 0;
            FaceId any = kInvalidId;
            mesh.forEachOutgoing(v, [&](HalfedgeId h) {
                ++faces;
                any = HalfedgeMesh::face(h);
            });
            freeFan[v] =
                faces > hubValence && 4 * std::uint64_t(faces) <= componentFaces[mesh.faceComponents()[any]];
        }
    }
    for (HalfedgeId h = 0; h < 3 * nf; ++h) {
        HalfedgeId o = mesh.opposite(h);
        if (o == kInvalidId) continue;
        neighbor_[h] = HalfedgeMesh::face(o);
        if (h < o) {
            const bool inFreeFan = freeFan[mesh.from(h)] || freeFan[mesh.to(h)];
            double c = inFreeFan
                           ? 0.0
                           : distance(centroid_[HalfedgeMesh::face(h)], centroid_[HalfedgeMesh::face(o)]);
            cost_[h] = c;
            cost_[o] = c;
        }
    }
}

} // namespace mrmesh

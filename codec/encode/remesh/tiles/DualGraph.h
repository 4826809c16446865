// The dual graph of Eck et al. §5.1: one node per face of M, one arc per interior edge, and
// the arc cost is the distance between the two face centroids. Shortest paths in it are the
// approximation of geodesic distance that the Voronoi-like tiles are grown with.
#pragma once

#include "mesh/HalfedgeMesh.h"
#include "mesh/Vec3.h"

#include <vector>

namespace mrmesh {

class DualGraph {
  public:
    // positions are indexed by the mesh's vertex ids. Arcs across an edge at a vertex with more
    // than hubValence faces, at most a quarter of its component's, cost nothing (0: no such
    // rule), so that the first tile to reach a hub's fan takes all of it (see SiteSelection.h).
    DualGraph(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions, std::uint32_t hubValence = 0);

    std::uint32_t nodeCount() const { return std::uint32_t(centroid_.size()); }
    const Vec3& centroid(FaceId f) const { return centroid_[f]; }
    // The face across halfedge 3f+k, or kInvalidId when that edge is on the boundary.
    FaceId neighbor(FaceId f, int k) const { return neighbor_[3 * f + std::uint32_t(k)]; }
    // Stored once per edge and read from both sides, so that a path and its reverse have
    // bit-identical lengths: the incremental and from-scratch diagrams then agree exactly.
    double cost(FaceId f, int k) const { return cost_[3 * f + std::uint32_t(k)]; }

  private:
    std::vector<Vec3> centroid_;
    std::vector<FaceId> neighbor_;
    std::vector<double> cost_;
};

} // namespace mrmesh

// Exact distance from a point to the surface of a triangle mesh: the minimum over all its
// triangles of the Euclidean point-to-triangle distance (no sampling of the target), found
// with a CGAL AABB tree. It is the reference the encoder's error bounds are checked against,
// so it deliberately shares no code with the encoder.
//
// "Surface" means the triangles with nonzero area. Exactly collinear triangles (decided by an
// exact predicate) are segments or points: they carry no area, a cleaned or decoded mesh
// drops them, and keeping them would let a stray degenerate spike shrink distances to the
// surface. They are ignored here and by the sampler alike.
#pragma once

#include "mesh/TriangleMesh.h"

#include <memory>
#include <string>
#include <vector>

namespace mrmesh {

// The faces of `mesh` that form its measured surface (nonzero area), in face order. Throws
// Error(Mesh) naming `name` when a triangle references a missing vertex, a referenced
// position is not finite, or no triangle has nonzero area (which includes an empty mesh).
std::vector<FaceId> measuredSurfaceFaces(const TriangleMesh& mesh, const std::string& name);

class DistanceToSurface {
  public:
    // Builds the tree over measuredSurfaceFaces(mesh, name); throws as that does. The mesh
    // is copied into the tree, so it need not outlive this object.
    DistanceToSurface(const TriangleMesh& mesh, const std::string& name);
    ~DistanceToSurface();
    DistanceToSurface(DistanceToSurface&&) noexcept;
    DistanceToSurface& operator=(DistanceToSurface&&) noexcept;

    struct Closest {
        Vec3 point;             // the nearest point on the surface, as the tree constructs it
        double squaredDistance; // query to surface; can be a rounding error below |query - point|^2
        FaceId face;            // the mesh face that point lies on
    };

    // Safe to call from several threads at once: the tree is complete and immutable after
    // construction.
    Closest closest(const Vec3& query) const;
    double squaredDistance(const Vec3& query) const { return closest(query).squaredDistance; }
    double distance(const Vec3& query) const;

    // The mesh faces in the tree: measuredSurfaceFaces of the mesh it was built from.
    const std::vector<FaceId>& faces() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace mrmesh

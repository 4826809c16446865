// Point location in the image of a harmonic map, i.e. evaluation of the inverse map h^-1
// (Eck et al. §4: "the inverse h^-1 is a parametrization of D over P"), used by §5.2 to map
// lines back onto M and by §6-7 to evaluate rho and sample it.
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/Vec2.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace mrmesh {

struct PlanarLocation {
    FaceId face = kInvalidId;
    std::array<double, 3> barycentric{}; // weights of the face's corners: in [0,1], sum 1
};

struct PlanarLocatorOptions {
    // Points within this fraction of the triangulation's extent outside every face still
    // locate (snapped onto the nearest face), so that vertices and edges are found.
    double relativeTolerance = 1e-9;
    // Grid cells per triangle; about one keeps the expected candidates per query constant.
    double cellsPerTriangle = 1.0;
};

// Uniform grid over the bounding boxes of the triangles: O(1) expected per query for the
// well-spread images harmonic maps give.
class PlanarLocator {
  public:
    PlanarLocator(std::vector<Vec2> uv, std::vector<Triangle> triangles, PlanarLocatorOptions options = {});

    // The face containing p; when p is on an edge or vertex, the most interior candidate (the
    // one whose nearest edge line is farthest from p, inside). Empty when p is farther than
    // the tolerance outside every face.
    std::optional<PlanarLocation> locate(const Vec2& p) const;

    double tolerance() const { return tolerance_; } // absolute, in uv units
    const std::vector<Vec2>& uv() const { return uv_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }

  private:
    std::vector<Vec2> uv_;
    std::vector<Triangle> triangles_;
    double tolerance_ = 0;
    Vec2 origin_;
    double cellSize_ = 1;
    std::int64_t nx_ = 0, ny_ = 0;
    std::vector<std::uint32_t> cellStart_; // compressed rows: faces overlapping each cell
    std::vector<FaceId> cellFaces_;
};

// h^-1: the surface point of a location in the patch's parameter plane.
Vec3 mapToSurface(const DiskPatch& patch, const PlanarLocation& location);

} // namespace mrmesh

// Where the renderer looks from: named or AZIMUTH,ELEVATION views, perspective or orthographic
// projection, and a camera that fits a bounding sphere into the frame, so that any mesh fills
// the picture the same way whatever its units.
#pragma once

#include "mesh/TriangleMesh.h"
#include "mesh/Vec3.h"

#include <string>

namespace mrmesh::render {

// The direction the camera looks from, in degrees. Azimuth turns about +y from +z toward +x;
// elevation lifts toward +y. front = 0,0 (camera on +z, +x to the right, +y up); right = 90,0;
// back = 180,0; left = -90,0; top = 0,90 (+z toward the bottom of the picture); bottom = 0,-90.
struct View {
    double azimuth = 35, elevation = 25; // "iso": a 3/4 view from the front right, above
};

// A named view (front back left right top bottom iso) or "AZIMUTH,ELEVATION" in degrees with
// elevation in [-90, 90]. Throws Error(Usage) naming `optionName` otherwise.
View parseView(const std::string& text, const std::string& optionName = "--view");

enum class Projection { Perspective, Orthographic };
Projection parseProjection(const std::string& text, const std::string& optionName = "--projection");

struct BoundingSphere {
    Vec3 center{};
    double radius = 0;
};
// Centre of the bounding box of the vertices used by triangles (or of all vertices when there
// are no triangles), radius the largest distance from it; a point set gets radius 1. Throws
// Error(Mesh) when there is nothing finite to look at.
BoundingSphere boundingSphere(const TriangleMesh& mesh);

// A projected point: pixel coordinates (x right, y down; pixel (i, j) covers [i, i+1)×[j, j+1)),
// a depth key that is affine in screen space and smaller for nearer points (1/distance negated
// in perspective, the distance in orthographic), and the weight 1/distance (perspective) or 1
// (orthographic) that makes interpolation of attributes perspective-correct.
struct ScreenPoint {
    double x = 0, y = 0, depth = 0, weight = 1;
};

class Camera {
  public:
    // Fits `sphere` (with margin `fill` ≤ 1: the sphere's image spans that fraction of the
    // smaller side) into a width×height picture. Vertical field of view 30° in perspective.
    Camera(const View& view, Projection projection, const BoundingSphere& sphere, int width, int height,
           double fill = 0.9);

    ScreenPoint project(const Vec3& p) const;
    // Distance along the viewing direction; > 0 for every point of the fitted sphere.
    double viewDistance(const Vec3& p) const { return dot(eye_ - p, back_); }
    // Unit vector from p toward the camera (the same for every point in orthographic).
    Vec3 towardCamera(const Vec3& p) const;

    const Vec3& right() const { return right_; }
    const Vec3& up() const { return up_; }
    const Vec3& back() const { return back_; } // from the scene toward the camera
    Projection projection() const { return projection_; }
    double radius() const { return radius_; }

  private:
    Projection projection_;
    Vec3 eye_{}, center_{}, right_{}, up_{}, back_{};
    double focal_ = 1; // pixels per unit at distance 1 (perspective) or pixels per unit (ortho)
    double cx_ = 0, cy_ = 0, radius_ = 1;
};

} // namespace mrmesh::render

// Points and triangles in the 2D frame of one base face, and a uniform-grid locator over
// a set of such triangles (the images of M' faces, or the faces of K^J, inside one base face).
//
// The frame is (u, v) = (bary[1], bary[2]) of the base face: an affine image of the face, so
// straight lines, containment, area ratios and segment crossings are those of K⁰ (Eck et al.
// §6-7 only need those); the base face itself has area 1/2 there.
#pragma once

#include "codec/encode/remesh/maps/Vec2.h"
#include "codec/encode/remesh/parametrization/Parametrization.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mrmesh {

// (u, v) of a base face's frame, as x and y: straight lines and areas are the plane's.
using ParamPoint = Vec2;

constexpr ParamPoint paramPoint(const Barycentric& b) {
    return {b[1], b[2]};
}
constexpr Barycentric toBarycentric(const ParamPoint& p) {
    return {1.0 - p.x - p.y, p.x, p.y};
}
// Twice the signed area of (a, b, c); positive when counter-clockwise.
constexpr double orient(ParamPoint a, ParamPoint b, ParamPoint c) {
    return cross(b - a, c - a);
}

using ParamTriangle = std::array<ParamPoint, 3>;

// Barycentric coordinates of p in t; all three are NaN-free only for a non-degenerate t.
Barycentric barycentricIn(const ParamTriangle& t, ParamPoint p);

struct GridLocation {
    std::uint32_t triangle = kInvalidId;
    Barycentric bary{};
};

class ParamTriangleGrid {
  public:
    ParamTriangleGrid() = default;
    // About one cell per triangle: O(1) expected candidates per query for triangles of
    // comparable size. Degenerate triangles are kept but never returned by locate.
    explicit ParamTriangleGrid(std::vector<ParamTriangle> triangles);

    std::size_t size() const { return triangles_.size(); }
    const ParamTriangle& triangle(std::uint32_t i) const { return triangles_[i]; }

    // The triangle containing p and p's barycentrics in it. A point outside all of them by
    // rounding gets the triangle it is least outside of (its coordinates are then clamped
    // to the triangle), so every point of the union is answered.
    GridLocation locate(ParamPoint p) const;

    // Indices of the triangles that may meet the box [lo, hi], each once, in the order of the
    // cells they are first met in.
    std::vector<std::uint32_t> candidatesInBox(ParamPoint lo, ParamPoint hi) const;

  private:
    int cellX(double u) const;
    int cellY(double v) const;
    // The candidate p is least outside of, and how far outside (negative minimum barycentric).
    GridLocation bestOf(std::span<const std::uint32_t> candidates, ParamPoint p, double& minBary) const;

    std::vector<ParamTriangle> triangles_;
    ParamPoint lo_{}, hi_{};
    int nx_ = 0, ny_ = 0;
    double sx_ = 0, sy_ = 0;               // cells per unit length
    std::vector<std::uint32_t> cellStart_; // CSR: cell c holds cellItems_[cellStart_[c] .. cellStart_[c+1])
    std::vector<std::uint32_t> cellItems_;
    std::vector<std::array<int, 4>> cellBox_; // per triangle: x0, y0, x1, y1 of its bounding box in cells
};

} // namespace mrmesh

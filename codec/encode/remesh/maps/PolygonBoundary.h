// Boundary conditions of a harmonic map (Eck et al. §4): the homeomorphism g from the
// boundary of the disk D onto the boundary of a convex polygon P.
//
// The paper's choice puts the n corners on a circle, each side subtending an angle
// proportional to the arc length of the boundary segment it receives, and maps each segment
// to its side by a homothety (uniform speed in arc length). §6 wants a prescribed triangle
// and §5.2's straightening a prescribed quadrilateral, so the polygon can also be given; and
// explicit per-vertex positions cover everything else (e.g. the identity of Figure 3).
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/Vec2.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrmesh {

struct BoundaryCondition {
    // Image of each boundary-loop vertex, in DiskPatch::boundary order.
    std::vector<Vec2> positions;
    // Loop indices of the polygon's corners in loop order (cyclically increasing). Side s
    // runs from corner s to corner s+1 (mod n) and holds the loop vertices strictly between.
    std::vector<std::uint32_t> corners;

    std::size_t sideCount() const { return corners.size(); }
    std::vector<Vec2> polygon() const;
    // Side of each loop index: s for corner s and for the vertices after it up to corner s+1.
    // Corner s also ends side s-1, which callers must take into account (see sharesSide).
    std::vector<std::uint32_t> sideOfLoopIndex() const;
    // Whether loop indices a and b lie on one common (closed) side of the polygon.
    bool sharesSide(std::uint32_t a, std::uint32_t b, const std::vector<std::uint32_t>& sideOf) const;
};

// Corners are local vertex ids on the boundary loop, n >= 3, in loop order (any rotation).
// Throws std::invalid_argument otherwise, or when a side would have zero arc length.
// The circle is the unit circle; corner 0 is placed at angle 0.
BoundaryCondition circleBoundary(const DiskPatch& patch, std::span<const VertexId> cornerVertices);
// Corner i goes to polygon[i]; the polygon should be strictly convex and counter-clockwise
// (checked by boundaryConditionProblem, not here, so that callers may inspect a bad one).
BoundaryCondition convexPolygonBoundary(const DiskPatch& patch, std::span<const VertexId> cornerVertices,
                                        std::span<const Vec2> polygon);
// Given images of the loop vertices; a vertex is a corner unless it lies between its loop
// neighbours on the segment joining them, within relativeTolerance times the extent of the
// positions. Vertices exactly on a straight side (e.g. a square's edge) are thus side vertices.
BoundaryCondition explicitBoundary(std::vector<Vec2> loopPositions, double relativeTolerance = 1e-9);

// Why the condition is not a homeomorphism onto the boundary of a strictly convex,
// counter-clockwise polygon; empty when it is. Side vertices must lie on their side (within
// relativeTolerance times the polygon's extent) in increasing order.
std::string boundaryConditionProblem(const BoundaryCondition& boundary, double relativeTolerance = 1e-9);

} // namespace mrmesh

// Boundary maps g : dD -> dP of Eck et al. §4 (circle polygon with arc-length-proportional
// sides, homothety along each side), plus prescribed polygons for §5.2 and §6.
#include "codec/encode/remesh/maps/PolygonBoundary.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mrmesh {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

CGAL::Orientation orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return CGAL::orientation(Kernel::Point_2(a.x, a.y), Kernel::Point_2(b.x, b.y), Kernel::Point_2(c.x, c.y));
}

std::vector<std::uint32_t> cornerLoopIndices(const DiskPatch& patch,
                                             std::span<const VertexId> cornerVertices) {
    const std::size_t n = cornerVertices.size();
    if (n < 3) throw std::invalid_argument("a boundary polygon needs at least 3 corners");
    std::vector<std::uint32_t> loopIndex = patch.boundaryIndices();
    std::vector<std::uint32_t> corners;
    for (VertexId v : cornerVertices) {
        if (v >= loopIndex.size() || loopIndex[v] == kInvalidId)
            throw std::invalid_argument("corner vertex " + std::to_string(v) +
                                        " is not on the boundary loop");
        corners.push_back(loopIndex[v]);
    }
    // Distinct indices in cyclic loop order descend exactly once around the cycle.
    std::size_t descents = 0;
    for (std::size_t s = 0; s < n; ++s) {
        if (corners[s] == corners[(s + 1) % n]) throw std::invalid_argument("a corner is repeated");
        if (corners[(s + 1) % n] < corners[s]) ++descents;
    }
    if (descents != 1) throw std::invalid_argument("corners are not in boundary loop order");
    return corners;
}

// Arc length from loop index a forward to loop index b (the whole loop when a == b).
double forwardArc(const std::vector<double>& arc, std::uint32_t a, std::uint32_t b) {
    double d = arc[b] - arc[a];
    return d > 0 ? d : d + arc.back();
}

// Homothety of every boundary segment onto its side: each vertex at its arc-length fraction.
BoundaryCondition placeOnSides(const DiskPatch& patch, std::vector<std::uint32_t> corners,
                               const std::vector<Vec2>& polygon) {
    const std::vector<double> arc = patch.boundaryArcLengths();
    const std::size_t nb = patch.boundary.size(), n = corners.size();
    BoundaryCondition bc;
    bc.positions.resize(nb);
    for (std::size_t s = 0; s < n; ++s) {
        std::uint32_t i0 = corners[s], i1 = corners[(s + 1) % n];
        double length = forwardArc(arc, i0, i1);
        if (!(length > 0))
            throw std::invalid_argument("boundary segment " + std::to_string(s) + " has zero length");
        const Vec2 &a = polygon[s], &b = polygon[(s + 1) % n];
        for (std::uint32_t i = i0; i != i1; i = std::uint32_t((i + 1) % nb)) {
            double t = i == i0 ? 0.0 : forwardArc(arc, i0, i) / length;
            bc.positions[i] = a * (1 - t) + b * t;
        }
    }
    bc.corners = std::move(corners);
    return bc;
}

} // namespace

std::vector<Vec2> BoundaryCondition::polygon() const {
    std::vector<Vec2> p;
    for (std::uint32_t c : corners) p.push_back(positions[c]);
    return p;
}

std::vector<std::uint32_t> BoundaryCondition::sideOfLoopIndex() const {
    const std::size_t nb = positions.size(), n = corners.size();
    std::vector<std::uint32_t> side(nb, kInvalidId);
    for (std::size_t s = 0; s < n; ++s)
        for (std::uint32_t i = corners[s]; i != corners[(s + 1) % n]; i = std::uint32_t((i + 1) % nb))
            side[i] = std::uint32_t(s);
    return side;
}

bool BoundaryCondition::sharesSide(std::uint32_t a, std::uint32_t b,
                                   const std::vector<std::uint32_t>& sideOf) const {
    const std::uint32_t n = std::uint32_t(corners.size());
    const std::uint32_t sa = sideOf[a], sb = sideOf[b];
    if (sa == sb) return true;
    if (corners[sa] == a && (sa + n - 1) % n == sb) return true;
    if (corners[sb] == b && (sb + n - 1) % n == sa) return true;
    return false;
}

BoundaryCondition circleBoundary(const DiskPatch& patch, std::span<const VertexId> cornerVertices) {
    std::vector<std::uint32_t> corners = cornerLoopIndices(patch, cornerVertices);
    const std::vector<double> arc = patch.boundaryArcLengths();
    if (!(arc.back() > 0)) throw std::invalid_argument("boundary loop has zero length");
    std::vector<Vec2> polygon;
    for (std::uint32_t c : corners) {
        double angle =
            c == corners[0] ? 0.0 : 2 * std::numbers::pi * forwardArc(arc, corners[0], c) / arc.back();
        polygon.push_back({std::cos(angle), std::sin(angle)});
    }
    return placeOnSides(patch, std::move(corners), polygon);
}

BoundaryCondition convexPolygonBoundary(const DiskPatch& patch, std::span<const VertexId> cornerVertices,
                                        std::span<const Vec2> polygon) {
    if (polygon.size() != cornerVertices.size())
        throw std::invalid_argument("polygon and corner counts differ");
    return placeOnSides(patch, cornerLoopIndices(patch, cornerVertices),
                        std::vector<Vec2>(polygon.begin(), polygon.end()));
}

namespace {

double extent(std::span<const Vec2> points) {
    Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
    for (const Vec2& p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return points.empty() ? 0.0 : distance(lo, hi);
}

} // namespace

BoundaryCondition explicitBoundary(std::vector<Vec2> loopPositions, double relativeTolerance) {
    BoundaryCondition bc;
    const std::size_t nb = loopPositions.size();
    const double tol = relativeTolerance * extent(loopPositions);
    for (std::size_t i = 0; i < nb; ++i) {
        const Vec2 &a = loopPositions[(i + nb - 1) % nb], &p = loopPositions[i],
                   &b = loopPositions[(i + 1) % nb];
        const Vec2 ab = b - a;
        const double len = norm(ab);
        bool onSegment =
            len > 0 && std::abs(cross(ab, p - a)) <= tol * len && dot(p - a, ab) > 0 && dot(b - p, ab) > 0;
        if (!onSegment) bc.corners.push_back(std::uint32_t(i));
    }
    bc.positions = std::move(loopPositions);
    return bc;
}

std::string boundaryConditionProblem(const BoundaryCondition& bc, double relativeTolerance) {
    const std::size_t nb = bc.positions.size(), n = bc.corners.size();
    if (n < 3) return "the boundary polygon has fewer than 3 corners";
    for (std::size_t s = 0; s < n; ++s) {
        if (bc.corners[s] >= nb) return "corner index out of range";
        if (bc.corners[s] == bc.corners[(s + 1) % n]) return "a corner is repeated";
    }
    std::size_t descents = 0;
    for (std::size_t s = 0; s < n; ++s)
        if (bc.corners[(s + 1) % n] < bc.corners[s]) ++descents;
    if (descents != 1) return "corners are not in boundary loop order";
    for (const Vec2& p : bc.positions)
        if (!isFinite(p)) return "a boundary position is not finite";

    const std::vector<Vec2> poly = bc.polygon();
    double turning = 0;
    for (std::size_t s = 0; s < n; ++s) {
        const Vec2 &a = poly[(s + n - 1) % n], &b = poly[s], &c = poly[(s + 1) % n];
        if (orient(a, b, c) != CGAL::LEFT_TURN)
            return "the boundary polygon is not strictly convex and counter-clockwise at corner " +
                   std::to_string(s);
        turning += std::atan2(cross(b - a, c - b), dot(b - a, c - b));
    }
    // Left turns everywhere still allow a star that winds several times around.
    if (std::abs(turning - 2 * std::numbers::pi) > 0.5 * std::numbers::pi)
        return "the boundary polygon winds more than once";

    const double tol = relativeTolerance * extent(poly);
    for (std::size_t s = 0; s < n; ++s) {
        const Vec2 &a = poly[s], &b = poly[(s + 1) % n];
        const Vec2 ab = b - a;
        const double len2 = squaredNorm(ab);
        double last = 0;
        for (std::uint32_t i = (bc.corners[s] + 1) % nb; i != bc.corners[(s + 1) % n];
             i = std::uint32_t((i + 1) % nb)) {
            const Vec2 ap = bc.positions[i] - a;
            const double t = dot(ap, ab) / len2;
            if (std::abs(cross(ab, ap)) > tol * std::sqrt(len2))
                return "boundary vertex " + std::to_string(i) + " is off side " + std::to_string(s);
            if (!(t > last) || !(t < 1))
                return "boundary vertices along side " + std::to_string(s) + " are not in increasing order";
            last = t;
        }
    }
    return {};
}

} // namespace mrmesh

// Inverse harmonic map h^-1 by point location (Eck et al. §4, used in §5.2 and §6-7).
#include "codec/encode/remesh/paths/PlanarLocator.h"

#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrmesh {

PlanarLocator::PlanarLocator(std::vector<Vec2> uv, std::vector<Triangle> triangles,
                             PlanarLocatorOptions options)
    : uv_(std::move(uv)), triangles_(std::move(triangles)) {
    Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
    for (const Triangle& t : triangles_)
        for (VertexId v : t) {
            lo = {std::min(lo.x, uv_[v].x), std::min(lo.y, uv_[v].y)};
            hi = {std::max(hi.x, uv_[v].x), std::max(hi.y, uv_[v].y)};
        }
    if (triangles_.empty()) return;
    const double extent = distance(lo, hi);
    tolerance_ = options.relativeTolerance * extent;
    lo -= Vec2{tolerance_, tolerance_};
    hi += Vec2{tolerance_, tolerance_};
    const double w = hi.x - lo.x, h = hi.y - lo.y;
    const double target = std::max(1.0, double(triangles_.size()) * options.cellsPerTriangle);
    // Square cells of the target count; a sliver-shaped domain gets a single row instead.
    cellSize_ =
        std::max({std::sqrt(w * h / target), std::max(w, h) / target, std::numeric_limits<double>::min()});
    origin_ = lo;
    nx_ = std::max<std::int64_t>(1, std::int64_t(std::ceil(w / cellSize_)));
    ny_ = std::max<std::int64_t>(1, std::int64_t(std::ceil(h / cellSize_)));

    auto cellRange = [&](const Triangle& t, std::int64_t& x0, std::int64_t& x1, std::int64_t& y0,
                         std::int64_t& y1) {
        Vec2 a{INFINITY, INFINITY}, b{-INFINITY, -INFINITY};
        for (VertexId v : t) {
            a = {std::min(a.x, uv_[v].x), std::min(a.y, uv_[v].y)};
            b = {std::max(b.x, uv_[v].x), std::max(b.y, uv_[v].y)};
        }
        auto cx = [&](double x) {
            return std::clamp<std::int64_t>(std::int64_t(std::floor((x - origin_.x) / cellSize_)), 0,
                                            nx_ - 1);
        };
        auto cy = [&](double y) {
            return std::clamp<std::int64_t>(std::int64_t(std::floor((y - origin_.y) / cellSize_)), 0,
                                            ny_ - 1);
        };
        x0 = cx(a.x - tolerance_), x1 = cx(b.x + tolerance_), y0 = cy(a.y - tolerance_),
        y1 = cy(b.y + tolerance_);
    };
    // Triangles are bucketed by bounding box, so a fan of long thin wedges (a hub of huge
    // valence) could ask for O(valence²) entries and overflow the 32-bit offsets: refuse it.
    std::uint64_t entries = 0;
    for (const Triangle& t : triangles_) {
        std::int64_t x0, x1, y0, y1;
        cellRange(t, x0, x1, y0, y1);
        entries += std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1);
    }
    if (entries > std::min<std::uint64_t>(256 * std::uint64_t(triangles_.size()) + std::uint64_t(nx_ * ny_),
                                          std::uint64_t(1) << 31))
        throwMeshError("planar locator: the map's triangles are too elongated to bucket (" +
                       std::to_string(entries) + " cell entries for " + std::to_string(triangles_.size()) +
                       " triangles)");
    cellStart_.assign(std::size_t(nx_ * ny_ + 1), 0);
    for (const Triangle& t : triangles_) {
        std::int64_t x0, x1, y0, y1;
        cellRange(t, x0, x1, y0, y1);
        for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0; x <= x1; ++x) ++cellStart_[std::size_t(y * nx_ + x + 1)];
    }
    for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    cellFaces_.resize(cellStart_.back());
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (FaceId f = 0; f < triangles_.size(); ++f) {
        std::int64_t x0, x1, y0, y1;
        cellRange(triangles_[f], x0, x1, y0, y1);
        for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0; x <= x1; ++x) cellFaces_[fill[std::size_t(y * nx_ + x)]++] = f;
    }
}

std::optional<PlanarLocation> PlanarLocator::locate(const Vec2& p) const {
    if (triangles_.empty() || !isFinite(p)) return std::nullopt;
    const double fx = (p.x - origin_.x) / cellSize_, fy = (p.y - origin_.y) / cellSize_;
    if (fx < 0 || fy < 0 || fx >= double(nx_) + 1e-9 || fy >= double(ny_) + 1e-9) return std::nullopt;
    const std::int64_t cx = std::min(std::int64_t(fx), nx_ - 1), cy = std::min(std::int64_t(fy), ny_ - 1);
    const std::size_t cell = std::size_t(cy * nx_ + cx);

    std::optional<PlanarLocation> best;
    double bestDistance = -INFINITY; // smallest signed distance of p to the face's edge lines
    for (std::uint32_t i = cellStart_[cell]; i < cellStart_[cell + 1]; ++i) {
        const FaceId f = cellFaces_[i];
        const Triangle& t = triangles_[f];
        const Vec2 &a = uv_[t[0]], &b = uv_[t[1]], &c = uv_[t[2]];
        const double area2 = cross(b - a, c - a);
        if (!(area2 > 0)) continue; // folded or degenerate images have no inside
        const std::array<double, 3> lambda{cross(b - p, c - p) / area2, cross(c - p, a - p) / area2,
                                           cross(a - p, b - p) / area2};
        const std::array<double, 3> edgeLength{distance(b, c), distance(c, a), distance(a, b)};
        double nearest = INFINITY;
        for (int k = 0; k < 3; ++k) nearest = std::min(nearest, lambda[k] * area2 / edgeLength[k]);
        if (nearest < -tolerance_ || nearest <= bestDistance) continue;
        bestDistance = nearest;
        best = PlanarLocation{f, lambda};
    }
    if (best) {
        // Snap points just outside onto the face, so that the weights are a convex combination.
        double sum = 0;
        for (double& l : best->barycentric) sum += (l = std::max(l, 0.0));
        for (double& l : best->barycentric) l /= sum;
    }
    return best;
}

Vec3 mapToSurface(const DiskPatch& patch, const PlanarLocation& location) {
    const Triangle& t = patch.triangles[location.face];
    return patch.positions[t[0]] * location.barycentric[0] + patch.positions[t[1]] * location.barycentric[1] +
           patch.positions[t[2]] * location.barycentric[2];
}

} // namespace mrmesh

// Uniform bucketing of parameter-space triangles (supports the point location of Eck et al.
// §6-7.2: evaluating ρ and ρ^J at points of a base face).
#include "codec/encode/remesh/parametrization/ParamTriangleGrid.h"

#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace mrmesh {

Barycentric barycentricIn(const ParamTriangle& t, ParamPoint p) {
    double area = orient(t[0], t[1], t[2]);
    double b1 = orient(t[0], p, t[2]) / area;
    double b2 = orient(t[0], t[1], p) / area;
    return {1.0 - b1 - b2, b1, b2};
}

ParamTriangleGrid::ParamTriangleGrid(std::vector<ParamTriangle> triangles)
    : triangles_(std::move(triangles)) {
    if (triangles_.empty()) return;
    lo_ = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    hi_ = {-lo_.x, -lo_.y};
    for (const ParamTriangle& t : triangles_)
        for (const ParamPoint& p : t) {
            lo_ = {std::min(lo_.x, p.x), std::min(lo_.y, p.y)};
            hi_ = {std::max(hi_.x, p.x), std::max(hi_.y, p.y)};
        }
    // The base face covers half its bounding box, so 2n cells give about one triangle per
    // occupied cell.
    int side = std::max(1, int(std::ceil(std::sqrt(2.0 * double(triangles_.size())))));
    side = std::min(side, 4096);
    nx_ = ny_ = side;
    double w = std::max(hi_.x - lo_.x, 1e-300), h = std::max(hi_.y - lo_.y, 1e-300);
    sx_ = nx_ / w;
    sy_ = ny_ / h;

    std::vector<std::uint32_t> counts(std::size_t(nx_) * ny_ + 1, 0);
    cellBox_.resize(triangles_.size());
    for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
        const ParamTriangle& t = triangles_[i];
        cellBox_[i] = {cellX(std::min({t[0].x, t[1].x, t[2].x})), cellY(std::min({t[0].y, t[1].y, t[2].y})),
                       cellX(std::max({t[0].x, t[1].x, t[2].x})), cellY(std::max({t[0].y, t[1].y, t[2].y}))};
    }
    // The cells a triangle meets, row by row: the u-range of its intersection with the row's
    // strip (its corners inside the strip and its edges' crossings of the strip's lines),
    // widened by a little of a cell against rounding. A long thin triangle (a hub's fan, a
    // sliver) then costs the cells it crosses, not its bounding box's.
    const double slack = 1e-9 / sx_;
    auto forCells = [&](std::uint32_t i, auto&& f) {
        const std::array<int, 4>& b = cellBox_[i];
        if (b[1] == b[3]) {
            for (int x = b[0]; x <= b[2]; ++x) f(std::size_t(b[1]) * nx_ + x);
            return;
        }
        const ParamTriangle& t = triangles_[i];
        for (int y = b[1]; y <= b[3]; ++y) {
            const double v0 = lo_.y + y / sy_, v1 = lo_.y + (y + 1) / sy_;
            double umin = std::numeric_limits<double>::infinity(), umax = -umin;
            for (int k = 0; k < 3; ++k) {
                const ParamPoint &p = t[k], &q = t[(k + 1) % 3];
                if ((p.y >= v0 || y == b[1]) && (p.y <= v1 || y == b[3]))
                    umin = std::min(umin, p.x), umax = std::max(umax, p.x);
                for (double c : {v0, v1})
                    if ((p.y - c) * (q.y - c) < 0) {
                        const double u = p.x + (c - p.y) / (q.y - p.y) * (q.x - p.x);
                        umin = std::min(umin, u), umax = std::max(umax, u);
                    }
            }
            if (!(umin <= umax)) continue;
            const int x0 = std::max(b[0], cellX(umin - slack)), x1 = std::min(b[2], cellX(umax + slack));
            for (int x = x0; x <= x1; ++x) f(std::size_t(y) * nx_ + x);
        }
    };
    // Even so, entries must fit the 32-bit offsets: a triangulation of the square meets about
    // its cells plus its edges' lengths in cells, far below this.
    std::uint64_t entries = 0;
    for (std::uint32_t i = 0; i < triangles_.size(); ++i) forCells(i, [&](std::size_t) { ++entries; });
    if (entries >= (std::uint64_t(1) << 31))
        throwMeshError("parametrization grid: " + std::to_string(entries) + " cell entries for " +
                       std::to_string(triangles_.size()) + " triangles exceed the grid's 32-bit offsets");
    for (std::uint32_t i = 0; i < triangles_.size(); ++i)
        forCells(i, [&](std::size_t c) { ++counts[c + 1]; });
    std::partial_sum(counts.begin(), counts.end(), counts.begin());
    cellStart_ = counts;
    cellItems_.resize(cellStart_.back());
    for (std::uint32_t i = 0; i < triangles_.size(); ++i)
        forCells(i, [&](std::size_t c) { cellItems_[counts[c]++] = i; });
}

int ParamTriangleGrid::cellX(double u) const {
    double c = std::floor((u - lo_.x) * sx_);
    return int(std::clamp(c, 0.0, double(nx_ - 1)));
}

int ParamTriangleGrid::cellY(double v) const {
    double c = std::floor((v - lo_.y) * sy_);
    return int(std::clamp(c, 0.0, double(ny_ - 1)));
}

GridLocation ParamTriangleGrid::bestOf(std::span<const std::uint32_t> candidates, ParamPoint p,
                                       double& minBary) const {
    GridLocation best;
    minBary = -std::numeric_limits<double>::infinity();
    for (std::uint32_t i : candidates) {
        const ParamTriangle& t = triangles_[i];
        if (!(orient(t[0], t[1], t[2]) > 0)) continue;
        Barycentric b = barycentricIn(t, p);
        double m = std::min({b[0], b[1], b[2]});
        if (m > minBary) {
            minBary = m;
            best = {i, b};
        }
        if (m >= 0) break; // inside: any containing triangle gives the same interpolant
    }
    return best;
}

GridLocation ParamTriangleGrid::locate(ParamPoint p) const {
    if (triangles_.empty()) return {};
    std::size_t c = std::size_t(cellY(p.y)) * nx_ + cellX(p.x);
    double minBary = 0;
    GridLocation found = bestOf(
        std::span<const std::uint32_t>(cellItems_.data() + cellStart_[c], cellStart_[c + 1] - cellStart_[c]),
        p, minBary);
    // Points on edges come out a few ulps outside: accept them rather than search further.
    constexpr double kRounding = 1e-12;
    if (found.triangle == kInvalidId || minBary < -kRounding) {
        // Outside every triangle of the cell: the exhaustive search is rare (points outside
        // the union) and keeps the answer independent of the grid resolution.
        std::vector<std::uint32_t> all(triangles_.size());
        std::iota(all.begin(), all.end(), 0u);
        found = bestOf(all, p, minBary);
    }
    if (found.triangle != kInvalidId && minBary < 0) {
        Barycentric& b = found.bary;
        for (double& x : b) x = std::max(x, 0.0);
        double s = b[0] + b[1] + b[2];
        for (double& x : b) x /= s;
    }
    return found;
}

std::vector<std::uint32_t> ParamTriangleGrid::candidatesInBox(ParamPoint lo, ParamPoint hi) const {
    std::vector<std::uint32_t> out;
    if (triangles_.empty()) return out;
    // A triangle is in every cell it meets: each is reported once through per-thread marks
    // of the current query (a sort of the duplicates cost a fifth of the resampling time).
    struct Marks {
        std::vector<std::uint32_t> query; // the query that last reported each triangle index
        std::uint32_t current = 0;
    };
    thread_local Marks marks;
    if (marks.query.size() < triangles_.size()) marks.query.resize(triangles_.size(), 0);
    if (++marks.current == 0) {
        std::fill(marks.query.begin(), marks.query.end(), 0);
        marks.current = 1;
    }
    const int x0 = cellX(lo.x), y0 = cellY(lo.y), x1 = cellX(hi.x), y1 = cellY(hi.y);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            std::size_t c = std::size_t(y) * nx_ + x;
            for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
                const std::uint32_t t = cellItems_[k];
                if (marks.query[t] == marks.current) continue;
                marks.query[t] = marks.current;
                out.push_back(t);
            }
        }
    return out;
}

} // namespace mrmesh

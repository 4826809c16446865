// Uniform bucketing of parameter-space triangles (supports the point location of Eck et al.
// §6-7.2: evaluating ρ and ρ^J at points of a base face).
#include "codec/encode/remesh/ParamTriangleGrid.h"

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
    hi_ = {-lo_.u, -lo_.v};
    for (const ParamTriangle& t : triangles_)
        for (const ParamPoint& p : t) {
            lo_ = {std::min(lo_.u, p.u), std::min(lo_.v, p.v)};
            hi_ = {std::max(hi_.u, p.u), std::max(hi_.v, p.v)};
        }
    // The base face covers half its bounding box, so 2n cells give about one triangle per
    // occupied cell.
    int side = std::max(1, int(std::ceil(std::sqrt(2.0 * double(triangles_.size())))));
    side = std::min(side, 4096);
    nx_ = ny_ = side;
    double w = std::max(hi_.u - lo_.u, 1e-300), h = std::max(hi_.v - lo_.v, 1e-300);
    sx_ = nx_ / w;
    sy_ = ny_ / h;

    std::vector<std::uint32_t> counts(std::size_t(nx_) * ny_ + 1, 0);
    cellBox_.resize(triangles_.size());
    for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
        const ParamTriangle& t = triangles_[i];
        cellBox_[i] = {cellX(std::min({t[0].u, t[1].u, t[2].u})), cellY(std::min({t[0].v, t[1].v, t[2].v})),
                       cellX(std::max({t[0].u, t[1].u, t[2].u})), cellY(std::max({t[0].v, t[1].v, t[2].v}))};
    }
    auto forCells = [&](std::uint32_t i, auto&& f) {
        const std::array<int, 4>& b = cellBox_[i];
        for (int y = b[1]; y <= b[3]; ++y)
            for (int x = b[0]; x <= b[2]; ++x) f(std::size_t(y) * nx_ + x);
    };
    // Bucketing by bounding box: a fan of long thin triangles could ask for O(n²) entries and
    // overflow the 32-bit offsets, so such a chart is refused with a message instead.
    std::uint64_t entries = 0;
    for (const std::array<int, 4>& b : cellBox_)
        entries += std::uint64_t(b[2] - b[0] + 1) * std::uint64_t(b[3] - b[1] + 1);
    if (entries > std::min<std::uint64_t>(256 * std::uint64_t(triangles_.size()) + counts.size(),
                                          std::uint64_t(1) << 31))
        throwMeshError("parametrization grid: the charts' triangles are too elongated to bucket (" +
                       std::to_string(entries) + " cell entries for " + std::to_string(triangles_.size()) +
                       " triangles)");
    for (std::uint32_t i = 0; i < triangles_.size(); ++i)
        forCells(i, [&](std::size_t c) { ++counts[c + 1]; });
    std::partial_sum(counts.begin(), counts.end(), counts.begin());
    cellStart_ = counts;
    cellItems_.resize(cellStart_.back());
    for (std::uint32_t i = 0; i < triangles_.size(); ++i)
        forCells(i, [&](std::size_t c) { cellItems_[counts[c]++] = i; });
}

int ParamTriangleGrid::cellX(double u) const {
    double c = std::floor((u - lo_.u) * sx_);
    return int(std::clamp(c, 0.0, double(nx_ - 1)));
}

int ParamTriangleGrid::cellY(double v) const {
    double c = std::floor((v - lo_.v) * sy_);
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
    std::size_t c = std::size_t(cellY(p.v)) * nx_ + cellX(p.u);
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
    const int x0 = cellX(lo.u), y0 = cellY(lo.v), x1 = cellX(hi.u), y1 = cellY(hi.v);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            std::size_t c = std::size_t(y) * nx_ + x;
            for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
                std::uint32_t i = cellItems_[k];
                // Reported from the first cell shared by its box and the query's only.
                const std::array<int, 4>& b = cellBox_[i];
                if (std::max(b[0], x0) == x && std::max(b[1], y0) == y) out.push_back(i);
            }
        }
    return out;
}

} // namespace mrmesh

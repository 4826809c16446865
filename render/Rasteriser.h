// Triangle and line scan conversion with a z-buffer. Vertices are snapped to a 1/256-pixel grid
// and edge functions are evaluated in exact integer arithmetic with the top-left fill rule:
// a pixel whose centre lies exactly on an edge shared by two triangles belongs to exactly one
// of them, so a closed surface has neither gaps nor pixels drawn twice.
#pragma once

#include "render/Camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace mrmesh::render {

// Screen-space barycentric coordinates of a pixel centre (sum 1) and those corrected for
// perspective with the vertices' weights (also sum 1), for interpolating attributes.
struct Fragment {
    int x = 0, y = 0;
    double depth = 0;
    std::array<double, 3> perspective{};
};

// Calls fragment(const Fragment&) for every pixel of the width×height grid whose centre
// (x + 0.5, y + 0.5) the triangle covers under the top-left rule, either orientation. Skips
// degenerate triangles, non-finite vertices and triangles far outside the picture.
template <class F>
void rasterTriangle(const std::array<ScreenPoint, 3>& v, int width, int height, F&& fragment);

// A depth per pixel, initially "infinitely far".
class DepthBuffer {
  public:
    DepthBuffer(int width, int height)
        : width_(width),
          depth_(std::size_t(width) * std::size_t(height), std::numeric_limits<float>::infinity()) {}
    // True (and the depth stored) when `depth` is nearer than or as near as what is there.
    bool testAndSet(int x, int y, double depth) {
        float& d = depth_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
        float f = float(depth);
        if (!(f <= d)) return false;
        d = f;
        return true;
    }
    float at(int x, int y) const { return depth_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }

  private:
    int width_;
    std::vector<float> depth_;
};

// Calls plot(x, y, depth, coverage) along the segment a-b, `thickness` pixels wide, with
// antialiased coverage in (0, 1]; depth interpolated in screen space (the key is affine there).
template <class F>
void rasterLine(const ScreenPoint& a, const ScreenPoint& b, double thickness, int width, int height,
                F&& plot);

// ---------------------------------------------------------------------------------------------

namespace detail {

inline constexpr int kSubpixelBits = 8;
inline constexpr double kSubpixel = double(1 << kSubpixelBits);

struct Snapped {
    std::int64_t x, y;
};

// Edge function of a→b at p, times 2: positive when p is to the right in y-down coordinates
// for the orientation the rasteriser normalizes to.
inline std::int64_t edge(const Snapped& a, const Snapped& b, std::int64_t px, std::int64_t py) {
    return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// Top edge (horizontal, interior below) or left edge, for the normalized orientation.
inline bool isTopLeft(const Snapped& a, const Snapped& b) {
    const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
    return (dy == 0 && dx > 0) || dy < 0;
}

} // namespace detail

template <class F>
void rasterTriangle(const std::array<ScreenPoint, 3>& v, int width, int height, F&& fragment) {
    using namespace detail;
    // Triangles beyond this many pixels from the picture are dropped, which keeps every
    // snapped coordinate below 2^25 and the edge products far inside int64.
    const double limit = 4.0 * (std::max(width, height) + 16);
    std::array<Snapped, 3> s;
    for (int i = 0; i < 3; ++i) {
        // weight ≤ 0: behind the camera (never for what the camera was fitted to).
        if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y) || !std::isfinite(v[i].depth) ||
            !(v[i].weight > 0))
            return;
        if (std::abs(v[i].x) > limit || std::abs(v[i].y) > limit) return;
        s[i] = {std::int64_t(std::llround(v[i].x * kSubpixel)),
                std::int64_t(std::llround(v[i].y * kSubpixel))};
    }
    std::array<int, 3> order{0, 1, 2};
    std::int64_t area = edge(s[0], s[1], s[2].x, s[2].y);
    if (area == 0) return;
    if (area < 0) {
        std::swap(order[1], order[2]);
        area = -area;
    }
    const Snapped& a = s[order[0]];
    const Snapped& b = s[order[1]];
    const Snapped& c = s[order[2]];
    auto floorPixel = [](std::int64_t q) { return int((q >> kSubpixelBits)); };
    int x0 = std::max(0, floorPixel(std::min({a.x, b.x, c.x})) - 1);
    int x1 = std::min(width - 1, floorPixel(std::max({a.x, b.x, c.x})) + 1);
    int y0 = std::max(0, floorPixel(std::min({a.y, b.y, c.y})) - 1);
    int y1 = std::min(height - 1, floorPixel(std::max({a.y, b.y, c.y})) + 1);
    if (x0 > x1 || y0 > y1) return;
    // Edge e_i is opposite vertex i; its function is vertex i's barycentric weight × area.
    const bool tl0 = isTopLeft(b, c), tl1 = isTopLeft(c, a), tl2 = isTopLeft(a, b);
    const double inv = 1.0 / double(area);
    const ScreenPoint& va = v[order[0]];
    const ScreenPoint& vb = v[order[1]];
    const ScreenPoint& vc = v[order[2]];
    const std::int64_t half = std::int64_t(1) << (kSubpixelBits - 1);
    for (int y = y0; y <= y1; ++y) {
        const std::int64_t py = (std::int64_t(y) << kSubpixelBits) + half;
        for (int x = x0; x <= x1; ++x) {
            const std::int64_t px = (std::int64_t(x) << kSubpixelBits) + half;
            const std::int64_t w0 = edge(b, c, px, py), w1 = edge(c, a, px, py), w2 = edge(a, b, px, py);
            if (w0 < 0 || w1 < 0 || w2 < 0) continue;
            if ((w0 == 0 && !tl0) || (w1 == 0 && !tl1) || (w2 == 0 && !tl2)) continue;
            const double l0 = double(w0) * inv, l1 = double(w1) * inv, l2 = 1 - l0 - l1;
            Fragment f;
            f.x = x;
            f.y = y;
            f.depth = l0 * va.depth + l1 * vb.depth + l2 * vc.depth;
            const double p0 = l0 * va.weight, p1 = l1 * vb.weight, p2 = l2 * vc.weight;
            const double sum = p0 + p1 + p2;
            std::array<double, 3> persp{};
            if (sum > 0)
                persp = {p0 / sum, p1 / sum, p2 / sum};
            else
                persp = {l0, l1, l2};
            f.perspective[std::size_t(order[0])] = persp[0];
            f.perspective[std::size_t(order[1])] = persp[1];
            f.perspective[std::size_t(order[2])] = persp[2];
            fragment(f);
        }
    }
}

template <class F>
void rasterLine(const ScreenPoint& a, const ScreenPoint& b, double thickness, int width, int height,
                F&& plot) {
    const double limit = 4.0 * (std::max(width, height) + 16);
    for (const ScreenPoint* p : {&a, &b})
        if (!std::isfinite(p->x) || !std::isfinite(p->y) || !std::isfinite(p->depth) || !(p->weight > 0) ||
            std::abs(p->x) > limit || std::abs(p->y) > limit)
            return;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double length = std::sqrt(dx * dx + dy * dy);
    const double r = 0.5 * std::max(thickness, 0.5);
    const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - r - 1)));
    const int x1 = std::min(width - 1, int(std::ceil(std::max(a.x, b.x) + r + 1)));
    const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - r - 1)));
    const int y1 = std::min(height - 1, int(std::ceil(std::max(a.y, b.y) + r + 1)));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5 - a.x, py = y + 0.5 - a.y;
            double t = length > 0 ? (px * dx + py * dy) / (length * length) : 0;
            t = std::clamp(t, 0.0, 1.0);
            const double ex = px - t * dx, ey = py - t * dy;
            const double d = std::sqrt(ex * ex + ey * ey);
            const double coverage = std::clamp(r + 0.5 - d, 0.0, 1.0);
            if (coverage <= 0) continue;
            plot(x, y, a.depth + t * (b.depth - a.depth), coverage);
        }
}

} // namespace mrmesh::render

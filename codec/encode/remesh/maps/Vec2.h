// Small 2-vector in double precision: coordinates in the parameter plane of a harmonic map
// (Eck et al. §4), where a disk of the surface is laid out over a convex polygon.
#pragma once

#include <cmath>

namespace mrmesh {

struct Vec2 {
    double x = 0, y = 0;

    constexpr Vec2() = default;
    constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

    constexpr double operator[](int i) const { return i == 0 ? x : y; }
    constexpr double& operator[](int i) { return i == 0 ? x : y; }

    constexpr Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
    constexpr Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
    constexpr Vec2 operator-() const { return {-x, -y}; }
    constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
    constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
    constexpr Vec2& operator+=(const Vec2& o) {
        x += o.x;
        y += o.y;
        return *this;
    }
    constexpr Vec2& operator-=(const Vec2& o) {
        x -= o.x;
        y -= o.y;
        return *this;
    }
    constexpr Vec2& operator*=(double s) {
        x *= s;
        y *= s;
        return *this;
    }
    constexpr bool operator==(const Vec2& o) const = default;
};

constexpr Vec2 operator*(double s, const Vec2& v) {
    return v * s;
}
constexpr double dot(const Vec2& a, const Vec2& b) {
    return a.x * b.x + a.y * b.y;
}
// z of the 3D cross product: positive when b is counter-clockwise of a.
constexpr double cross(const Vec2& a, const Vec2& b) {
    return a.x * b.y - a.y * b.x;
}
inline double norm(const Vec2& v) {
    return std::sqrt(dot(v, v));
}
constexpr double squaredNorm(const Vec2& v) {
    return dot(v, v);
}
inline double distance(const Vec2& a, const Vec2& b) {
    return norm(a - b);
}
inline bool isFinite(const Vec2& v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}

} // namespace mrmesh

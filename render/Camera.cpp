// Camera: view parsing, the bounding sphere, and fitting it into the frame (see Camera.h).
#include "render/Camera.h"

#include "mesh/Error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace mrmesh::render {

namespace {

bool parseDegrees(const std::string& s, double& out) {
    if (s.empty() || s.size() > 64) return false;
    errno = 0;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

std::string trimmed(const std::string& s) {
    std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

} // namespace

View parseView(const std::string& text, const std::string& optionName) {
    struct Named {
        const char* name;
        double azimuth, elevation;
    };
    static constexpr Named kNamed[] = {{"front", 0, 0},  {"back", 180, 0}, {"left", -90, 0},
                                       {"right", 90, 0}, {"top", 0, 90},   {"bottom", 0, -90},
                                       {"iso", 35, 25}};
    for (const Named& n : kNamed)
        if (text == n.name) return {n.azimuth, n.elevation};
    std::size_t comma = text.find(',');
    View v;
    if (comma != std::string::npos && parseDegrees(trimmed(text.substr(0, comma)), v.azimuth) &&
        parseDegrees(trimmed(text.substr(comma + 1)), v.elevation)) {
        if (v.elevation < -90 || v.elevation > 90)
            throw Error(ErrorKind::Usage, optionName + ": elevation must be between -90 and 90 degrees");
        return v;
    }
    throw Error(ErrorKind::Usage, optionName + ": '" + text.substr(0, 80) +
                                      "' is not a view (front back left right top bottom iso, or "
                                      "AZIMUTH,ELEVATION in degrees)");
}

Projection parseProjection(const std::string& text, const std::string& optionName) {
    if (text == "perspective") return Projection::Perspective;
    if (text == "ortho" || text == "orthographic") return Projection::Orthographic;
    throw Error(ErrorKind::Usage, optionName + ": '" + text.substr(0, 80) + "' is not perspective or ortho");
}

BoundingSphere boundingSphere(const TriangleMesh& mesh) {
    std::vector<char> used(mesh.positions.size(), mesh.triangles.empty() ? 1 : 0);
    for (const Triangle& t : mesh.triangles)
        for (VertexId v : t)
            if (v < used.size()) used[v] = 1;
    BoundingBox box;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        if (used[v] && isFinite(mesh.positions[v])) box.add(mesh.positions[v]);
    if (box.empty()) throwMeshError("nothing to render: the mesh has no finite vertices");
    BoundingSphere s;
    s.center = 0.5 * (box.min + box.max);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        if (used[v] && isFinite(mesh.positions[v]))
            s.radius = std::max(s.radius, distance(mesh.positions[v], s.center));
    if (!std::isfinite(s.radius) || !std::isfinite(norm(s.center)))
        throwMeshError("nothing to render: the mesh's extent overflows double");
    if (!(s.radius > 0)) s.radius = 1;
    return s;
}

Camera::Camera(const View& view, Projection projection, const BoundingSphere& sphere, int width, int height,
               double fill)
    : projection_(projection), center_(sphere.center), radius_(sphere.radius > 0 ? sphere.radius : 1) {
    const double deg = std::numbers::pi / 180;
    const double a = view.azimuth * deg, e = std::clamp(view.elevation, -90.0, 90.0) * deg;
    back_ = {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
    // d(back)/d(elevation): the world's +y tilted with the camera, defined even straight above.
    up_ = {-std::sin(a) * std::sin(e), std::cos(e), -std::cos(a) * std::sin(e)};
    right_ = cross(up_, back_);
    cx_ = 0.5 * width;
    cy_ = 0.5 * height;
    const double halfSide = 0.5 * std::min(width, height);
    fill = std::clamp(fill, 0.05, 1.0);
    if (projection_ == Projection::Perspective) {
        const double halfFov = 15 * deg; // vertical
        const double tanHalf = std::tan(halfFov);
        // Half-angle of the narrower side; the sphere's tangent cone must fit inside it.
        const double tanNarrow = tanHalf * halfSide / (0.5 * height);
        const double narrow = std::atan(tanNarrow) * fill;
        const double dist = radius_ / std::sin(narrow);
        eye_ = center_ + dist * back_;
        focal_ = (0.5 * height) / tanHalf;
    } else {
        eye_ = center_ + 3 * radius_ * back_;
        focal_ = fill * halfSide / radius_;
    }
}

ScreenPoint Camera::project(const Vec3& p) const {
    const Vec3 d = p - center_;
    const double x = dot(d, right_), y = dot(d, up_);
    const double dist = viewDistance(p);
    ScreenPoint s;
    if (projection_ == Projection::Perspective) {
        const double w = 1 / dist;
        s.x = cx_ + focal_ * x * w;
        s.y = cy_ - focal_ * y * w;
        s.depth = -w;
        s.weight = w;
    } else {
        s.x = cx_ + focal_ * x;
        s.y = cy_ - focal_ * y;
        s.depth = dist;
        s.weight = 1;
    }
    return s;
}

Vec3 Camera::towardCamera(const Vec3& p) const {
    if (projection_ == Projection::Orthographic) return back_;
    Vec3 d = eye_ - p;
    double n = norm(d);
    return n > 0 ? d / n : back_;
}

} // namespace mrmesh::render

// Renderer: the drawing pass over a Scene (see Renderer.h).
#include "render/Renderer.h"

#include "mesh/Error.h"
#include "render/Rasteriser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace mrmesh::render {

namespace {

Vec3 normalized(const Vec3& v) {
    const double n = norm(v);
    return n > 0 && std::isfinite(n) ? v / n : Vec3{0, 0, 0};
}

// Area-weighted vertex normals (unnormalized sums are normalized here).
std::vector<Vec3> vertexNormals(const TriangleMesh& mesh) {
    std::vector<Vec3> n(mesh.positions.size(), Vec3{0, 0, 0});
    for (const Triangle& t : mesh.triangles) {
        if (t[0] >= n.size() || t[1] >= n.size() || t[2] >= n.size()) continue;
        const Vec3 c =
            cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
        if (!isFinite(c)) continue;
        for (VertexId v : t) n[v] += c;
    }
    for (Vec3& v : n) v = normalized(v);
    return n;
}

// An integer, or INT_MAX for one too long to hold (checkImageSize then names the range).
bool parseInteger(std::string_view s, int& out) {
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ec == std::errc::result_out_of_range) out = std::numeric_limits<int>::max();
    return !s.empty() && end == s.data() + s.size() &&
           (ec == std::errc() || ec == std::errc::result_out_of_range);
}

} // namespace

void checkImageSize(int width, int height, const std::string& optionName) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        throw Error(ErrorKind::Usage, optionName + ": width and height must be between 1 and " +
                                          std::to_string(kMaxImageSide) + " pixels");
    if (std::uint64_t(width) * std::uint64_t(height) > kMaxImagePixels)
        throw Error(ErrorKind::Usage, optionName + ": " + std::to_string(width) + "x" +
                                          std::to_string(height) + " is more than " +
                                          std::to_string(kMaxImagePixels >> 20) + " megapixels");
}

std::array<int, 2> parseImageSize(const std::string& text, const std::string& optionName) {
    std::size_t at = std::string::npos, sepLength = 1;
    if (std::size_t p = text.find("\u00d7"); p != std::string::npos) {
        at = p;
        sepLength = std::string("\u00d7").size();
    } else {
        at = text.find_first_of("xX");
    }
    int w = 0, h = 0;
    if (at == std::string::npos || !parseInteger(std::string_view(text).substr(0, at), w) ||
        !parseInteger(std::string_view(text).substr(at + sepLength), h))
        throw Error(ErrorKind::Usage, optionName + ": '" + text.substr(0, 80) +
                                          "' is not WIDTHxHEIGHT in pixels, e.g. 800x600");
    checkImageSize(w, h, optionName);
    return {w, h};
}

Image renderScene(const Scene& scene, const RenderOptions& o) {
    checkImageSize(o.width, o.height, "image size");
    const TriangleMesh& mesh = *scene.mesh;
    const BoundingSphere sphere = o.fit ? *o.fit : boundingSphere(mesh);
    const Camera camera(o.view, o.projection, sphere, o.width, o.height, o.fill);
    Image image(o.width, o.height, o.background);
    DepthBuffer depth(o.width, o.height);

    std::vector<ScreenPoint> screen(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) screen[v] = camera.project(mesh.positions[v]);
    const Vec3 toLight =
        normalized(o.lightDirection ? *o.lightDirection
                                    : -0.45 * camera.right() + 0.55 * camera.up() + 0.7 * camera.back());
    const std::vector<Vec3> normals =
        o.shading == ShadingMode::Phong ? vertexNormals(mesh) : std::vector<Vec3>{};
    const std::size_t vertexCount = mesh.positions.size();

    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const Triangle& t = mesh.triangles[f];
        if (t[0] >= vertexCount || t[1] >= vertexCount || t[2] >= vertexCount) continue;
        const Vec3 &p0 = mesh.positions[t[0]], &p1 = mesh.positions[t[1]], &p2 = mesh.positions[t[2]];
        const Vec3 faceNormal = normalized(cross(p1 - p0, p2 - p0));
        const Color material = f < scene.faceColors.size() ? scene.faceColors[f] : o.material;
        const std::array<ScreenPoint, 3> v{screen[t[0]], screen[t[1]], screen[t[2]]};
        rasterTriangle(v, o.width, o.height, [&](const Fragment& frag) {
            if (!depth.testAndSet(frag.x, frag.y, frag.depth)) return;
            const auto& b = frag.perspective;
            const Vec3 p = b[0] * p0 + b[1] * p1 + b[2] * p2;
            Vec3 n = faceNormal;
            if (o.shading == ShadingMode::Phong) {
                const Vec3 s = b[0] * normals[t[0]] + b[1] * normals[t[1]] + b[2] * normals[t[2]];
                // A vertex normal can oppose the face (a fold); keep it on the face's side.
                n = normalized(dot(s, faceNormal) < 0 ? -s : s);
                if (dot(n, n) == 0) n = faceNormal;
            }
            image.set(frag.x, frag.y, shade(material, n, toLight, camera.towardCamera(p), o.lighting));
        });
    }

    // Lines are lifted toward the camera by a fraction of the scene's size so that a segment
    // lying on the surface wins the depth test against it, while the far side stays hidden.
    const double lift = 0.004 * camera.radius();
    const double width =
        o.lineWidth > 0 ? o.lineWidth : std::clamp(std::min(o.width, o.height) / 400.0, 1.0, 4.0);
    auto drawSegment = [&](VertexId a, VertexId b, Color c, double w) {
        if (a >= vertexCount || b >= vertexCount) return;
        const Vec3 &pa = mesh.positions[a], &pb = mesh.positions[b];
        const ScreenPoint sa = camera.project(pa + lift * camera.towardCamera(pa));
        const ScreenPoint sb = camera.project(pb + lift * camera.towardCamera(pb));
        rasterLine(sa, sb, w, o.width, o.height, [&](int x, int y, double d, double coverage) {
            if (float(d) <= depth.at(x, y)) image.blend(x, y, c, coverage);
        });
    };
    if (o.wireframe) {
        // Each edge once: blending a shared edge twice would darken it.
        std::vector<std::array<VertexId, 2>> wires;
        wires.reserve(3 * mesh.triangles.size());
        for (const Triangle& t : mesh.triangles)
            for (int k = 0; k < 3; ++k)
                wires.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
        std::sort(wires.begin(), wires.end());
        wires.erase(std::unique(wires.begin(), wires.end()), wires.end());
        for (const auto& [a, b] : wires) drawSegment(a, b, o.wireColor, 0.75 * width);
    }
    for (std::size_t e = 0; e < scene.edges.size(); ++e)
        drawSegment(scene.edges[e][0], scene.edges[e][1],
                    e < scene.edgeColors.size() ? scene.edgeColors[e] : o.edgeColor, width);
    return image;
}

} // namespace mrmesh::render

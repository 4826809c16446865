// A mesh to a picture: projects with a Camera, rasterises every triangle into a z-buffer,
// shades each pixel (flat or Phong, per-face colours when given) and draws line segments (the
// debug stages' paths, or every triangle edge with `wireframe`) over the surface.
#pragma once

#include "mesh/TriangleMesh.h"
#include "render/Camera.h"
#include "render/Image.h"
#include "render/Shading.h"

#include <array>
#include <optional>
#include <span>
#include <string>

namespace mrmesh::render {

struct Scene {
    const TriangleMesh* mesh = nullptr;
    std::span<const Color> faceColors;              // one per triangle, or empty: `material`
    std::span<const std::array<VertexId, 2>> edges; // segments between mesh vertices
    std::span<const Color> edgeColors;              // one per edge, or empty: `edgeColor`
};

struct RenderOptions {
    int width = 800, height = 600;
    View view;
    Projection projection = Projection::Perspective;
    ShadingMode shading = ShadingMode::Phong;
    Lighting lighting;
    // Toward the light, in world coordinates; default: from the camera's upper left.
    std::optional<Vec3> lightDirection;
    Color background{238, 241, 245};
    Color material{225, 222, 215};
    Color edgeColor{20, 20, 20};
    Color wireColor{60, 60, 60};
    bool wireframe = false;            // also draw every triangle edge
    double lineWidth = 0;              // pixels; 0: by picture size
    std::optional<BoundingSphere> fit; // what the camera frames; default: the mesh's sphere
    double fill = 0.9;                 // fraction of the smaller side the sphere spans
};

// Throws Error(Usage) for a size outside 1..kMaxImageSide per side or above kMaxImagePixels,
// Error(Mesh) when the mesh has nothing finite to frame.
Image renderScene(const Scene& scene, const RenderOptions& options);

// Error(Usage) naming `optionName` unless 1 ≤ width, height ≤ kMaxImageSide and the product
// is at most kMaxImagePixels.
void checkImageSize(int width, int height, const std::string& optionName = "--size");

// "WxH" (also with 'X' or the Unicode '×'), validated as checkImageSize does.
std::array<int, 2> parseImageSize(const std::string& text, const std::string& optionName = "--size");

} // namespace mrmesh::render

// How a surface point gets its colour: one directional light plus ambient (Lambert diffuse and a
// Blinn-Phong highlight), lit from both sides so that open meshes show their inside. Flat
// shading uses the face normal; Phong shading interpolates vertex normals per pixel.
#pragma once

#include "mesh/Vec3.h"
#include "render/Image.h"

#include <string>

namespace mrmesh::render {

enum class ShadingMode { Flat, Phong };
// "flat" or "phong"; Error(Usage) naming the option otherwise.
ShadingMode parseShading(const std::string& text, const std::string& optionName = "--shading");

struct Lighting {
    double ambient = 0.3;
    double diffuse = 0.7;
    double specular = 0.2; // white highlight, added on top
    double shininess = 40;
};

// `material` lit at a point with unit normal `normal`, unit direction `toLight` (toward the
// light) and unit `toViewer`. The normal is flipped to face the viewer first. The result is
// material·(ambient + diffuse·max(0, n·l)) + 255·specular·max(0, n·h)^shininess, clamped and
// rounded to the nearest byte.
Color shade(const Color& material, Vec3 normal, const Vec3& toLight, const Vec3& toViewer,
            const Lighting& lighting);

} // namespace mrmesh::render

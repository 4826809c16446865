// What `render` and `sheet` share: the camera and shading options, checking that the output is
// a .png, and writing the picture.
#pragma once

#include "render/Image.h"
#include "render/Renderer.h"

#include <CLI/CLI.hpp>

#include <string>

namespace mrmesh::cli {

struct PictureOptions {
    std::string view = "iso";
    std::string projection = "perspective";
    std::string shading = "phong";
    bool wireframe = false;
};

// --view, --projection, --shading, --wireframe.
void addPictureOptions(CLI::App& cmd, PictureOptions& o);
// Parsed (Error(Usage) for bad values) into options for renderScene(); the size is left alone.
render::RenderOptions renderOptionsFrom(const PictureOptions& o);

// Error(Usage) unless `path` ends in .png (any case).
void checkPngOutput(const std::string& path);
// PNG-encodes and writes; Error(Io) naming the file when that fails.
void writePng(const std::string& path, const render::Image& image);

} // namespace mrmesh::cli

// The options and output of the picture commands (PictureOptions.h).
#include "cli/PictureOptions.h"

#include "convert/MeshIO.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cctype>

namespace mrmesh::cli {

void addPictureOptions(CLI::App& cmd, PictureOptions& o) {
    cmd.add_option("--view", o.view,
                   "Camera direction: front back left right top bottom iso, or AZIMUTH,ELEVATION in degrees "
                   "(azimuth from +z toward +x, elevation toward +y)")
        ->default_str("iso");
    cmd.add_option("--projection", o.projection, "perspective or ortho")->default_str("perspective");
    cmd.add_option("--shading", o.shading, "flat (face normals) or phong (interpolated vertex normals)")
        ->default_str("phong");
    cmd.add_flag("--wireframe", o.wireframe, "Draw every triangle edge over the surface");
}

render::RenderOptions renderOptionsFrom(const PictureOptions& o) {
    render::RenderOptions r;
    r.view = render::parseView(o.view);
    r.projection = render::parseProjection(o.projection);
    r.shading = render::parseShading(o.shading);
    r.wireframe = o.wireframe;
    return r;
}

void checkPngOutput(const std::string& path) {
    std::string lower = path;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (lower.size() < 5 || lower.compare(lower.size() - 4, 4, ".png") != 0 || lower.back() == '/')
        throw Error(ErrorKind::Usage, path + ": the output must be a .png file");
}

void writePng(const std::string& path, const render::Image& image) {
    std::vector<std::uint8_t> bytes = render::encodePng(image);
    if (bytes.empty()) throwIoError(path, "PNG encoding failed");
    writeFileBytes(path, bytes);
}

} // namespace mrmesh::cli

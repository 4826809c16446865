// Shading: the lighting model of the renderer (see Shading.h).
#include "render/Shading.h"

#include "mesh/Error.h"

#include <algorithm>
#include <cmath>

namespace mrmesh::render {

ShadingMode parseShading(const std::string& text, const std::string& optionName) {
    if (text == "flat") return ShadingMode::Flat;
    if (text == "phong") return ShadingMode::Phong;
    throw Error(ErrorKind::Usage, optionName + ": '" + text.substr(0, 80) + "' is not flat or phong");
}

Color shade(const Color& material, Vec3 normal, const Vec3& toLight, const Vec3& toViewer,
            const Lighting& lighting) {
    if (dot(normal, toViewer) < 0) normal = -normal;
    const double diffuse = std::max(0.0, dot(normal, toLight));
    double highlight = 0;
    if (lighting.specular > 0 && diffuse > 0) {
        Vec3 h = toLight + toViewer;
        const double n = norm(h);
        if (n > 0) highlight = std::pow(std::max(0.0, dot(normal, h / n)), lighting.shininess);
    }
    const double lit = lighting.ambient + lighting.diffuse * diffuse;
    Color out;
    for (int k = 0; k < 3; ++k) {
        const double v = material[k] * lit + 255 * lighting.specular * highlight;
        out[k] = std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0)));
    }
    return out;
}

} // namespace mrmesh::render

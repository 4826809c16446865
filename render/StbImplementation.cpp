// The one translation unit that compiles stb_image_write and stb_truetype (Debian's libstb-dev,
// single-header libraries: exactly one .cpp may define their implementation macros).
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>

#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

#include "render/Image.h"

#include <cstring>

namespace mrmesh::render {

namespace {
void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* p = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}
} // namespace

std::vector<std::uint8_t> encodePng(const Image& image) {
    std::vector<std::uint8_t> out;
    if (image.width <= 0 || image.height <= 0) return out;
    int ok = stbi_write_png_to_func(appendBytes, &out, image.width, image.height, 3, image.pixels.data(),
                                    image.width * 3);
    if (!ok) out.clear();
    return out;
}

} // namespace mrmesh::render

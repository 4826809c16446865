// The one translation unit of the tests that compiles stb_image (see PngImage.h); built without
// warnings (tests/CMakeLists.txt): they are stb's.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>

#include "support/PngImage.h"

namespace mrmesh::test {

PngImage decodePng(const std::vector<std::uint8_t>& bytes) {
    PngImage p;
    int channels = 0;
    unsigned char* data =
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &p.width, &p.height, &channels, 3);
    if (!data) return {};
    p.rgb.assign(data, data + std::size_t(p.width) * std::size_t(p.height) * 3);
    stbi_image_free(data);
    return p;
}

} // namespace mrmesh::test

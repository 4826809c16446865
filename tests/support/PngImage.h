// PNG files read back with stb_image (Debian libstb-dev), to check what the renderer wrote.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh::test {

struct PngImage {
    int width = 0, height = 0; // 0 when the bytes are not a PNG stb_image reads
    std::vector<std::uint8_t> rgb;
    std::array<std::uint8_t, 3> at(int x, int y) const {
        const std::uint8_t* p = &rgb[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
        return {p[0], p[1], p[2]};
    }
};

PngImage decodePng(const std::vector<std::uint8_t>& bytes);

} // namespace mrmesh::test

// An RGB picture in memory (8 bits per channel, rows top to bottom) and its PNG encoding:
// what the rasteriser draws into, the contact sheet is pasted from, and the CLI writes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace mrmesh::render {

using Color = std::array<std::uint8_t, 3>; // the same type as convert's Rgb

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels; // width·height·3 bytes, row-major from the top

    Image() = default;
    Image(int w, int h, Color fill);

    Color at(int x, int y) const {
        const std::uint8_t* p = &pixels[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
        return {p[0], p[1], p[2]};
    }
    void set(int x, int y, Color c) {
        std::uint8_t* p = &pixels[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
        p[0] = c[0], p[1] = c[1], p[2] = c[2];
    }
    // c over the pixel with coverage alpha in [0, 1].
    void blend(int x, int y, Color c, double alpha);
    // Solid rectangle, clipped to the image.
    void fillRect(int x0, int y0, int w, int h, Color c);
    // `src` pasted with its top-left corner at (x0, y0), clipped.
    void paste(const Image& src, int x0, int y0);
};

// The largest picture the tools make: per side, and in pixels overall (a 16384² RGB image
// with its depth buffer would need 1.3 GB).
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t(64) << 20;

// PNG bytes (stb_image_write, RGB 8-bit); empty when encoding fails.
std::vector<std::uint8_t> encodePng(const Image& image);

} // namespace mrmesh::render

// Image: pixel access, blending and pasting for the renderer and the contact sheet.
#include "render/Image.h"

#include <algorithm>
#include <cmath>

namespace mrmesh::render {

Image::Image(int w, int h, Color fill) : width(w), height(h) {
    pixels.resize(std::size_t(w) * std::size_t(h) * 3);
    for (std::size_t i = 0; i < pixels.size(); i += 3)
        pixels[i] = fill[0], pixels[i + 1] = fill[1], pixels[i + 2] = fill[2];
}

void Image::blend(int x, int y, Color c, double alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height || !(alpha > 0)) return;
    alpha = std::min(alpha, 1.0);
    std::uint8_t* p = &pixels[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
    for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::lround(p[k] + alpha * (double(c[k]) - p[k])));
}

void Image::fillRect(int x0, int y0, int w, int h, Color c) {
    int x1 = std::min(width, x0 + w), y1 = std::min(height, y0 + h);
    for (int y = std::max(0, y0); y < y1; ++y)
        for (int x = std::max(0, x0); x < x1; ++x) set(x, y, c);
}

void Image::paste(const Image& src, int x0, int y0) {
    for (int y = 0; y < src.height; ++y) {
        int ty = y0 + y;
        if (ty < 0 || ty >= height) continue;
        for (int x = 0; x < src.width; ++x) {
            int tx = x0 + x;
            if (tx >= 0 && tx < width) set(tx, ty, src.at(x, y));
        }
    }
}

} // namespace mrmesh::render

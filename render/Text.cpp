// Text: labels with stb_truetype and DejaVu Sans, or stb_easy_font without the font (Text.h).
#include "render/Text.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop
#include <stb_truetype.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

namespace mrmesh::render {

namespace {

struct Font {
    std::vector<unsigned char> bytes;
    stbtt_fontinfo info{};
    bool ok = false;
};

const Font& font() {
    static Font f;
    static std::once_flag once;
    std::call_once(once, [] {
        std::ifstream in(MRMESH_FONT_PATH, std::ios::binary);
        if (!in) return;
        f.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        if (f.bytes.size() < 1024) return;
        int offset = stbtt_GetFontOffsetForIndex(f.bytes.data(), 0);
        f.ok = offset >= 0 && stbtt_InitFont(&f.info, f.bytes.data(), offset) != 0;
    });
    return f;
}

// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<int> codepoints(const std::string& s) {
    std::vector<int> out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
        int cp = n == 0 ? c : c & (0x3f >> n);
        bool ok = n >= 0 && i + std::size_t(n) < s.size();
        for (int k = 1; ok && k <= n; ++k) {
            const unsigned char d = static_cast<unsigned char>(s[i + std::size_t(k)]);
            ok = (d >> 6) == 2;
            cp = (cp << 6) | (d & 0x3f);
        }
        out.push_back(ok ? cp : 0xfffd);
        i += ok ? std::size_t(n) + 1 : 1;
    }
    return out;
}

// stb_easy_font draws 1-unit strokes: capitals 7 units tall, descenders 2 more.
constexpr double kEasyFontUnits = 9;

std::string asciiOnly(const std::string& text) {
    std::string a;
    for (int cp : codepoints(text)) a.push_back(cp >= 32 && cp < 127 ? char(cp) : '?');
    return a;
}

int easyText(Image* image, int x, int y, const std::string& text, double pixelHeight, Color color) {
    std::string a = asciiOnly(text);
    const double scale = pixelHeight / kEasyFontUnits;
    if (image) {
        std::vector<char> buffer(a.size() * 270 + 1024);
        std::vector<char> textCopy(a.begin(), a.end());
        textCopy.push_back('\0');
        int quads = stb_easy_font_print(0, 0, textCopy.data(), nullptr, buffer.data(), int(buffer.size()));
        struct V {
            float x, y, z;
            unsigned char c[4];
        };
        const V* v = reinterpret_cast<const V*>(buffer.data());
        for (int q = 0; q < quads; ++q) {
            const V* quad = v + 4 * q;
            const double qx0 = x + quad[0].x * scale, qy0 = y + (quad[0].y + 1.5) * scale;
            const double qx1 = x + quad[2].x * scale, qy1 = y + (quad[2].y + 1.5) * scale;
            for (int py = int(std::floor(qy0)); py < int(std::ceil(qy1)); ++py)
                for (int px = int(std::floor(qx0)); px < int(std::ceil(qx1)); ++px) {
                    const double cx = std::min(px + 1.0, qx1) - std::max(double(px), qx0);
                    const double cy = std::min(py + 1.0, qy1) - std::max(double(py), qy0);
                    image->blend(px, py, color, cx * cy);
                }
        }
    }
    std::vector<char> textCopy(a.begin(), a.end());
    textCopy.push_back('\0');
    return int(std::ceil(stb_easy_font_width(textCopy.data()) * scale));
}

int trueTypeText(Image* image, int x, int y, const std::string& text, double pixelHeight, Color color) {
    const Font& f = font();
    const float scale = stbtt_ScaleForPixelHeight(&f.info, float(pixelHeight));
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&f.info, &ascent, &descent, &gap);
    const int baseline = y + int(std::lround(ascent * scale));
    double pen = x;
    int previous = 0;
    std::vector<unsigned char> bitmap;
    for (int cp : codepoints(text)) {
        const int glyph = stbtt_FindGlyphIndex(&f.info, cp);
        if (glyph == 0 && cp != ' ') continue;
        if (previous) pen += scale * stbtt_GetGlyphKernAdvance(&f.info, previous, glyph);
        int advance = 0, bearing = 0;
        stbtt_GetGlyphHMetrics(&f.info, glyph, &advance, &bearing);
        if (image) {
            int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
            const float shift = float(pen - std::floor(pen));
            stbtt_GetGlyphBitmapBoxSubpixel(&f.info, glyph, scale, scale, shift, 0, &x0, &y0, &x1, &y1);
            const int w = x1 - x0, h = y1 - y0;
            if (w > 0 && h > 0 && w < 4096 && h < 4096) {
                bitmap.assign(std::size_t(w) * std::size_t(h), 0);
                stbtt_MakeGlyphBitmapSubpixel(&f.info, bitmap.data(), w, h, w, scale, scale, shift, 0, glyph);
                const int ox = int(std::floor(pen)) + x0, oy = baseline + y0;
                for (int j = 0; j < h; ++j)
                    for (int i = 0; i < w; ++i)
                        if (unsigned char a = bitmap[std::size_t(j) * std::size_t(w) + std::size_t(i)])
                            image->blend(ox + i, oy + j, color, a / 255.0);
            }
        }
        pen += scale * advance;
        previous = glyph;
    }
    return int(std::ceil(pen - x));
}

} // namespace

bool haveTrueTypeFont() {
    return font().ok;
}

int drawText(Image& image, int x, int y, const std::string& text, double pixelHeight, Color color) {
    return haveTrueTypeFont() ? trueTypeText(&image, x, y, text, pixelHeight, color)
                              : easyText(&image, x, y, text, pixelHeight, color);
}

int drawBuiltinText(Image& image, int x, int y, const std::string& text, double pixelHeight, Color color) {
    return easyText(&image, x, y, text, pixelHeight, color);
}

int textWidth(const std::string& text, double pixelHeight) {
    return haveTrueTypeFont() ? trueTypeText(nullptr, 0, 0, text, pixelHeight, {0, 0, 0})
                              : easyText(nullptr, 0, 0, text, pixelHeight, {0, 0, 0});
}

} // namespace mrmesh::render

// Text labels drawn into an Image (the contact sheet's panel captions): DejaVu Sans through
// stb_truetype, antialiased, UTF-8; when the font file is missing, stb_easy_font's built-in
// line font instead (ASCII only) so that a picture is still made.
#pragma once

#include "render/Image.h"

#include <string>

namespace mrmesh::render {

// True when the TrueType font could be loaded (labels may then use symbols such as ε).
bool haveTrueTypeFont();

// Draws `text` with its top-left corner at (x, y), `pixelHeight` pixels from ascent to descent;
// returns the width drawn in pixels. Characters the font lacks are skipped (TrueType) or drawn
// as '?' (fallback).
int drawText(Image& image, int x, int y, const std::string& text, double pixelHeight, Color color);

// The width drawText would draw.
int textWidth(const std::string& text, double pixelHeight);

// The fallback alone (stb_easy_font, ASCII, other characters as '?'), as drawText uses it
// without the font file.
int drawBuiltinText(Image& image, int x, int y, const std::string& text, double pixelHeight, Color color);

} // namespace mrmesh::render

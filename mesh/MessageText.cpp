#include "mesh/MessageText.h"

#include <cstdint>

namespace mrmesh {

namespace {

// The length of the well-formed UTF-8 sequence starting at text[i], or 0 when the byte
// starts none (stray continuation byte, overlong form, surrogate, beyond U+10FFFF, cut short).
std::size_t utf8SequenceLength(std::string_view text, std::size_t i, std::uint32_t& codePoint) {
    const auto byte = [&](std::size_t k) { return std::uint8_t(text[i + k]); };
    const std::uint8_t b0 = byte(0);
    if (b0 < 0x80) {
        codePoint = b0;
        return 1;
    }
    std::size_t n;
    std::uint32_t min;
    if (b0 >= 0xc2 && b0 <= 0xdf) {
        n = 2;
        min = 0x80;
        codePoint = b0 & 0x1fu;
    } else if (b0 >= 0xe0 && b0 <= 0xef) {
        n = 3;
        min = 0x800;
        codePoint = b0 & 0x0fu;
    } else if (b0 >= 0xf0 && b0 <= 0xf4) {
        n = 4;
        min = 0x10000;
        codePoint = b0 & 0x07u;
    } else {
        return 0;
    }
    if (text.size() - i < n) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(k) & 0xc0) != 0x80) return 0;
        codePoint = (codePoint << 6) | (byte(k) & 0x3fu);
    }
    if (codePoint < min || codePoint > 0x10ffff || (codePoint >= 0xd800 && codePoint <= 0xdfff)) return 0;
    return n;
}

void appendHexByte(std::string& out, std::uint8_t b) {
    static const char digits[] = "0123456789abcdef";
    out += "\\x";
    out += digits[b >> 4];
    out += digits[b & 0xf];
}

// Appends the character at text[i] escaped as needed; returns how many bytes it took.
std::size_t appendEscaped(std::string& out, std::string_view text, std::size_t i) {
    std::uint32_t cp = 0;
    const std::size_t n = utf8SequenceLength(text, i, cp);
    if (n == 0) {
        appendHexByte(out, std::uint8_t(text[i]));
        return 1;
    }
    if (cp == '\t') {
        out += "\\t";
    } else if (cp == '\n') {
        out += "\\n";
    } else if (cp == '\r') {
        out += "\\r";
    } else if (cp < 0x20 || (cp >= 0x7f && cp <= 0x9f)) {
        for (std::size_t k = 0; k < n; ++k) appendHexByte(out, std::uint8_t(text[i + k]));
    } else {
        out.append(text.substr(i, n));
    }
    return n;
}

} // namespace

std::string escapeForMessage(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) i += appendEscaped(out, text, i);
    return out;
}

std::string excerptForMessage(std::string_view text, std::size_t maxChars) {
    std::string out;
    std::size_t i = 0;
    for (std::size_t chars = 0; i < text.size() && chars < maxChars; ++chars)
        i += appendEscaped(out, text, i);
    if (i < text.size()) out += "...";
    return out;
}

} // namespace mrmesh

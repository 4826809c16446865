#include "format/ByteIO.h"

#include <cmath>
#include <cstring>

namespace mrmesh::format {

void ByteWriter::u16(std::uint16_t v) {
    for (int i = 0; i < 2; ++i) out_.push_back(std::uint8_t(v >> (8 * i)));
}
void ByteWriter::u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(std::uint8_t(v >> (8 * i)));
}
void ByteWriter::u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(std::uint8_t(v >> (8 * i)));
}
void ByteWriter::f64(double v) {
    // memcpy, not std::bit_cast: the same bits, and the libc++ of Debian's emscripten (13)
    // has no bit_cast.
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
}
void ByteWriter::f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
}
void ByteWriter::bytes(const std::uint8_t* data, std::size_t size) {
    if (size != 0) out_.insert(out_.end(), data, data + size);
}
void ByteWriter::varint(std::uint32_t v) {
    varint64(v);
}
void ByteWriter::svarint(std::int32_t v) {
    varint(zigzagEncode(v));
}
void ByteWriter::varint64(std::uint64_t v) {
    while (v >= 0x80u) {
        out_.push_back(std::uint8_t(v | 0x80u));
        v >>= 7;
    }
    out_.push_back(std::uint8_t(v));
}

template <class T> bool ByteReader::fixed(T& v) {
    if (remaining() < sizeof(T)) return fail("field runs past the end");
    T r = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) r |= T(data_[pos_ + i]) << (8 * i);
    v = r;
    pos_ += sizeof(T);
    return true;
}

bool ByteReader::u8(std::uint8_t& v) {
    return fixed(v);
}
bool ByteReader::u16(std::uint16_t& v) {
    return fixed(v);
}
bool ByteReader::u32(std::uint32_t& v) {
    return fixed(v);
}
bool ByteReader::u64(std::uint64_t& v) {
    return fixed(v);
}
bool ByteReader::f64(double& v) {
    std::uint64_t bits;
    if (!fixed(bits)) return false;
    std::memcpy(&v, &bits, sizeof v);
    return true;
}

bool ByteReader::f32(float& v) {
    std::uint32_t bits;
    if (!fixed(bits)) return false;
    std::memcpy(&v, &bits, sizeof v);
    return true;
}

// Spec §2's varints of up to `Bits` bits: at most ⌈Bits/7⌉ bytes, the last of which holds only
// the bits that remain, minimal encoding. One reader for both widths, so their rules agree.
template <int Bits, class T> bool ByteReader::varintOf(T& v, const char* tooLong, const char* tooLarge) {
    constexpr std::size_t kBytes = (Bits + 6) / 7;
    constexpr unsigned kLastByteMax = (1u << (Bits - 7 * (kBytes - 1))) - 1;
    T value = 0;
    for (std::size_t i = 0; i < kBytes; ++i) {
        if (pos_ + i >= size_) return fail("varint runs past the end");
        const std::uint8_t b = data_[pos_ + i];
        if (i + 1 == kBytes && b > kLastByteMax) return fail(b & 0x80u ? tooLong : tooLarge);
        value |= T(b & 0x7Fu) << (7 * i);
        if (!(b & 0x80u)) {
            if (b == 0 && i > 0) return fail("non-minimal varint");
            v = value;
            pos_ += i + 1;
            return true;
        }
    }
    return fail(tooLong); // unreachable: the last byte returns above
}

bool ByteReader::varint(std::uint32_t& v) {
    return varintOf<32>(v, "varint longer than 5 bytes", "varint value of 2^32 or more");
}
bool ByteReader::varint64(std::uint64_t& v) {
    return varintOf<64>(v, "varint longer than 10 bytes", "varint value of 2^64 or more");
}

bool ByteReader::svarint(std::int32_t& v) {
    std::uint32_t z;
    if (!varint(z)) return false;
    v = zigzagDecode(z);
    return true;
}

bool ByteReader::skip(std::size_t n) {
    if (remaining() < n) return fail("field runs past the end");
    pos_ += n;
    return true;
}

float roundUpToFloat(double v) {
    const float f = float(v);
    return double(f) < v ? std::nextafter(f, INFINITY) : f;
}
float roundDownToFloat(double v) {
    const float f = float(v);
    return double(f) > v ? std::nextafter(f, -INFINITY) : f;
}

} // namespace mrmesh::format

namespace mrmesh::format {

bool isValidUtf8(const std::uint8_t* s, std::size_t n) {
    std::size_t i = 0;
    while (i < n) {
        const std::uint8_t c = s[i];
        std::size_t len;
        std::uint32_t cp, min;
        if (c < 0x80) {
            ++i;
            continue;
        } else if ((c & 0xE0) == 0xC0) {
            len = 2, cp = c & 0x1Fu, min = 0x80;
        } else if ((c & 0xF0) == 0xE0) {
            len = 3, cp = c & 0x0Fu, min = 0x800;
        } else if ((c & 0xF8) == 0xF0) {
            len = 4, cp = c & 0x07u, min = 0x10000;
        } else {
            return false;
        }
        if (n - i < len) return false;
        for (std::size_t k = 1; k < len; ++k) {
            if ((s[i + k] & 0xC0) != 0x80) return false;
            cp = (cp << 6) | (s[i + k] & 0x3Fu);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
        i += len;
    }
    return true;
}

} // namespace mrmesh::format

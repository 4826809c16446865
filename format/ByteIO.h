// Little-endian fields and the varints of spec §2 over plain byte buffers. The reader never
// reads past its span and reports why a varint is refused, because §13 makes every
// malformed varint an invalid stream rather than something to guess around.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrmesh::format {

// Appends to a vector the caller owns, so a chunk payload can be built and then framed.
class ByteWriter {
  public:
    explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

    void u8(std::uint8_t v) { out_.push_back(v); }
    void u16(std::uint16_t v);
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void f64(double v); // the IEEE bits, so NaN payloads and -0 survive unchanged
    void f32(float v);
    void bytes(const std::uint8_t* data, std::size_t size);
    void varint(std::uint32_t v);
    void svarint(std::int32_t v);
    void varint64(std::uint64_t v);

  private:
    std::vector<std::uint8_t>& out_;
};

// Reads from a span it does not own. Every method returns false (and leaves the position
// where the field started) when the field is cut off or malformed; error() says which.
class ByteReader {
  public:
    ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    bool u8(std::uint8_t& v);
    bool u16(std::uint16_t& v);
    bool u32(std::uint32_t& v);
    bool u64(std::uint64_t& v);
    bool f64(double& v);
    bool f32(float& v);
    // Spec §2: at most 5 bytes, value < 2^32, minimal encoding.
    bool varint(std::uint32_t& v);
    bool svarint(std::int32_t& v);
    // Spec §2: at most 10 bytes, value < 2^64, minimal encoding.
    bool varint64(std::uint64_t& v);
    bool skip(std::size_t n);

    std::size_t position() const { return pos_; }
    std::size_t remaining() const { return size_ - pos_; }
    bool atEnd() const { return pos_ == size_; }
    const std::uint8_t* current() const { return data_ + pos_; }
    const char* error() const { return error_; }

  private:
    bool fail(const char* why) {
        error_ = why;
        return false;
    }
    template <class T> bool fixed(T& v);
    template <int Bits, class T> bool varintOf(T& v, const char* tooLong, const char* tooLarge);

    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
    const char* error_ = "";
};

// The zigzag map of spec §2, exposed because the writer and the tests both need it.
inline std::uint32_t zigzagEncode(std::int32_t s) {
    return (std::uint32_t(s) << 1) ^ std::uint32_t(-std::int32_t(std::uint32_t(s) >> 31));
}
inline std::int32_t zigzagDecode(std::uint32_t z) {
    return std::int32_t((z >> 1) ^ (0u - (z & 1u)));
}

// Spec §2's binary32 roundings of a finite double: the nearest float on the chosen side, so a
// stored bound never shrinks and a stored box still contains the input. Infinite when the
// value is beyond binary32's range, which writers refuse.
float roundUpToFloat(double v);
float roundDownToFloat(double v);

// Little-endian loads for code that has already bounds-checked a fixed-size record.
inline std::uint32_t loadU32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}
inline void storeU32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = std::uint8_t(v >> (8 * i));
}

} // namespace mrmesh::format

namespace mrmesh::format {

// Strict UTF-8 (no overlongs, surrogates or code points past U+10FFFF): the `name` chunk of
// §8 is UTF-8, and glTF writers copy it into JSON, which must not receive broken text.
bool isValidUtf8(const std::uint8_t* data, std::size_t size);

} // namespace mrmesh::format

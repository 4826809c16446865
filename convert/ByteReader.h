// Bounds-checked reading of binary records (PLY, OFF and STL binary bodies). Every read is
// checked against the bytes left, and errors name the byte offset where the record starts.
#pragma once

#include "mesh/Error.h"

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <utility>

namespace mrmesh {

class ByteReader {
  public:
    ByteReader(std::span<const std::uint8_t> bytes, const std::string& name, std::size_t offset = 0)
        : bytes_(bytes), name_(name), pos_(offset) {}

    std::size_t offset() const { return pos_; }
    std::size_t size() const { return bytes_.size(); }
    std::uint64_t remaining() const { return bytes_.size() - pos_; }
    bool atEnd() const { return pos_ >= bytes_.size(); }

    [[noreturn]] void fail(const std::string& what) const { throwParseErrorAtByte(name_, pos_, what); }
    [[noreturn]] void failAt(std::uint64_t offset, const std::string& what) const {
        throwParseErrorAtByte(name_, offset, what);
    }

    // Throws unless `n` more bytes are available.
    void require(std::uint64_t n, const char* what) const {
        if (n > remaining())
            fail(std::string("truncated ") + what + ": needs " + std::to_string(n) + " bytes, " +
                 std::to_string(remaining()) + " left");
    }

    void skip(std::uint64_t n, const char* what) {
        require(n, what);
        pos_ += std::size_t(n);
    }

    template <class T> T read(bool bigEndian, const char* what) {
        static_assert(std::is_arithmetic_v<T>);
        require(sizeof(T), what);
        T value = load<T>(bytes_.data() + pos_, bigEndian);
        pos_ += sizeof(T);
        return value;
    }

    // Reads a T stored at `p` in the given byte order, whatever the host's order.
    template <class T> static T load(const std::uint8_t* p, bool bigEndian) {
        std::uint8_t buf[sizeof(T)];
        std::memcpy(buf, p, sizeof(T));
        if (bigEndian != hostIsBigEndian())
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buf[i], buf[sizeof(T) - 1 - i]);
        T value;
        std::memcpy(&value, buf, sizeof(T));
        return value;
    }

    static bool hostIsBigEndian() {
        const std::uint16_t one = 1;
        std::uint8_t first;
        std::memcpy(&first, &one, 1);
        return first == 0;
    }

  private:
    std::span<const std::uint8_t> bytes_;
    std::string name_;
    std::size_t pos_;
};

} // namespace mrmesh

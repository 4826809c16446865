// Byte-layout constants of spec §3-§8 shared by the reader, the writer and the tests, so the
// three agree by construction rather than by repeating numbers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace mrmesh::format {

using ChunkType = std::array<std::uint8_t, 4>;

inline constexpr ChunkType kHead = {'H', 'E', 'A', 'D'};
inline constexpr ChunkType kBase = {'B', 'A', 'S', 'E'};
inline constexpr ChunkType kCkpt = {'C', 'K', 'P', 'T'};
inline constexpr ChunkType kSegm = {'S', 'E', 'G', 'M'};
inline constexpr ChunkType kMend = {'M', 'E', 'N', 'D'};
inline constexpr ChunkType kName = {'n', 'a', 'm', 'e'};

inline constexpr std::size_t kPreambleSize = 12; // signature + version
// A chunk's type and CRC; its length is a varint of 1 to 5 bytes (§3).
inline constexpr std::size_t kChunkTypeAndCrc = 8;
inline constexpr std::size_t kMinChunkSize = 9;    // an empty payload: type, length 0, CRC
inline constexpr std::size_t kMaxNameBytes = 1024; // `name`, §8
// The smallest SEGM chunk (count 0, empty payload): an ancillary chunk before segment k must
// leave room for it (§6).
inline constexpr std::size_t kMinSegmentChunk = kMinChunkSize;

inline constexpr std::size_t varintSize(std::uint64_t v) {
    std::size_t n = 1;
    while (v >= 0x80u) v >>= 7, ++n;
    return n;
}
// The whole chunk for a payload of n bytes.
inline constexpr std::uint64_t chunkSize(std::uint64_t n) {
    return kChunkTypeAndCrc + varintSize(n) + n;
}

inline bool isCritical(const ChunkType& t) {
    return t[0] >= 'A' && t[0] <= 'Z';
}
inline bool isChunkTypeValid(const ChunkType& t) {
    for (std::uint8_t c : t)
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))) return false;
    return true;
}

} // namespace mrmesh::format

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

inline constexpr std::size_t kPreambleSize = 12;    // signature + version
inline constexpr std::size_t kChunkOverhead = 12;   // type + length + crc
inline constexpr std::size_t kHeadFixedSize = 124;  // HEAD payload before levelStep
inline constexpr std::size_t kCheckpointSize = 41;  // one CKPT record
inline constexpr std::size_t kSegmentFixedSize = 5; // SEGM level + count
inline constexpr std::size_t kMaxNameBytes = 1024;  // `name`, §8
// The smallest SEGM chunk (count 0): an ancillary chunk before segment k must leave room for it.
inline constexpr std::size_t kMinSegmentChunk = kChunkOverhead + kSegmentFixedSize;

// §13 caps on zstd content sizes: every varint is at most 5 bytes, so these are generous.
inline constexpr std::uint64_t segmentContentCap(std::uint64_t n) {
    return 20 * n + 16;
}
inline constexpr std::uint64_t baseContentCap(std::uint64_t m, std::uint64_t r) {
    return 40 * (m + r) + 16;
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

// A structure-aware form of .mrm input for fuzz_mrm_decode: BASE payloads and SEGM payloads
// after their 5-byte level/count prefix hold the *uncompressed* content, and this compresses
// them with zstd, rewrites the lengths and CRCs, and sets the CKPT table's endOffsets to where
// CKPT and the SEGM chunks now end. Mutations of the content then reach the varint and value
// decoding and synthesis, which they almost never do through a compressed frame. A chunk
// cut off by the end of the data is copied as it is, so prefixes stay prefixes.
#pragma once

#include "format/ChunkLayout.h"
#include "format/Crc32.h"

#include <zstd.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mrmesh::fuzz {

namespace detail {

inline std::uint32_t loadU32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}
inline void storeU32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = std::uint8_t(v >> (8 * i));
}
inline void storeU64(std::uint8_t* p, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) p[i] = std::uint8_t(v >> (8 * i));
}

inline void appendFrame(std::vector<std::uint8_t>& out, const std::uint8_t* p, std::size_t n) {
    const std::size_t at = out.size();
    out.resize(at + ZSTD_compressBound(n));
    const std::size_t written = ZSTD_compress(out.data() + at, out.size() - at, p, n, 1);
    out.resize(ZSTD_isError(written) ? at : at + written);
}

inline void sealChunk(std::vector<std::uint8_t>& out, std::size_t start) {
    const std::size_t length = out.size() - start - 8;
    storeU32(out.data() + start + 4, std::uint32_t(length));
    const std::uint32_t crc =
        format::crc32(out.data() + start + 8, length, format::crc32(out.data() + start, 4));
    out.resize(out.size() + 4);
    storeU32(out.data() + out.size() - 4, crc);
}

} // namespace detail

inline std::vector<std::uint8_t> compressContents(const std::uint8_t* data, std::size_t size) {
    using namespace detail;
    std::vector<std::uint8_t> out(data, data + std::min(size, format::kPreambleSize));
    std::size_t pos = out.size(), ckptStart = 0, ckptRecords = 0, ckptEnd = 0;
    std::vector<std::uint64_t> segmentEnds;
    while (size - pos >= 8) {
        const std::uint8_t* h = data + pos;
        const std::uint64_t length = loadU32(h + 4);
        if (length + format::kChunkOverhead > size - pos) break; // cut off: copied below
        const format::ChunkType type = {h[0], h[1], h[2], h[3]};
        const std::uint8_t* payload = h + 8;
        const std::size_t start = out.size();
        out.insert(out.end(), h, h + 8);
        if (type == format::kBase) {
            appendFrame(out, payload, std::size_t(length));
        } else if (type == format::kSegm && length > format::kSegmentFixedSize) {
            out.insert(out.end(), payload, payload + format::kSegmentFixedSize);
            appendFrame(out, payload + format::kSegmentFixedSize,
                        std::size_t(length) - format::kSegmentFixedSize);
        } else {
            out.insert(out.end(), payload, payload + length);
        }
        if (type == format::kCkpt && ckptStart == 0) {
            ckptStart = start;
            ckptRecords = std::size_t(length) / format::kCheckpointSize;
        }
        sealChunk(out, start);
        if (type == format::kCkpt && ckptStart == start) ckptEnd = out.size();
        if (type == format::kSegm) segmentEnds.push_back(out.size());
        pos += std::size_t(length) + format::kChunkOverhead;
    }
    out.insert(out.end(), data + pos, data + size);
    if (ckptStart != 0 && ckptRecords > 0) {
        std::uint8_t* records = out.data() + ckptStart + 8;
        storeU64(records, ckptEnd);
        for (std::size_t k = 1; k < ckptRecords && k <= segmentEnds.size(); ++k)
            storeU64(records + k * format::kCheckpointSize, segmentEnds[k - 1]);
        const std::size_t length = loadU32(out.data() + ckptStart + 4);
        const std::uint32_t crc = format::crc32(records, length, format::crc32(out.data() + ckptStart, 4));
        storeU32(out.data() + ckptStart + 8 + length, crc);
    }
    return out;
}

} // namespace mrmesh::fuzz

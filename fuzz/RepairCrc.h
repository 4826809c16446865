// Recomputes the CRC-32 of every chunk whose framing fits in the data (spec §3: the CRC
// covers the type and the payload). A mutated byte then reaches the chunk parsers and the
// decoder instead of stopping at the checksum check, which would otherwise reject nearly
// every mutation of a valid file.
#pragma once

#include "format/ChunkLayout.h"
#include "format/Crc32.h"

#include <cstdint>
#include <vector>

namespace mrmesh::fuzz {

inline void repairChunkCrcs(std::vector<std::uint8_t>& bytes) {
    std::uint64_t pos = format::kPreambleSize;
    while (bytes.size() >= 8 && pos <= bytes.size() - 8) {
        std::uint8_t* h = bytes.data() + pos;
        const std::uint64_t length = std::uint64_t(h[4]) | std::uint64_t(h[5]) << 8 |
                                     std::uint64_t(h[6]) << 16 | std::uint64_t(h[7]) << 24;
        if (pos + format::kChunkOverhead + length > bytes.size()) return;
        const std::uint32_t crc = format::crc32(h + 8, std::size_t(length), format::crc32(h, 4));
        for (int i = 0; i < 4; ++i) h[8 + length + i] = std::uint8_t(crc >> (8 * i));
        pos += format::kChunkOverhead + length;
    }
}

} // namespace mrmesh::fuzz

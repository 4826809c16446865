// Recomputes the CRC-32 of every chunk whose framing fits in the data (spec §3: a chunk is
// type:u8[4] length:varint payload crc:u32, and the CRC covers the type and the payload, not
// the length). A mutated byte then reaches the chunk parsers, the range decoders of BASE and
// SEGM and the synthesis instead of stopping at the checksum check, which would otherwise
// reject nearly every mutation of a valid file.
//
// The length is parsed as the reader parses it (format::ByteReader::varint: at most 5 bytes,
// < 2^32, minimal). The walk stops at the first length the reader would refuse, or at the
// first chunk that the data cuts off: the reader stops there too, so nothing after it is
// read and repairing it would change nothing.
#pragma once

#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/Crc32.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mrmesh::fuzz {

inline void repairChunkCrcs(std::vector<std::uint8_t>& bytes) {
    std::size_t pos = format::kPreambleSize;
    while (pos < bytes.size() && bytes.size() - pos >= format::kMinChunkSize) {
        std::uint8_t* h = bytes.data() + pos;
        format::ByteReader lengthField(h + 4, std::min<std::size_t>(bytes.size() - pos - 4, 5));
        std::uint32_t length = 0;
        if (!lengthField.varint(length)) return;
        const std::size_t header = 4 + lengthField.position();
        if (std::uint64_t(length) + header + 4 > bytes.size() - pos) return; // cut off
        std::uint8_t* payload = h + header;
        format::storeU32(payload + length, format::crc32(payload, length, format::crc32(h, 4)));
        pos += header + std::size_t(length) + 4;
    }
}

} // namespace mrmesh::fuzz

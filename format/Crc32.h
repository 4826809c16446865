// CRC-32 of spec §2 (ISO-HDLC / zlib / PNG). Written by hand rather than taken from zlib:
// the decoder core depends on the standard library only (and links zstd, which it no longer calls).
#pragma once

#include <cstddef>
#include <cstdint>

namespace mrmesh::format {

// Chains like zlib's crc32(): crc32(b, nb, crc32(a, na)) is the CRC of a followed by b, which
// is how a chunk's CRC covers its type bytes and payload without copying them together.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t previous = 0);

} // namespace mrmesh::format

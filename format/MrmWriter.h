// Writing an MrmFile as an .mrm stream (spec §3-§8). The writer refuses what a reader would
// reject, so an encoder bug surfaces as a Status at write time instead of as a file that no
// decoder opens.
#pragma once

#include "format/MrmFile.h"
#include "format/Status.h"

#include <cstdint>
#include <vector>

namespace mrmesh::format {

// Fills in the fields that only the serialization determines (header.baseVertexCount,
// baseFaceCount, segmentCount, coefficientCount, componentCount; every checkpoint's endOffset
// and coefficients; the binary32 fields of §4 and §6 as rounded for storage), which is why
// `file` is not const; the caller supplies the rest, including checkpoint faces, vertices,
// level and errorBound. K⁰ must already be numbered in its coded order (§15). On failure `out` is empty and
// `file` is unchanged. Never throws.
Status writeMrm(MrmFile& file, std::vector<std::uint8_t>& out);

} // namespace mrmesh::format

// Writing an MrmFile as an .mrm stream (spec §3-§8). The writer refuses what a reader would
// reject, so an encoder bug surfaces as a Status at write time instead of as a file that no
// decoder opens.
#pragma once

#include "format/MrmFile.h"
#include "format/Status.h"

#include <cstdint>
#include <vector>

namespace mrmesh::format {

struct WriteOptions {
    // zstd's level for BASE and every SEGM frame: files are written once and read often, so the
    // default favours size over encoding time.
    int zstdLevel = 19;
};

// Fills in the fields that only the serialization determines (header.baseVertexCount,
// baseFaceCount, segmentCount, coefficientCount; every checkpoint's endOffset and
// coefficients), which is why `file` is not const; the caller supplies the rest, including
// checkpoint faces, vertices, level and errorBound. On failure `out` is empty and `file` is
// unchanged. Never throws.
Status writeMrm(MrmFile& file, std::vector<std::uint8_t>& out, const WriteOptions& options = {});

} // namespace mrmesh::format

// Hand-built .mrm files and byte-level surgery for the container tests: a small valid file,
// splitting a stream into chunks and joining it back with CRCs (and CKPT offsets) recomputed,
// and zstd frames made independently of the writer.
#pragma once

#include "format/ChunkLayout.h"
#include "format/MrmFile.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh::test {

// Octahedron K⁰ (m = 6, r = 8, E_0 = 12, E_1 = 48), J = 2, five segments (one of them empty),
// named "octahedron.obj". Levels 0, 0, 1, 1, 1.
format::MrmFile octahedronFile();

// A header and base complex over `mesh` (its positions quantized on a 1/1024 lattice) with J
// levels and no segments or checkpoints yet: the start of the decoder tests' random files.
format::MrmFile fileWithBase(const TriangleMesh& mesh, int levels, format::Wavelet wavelet);

// The same base with J = 0: no segments, one checkpoint.
format::MrmFile octahedronBaseOnly();

// writeMrm of the file, failing the test on error.
std::vector<std::uint8_t> writeOrFail(format::MrmFile file);

struct RawChunk {
    format::ChunkType type;
    std::vector<std::uint8_t> payload;
};

// The chunks of a stream whose framing is intact (the test fails otherwise).
std::vector<RawChunk> splitChunks(const std::vector<std::uint8_t>& file);

// Signature, version and the chunks with fresh CRCs. With fixOffsets, CKPT's endOffset
// fields are rewritten to where CKPT and the SEGM chunks now end, so chunks can be inserted
// or resized without tripping the table check.
std::vector<std::uint8_t> joinChunks(const std::vector<RawChunk>& chunks, bool fixOffsets = true,
                                     std::uint32_t version = format::kFormatVersion);

// Offset just past each chunk of a stream (chunk i ends at ends[i]).
std::vector<std::size_t> chunkEnds(const std::vector<std::uint8_t>& file);

std::size_t findChunk(const std::vector<RawChunk>& chunks, const format::ChunkType& type,
                      std::size_t nth = 0);

std::vector<std::uint8_t> zstdFrame(const std::vector<std::uint8_t>& content, bool withContentSize = true);
std::vector<std::uint8_t> zstdContent(const std::vector<std::uint8_t>& frame);

// A SEGM payload from raw gap and value lists, so tests can write what the writer refuses.
std::vector<std::uint8_t> segmentPayload(std::uint8_t level, const std::vector<std::uint32_t>& edges,
                                         const std::vector<format::QuantizedVec>& values);

void putU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v);
void putU64(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v);
void putF64(std::vector<std::uint8_t>& bytes, std::size_t at, double v);
std::uint64_t getU64(const std::vector<std::uint8_t>& bytes, std::size_t at);

std::string describe(const format::ChunkType& t);

} // namespace mrmesh::test

// Hand-built .mrm files and byte-level surgery for the container tests: a small valid file,
// splitting a stream into chunks and joining it back with CRCs (and CKPT segment sizes)
// recomputed, and the checkpoint table as records.
#pragma once

#include "format/ChunkLayout.h"
#include "format/MrmFile.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh::test {

// Octahedron K⁰ (m = 6, r = 8, E_0 = 12, E_1 = 48), J = 2, five segments (one of them empty),
// named "octahedron.obj". Levels 0, 0, 1, 1, 1. Its base is in the coded order (§15).
format::MrmFile octahedronFile();

// A header and base complex over `mesh` (its positions quantized on a 1/1024 lattice) with J
// levels and no segments or checkpoints yet: the start of the decoder tests' random files.
format::MrmFile fileWithBase(const TriangleMesh& mesh, int levels, format::Wavelet wavelet);

// The same base with J = 0: no segments, one checkpoint.
format::MrmFile octahedronBaseOnly();

// Renumbers K⁰ of a file without segments into the coded order that the writer requires.
void renumberToCodedOrder(format::MrmFile& file);

// writeMrm of the file, failing the test on error.
std::vector<std::uint8_t> writeOrFail(format::MrmFile file);

struct RawChunk {
    format::ChunkType type;
    std::vector<std::uint8_t> payload;
};

// The chunks of a stream whose framing is intact (the test fails otherwise).
std::vector<RawChunk> splitChunks(const std::vector<std::uint8_t>& file);

// One record of the CKPT table as stored (§6); record 0 has only its bound.
struct CheckpointRecord {
    std::uint32_t levelIncrease = 0, count = 0, segmentBytes = 0;
    std::uint64_t facesIncrease = 0, verticesIncrease = 0;
    float errorBound = 0;
};
bool parseCheckpointTable(const std::vector<std::uint8_t>& payload, std::vector<CheckpointRecord>& out);
std::vector<std::uint8_t> checkpointTable(const std::vector<CheckpointRecord>& records);

// Signature, version and the chunks with fresh CRCs. With fixOffsets, CKPT's segmentBytes
// fields are rewritten to where the SEGM chunks now end, so chunks can be inserted or resized
// without tripping the table check.
std::vector<std::uint8_t> joinChunks(const std::vector<RawChunk>& chunks, bool fixOffsets = true,
                                     std::uint32_t version = format::kFormatVersion);

// Where a chunk's fields lie, from the stream's own framing (the length is a varint of 1 to 5
// bytes, so nothing after the first chunk has a fixed offset).
struct ChunkSpan {
    format::ChunkType type{};
    std::size_t start = 0, lengthBytes = 0, payloadSize = 0;
    std::size_t payloadStart() const { return start + 4 + lengthBytes; }
    std::size_t end() const { return payloadStart() + payloadSize + 4; }
};
// Every chunk of a whole stream (the test fails on a framing error or bytes after the last).
std::vector<ChunkSpan> framing(const std::vector<std::uint8_t>& bytes);

// Offset just past each chunk of a stream (chunk i ends at ends[i]).
std::vector<std::size_t> chunkEnds(const std::vector<std::uint8_t>& file);

std::size_t findChunk(const std::vector<RawChunk>& chunks, const format::ChunkType& type,
                      std::size_t nth = 0);

// A SEGM payload (§16) from edge and value lists, so tests can write what the writer refuses
// (edges past E_j, repeated edges).
std::vector<std::uint8_t> segmentPayload(const std::vector<std::uint32_t>& edges,
                                         const std::vector<format::QuantizedVec>& values);

void putU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v);
void putU64(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v);
void putF64(std::vector<std::uint8_t>& bytes, std::size_t at, double v);
void putF32(std::vector<std::uint8_t>& bytes, std::size_t at, float v);
std::uint64_t getU64(const std::vector<std::uint8_t>& bytes, std::size_t at);

std::string describe(const format::ChunkType& t);

} // namespace mrmesh::test

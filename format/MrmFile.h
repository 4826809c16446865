// The .mrm file as data: one struct per chunk of spec/FORMAT.md (§3-§8). Reading and writing
// live in MrmReader.h / MrmWriter.h. Standard library only: the decoder core embeds this.
// The arrays that grow with the file use the caller's allocation hook (Allocation.h).
#pragma once

#include "format/Allocation.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh::format {

// The one version constant; tests keep it equal to the "Format version:" line of the spec.
inline constexpr std::uint32_t kFormatVersion = 2;

inline constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'M', 'R', 'M', 0x0D, 0x0A, 0x1A, 0x0A};

// Limits of spec §13.
inline constexpr std::uint32_t kMaxBaseVertices = 1u << 24;
inline constexpr std::uint32_t kMaxBaseFaces = 1u << 24;
inline constexpr int kMaxLevels = 15;
inline constexpr std::uint32_t kMaxSegments = 1u << 16;
inline constexpr std::uint64_t kMaxChunkPayload = 1ull << 31;
inline constexpr std::uint8_t kNoLevel = 255; // CKPT.level of checkpoint 0

enum class Wavelet : std::uint8_t { Lazy = 0, Lifted = 1 };

struct Header { // HEAD, §4 (componentCount and coefficientCount are derived, not stored)
    Wavelet wavelet = Wavelet::Lifted;
    int levels = 0; // J
    std::uint32_t baseVertexCount = 0;
    std::uint32_t baseFaceCount = 0;
    std::uint32_t componentCount = 0;
    std::uint32_t segmentCount = 0;
    std::uint64_t coefficientCount = 0;
    std::array<double, 3> boxMin{}, boxMax{};
    double epsilon1 = 0;
    double epsilon2 = 0;
    std::array<double, 3> origin{};
    double baseStep = 1;
    std::vector<double> levelStep; // J entries
};

using QuantizedVec = std::array<std::int32_t, 3>;

struct BaseComplexChunk { // BASE, §5
    Vector<std::array<std::uint32_t, 3>> faces;
    Vector<QuantizedVec> positions; // q_i, not delta coded
};

struct Checkpoint { // one CKPT record, §6
    std::uint64_t endOffset = 0;
    std::uint64_t coefficients = 0;
    std::uint64_t faces = 0;
    std::uint64_t vertices = 0;
    std::uint8_t level = kNoLevel;
    double errorBound = 0;
};

struct Segment { // SEGM, §7
    std::uint8_t level = 0;
    Vector<std::uint32_t> edges; // strictly increasing edge indices of K^level
    Vector<QuantizedVec> values; // same length as edges
};

struct ChunkExtent { // where the reader found a chunk (for `mrmesh info`)
    std::string type;
    std::uint64_t offset = 0; // of its type field
    std::uint64_t bytes = 0;  // header, payload and CRC
};

struct MrmFile {
    Header header;
    BaseComplexChunk base;
    Vector<Checkpoint> checkpoints; // segmentCount + 1
    Vector<Segment> segments;       // a prefix holds only the segments it reached
    std::string name;               // ancillary `name`, empty when absent
    // Reading: the last checkpoint the data reached (segments.size()), and whether MEND was seen.
    std::uint32_t reachedCheckpoint = 0;
    bool complete = false;
    std::vector<ChunkExtent> chunks; // filled by the reader, in file order
};

} // namespace mrmesh::format

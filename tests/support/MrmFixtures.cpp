#include "support/MrmFixtures.h"

#include "format/BaseComplexCoding.h"
#include "format/ByteIO.h"
#include "format/CoefficientCoding.h"
#include "format/Crc32.h"
#include "format/MrmWriter.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace mrmesh::test {

using namespace mrmesh::format;

namespace {

MrmFile octahedronBase(int levels) {
    MrmFile f;
    Header& h = f.header;
    h.wavelet = Wavelet::Lifted;
    h.levels = levels;
    h.componentCount = 1;
    h.boxMin = {-1, -1, -1};
    h.boxMax = {1, 1, 1};
    h.epsilon1 = 0.001;
    h.epsilon2 = 0.01;
    h.origin = {0, 0, 0};
    h.baseStep = 0.5;
    for (int j = 0; j < levels; ++j) h.levelStep.push_back(0.01 / double(1 << j));
    f.base.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    f.base.positions = {{2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2}};
    renumberToCodedOrder(f);
    Checkpoint c0;
    c0.faces = 8;
    c0.vertices = 6;
    c0.level = kNoLevel;
    c0.errorBound = 0.5;
    f.checkpoints.push_back(c0);
    f.name = "octahedron.obj";
    return f;
}

} // namespace

void renumberToCodedOrder(MrmFile& f) {
    REQUIRE(f.segments.empty());
    std::vector<std::uint8_t> code;
    BaseComplexOrder order;
    const Status s = encodeBaseComplex(f.base, code, order);
    REQUIRE_MESSAGE(s.ok(), s.message);
    BaseComplexChunk coded;
    const Status d = decodeBaseComplex(code.data(), code.size(), std::uint32_t(f.base.positions.size()),
                                       std::uint32_t(f.base.faces.size()), coded);
    REQUIRE_MESSAGE(d.ok(), d.message);
    f.base = std::move(coded);
}

MrmFile octahedronFile() {
    MrmFile f = octahedronBase(2);
    auto seg = [](std::uint8_t level, std::vector<std::uint32_t> edges, std::vector<QuantizedVec> values) {
        Segment s;
        s.level = level;
        s.edges.assign(edges.begin(), edges.end());
        s.values.assign(values.begin(), values.end());
        return s;
    };
    f.segments.push_back(seg(0, {0, 3, 5, 11}, {{1, -2, 3}, {0, 0, 7}, {-64, 65, 0}, {1000, -1000, 1}}));
    f.segments.push_back(seg(0, {1, 2, 7}, {{0, 0, -1}, {12345, 0, 0}, {3, 3, 3}}));
    f.segments.push_back(seg(1, {0, 10, 47}, {{INT32_MIN, INT32_MAX, 0}, {-1, 1, -1}, {8191, -8192, 8192}}));
    f.segments.push_back(seg(1, {}, {}));
    f.segments.push_back(seg(1, {5, 20}, {{2, 0, 0}, {0, -5, 0}}));
    const std::uint64_t faces[] = {20, 32, 60, 60, 70}, vertices[] = {12, 18, 33, 33, 38};
    const double bounds[] = {0.3, 0.2, 0.25, 0.25, 0.01};
    for (std::size_t k = 0; k < f.segments.size(); ++k) {
        Checkpoint c;
        c.faces = faces[k];
        c.vertices = vertices[k];
        c.level = f.segments[k].level;
        c.errorBound = bounds[k];
        f.checkpoints.push_back(c);
    }
    return f;
}

MrmFile octahedronBaseOnly() {
    MrmFile f = octahedronBase(0);
    f.name.clear();
    return f;
}

std::vector<std::uint8_t> writeOrFail(MrmFile file) {
    std::vector<std::uint8_t> out;
    Status s = writeMrm(file, out);
    REQUIRE_MESSAGE(s.ok(), s.message);
    return out;
}

std::vector<RawChunk> splitChunks(const std::vector<std::uint8_t>& file) {
    std::vector<RawChunk> chunks;
    REQUIRE(file.size() >= kPreambleSize);
    std::size_t pos = kPreambleSize;
    while (pos < file.size()) {
        REQUIRE(file.size() - pos >= kMinChunkSize);
        RawChunk c;
        std::memcpy(c.type.data(), &file[pos], 4);
        ByteReader r(&file[pos + 4], file.size() - pos - 4);
        std::uint32_t length;
        REQUIRE(r.varint(length));
        const std::size_t start = pos + 4 + r.position();
        REQUIRE(file.size() - start >= std::size_t(length) + 4);
        c.payload.assign(file.begin() + std::ptrdiff_t(start), file.begin() + std::ptrdiff_t(start + length));
        chunks.push_back(std::move(c));
        pos = start + length + 4;
    }
    return chunks;
}

bool parseCheckpointTable(const std::vector<std::uint8_t>& payload, std::vector<CheckpointRecord>& out) {
    out.clear();
    ByteReader r(payload.data(), payload.size());
    CheckpointRecord first;
    if (!r.f32(first.errorBound)) return false;
    out.push_back(first);
    while (!r.atEnd()) {
        CheckpointRecord c;
        if (!r.varint(c.levelIncrease) || !r.varint(c.count) || !r.varint(c.segmentBytes) ||
            !r.varint64(c.facesIncrease) || !r.varint64(c.verticesIncrease) || !r.f32(c.errorBound))
            return false;
        out.push_back(c);
    }
    return true;
}

std::vector<std::uint8_t> checkpointTable(const std::vector<CheckpointRecord>& records) {
    std::vector<std::uint8_t> out;
    ByteWriter w(out);
    for (std::size_t k = 0; k < records.size(); ++k) {
        const CheckpointRecord& c = records[k];
        if (k > 0) {
            w.varint(c.levelIncrease), w.varint(c.count), w.varint(c.segmentBytes);
            w.varint64(c.facesIncrease), w.varint64(c.verticesIncrease);
        }
        w.f32(c.errorBound);
    }
    return out;
}

std::vector<std::uint8_t> joinChunks(const std::vector<RawChunk>& chunksIn, bool fixOffsets,
                                     std::uint32_t version) {
    std::vector<RawChunk> chunks = chunksIn;
    if (fixOffsets) { // segmentBytes k = the bytes from the end of segment k − 1 (or CKPT) to segment k's end
        std::size_t ckpt = chunks.size();
        std::vector<std::uint64_t> sizes;
        std::uint64_t sinceLast = 0;
        for (std::size_t i = 0; i < chunks.size(); ++i) {
            const std::uint64_t size = chunkSize(chunks[i].payload.size());
            if (chunks[i].type == kCkpt && ckpt == chunks.size()) {
                ckpt = i;
                sinceLast = 0;
                continue;
            }
            sinceLast += size;
            if (chunks[i].type == kSegm && ckpt < i) sizes.push_back(sinceLast), sinceLast = 0;
        }
        std::vector<CheckpointRecord> records;
        if (ckpt < chunks.size() && parseCheckpointTable(chunks[ckpt].payload, records)) {
            for (std::size_t k = 1; k < records.size() && k <= sizes.size(); ++k)
                records[k].segmentBytes = std::uint32_t(sizes[k - 1]);
            chunks[ckpt].payload = checkpointTable(records);
        }
    }
    std::vector<std::uint8_t> out(kSignature.begin(), kSignature.end());
    ByteWriter w(out);
    w.u32(version);
    for (const RawChunk& c : chunks) {
        w.bytes(c.type.data(), 4);
        w.varint(std::uint32_t(c.payload.size()));
        w.bytes(c.payload.data(), c.payload.size());
        w.u32(crc32(c.payload.data(), c.payload.size(), crc32(c.type.data(), 4)));
    }
    return out;
}

std::vector<std::size_t> chunkEnds(const std::vector<std::uint8_t>& file) {
    std::vector<std::size_t> ends;
    std::size_t pos = kPreambleSize;
    for (const RawChunk& c : splitChunks(file))
        ends.push_back(pos += std::size_t(chunkSize(c.payload.size())));
    return ends;
}

std::vector<ChunkSpan> framing(const std::vector<std::uint8_t>& bytes) {
    std::vector<ChunkSpan> spans;
    std::size_t pos = kPreambleSize;
    while (pos < bytes.size()) {
        REQUIRE(bytes.size() - pos >= kMinChunkSize);
        ChunkSpan s;
        std::memcpy(s.type.data(), &bytes[pos], 4);
        s.start = pos;
        ByteReader r(&bytes[pos + 4], std::min<std::size_t>(5, bytes.size() - pos - 4));
        std::uint32_t length;
        REQUIRE(r.varint(length));
        s.lengthBytes = r.position();
        s.payloadSize = length;
        REQUIRE(s.end() <= bytes.size());
        spans.push_back(s);
        pos = s.end();
    }
    REQUIRE(pos == bytes.size());       // nothing after MEND: every byte belongs to the preamble or a chunk
    const auto ends = chunkEnds(bytes); // splitChunks' reading of the same framing
    REQUIRE(ends.size() == spans.size());
    for (std::size_t i = 0; i < spans.size(); ++i) REQUIRE(ends[i] == spans[i].end());
    return spans;
}

std::size_t findChunk(const std::vector<RawChunk>& chunks, const ChunkType& type, std::size_t nth) {
    for (std::size_t i = 0; i < chunks.size(); ++i)
        if (chunks[i].type == type && nth-- == 0) return i;
    FAIL("no chunk " << describe(type));
    return 0;
}

std::vector<std::uint8_t> segmentPayload(const std::vector<std::uint32_t>& edges,
                                         const std::vector<QuantizedVec>& values) {
    REQUIRE(edges.size() == values.size());
    Segment s;
    s.edges.assign(edges.begin(), edges.end());
    s.values.assign(values.begin(), values.end());
    std::vector<std::uint8_t> payload;
    encodeSegment(s, payload);
    return payload;
}

void putU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v) {
    REQUIRE(at + 4 <= bytes.size());
    storeU32(&bytes[at], v);
}
void putU64(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v) {
    REQUIRE(at + 8 <= bytes.size());
    for (int i = 0; i < 8; ++i) bytes[at + i] = std::uint8_t(v >> (8 * i));
}
void putF64(std::vector<std::uint8_t>& bytes, std::size_t at, double v) {
    putU64(bytes, at, std::bit_cast<std::uint64_t>(v));
}
void putF32(std::vector<std::uint8_t>& bytes, std::size_t at, float v) {
    putU32(bytes, at, std::bit_cast<std::uint32_t>(v));
}
std::uint64_t getU64(const std::vector<std::uint8_t>& bytes, std::size_t at) {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t(bytes[at + i]) << (8 * i);
    return v;
}

std::string describe(const ChunkType& t) {
    return std::string(t.begin(), t.end());
}

format::MrmFile fileWithBase(const TriangleMesh& mesh, int levels, format::Wavelet wavelet) {
    format::MrmFile f;
    format::Header& hd = f.header;
    hd.wavelet = wavelet;
    hd.levels = levels;
    hd.baseVertexCount = std::uint32_t(mesh.vertexCount());
    hd.baseFaceCount = std::uint32_t(mesh.faceCount());
    hd.componentCount = 1;
    hd.origin = {0.25, -0.5, 0.125};
    hd.baseStep = 1.0 / 1024;
    for (int j = 0; j < levels; ++j) hd.levelStep.push_back(1.0 / (4096.0 * double(1 << j)));
    for (const Triangle& t : mesh.triangles) f.base.faces.push_back({t[0], t[1], t[2]});
    for (const Vec3& x : mesh.positions) {
        format::QuantizedVec q;
        for (int a = 0; a < 3; ++a) q[a] = std::int32_t(std::llround((x[a] - hd.origin[a]) / hd.baseStep));
        f.base.positions.push_back(q);
    }
    renumberToCodedOrder(f);
    return f;
}

} // namespace mrmesh::test

// Full decode (format/MrmReader.cpp, then codec/decode/: checkpoint choice, dequantization,
// synthesis, adaptive triangulation, normals) of arbitrary bytes with a request the fuzzer
// chooses, format version 2. The input is 4 control bytes followed by the .mrm stream:
//   byte 0: bits 0-1 the LodMode, bit 2 set = uniform (not adaptive) output, bit 3 set =
//           keep the stream's CRCs (clear: fuzz/RepairCrc.h recomputes them, so mutations
//           reach the range decoders of BASE and SEGM and the synthesis; the header target
//           covers checksum failures); bits 4-7 are unused
//   byte 1: the level (byte % 17 - 1, so -1 and 16 are out of range) and the tolerance's
//           checkpoint (byte % checkpoints): its stored bound, scaled by byte 2 / 128
//   bytes 2-3: the face budget, shifted left by byte 1 / 16
// Version 2 has no compressed contents: BASE and SEGM are range-coded strings that a mutated
// byte reaches directly once the CRCs are repaired, so there is no structure-aware form.
// maxFaces is small so that each input stays fast; a file beyond it must be LimitExceeded,
// never a large allocation. An Ok decode must fill buffers of the sizes it reports with
// indices that address its vertices; adaptive output must have the face and vertex counts
// that CKPT records for the decoded checkpoint (spec §6, §11), uniform output r·4^level faces.
#include "codec/decode/Decoder.h"
#include "format/MrmReader.h"
#include "fuzz/MrmChecks.h"
#include "fuzz/RepairCrc.h"

#include <cstdint>
#include <vector>

using namespace mrmesh;

namespace {

constexpr std::size_t kControlBytes = 4;
constexpr std::uint64_t kMaxFaces = 1u << 17;

decode::LodRequest requestFrom(const std::uint8_t* c, const format::MrmFile& file) {
    decode::LodRequest r;
    r.mode = decode::LodMode(c[0] & 3);
    r.level = c[1] % 17 - 1;
    const auto& bound = file.checkpoints[c[1] % file.checkpoints.size()].errorBound;
    r.tolerance = bound * (double(c[2]) / 128.0);
    r.faces = std::uint64_t(c[2] | (c[3] << 8)) << (c[1] >> 4);
    return r;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < kControlBytes) return 0;
    const std::uint8_t* control = data;
    std::vector<std::uint8_t> stream(data + kControlBytes, data + size);
    if ((control[0] & 8) == 0) fuzz::repairChunkCrcs(stream);
    size = stream.size();

    format::ReadOptions readOptions;
    readOptions.maxFaces = kMaxFaces;
    format::MrmFile file;
    const format::Status read = format::readMrm(stream.data(), size, file, readOptions);
    fuzz::checkNoSwallowedException(read);
    if (!read.ok()) return 0;
    fuzz::checkReadFile(file, stream.data(), size);

    const decode::LodRequest request = requestFrom(control, file);
    decode::DecodeOptions options;
    options.maxFaces = kMaxFaces;
    options.adaptive = (control[0] & 4) == 0;
    decode::LodDecoder decoder;
    const format::Status status = decoder.prepare(file, request, options);
    if (!status.ok()) {
        MRMESH_FUZZ_CHECK(decoder.vertexCount() == 0 && decoder.triangleCount() == 0,
                          "a failed prepare holds no output");
        return 0;
    }
    MRMESH_FUZZ_CHECK(decoder.checkpoint() <= file.reachedCheckpoint, "the decoded checkpoint was reached");
    if (request.mode == decode::LodMode::Complete)
        MRMESH_FUZZ_CHECK(decoder.checkpoint() == file.reachedCheckpoint,
                          "Complete decodes the last reached");
    MRMESH_FUZZ_CHECK(decoder.triangleCount() <= kMaxFaces, "the output respects maxFaces");
    MRMESH_FUZZ_CHECK(decoder.level() <= file.header.levels, "the output level exists");
    if (options.adaptive && request.mode != decode::LodMode::Level) { // Level is always K^level
        const format::Checkpoint& c = file.checkpoints[decoder.checkpoint()];
        MRMESH_FUZZ_CHECK(decoder.triangleCount() == c.faces && decoder.vertexCount() == c.vertices,
                          "adaptive output has the counts CKPT records");
    } else {
        MRMESH_FUZZ_CHECK(decoder.triangleCount() == std::uint64_t(file.header.baseFaceCount)
                                                         << (2 * decoder.level()),
                          "uniform output is K^level, r * 4^level faces");
    }
    MRMESH_FUZZ_CHECK(decoder.errorBound() == file.checkpoints[decoder.checkpoint()].errorBound,
                      "the bound is the decoded checkpoint's");
    switch (request.mode) { // what each mode promises (codec/decode/Decoder.h)
    case decode::LodMode::Level:
        MRMESH_FUZZ_CHECK(decoder.level() == request.level, "Level gives K^level");
        break;
    case decode::LodMode::Tolerance:
        MRMESH_FUZZ_CHECK(decoder.errorBound() <= request.tolerance, "Tolerance meets the tolerance");
        break;
    case decode::LodMode::Faces:
        MRMESH_FUZZ_CHECK(decoder.triangleCount() <= request.faces, "Faces stays within the budget");
        break;
    case decode::LodMode::Complete:
    case decode::LodMode::Checkpoint: // not chosen here; the stream target decodes by checkpoint
        break;
    }

    const std::size_t vertices = std::size_t(decoder.vertexCount());
    const std::size_t triangles = std::size_t(decoder.triangleCount());
    std::vector<double> positions(3 * vertices);
    std::vector<float> positionsFloat(3 * vertices), normals(3 * vertices);
    std::vector<std::uint32_t> indices(3 * triangles);
    decoder.writePositions(positions.data());
    decoder.writePositions(positionsFloat.data());
    decoder.writeNormals(normals.data());
    decoder.writeIndices(indices.data());
    for (std::uint32_t v : indices) MRMESH_FUZZ_CHECK(v < vertices, "an index addresses an output vertex");
    return 0;
}

// Any level of detail from a read .mrm file (spec/FORMAT.md §6, §10-§12), in two phases so
// that callers own the output memory: prepare() picks the checkpoint, synthesizes and
// reports the sizes; write*() fills caller buffers of those sizes.
#pragma once

#include "codec/decode/AdaptiveTriangulation.h"
#include "codec/decode/Synthesis.h"
#include "format/MrmFile.h"
#include "format/Status.h"

#include <cstdint>
#include <vector>

namespace mrmesh::decode {

enum class LodMode {
    Complete,  // the last checkpoint the data reached (the whole file, or a prefix's last one)
    Level,     // the uniform mesh K^level with every coefficient of the levels below
    Tolerance, // the first checkpoint whose error bound is ≤ tolerance
    Faces,     // the last checkpoint whose face count is ≤ faces
};

struct LodRequest {
    LodMode mode = LodMode::Complete;
    int level = 0;
    double tolerance = 0;    // absolute, in the file's units
    std::uint64_t faces = 0; // triangle budget
};

struct DecodeOptions {
    std::uint64_t maxFaces = 1ull << 28; // refuse larger outputs before allocating
    bool adaptive = true; // Complete/Tolerance/Faces: §11 triangulation; false: uniform K^depth
};

class LodDecoder {
  public:
    format::Status prepare(const format::MrmFile& file, const LodRequest& request,
                           const DecodeOptions& options = {});

    std::uint64_t vertexCount() const;
    std::uint64_t triangleCount() const;
    std::uint32_t checkpoint() const { return checkpoint_; } // the checkpoint decoded
    double errorBound() const { return errorBound_; }        // its bound (spec §12)
    int level() const { return level_; }                     // deepest hierarchy level in the output

    // Buffers of 3·vertexCount() (positions, normals) and 3·triangleCount() (indices) entries.
    void writePositions(double* out) const;
    void writePositions(float* out) const;
    void writeIndices(std::uint32_t* out) const;
    // Area-weighted vertex normals, unit length (0 for a vertex whose faces have no area).
    void writeNormals(float* out) const;

  private:
    std::vector<Vec3d> positions_; // output vertices
    std::vector<Face> triangles_;  // output indices
    std::uint32_t checkpoint_ = 0;
    double errorBound_ = 0;
    int level_ = 0;
};

} // namespace mrmesh::decode

// Any level of detail from a read .mrm file (spec/FORMAT.md §6, §10-§12), in two phases so
// that callers own the output memory: prepare() picks the checkpoint, synthesizes and
// reports the sizes; write*() fills caller buffers of those sizes.
#pragma once

#include "codec/decode/AdaptiveTriangulation.h"
#include "codec/decode/Synthesis.h"
#include "format/MrmFile.h"
#include "format/Status.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace mrmesh::decode {

class IncrementalSynthesis;

enum class LodMode {
    Complete, // the last checkpoint the data reached (the whole file, or a prefix's last one)
    // The uniform mesh K^level with every coefficient of the levels below: the last checkpoint
    // of level - 1 (BadRequest when a prefix has not reached it).
    Level,
    Tolerance, // the first reached checkpoint whose error bound is ≤ tolerance
    // The last reached checkpoint whose output has ≤ faces triangles: CKPT.faces, or r·4^depth
    // when DecodeOptions::adaptive is false.
    Faces,
    Checkpoint, // checkpoint `checkpoint`, which the data must have reached
};

struct LodRequest {
    LodMode mode = LodMode::Complete;
    int level = 0;
    double tolerance = 0;    // absolute, in the file's units
    std::uint64_t faces = 0; // triangle budget
    std::uint32_t checkpoint = 0;
};

struct DecodeOptions {
    // Refuse, before allocating, outputs whose hierarchy K^depth has more faces (r·4^depth,
    // what synthesis needs even when the adaptive output is far smaller).
    std::uint64_t maxFaces = 1ull << 28;
    bool adaptive = true; // Complete/Tolerance/Faces: §11 triangulation; false: uniform K^depth
    // Also record where each output triangle lies in K⁰, for writeCharts() (ChartCoordinates.h):
    // about 56 more bytes per triangle and 40 per hierarchy vertex while preparing.
    bool charts = false;
};

class LodDecoder {
  public:
    // On failure the decoder holds no output (counts 0). Invalid also covers a decoded
    // checkpoint whose CKPT faces or vertices disagree with its coefficients (adaptive output).
    format::Status prepare(const format::MrmFile& file, const LodRequest& request,
                           const DecodeOptions& options = {});
    // A geomorph (Eck et al. §1): the mesh of checkpoint `fine`, as prepare() gives it, plus for
    // every vertex where the surface of checkpoint `coarse` ≤ fine passes at the same parameter
    // point. Synthesis is linear and its prediction is the midpoint, so the coarse surface over
    // the finer hierarchy is exactly the coarse level's; writeMorphPositions(t) then blends.
    // The same, moving `cache` to the checkpoint by the coefficients that differ from the one
    // it holds instead of synthesizing from scratch (IncrementalSynthesis.h); the file must be
    // the same stream on every call with one cache. Charts are not taken from the cache.
    format::Status prepare(const format::MrmFile& file, const LodRequest& request,
                           const DecodeOptions& options, IncrementalSynthesis& cache);
    format::Status prepareMorph(const format::MrmFile& file, std::uint32_t coarse, std::uint32_t fine,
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
    // Only after prepare() with DecodeOptions::charts (else false, nothing written): for each
    // triangle the base face it lies in (triangleCount() entries), and for each of its corners
    // the barycentric coordinates (b1, b2) relative to that face's corners 1 and 2 (6 per
    // triangle), exact dyadic values. Corners keep their order, so the triangle's orientation
    // in the base face is the base face's.
    bool writeCharts(std::uint32_t* baseFaces, double* barycentric) const;
    // Only after prepareMorph() (else false, nothing written): (1 − t)·coarse + t·fine per vertex.
    bool writeMorphPositions(double t, float* out) const;

  private:
    format::Status run(const format::MrmFile& file, const LodRequest& request, const DecodeOptions& options,
                       std::optional<std::uint32_t> morphFrom, IncrementalSynthesis* cache);

    Buffer<Vec3d> positions_; // output vertices
    // Output indices. A uniform K^J (J > 0) keeps K^{J-1}'s tables instead, half the memory,
    // and writeIndices() makes the children straight into the caller's buffer.
    Buffer<Face> triangles_;
    LeanLevel parent_;
    std::uint64_t triangleCount_ = 0;
    // Area-weighted normal sums, computed in prepare() so that writing cannot fail; writing
    // normalizes them (the same operations as normalizing first, one array fewer).
    Buffer<Vec3d> normalSums_;
    Buffer<std::uint32_t> chartFaces_;               // with DecodeOptions::charts
    Buffer<std::array<double, 2>> chartBarycentric_; // 3 per triangle
    bool charts_ = false;
    Buffer<Vec3d> morphFrom_; // prepareMorph: the coarse surface at each output vertex
    std::uint32_t checkpoint_ = 0;
    double errorBound_ = 0;
    int level_ = 0;
};

} // namespace mrmesh::decode

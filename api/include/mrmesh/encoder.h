// mrmesh encoder: the C++ API a pipeline calls to write .mrm files (docs/library.md).
//
// One call, mrmesh::encode, takes a triangle mesh in caller arrays and returns the bytes of an
// .mrm file (spec/FORMAT.md) and the statistics `mrmesh encode --stats` writes. It runs the
// CLI's pipeline: clean the mesh as `mrmesh encode` does (weld, drop degenerate and duplicate
// faces, repair non-manifold edges and vertices, orient), remesh it within ε1 (Eck et al.
// §3-7), then wavelet analysis and L∞ compression within ε2 (App. A). Every point of any
// decoded checkpoint is within its stored error bound (≤ ε1 + ε2) of the input. The bytes are
// the same as the CLI writes for the same mesh and options.
//
// Errors: encode never throws. It returns an EncoderResult whose status is Ok, or says what
// failed with a message (the CLI's message, with the options spelt as in this header).
//
// Threads: no global state; concurrent calls on different meshes are fine. Each call uses up
// to two threads of its own for remeshing. The progress callback runs on the calling thread.
//
// Ownership: encode copies what it needs from the arrays before it returns and keeps no
// pointer to them; the result owns its bytes.
//
// Dependencies: this header needs only the C++20 standard library. Link mrmesh::encoder
// (CMake) or libmrmesh_encoder.a with the libraries its CMake package names.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mrmesh {

// A length: absolute (in the mesh's units) or a percentage of the bounding-box diagonal of
// the cleaned mesh, as the CLI's "0.5%" or "0.002".
struct Tolerance {
    double value = 0;
    bool relative = false; // value is a percentage of the diagonal

    static constexpr Tolerance length(double absolute) { return {absolute, false}; }
    static constexpr Tolerance percent(double ofDiagonal) { return {ofDiagonal, true}; }
    constexpr double absolute(double diagonal) const { return relative ? value / 100.0 * diagonal : value; }
};

enum class Wavelet { Lifted, Lazy }; // spec §4: Lounsbery's lifted wavelets, or the lazy ones
// Where the remesh places its knots (Eck et al. §7): parametric, geometric, or the hybrid.
enum class Sampling { Hybrid, Parametric, Geometric };

struct EncoderOptions {
    Tolerance eps1 = Tolerance::percent(0.5); // remeshing tolerance; must come out > 0
    Tolerance eps2 = Tolerance::percent(0.7); // compression tolerance; must come out > 0
    Wavelet wavelet = Wavelet::Lifted;
    Sampling sampling = Sampling::Hybrid;
    int maxLevel = 7;               // highest subdivision level J to try, 0 ≤ maxLevel ≤ 12
    double featureAngleDegrees = 0; // 0: off; else in (0, 180): sharp corners may become base vertices
    // Experimental. 0: off; else in (0, 180): M is cut open along the creases sharper than this,
    // tiled and glued back, so that base edges run along every crease (remesh/creases/).
    double creaseAngleDegrees = 0;
    // The remesh's vertices may leave the surface where that lowers its exact error (a level
    // that misses eps1 by less than 2 times is fitted; remesh/resampling/KnotFitting.h); false
    // keeps them at ρ(x), on the input surface, as Eck et al. §7 place them.
    bool fitKnots = true;
    std::string name; // stored in the file's `name` chunk ("" stores none)
    // Told each stage's name as it starts ("cleaning", "base complex (...)", "wavelet
    // analysis", ...), on the calling thread. Returning false cancels the encode.
    std::function<bool(const std::string& stage)> progress;
    // When non-null and true at the start of a stage, the encode stops with Cancelled. May be
    // set from another thread. A stage that has started runs to its end first (remeshing a
    // large mesh is one or two long stages).
    const std::atomic<bool>* cancel = nullptr;
};

enum class EncoderStatus {
    Ok = 0,
    InvalidArgument, // an option out of range, a null array with a non-zero count
    InvalidMesh,     // the mesh: non-finite coordinates, indices out of range, non-orientable,
                     // nothing left after cleaning, a diagonal beyond double
    CannotEncode,    // a valid mesh that cannot be remeshed within ε1 by level maxLevel
    Cancelled,       // by the progress callback (or its exception) or the cancel flag
    OutOfMemory,
    Internal, // a bug: please report the message
};

// A static name: "Ok", "InvalidArgument", ...
const char* encoderStatusName(EncoderStatus status);

// One row of the checkpoint table (also in `mrmesh info --json`).
struct EncoderCheckpoint {
    std::uint64_t coefficients = 0; // decoded at this checkpoint
    std::uint64_t faces = 0;        // of its adaptive mesh
    std::uint64_t vertices = 0;
    std::uint64_t bytes = 0; // offset just past its data: the prefix a decoder needs
    int level = -1;          // of its last segment; -1 for checkpoint 0, the base complex
    double errorBound = 0;   // distance to the input, in its units
};

// What `mrmesh encode --stats` reports (the JSON key in brackets).
struct EncoderStats {
    std::uint64_t inputFaces = 0;               // [input_faces] after cleaning
    std::uint64_t tiles = 0;                    // [tiles] Voronoi tiles of the base complex
    std::uint32_t baseFaces = 0;                // [base_faces] of K⁰
    std::uint32_t baseVertices = 0;             // [base_vertices]
    int level = 0;                              // [level] J
    std::uint64_t remeshFaces = 0;              // [remesh_faces] of K^J
    Wavelet wavelet = Wavelet::Lifted;          // [wavelet]
    Sampling sampling = Sampling::Hybrid;       // [sampling]
    std::uint64_t coefficients = 0;             // [coefficients] stored
    std::uint64_t coefficientCandidates = 0;    // [coefficient_candidates] before thresholding
    std::uint64_t faces = 0;                    // [faces] of the complete file's adaptive mesh
    std::uint64_t vertices = 0;                 // [vertices]
    std::uint64_t bytes = 0;                    // [bytes] of the file
    double diagonal = 0;                        // [diagonal] of the cleaned mesh's bounding box
    double eps1Requested = 0;                   // [eps1_requested] absolute
    double eps1 = 0;                            // [eps1] the remesh's exact L∞ error
    double eps2 = 0;                            // [eps2] absolute
    double eps2Achieved = 0;                    // [eps2_achieved]
    double errorBound = 0;                      // [eps_bound] of the complete file
    double quantizationStep = 0;                // [quantization_step]
    double quantizationError = 0;               // [quantization_error]
    std::vector<EncoderCheckpoint> checkpoints; // [checkpoints]
    // [used_trivial_base] K⁰ is the input itself (one level, exact at J = 0), and
    // [fallback_reason] why: no tiling, or a small input whose tolerance even a refined K⁰
    // could not meet. Only inputs of at most a few hundred faces, or coarser than their tiles.
    bool trivialBase = false;
    std::string fallbackReason;
    // [creases] with creaseAngleDegrees: whether base edges run along every crease, and why not.
    bool creasesAligned = false;
    std::string creaseFallbackReason;
    // [error_per_level] exact L∞ of M^j, j = 0..J, each as the level choice tried it (fitted
    // where that level was fitted, so the entries below J are not those of the file's prefixes)
    std::vector<double> errorPerLevel;
    int knotFittingRounds = 0; // [knot_fitting_rounds] fitting rounds kept in M^J (fitKnots)
    // [refinement] K⁰ refined where the error is (Remesher.h): rounds, and base faces before.
    std::uint32_t refinementRounds = 0;
    std::uint32_t tiledBaseFaces = 0;
    bool refinementTargetRaised = false; // [refinement.target_level_raised] Remesher.h
    // [seconds] per stage: "clean", "remesh_*", "analysis", "compression", ..., "total"
    std::map<std::string, double> seconds;
};

struct EncoderResult {
    EncoderStatus status = EncoderStatus::Ok;
    std::string message;             // "" when ok
    std::vector<std::uint8_t> bytes; // the .mrm file; empty unless ok
    EncoderStats stats;              // filled when ok
    bool ok() const { return status == EncoderStatus::Ok; }
};

// positions: 3·vertexCount coordinates (x, y, z per vertex); indices: 3·triangleCount vertex
// numbers, counter-clockwise seen from outside. Unreferenced vertices are dropped.
EncoderResult encode(const double* positions, std::size_t vertexCount, const std::uint32_t* indices,
                     std::size_t triangleCount, const EncoderOptions& options = {});
// The same from float positions (converted to double first, exactly).
EncoderResult encode(const float* positions, std::size_t vertexCount, const std::uint32_t* indices,
                     std::size_t triangleCount, const EncoderOptions& options = {});

} // namespace mrmesh

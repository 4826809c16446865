// The whole encoder as one call: remesh (Eck et al. §3-7), wavelet analysis (App. A.1), L∞
// compression with rounding counted (A.2), progressive checkpoints, and the .mrm bytes.
#pragma once

#include "codec/encode/compress/LinfCompression.h"
#include "codec/encode/compress/ProgressiveStream.h"
#include "codec/encode/remesh/Remesher.h"
#include "format/MrmFile.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mrmesh {

struct EncodeOptions {
    RemeshOptions remesh;               // epsilon1 (absolute) must be set
    LinfCompressionOptions compression; // epsilon2 (absolute) must be set
    ProgressiveOptions progressive;     // wavelet family, segments
    // compression.quantizationShare is replaced by each of these in turn, and the smallest
    // file kept: all of them meet ε1 and ε2, and which step pays best depends on the mesh.
    std::vector<double> quantizationShares = {0.125, 0.25, 0.5, 1.0};
    std::string name; // stored in the ancillary `name` chunk
};

struct EncodeResult {
    RemeshResult remesh;
    LinfCompression compression;
    format::MrmFile file; // as written: checkpoint offsets filled in
    std::vector<std::uint8_t> bytes;
    double quantizationShare = 0;          // the one of EncodeOptions::quantizationShares that was kept
    std::map<std::string, double> seconds; // per stage, plus "total"
};

// `cleaned` as mesh/Clean.h leaves it. Throws Error(Mesh) when ε1 cannot be met or the
// stream cannot be written.
EncodeResult encodeMesh(const TriangleMesh& cleaned, const EncodeOptions& options,
                        const std::function<void(const std::string&)>& onStage = {});

} // namespace mrmesh

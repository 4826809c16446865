// Stage order and timing of the encoder; each stage lives in its own file.
#include "codec/encode/EncodeMesh.h"

#include "codec/encode/compress/CodedBaseOrder.h"
#include "codec/encode/compress/WaveletAnalysis.h"
#include "format/MrmWriter.h"
#include "mesh/Error.h"

#include <chrono>

namespace mrmesh {

EncodeResult encodeMesh(const TriangleMesh& cleaned, const EncodeOptions& options,
                        const std::function<void(const std::string&)>& onStage) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto stage = [&](const std::string& name) {
        if (onStage) onStage(name);
    };
    auto seconds = [](Clock::time_point from) {
        return std::chrono::duration<double>(Clock::now() - from).count();
    };

    EncodeResult r;
    r.remesh = remeshMesh(cleaned, options.remesh, onStage);
    r.seconds["remesh"] = r.remesh.seconds.at("total");

    std::vector<decode::Vec3d> remeshPositions;
    remeshPositions.reserve(r.remesh.remesh.mesh.positions.size());
    for (const Vec3& p : r.remesh.remesh.mesh.positions) remeshPositions.push_back({p.x, p.y, p.z});
    // The file's numbering from here on (r.remesh keeps the remesher's): K⁰ in the order its
    // traversal code meets it, every level and M^J's vertices with it.
    RenumberedRemesh coded =
        renumberToCodedBaseOrder(r.remesh.remesh.connectivity.hierarchy, remeshPositions);
    remeshPositions = {};
    const decode::SubdivisionHierarchy& h = coded.hierarchy;
    std::vector<decode::Vec3d>& positions = coded.positions;

    stage("wavelet analysis");
    auto t = Clock::now();
    const format::Wavelet wavelet = options.progressive.wavelet;
    WaveletDecomposition d = analyzeWavelets(h, wavelet, positions);
    r.seconds["analysis"] = seconds(t);

    // The quantization step is a rate-distortion choice: a coarser step leaves less of ε2 for
    // dropping coefficients but costs fewer bits for every one kept. Every candidate meets the
    // same bounds (each file's are measured on its own decode), so the smallest file is kept.
    const BoundingBox box = surfaceBoundingBox(cleaned);
    const std::array<double, 3> boxMin{box.min.x, box.min.y, box.min.z},
        boxMax{box.max.x, box.max.y, box.max.z};
    StreamDescription description;
    description.boxMin = boxMin;
    description.boxMax = boxMax;
    description.epsilon1 = r.remesh.error.maxError;
    description.epsilon2 = options.compression.epsilon2;
    description.name = options.name;
    if (options.quantizationShares.empty()) throwMeshError("no quantization share to try");
    r.seconds["compression"] = r.seconds["checkpoints"] = r.seconds["entropy_coding"] = 0;
    for (double share : options.quantizationShares) {
        stage("L-infinity compression");
        t = Clock::now();
        LinfCompressionOptions compression = options.compression;
        compression.quantizationShare = share;
        LinfCompression candidate = compressLinf(h, wavelet, positions, d, boxMin, compression);
        r.seconds["compression"] += seconds(t);
        if (!r.bytes.empty() && candidate.step == r.compression.step) continue; // the same file again

        stage("checkpoints");
        t = Clock::now();
        format::MrmFile file =
            buildProgressiveFile(h, positions, candidate, description, options.progressive);
        r.seconds["checkpoints"] += seconds(t);

        stage("writing the stream");
        t = Clock::now();
        std::vector<std::uint8_t> bytes;
        if (format::Status s = format::writeMrm(file, bytes); !s.ok())
            throwMeshError("cannot write the .mrm stream: " + s.message);
        r.seconds["entropy_coding"] += seconds(t);
        if (r.bytes.empty() || bytes.size() < r.bytes.size()) {
            r.compression = std::move(candidate);
            r.file = std::move(file);
            r.bytes = std::move(bytes);
            r.quantizationShare = share;
        }
    }
    r.seconds["entropy_coding"] = seconds(t);
    r.seconds["total"] = seconds(start);
    return r;
}

} // namespace mrmesh

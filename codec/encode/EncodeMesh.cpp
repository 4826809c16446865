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

    stage("L-infinity compression");
    t = Clock::now();
    const BoundingBox box = surfaceBoundingBox(cleaned);
    const std::array<double, 3> boxMin{box.min.x, box.min.y, box.min.z},
        boxMax{box.max.x, box.max.y, box.max.z};
    r.compression = compressLinf(h, wavelet, positions, d, boxMin, options.compression);
    r.seconds["compression"] = seconds(t);

    stage("checkpoints");
    t = Clock::now();
    StreamDescription description;
    description.boxMin = boxMin;
    description.boxMax = boxMax;
    description.epsilon1 = r.remesh.error.maxError;
    description.epsilon2 = options.compression.epsilon2;
    description.name = options.name;
    r.file = buildProgressiveFile(h, positions, r.compression, description, options.progressive);
    r.seconds["checkpoints"] = seconds(t);

    stage("writing the stream");
    t = Clock::now();
    if (format::Status s = format::writeMrm(r.file, r.bytes); !s.ok())
        throwMeshError("cannot write the .mrm stream: " + s.message);
    r.seconds["entropy_coding"] = seconds(t);
    r.seconds["total"] = seconds(start);
    return r;
}

} // namespace mrmesh

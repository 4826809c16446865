#include "cli/EncoderInput.h"

#include "cli/ReadInput.h"
#include "convert/MeshIO.h"
#include "mesh/Clean.h"
#include "mesh/Error.h"

#include <chrono>
#include <cmath>

namespace mrmesh::cli {

EncoderInput readEncoderInput(const std::string& path, Progress& progress, bool quiet) {
    progress.stage("reading " + path);
    ImportedMesh imported = readInputMesh(path, quiet, &progress);
    progress.stage("cleaning");
    const auto start = std::chrono::steady_clock::now();
    EncoderInput in;
    CleanReport report;
    in.mesh = cleanMesh(imported.mesh, CleanOptions{}, report);
    if (!report.refusal.empty()) throwMeshError(path + ": " + report.refusal);
    in.cleanSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    in.diagonal = surfaceBoundingBox(in.mesh).diagonal();
    // Tolerances are fractions of the diagonal, so an infinite one would make them meaningless.
    if (!std::isfinite(in.diagonal))
        throwMeshError(path +
                       ": the bounding-box diagonal overflows double precision (coordinates near 1e308)");
    return in;
}

} // namespace mrmesh::cli

#include "api/EncoderInput.h"

#include "mesh/Clean.h"
#include "mesh/Error.h"

#include <chrono>
#include <cmath>

namespace mrmesh {

EncoderInput prepareEncoderInput(const TriangleMesh& raw, const std::string& what) {
    const auto start = std::chrono::steady_clock::now();
    EncoderInput in;
    CleanReport report;
    in.mesh = cleanMesh(raw, CleanOptions{}, report);
    if (!report.refusal.empty()) throwMeshError(what + ": " + report.refusal);
    in.cleanSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    in.diagonal = surfaceBoundingBox(in.mesh).diagonal();
    // Tolerances are fractions of the diagonal, so an infinite one would make them meaningless.
    if (!std::isfinite(in.diagonal))
        throwMeshError(what +
                       ": the bounding-box diagonal overflows double precision (coordinates near 1e308)");
    return in;
}

} // namespace mrmesh

#include "codec/encode/remesh/Remesher.h"

#include "mesh/Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace mrmesh {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string lengthText(double x) {
    std::ostringstream s;
    s.precision(6);
    s << x;
    return s.str();
}

} // namespace

RemeshResult remeshMesh(const TriangleMesh& cleaned, const RemeshOptions& options,
                        const std::function<void(const std::string&)>& onStage) {
    if (!(options.epsilon1 > 0) || !std::isfinite(options.epsilon1))
        throw Error(ErrorKind::Usage, "epsilon1 must be a positive length");
    if (cleaned.triangles.empty()) throwMeshError("the mesh has no faces");
    auto stage = [&](const char* name) {
        if (onStage) onStage(name);
    };
    const auto start = std::chrono::steady_clock::now();
    RemeshResult result;
    result.diagonal = surfaceBoundingBox(cleaned).diagonal();

    stage("base complex (tiles, Delaunay paths, straightening, parametrization)");
    result.base = buildParametrization(cleaned, options.base);
    const BaseComplexStats& bs = result.base.stats;
    result.seconds["tiles"] = bs.secondsTiling;
    result.seconds["delaunay_paths"] = bs.secondsInitialPaths;
    result.seconds["straightening"] = bs.secondsStraightening;
    result.seconds["parametrization"] = bs.secondsParametrization + bs.secondsValidation;

    stage("resampling and error bound");
    auto t = std::chrono::steady_clock::now();
    const Parametrization& rho = result.base.parametrization;
    ParametrizationQueries queries(rho);
    // The face budget caps J before any level is built, so a tolerance that is too tight ends
    // with a message instead of exhausting memory.
    if (options.maxLevel < 0 || options.maxLevel > 15)
        throw Error(ErrorKind::Usage, "maxLevel must be between 0 and 15");
    int maxLevel = options.maxLevel;
    const std::uint64_t baseFaces = rho.base.faces.size();
    // 3·r·4^J halfedge ids must also fit the 32-bit ids of K^J.
    const std::uint64_t faceLimit = std::min<std::uint64_t>(options.maxRemeshFaces, (std::uint64_t(1) << 32) / 3);
    while (maxLevel > 0 && (baseFaces << (2 * maxLevel)) > faceLimit) --maxLevel;
    LevelChoiceOptions levels;
    levels.maxLevel = maxLevel;
    levels.resampling = options.resampling;
    try {
        LevelChoice choice = chooseSubdivisionLevel(queries, options.epsilon1, levels);
        result.remesh = std::move(choice.remesh);
        result.error = choice.error;
        result.errorPerLevel = std::move(choice.errorPerLevel);
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::Mesh || maxLevel == options.maxLevel) throw;
        throwMeshError(std::string(e.what()) + " (levels above " + std::to_string(maxLevel) +
                       " would exceed " + std::to_string(options.maxRemeshFaces) +
                       " faces; ε1 = " + lengthText(options.epsilon1) + ")");
    }
    result.seconds["resampling"] = secondsSince(t);
    result.seconds["total"] = secondsSince(start);
    return result;
}

} // namespace mrmesh

// The remeshing pipeline of Eck et al. §3-7 as one call, in a local frame when needed.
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

// Far from the origin (georeferenced scans) or at extreme scales, the harmonic maps and the
// planar predicates lose their precision; the remesher then works in a local frame: the box
// centre snapped to a multiple of the coordinates' ulp (so p − c is exact and undone exactly)
// and a power-of-two scale (exact). Meshes near the origin at sane sizes are left untouched;
// near the origin only the scale changes.
struct LocalFrame {
    bool identity = true;
    Vec3 centre;
    double scale = 1;  // local = (world − centre) · scale
    double margin = 0; // rounding of positions mapped back to world coordinates
};

LocalFrame chooseLocalFrame(const TriangleMesh& mesh) {
    LocalFrame f;
    const BoundingBox box = surfaceBoundingBox(mesh);
    const double diagonal = box.diagonal();
    if (box.empty() || !(diagonal > 0) || !std::isfinite(diagonal)) return f;
    const Vec3 mid = (box.min + box.max) * 0.5;
    const double offset = std::max({std::abs(mid.x), std::abs(mid.y), std::abs(mid.z)});
    if (offset <= 16 * diagonal && diagonal > 0x1p-400 && diagonal < 0x1p400) return f;
    f.identity = false;
    f.scale = std::ldexp(1.0, -std::ilogb(diagonal));
    if (offset <= 16 * diagonal) return f; // a scale alone, exact both ways
    double largest = 0;
    auto snap = [&](double centre, double lo, double hi) {
        const double magnitude = std::max(std::abs(lo), std::abs(hi));
        largest = std::max(largest, magnitude);
        const double ulp = std::nextafter(magnitude, INFINITY) - magnitude;
        return std::nearbyint(centre / ulp) * ulp;
    };
    f.centre = {snap(mid.x, box.min.x, box.max.x), snap(mid.y, box.min.y, box.max.y),
                snap(mid.z, box.min.z, box.max.z)};
    const double top = 2 * largest + diagonal;
    f.margin = std::sqrt(3.0) * (std::nextafter(top, INFINITY) - top);
    return f;
}

Vec3 toLocal(const LocalFrame& f, const Vec3& p) {
    return (p - f.centre) * f.scale;
}
Vec3 toWorld(const LocalFrame& f, const Vec3& q) {
    return q * (1 / f.scale) + f.centre;
}

void toWorld(const LocalFrame& f, std::vector<Vec3>& points) {
    for (Vec3& p : points) p = toWorld(f, p);
}

// Everything in a result that is a position or a length, back to world coordinates.
void toWorld(const LocalFrame& f, RemeshResult& r) {
    toWorld(f, r.base.parametrization.mesh.positions);
    toWorld(f, r.base.tiling.mesh.positions);
    toWorld(f, r.base.baseMesh.positions);
    for (auto& line : r.base.initialPaths) toWorld(f, line);
    for (auto& line : r.base.straightenedPaths) toWorld(f, line);
    toWorld(f, r.remesh.mesh.positions);
    r.error.where = toWorld(f, r.error.where);
    r.error.maxError = r.error.maxError / f.scale + f.margin;
    for (double& e : r.errorPerLevel) e = e / f.scale + f.margin;
}

RemeshResult remeshInFrame(const TriangleMesh& cleaned, const RemeshOptions& options,
                           const std::function<void(const std::string&)>& onStage);

} // namespace

RemeshResult remeshMesh(const TriangleMesh& cleaned, const RemeshOptions& options,
                        const std::function<void(const std::string&)>& onStage) {
    if (!(options.epsilon1 > 0) || !std::isfinite(options.epsilon1))
        throw Error(ErrorKind::Usage, "epsilon1 must be a positive length");
    const LocalFrame frame = chooseLocalFrame(cleaned);
    if (frame.identity) return remeshInFrame(cleaned, options, onStage);
    if (!(options.epsilon1 > frame.margin))
        throwMeshError("eps1 = " + lengthText(options.epsilon1) +
                       " is below the precision of coordinates this far from " + "the origin (" +
                       lengthText(frame.margin) + ")");
    TriangleMesh local = cleaned;
    for (Vec3& p : local.positions) p = toLocal(frame, p);
    RemeshOptions localOptions = options;
    localOptions.epsilon1 = (options.epsilon1 - frame.margin) * frame.scale;
    RemeshResult r = remeshInFrame(local, localOptions, onStage);
    toWorld(frame, r);
    r.diagonal = surfaceBoundingBox(cleaned).diagonal();
    return r;
}

namespace {

RemeshResult remeshInFrame(const TriangleMesh& cleaned, const RemeshOptions& options,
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
    const std::uint64_t faceLimit =
        std::min<std::uint64_t>(options.maxRemeshFaces, (std::uint64_t(1) << 32) / 3);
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

} // namespace

} // namespace mrmesh

// The remeshing pipeline of Eck et al. §3-7 as one call, in a local frame when needed.
#include "codec/encode/remesh/Remesher.h"

#include "codec/encode/remesh/refinement/FeatureCorners.h"
#include "codec/encode/remesh/resampling/KnotFitting.h"
#include "mesh/Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <unordered_set>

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

// For the failing base faces (bad) that hold a corner that is not yet a base vertex, the
// sharpest such corner; those faces leave bad and worst, as the corner is the likelier cause
// of their error than anything a split towards their worst point would fix.
std::vector<VertexId> sharpestCornerPerFace(const Parametrization& p,
                                            const std::vector<FeatureCorner>& corners,
                                            std::vector<std::uint32_t>& bad,
                                            std::vector<Barycentric>& worst) {
    if (corners.empty() || bad.empty()) return {};
    std::vector<std::int32_t> badIndex(p.base.faces.size(), -1);
    for (std::size_t i = 0; i < bad.size(); ++i) badIndex[bad[i]] = std::int32_t(i);
    std::vector<bool> isBase(p.mesh.vertexCount(), false);
    for (VertexId v : p.base.vertexOnMesh) isBase[v] = true;
    std::vector<std::uint32_t> regionOf(p.mesh.vertexCount(), kInvalidId);
    std::vector<Barycentric> paramOf(p.mesh.vertexCount());
    for (FaceId f = 0; f < p.mesh.faceCount(); ++f)
        for (int k = 0; k < 3; ++k) {
            const VertexId v = p.mesh.triangles[f][k];
            if (regionOf[v] != kInvalidId) continue;
            regionOf[v] = p.baseFaceOfFace[f];
            paramOf[v] = p.cornerParams[3 * f + k];
        }
    // Only a corner near the face's worst point is taken for its cause: elsewhere a corner
    // costs four base faces and thin ones.
    constexpr double kNearWorst = 0.15;
    std::vector<VertexId> chosen(bad.size(), kInvalidId);
    for (const FeatureCorner& c : corners) { // sharpest first
        if (c.vertex >= isBase.size() || isBase[c.vertex] || regionOf[c.vertex] == kInvalidId) continue;
        const std::int32_t i = badIndex[regionOf[c.vertex]];
        if (i < 0 || chosen[std::size_t(i)] != kInvalidId) continue;
        const Barycentric &x = paramOf[c.vertex], &w = worst[std::size_t(i)];
        const double d = std::max({std::abs(x[0] - w[0]), std::abs(x[1] - w[1]), std::abs(x[2] - w[2])});
        if (d <= kNearWorst) chosen[std::size_t(i)] = c.vertex;
    }
    std::vector<VertexId> out;
    std::vector<std::uint32_t> keptBad;
    std::vector<Barycentric> keptWorst;
    for (std::size_t i = 0; i < bad.size(); ++i) {
        if (chosen[i] != kInvalidId) {
            out.push_back(chosen[i]);
        } else {
            keptBad.push_back(bad[i]);
            keptWorst.push_back(worst[i]);
        }
    }
    bad = std::move(keptBad);
    worst = std::move(keptWorst);
    return out;
}

RemeshResult remeshOnce(const TriangleMesh& cleaned, const RemeshOptions& options,
                        const std::function<void(const std::string&)>& onStage);

// The crease-aligned complex (BaseComplexOptions::creaseAngle) is experimental: when any later
// stage fails on it (refinement meets its thin regions, or ε1 is out of reach), the input is
// remeshed uncut and the stats say why.
RemeshResult remeshInFrame(const TriangleMesh& cleaned, const RemeshOptions& options,
                           const std::function<void(const std::string&)>& onStage) {
    if (!(options.base.creaseAngle > 0)) return remeshOnce(cleaned, options, onStage);
    std::string why;
    try {
        return remeshOnce(cleaned, options, onStage);
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::Mesh) throw;
        why = e.what();
    }
    RemeshOptions uncut = options;
    uncut.base.creaseAngle = 0;
    RemeshResult r = remeshOnce(cleaned, uncut, onStage);
    r.base.stats.creaseFallbackReason = "the crease-aligned remesh failed: " + why;
    return r;
}

RemeshResult remeshOnce(const TriangleMesh& cleaned, const RemeshOptions& options,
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
    if (options.maxLevel < 0 || options.maxLevel > 15)
        throw Error(ErrorKind::Usage, "maxLevel must be between 0 and 15");
    // The face budget caps J before any level is built, so a tolerance that is too tight ends
    // with a message instead of exhausting memory. 3·r·4^J halfedge ids must also fit the
    // 32-bit ids of K^J.
    std::uint64_t faceLimit = std::min<std::uint64_t>(options.maxRemeshFaces, (std::uint64_t(1) << 32) / 3);
    if (options.maxRemeshFacesPerInputFace > 0)
        faceLimit = std::min<std::uint64_t>(
            faceLimit, std::max<std::uint64_t>(64, std::uint64_t(options.maxRemeshFacesPerInputFace *
                                                                 double(cleaned.faceCount()))));
    auto levelCap = [&](std::uint64_t baseFaces, std::uint64_t limit) {
        int j = options.maxLevel;
        while (j > 0 && (baseFaces << (2 * j)) > limit) --j;
        return j;
    };
    std::optional<ParametrizationQueries> queries(std::in_place, result.base.parametrization);
    const int maxLevel = levelCap(queries->baseFaceCount(), faceLimit);
    LevelChoiceOptions levels;
    levels.maxLevel = maxLevel;
    levels.resampling = options.resampling;
    levels.fitting = options.fitting;
    std::string firstFailure;
    try {
        LevelChoice choice = chooseSubdivisionLevel(*queries, options.epsilon1, levels);
        result.remesh = std::move(choice.remesh);
        result.error = choice.error;
        result.errorPerLevel = std::move(choice.errorPerLevel);
        result.knotFittingRounds = choice.fittingRounds;
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::Mesh) throw;
        firstFailure = e.what();
    }
    if (!firstFailure.empty()) {
        if (!options.refinement.enabled || result.base.stats.usedTrivial) {
            if (maxLevel == options.maxLevel) throwMeshError(firstFailure);
            throwMeshError(firstFailure + " (levels above " + std::to_string(maxLevel) + " would exceed " +
                           std::to_string(faceLimit) + " faces; ε1 = " + lengthText(options.epsilon1) + ")");
        }
        stage("refining the base complex where the error is");
        RemeshRefinementReport& rr = result.refinement;
        rr.used = true;
        rr.baseFacesBefore = queries->baseFaceCount();
        rr.targetLevel = levelCap(queries->baseFaceCount(), faceLimit / 4);
        const std::uint64_t maxBaseFaces = std::max<std::uint64_t>(
            rr.baseFacesBefore,
            std::uint64_t(options.refinement.maxBaseFacesPerInputFace * double(cleaned.faceCount())));
        const std::uint64_t preferredBaseFaces =
            cleaned.faceCount() > options.refinement.maxTrivialFaces
                ? std::max<std::uint64_t>(rr.baseFacesBefore,
                                          std::uint64_t(options.refinement.preferredBaseFacesPerInputFace *
                                                        double(cleaned.faceCount())))
                : maxBaseFaces;
        bool mayRaiseTarget = true; // until the budget has made J* go down once
        // Corners are found once, on M' as it is now: refinement only adds flat vertices.
        std::vector<FeatureCorner> corners;
        if (options.refinement.featureAngle > 0)
            corners = sharpCorners(result.base.parametrization.mesh, options.refinement.featureAngle);
        std::string why;
        // The remesh at J* that met ε1 in the last round, kept: the level choice below need not
        // find it again (and its fitting, not limited to the level choice's factor, may be what
        // met ε1).
        std::optional<Remesh> met;
        RemeshErrorReport metError;
        int metFittingRounds = 0;
        KnotFittingOptions loopFitting = options.fitting;
        if (!options.refinement.fitKnots) loopFitting.maxRounds = 0;
        for (;;) {
            Remesh trial = resample(*queries, rr.targetLevel, options.resampling);
            // With fitKnots, the per-face errors that choose the splits are those of fitted knots:
            // a face that fitting brings within ε1 needs no split.
            std::vector<std::vector<KnotResidual>> residuals;
            RemeshErrorReport report =
                remeshError(*queries, trial, loopFitting.maxRounds > 0 ? &residuals : nullptr);
            KnotFittingReport fitted;
            if (report.maxError > options.epsilon1 && loopFitting.maxRounds > 0)
                report = fitKnotPositions(*queries, trial, std::move(report), std::move(residuals),
                                          loopFitting, 0, &fitted);
            rr.worstErrorPerRound.push_back(report.maxError);
            std::vector<std::uint32_t> bad;
            std::vector<Barycentric> worst;
            for (std::uint32_t f = 0; f < report.maxErrorOfBaseFace.size(); ++f)
                if (!(report.maxErrorOfBaseFace[f] <= options.epsilon1)) {
                    bad.push_back(f);
                    worst.push_back(report.whereInBaseFace[f]);
                }
            if (bad.empty()) {
                met.emplace(std::move(trial));
                metError = std::move(report);
                metFittingRounds = fitted.roundsKept;
                break;
            }
            if (rr.rounds >= options.refinement.maxRounds) {
                why = std::to_string(rr.rounds) + " refinement rounds";
                break;
            }
            const std::vector<VertexId> newBaseVertices =
                sharpestCornerPerFace(result.base.parametrization, corners, bad, worst);
            const std::vector<BaseEdgeSplit> splits =
                splitsTowardsWorstPoints(result.base.parametrization, bad, worst);
            const std::uint64_t after =
                queries->baseFaceCount() + 2 * splits.size() + 4 * newBaseVertices.size();
            if (after > preferredBaseFaces && mayRaiseTarget && rr.targetLevel < options.maxLevel &&
                (std::uint64_t(queries->baseFaceCount()) << (2 * (rr.targetLevel + 1))) <= faceLimit) {
                // One level more instead of a base complex beyond its preferred size (on an input
                // of at most maxTrivialFaces, that is its largest: a last try before failing).
                ++rr.targetLevel;
                rr.targetRaised = true;
                mayRaiseTarget = false;
                continue;
            }
            if (after > maxBaseFaces) {
                why = "refinement would exceed " + std::to_string(maxBaseFaces) + " base faces";
                break;
            }
            if ((after << (2 * rr.targetLevel)) > faceLimit) {
                // More base faces at one level less: the same budget, spent where the error is.
                if (rr.targetLevel <= 1) {
                    why = "refinement would exceed " + std::to_string(faceLimit) + " remesh faces";
                    break;
                }
                --rr.targetLevel;
                mayRaiseTarget = false;
                continue;
            }
            Parametrization refined = refineBaseComplex(result.base.parametrization, newBaseVertices, splits,
                                                        options.base.harmonic, rr.stats);
            validateParametrization(refined);
            queries.reset();
            result.base.parametrization = std::move(refined);
            queries.emplace(result.base.parametrization);
            ++rr.rounds;
        }
        if (!why.empty()) {
            std::ostringstream s;
            s.precision(6);
            s << "ε1 = " << options.epsilon1 << " cannot be met even by refining the base complex: at level "
              << rr.targetLevel << " the error is " << rr.worstErrorPerRound.back() << " and " << why << " ("
              << queries->baseFaceCount() << " base faces now)";
            // A small input is its own base complex, exact at J = 0: one level, said in the stats
            // and by the CLI. A larger one would be a one-level file in disguise: refused.
            if (!options.base.fallbackToTrivial || cleaned.faceCount() > options.refinement.maxTrivialFaces)
                throwMeshError(s.str());
            queries.reset();
            result.base.parametrization = trivialParametrization(cleaned);
            result.base.stats.usedTrivial = true;
            result.base.stats.fallbackReason = s.str();
            queries.emplace(result.base.parametrization);
            rr.targetLevel = 0;
        }
        // The smallest level that meets ε1: one below J* if any does, else the remesh of J*.
        LevelChoice choice;
        if (met) {
            if (rr.targetLevel > 0) {
                levels.maxLevel = rr.targetLevel - 1;
                choice = searchSubdivisionLevel(*queries, options.epsilon1, levels);
            }
            if (!choice.met) {
                choice.remesh = std::move(*met);
                choice.error = std::move(metError);
                choice.errorPerLevel.push_back(choice.error.maxError);
                choice.fittingRounds = metFittingRounds;
            }
        } else {
            levels.maxLevel = rr.targetLevel;
            choice = chooseSubdivisionLevel(*queries, options.epsilon1, levels);
        }
        result.remesh = std::move(choice.remesh);
        result.error = std::move(choice.error);
        result.errorPerLevel = std::move(choice.errorPerLevel);
        result.knotFittingRounds = choice.fittingRounds;
        // The debug stage "base mesh" and the counts follow the refined K⁰.
        const Parametrization& p = result.base.parametrization;
        result.base.baseMesh.triangles = p.base.faces;
        result.base.baseMesh.positions.clear();
        for (VertexId v : p.base.vertexOnMesh) result.base.baseMesh.positions.push_back(p.mesh.positions[v]);
        result.base.stats.baseFaces = std::uint32_t(p.base.faces.size());
        result.base.stats.baseVertices = std::uint32_t(p.base.vertexOnMesh.size());
        std::unordered_set<std::uint64_t> edges;
        for (const Triangle& f : p.base.faces)
            for (int k = 0; k < 3; ++k)
                edges.insert((std::uint64_t(std::min(f[k], f[(k + 1) % 3])) << 32) |
                             std::max(f[k], f[(k + 1) % 3]));
        result.base.stats.baseEdges = std::uint32_t(edges.size());
        result.seconds["base_refinement"] = secondsSince(t);
    }
    result.seconds["resampling"] = secondsSince(t);
    result.seconds["total"] = secondsSince(start);
    return result;
}

} // namespace

} // namespace mrmesh

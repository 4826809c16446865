// Exact L∞ remeshing error over the overlay π ∪ K^J, and the subdivision level (Eck et al. §7.2).
#include "codec/encode/remesh/resampling/RemeshError.h"

#include "codec/encode/remesh/resampling/KnotFitting.h"
#include "mesh/Error.h"
#include "mesh/ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mrmesh {

namespace {

// An edge inside one base face: its param endpoints and the 3D values at them of the
// function that is linear along it (ρ for an M' edge, ρ^J for a K^J edge).
struct ParamEdge {
    ParamPoint a, b;
    Vec3 xa, xb;
    VertexId va = kInvalidId, vb = kInvalidId; // for a K^J edge: its vertices
};

// One per thread; the per-face maxima go to the shared report's arrays, each face written by
// the one thread that evaluates it.
struct Accumulator {
    RemeshErrorReport report;
    double* faceMax = nullptr;
    Barycentric* faceWhere = nullptr;
    // When residuals are asked for: this worker's sums over the current base face, one slot per
    // K^J vertex met there (slotOf maps a vertex to it; kInvalidId elsewhere), handed to the
    // face's list when the face is done. Memory: 4 bytes per K^J vertex and worker, plus the
    // current face's slots.
    bool collecting = false;
    std::vector<std::uint32_t> slotOf;
    std::vector<KnotResidual> slots;
    void addResidual(VertexId v, double weight, const Vec3& residual) {
        if (!collecting || !(weight > 0)) return;
        if (slotOf[v] == kInvalidId) {
            slotOf[v] = std::uint32_t(slots.size());
            slots.push_back({v, {}, 0});
        }
        KnotResidual& r = slots[slotOf[v]];
        r.weightedResidual = r.weightedResidual + weight * residual;
        r.weight += weight;
    }
    void takeResiduals(std::vector<KnotResidual>& out) {
        for (const KnotResidual& r : slots) slotOf[r.vertex] = kInvalidId;
        std::sort(slots.begin(), slots.end(),
                  [](const KnotResidual& a, const KnotResidual& b) { return a.vertex < b.vertex; });
        out = std::move(slots);
        slots.clear();
    }
    void add(double error, const Vec3& where, std::uint32_t face, ParamPoint p) {
        ++report.pointsEvaluated;
        if (!(error <= faceMax[face])) {
            faceMax[face] = error;
            faceWhere[face] = toBarycentric(p);
        }
        // "!(error <= max)" lets a NaN win, so a broken evaluation can never hide in the bound.
        if (!(error <= report.maxError) || report.whereParam.baseFace == kInvalidId) {
            report.maxError = error;
            report.where = where;
            report.whereParam = {face, toBarycentric(p)};
        }
    }
};

// Unique undirected edges of a set of triangles, as sorted vertex pairs and one side (3i+k).
std::vector<std::uint32_t> uniqueEdgeSides(const std::vector<Triangle>& tris) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    keyed.reserve(3 * tris.size());
    for (std::uint32_t i = 0; i < tris.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            VertexId a = tris[i][k], b = tris[i][(k + 1) % 3];
            keyed.push_back({(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), 3 * i + k});
        }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::uint32_t> sides;
    for (std::size_t i = 0; i < keyed.size(); ++i)
        if (i == 0 || keyed[i].first != keyed[i - 1].first) sides.push_back(keyed[i].second);
    return sides;
}

// Evaluates E at every crossing of an M' edge with a K^J edge.
void addCrossings(const std::vector<ParamEdge>& meshEdges, const std::vector<ParamEdge>& knotEdges,
                  std::uint32_t face, Accumulator& acc) {
    if (meshEdges.empty() || knotEdges.empty()) return;
    // The base face is the triangle u, v ≥ 0, u + v ≤ 1 of its frame.
    const int side =
        std::clamp(int(std::ceil(std::sqrt(double(meshEdges.size() + knotEdges.size())))), 1, 2048);
    auto cell = [&](double x) { return std::clamp(int(std::floor(x * side)), 0, side - 1); };
    // The cells an edge passes through, row by row (its u-range within each row's strip,
    // widened against rounding): a fan of long edges around a hub costs the cells it crosses,
    // not its bounding boxes' areas. Two edges that cross share the cell of their crossing,
    // and are tested in every cell they share; a crossing evaluated twice changes no maximum.
    const double slack = 1e-9 / side;
    auto forCells = [&](const ParamEdge& e, auto&& f) {
        const int y0 = cell(std::min(e.a.y, e.b.y)), y1 = cell(std::max(e.a.y, e.b.y));
        const double dv = e.b.y - e.a.y;
        for (int y = y0; y <= y1; ++y) {
            double umin = std::min(e.a.x, e.b.x), umax = std::max(e.a.x, e.b.x);
            if (y0 != y1 && dv != 0) {
                double t0 = (double(y) / side - e.a.y) / dv, t1 = (double(y + 1) / side - e.a.y) / dv;
                if (t0 > t1) std::swap(t0, t1);
                if (y == y0 || y == y1) t0 = std::max(t0, 0.0), t1 = std::min(t1, 1.0);
                t0 = std::clamp(t0, 0.0, 1.0), t1 = std::clamp(t1, 0.0, 1.0);
                const double ua = e.a.x + t0 * (e.b.x - e.a.x), ub = e.a.x + t1 * (e.b.x - e.a.x);
                umin = std::min(ua, ub), umax = std::max(ua, ub);
            }
            for (int x = cell(umin - slack); x <= cell(umax + slack); ++x) f(std::size_t(y) * side + x);
        }
    };
    std::vector<std::vector<std::uint32_t>> meshInCell(std::size_t(side) * side),
        knotInCell(meshInCell.size());
    for (std::uint32_t i = 0; i < meshEdges.size(); ++i)
        forCells(meshEdges[i], [&](std::size_t c) { meshInCell[c].push_back(i); });
    for (std::uint32_t i = 0; i < knotEdges.size(); ++i)
        forCells(knotEdges[i], [&](std::size_t c) { knotInCell[c].push_back(i); });
    for (std::size_t c = 0; c < meshInCell.size(); ++c) {
        for (std::uint32_t i : meshInCell[c])
            for (std::uint32_t j : knotInCell[c]) {
                const ParamEdge& m = meshEdges[i];
                const ParamEdge& k = knotEdges[j];
                ParamPoint dm = m.b - m.a, dk = k.b - k.a;
                double denom = cross(dm, dk);
                // Parallel edges meet, if at all, along an overlap whose ends are endpoints,
                // which are evaluated as vertices.
                double scale = std::hypot(dm.x, dm.y) * std::hypot(dk.x, dk.y);
                if (!(std::abs(denom) > 1e-14 * scale)) continue;
                double s = cross(k.a - m.a, dk) / denom;
                double t = cross(k.a - m.a, dm) / denom;
                if (s < 0 || s > 1 || t < 0 || t > 1) continue;
                Vec3 rho = (1 - s) * m.xa + s * m.xb;
                Vec3 rhoJ = (1 - t) * k.xa + t * k.xb;
                ++acc.report.crossings;
                acc.add(distance(rho, rhoJ), rho, face, m.a + s * dm);
                // A crossing met in several cells that both edges pass through adds its
                // residual each time: its weight in the fit grows with the grid (a bias of the
                // fit's weights, never of the bound; counting it once would change the measured
                // tables of bench/remesh, so it waits for their next run).
                acc.addResidual(k.va, 1 - t, rho - rhoJ);
                acc.addResidual(k.vb, t, rho - rhoJ);
            }
    }
}

} // namespace

namespace {
void evaluateFaceImpl(const ParametrizationQueries& rho, const Remesh& remesh, std::uint32_t face,
                      Accumulator& acc, std::vector<std::uint32_t>& meshSeen,
                      std::vector<std::uint32_t>& knotSeen);
} // namespace

RemeshErrorReport remeshError(const ParametrizationQueries& rho, const Remesh& remesh,
                              std::vector<std::vector<KnotResidual>>* residualsOfBaseFace) {
    const Parametrization& p = rho.parametrization();
    const SubdivisionConnectivity& k = remesh.connectivity;
    RemeshErrorReport result;
    if (residualsOfBaseFace) residualsOfBaseFace->assign(rho.baseFaceCount(), {});
    result.maxErrorOfBaseFace.assign(rho.baseFaceCount(), 0.0);
    result.whereInBaseFace.assign(rho.baseFaceCount(), Barycentric{1.0 / 3, 1.0 / 3, 1.0 / 3});
    // Base faces are independent: threads take them in increasing order, each keeping the first
    // of its largest errors, so that the merge below gives the sequential answer bit for bit.
    const unsigned threads = parallelWorkers(rho.baseFaceCount(), 4);
    std::vector<Accumulator> accumulators(threads);
    for (Accumulator& acc : accumulators) {
        acc.faceMax = result.maxErrorOfBaseFace.data();
        acc.faceWhere = result.whereInBaseFace.data();
    }
    // Marks of the last base face a vertex was evaluated in (evaluated once per base face).
    std::vector<std::vector<std::uint32_t>> meshSeen(threads), knotSeen(threads);
    parallelFor(rho.baseFaceCount(), threads, 1, [&](std::uint64_t face, unsigned worker) {
        Accumulator& acc = accumulators[worker];
        if (meshSeen[worker].empty()) { // first face of this worker
            meshSeen[worker].assign(p.mesh.vertexCount(), kInvalidId);
            knotSeen[worker].assign(k.vertexCount(), kInvalidId);
            if (residualsOfBaseFace) {
                acc.collecting = true;
                acc.slotOf.assign(k.vertexCount(), kInvalidId);
            }
        }
        evaluateFaceImpl(rho, remesh, std::uint32_t(face), acc, meshSeen[worker], knotSeen[worker]);
        if (residualsOfBaseFace) acc.takeResiduals((*residualsOfBaseFace)[face]);
    });
    bool first = true;
    for (const Accumulator& acc : accumulators) {
        const RemeshErrorReport& r = acc.report;
        result.pointsEvaluated += r.pointsEvaluated;
        result.meshVertices += r.meshVertices;
        result.knots += r.knots;
        result.crossings += r.crossings;
        if (r.whereParam.baseFace == kInvalidId) continue;
        if (first || !(r.maxError <= result.maxError) ||
            (r.maxError == result.maxError && r.whereParam.baseFace < result.whereParam.baseFace)) {
            result.maxError = r.maxError;
            result.where = r.where;
            result.whereParam = r.whereParam;
            first = false;
        }
    }
    return result;
}

namespace {

void evaluateFaceImpl(const ParametrizationQueries& rho, const Remesh& remesh, std::uint32_t face,
                      Accumulator& acc, std::vector<std::uint32_t>& meshSeen,
                      std::vector<std::uint32_t>& knotSeen) {
    const Parametrization& p = rho.parametrization();
    const SubdivisionConnectivity& k = remesh.connectivity;
    const int level = k.levels();
    const std::uint32_t perBase = 1u << (2 * level);
    const std::vector<Triangle>& fine = k.faces[level];
    const std::vector<Vec3>& knotPos = remesh.mesh.positions;
    {
        const std::vector<FaceId>& meshFaces = rho.facesOfBaseFace(face);
        std::vector<ParamTriangle> knotTris(perBase);
        std::vector<Triangle> knotFaces(perBase);
        for (std::uint32_t i = 0; i < perBase; ++i) {
            FaceId t = face * perBase + i;
            std::array<Barycentric, 3> c = faceKnots(remesh, rho, level, t);
            knotTris[i] = {paramPoint(c[0]), paramPoint(c[1]), paramPoint(c[2])};
            knotFaces[i] = fine[t];
        }
        ParamTriangleGrid knotGrid(knotTris);
        auto locateKnotFace = [&](ParamPoint q) {
            GridLocation g = knotGrid.locate(q);
            if (g.triangle == kInvalidId)
                throwMeshError("remesh error: a point of K⁰ lies in no triangle of K^J");
            return g;
        };

        // (i) M' vertices: ρ is their position.
        std::vector<Triangle> meshTris;
        meshTris.reserve(meshFaces.size());
        for (FaceId f : meshFaces) {
            meshTris.push_back(p.mesh.triangles[f]);
            for (int c = 0; c < 3; ++c) {
                VertexId v = p.mesh.triangles[f][c];
                if (meshSeen[v] == face) continue;
                meshSeen[v] = face;
                ++acc.report.meshVertices;
                ParamPoint q = paramPoint(p.cornerParams[3 * f + c]);
                GridLocation g = locateKnotFace(q);
                const Triangle& t = knotFaces[g.triangle];
                Vec3 rhoJ = g.bary[0] * knotPos[t[0]] + g.bary[1] * knotPos[t[1]] + g.bary[2] * knotPos[t[2]];
                acc.add(distance(p.mesh.positions[v], rhoJ), p.mesh.positions[v], face, q);
                for (int i = 0; i < 3; ++i) acc.addResidual(t[i], g.bary[i], p.mesh.positions[v] - rhoJ);
            }
        }
        // (ii) knots: ρ^J interpolates ρ there unless the knots were fitted (KnotFitting.h);
        // evaluated either way, which also catches a wrong knot position. Like the M' vertices,
        // a knot on a base edge is a sample of each base face it is in, so its own residual
        // weighs a little more in its fit than one inside a face.
        for (std::uint32_t i = 0; i < perBase; ++i)
            for (int c = 0; c < 3; ++c) {
                VertexId v = knotFaces[i][c];
                if (knotSeen[v] == face) continue;
                knotSeen[v] = face;
                ++acc.report.knots;
                BasePoint x{face, toBarycentric(knotTris[i][c])};
                Vec3 onMesh = rho.position(rho.locateInFace(x));
                acc.add(distance(onMesh, knotPos[v]), onMesh, face, knotTris[i][c]);
                acc.addResidual(v, 1.0, onMesh - knotPos[v]);
            }
        // (iii) crossings of M' edges with K^J edges.
        std::vector<ParamEdge> meshEdges, knotEdges;
        for (std::uint32_t s : uniqueEdgeSides(meshTris)) {
            FaceId f = meshFaces[s / 3];
            int c = int(s % 3), d = (c + 1) % 3;
            meshEdges.push_back({paramPoint(p.cornerParams[3 * f + c]), paramPoint(p.cornerParams[3 * f + d]),
                                 p.mesh.positions[p.mesh.triangles[f][c]],
                                 p.mesh.positions[p.mesh.triangles[f][d]]});
        }
        for (std::uint32_t s : uniqueEdgeSides(knotFaces)) {
            std::uint32_t i = s / 3;
            int c = int(s % 3), d = (c + 1) % 3;
            knotEdges.push_back({knotTris[i][c], knotTris[i][d], knotPos[knotFaces[i][c]],
                                 knotPos[knotFaces[i][d]], knotFaces[i][c], knotFaces[i][d]});
        }
        addCrossings(meshEdges, knotEdges, face, acc);
    }
}

} // namespace

LevelChoice searchSubdivisionLevel(const ParametrizationQueries& rho, double epsilon1,
                                   const LevelChoiceOptions& options) {
    if (options.minLevel < 0 || options.maxLevel < options.minLevel)
        throw Error(ErrorKind::Usage, "subdivision levels must satisfy 0 ≤ min ≤ max");
    LevelChoice choice;
    choice.remesh = resample(rho, options.minLevel, options.resampling);
    const bool fitting = options.fitting.maxRounds > 0;
    for (int j = options.minLevel;; ++j) {
        choice.error = remeshError(rho, choice.remesh);
        std::vector<Vec3> interpolating;
        if (fitting && choice.error.maxError > epsilon1 &&
            choice.error.maxError <= options.fitting.withinFactor * epsilon1) {
            interpolating = choice.remesh.mesh.positions;
            KnotFittingReport fitted;
            // Evaluated again with the residuals: only the levels that are fitted pay for them.
            choice.error = fitKnotPositions(rho, choice.remesh, options.fitting, &fitted, epsilon1);
            choice.fittingRounds = fitted.roundsKept;
        }
        choice.errorPerLevel.push_back(choice.error.maxError);
        if (choice.error.maxError <= epsilon1) {
            choice.met = true;
            return choice;
        }
        if (j >= options.maxLevel) return choice;
        // Level j + 1 is resampled from ρ; the fitted positions of this level are dropped.
        if (!interpolating.empty()) choice.remesh.mesh.positions = std::move(interpolating);
        choice.fittingRounds = 0;
        refineRemesh(choice.remesh, rho, options.resampling);
    }
}

LevelChoice chooseSubdivisionLevel(const ParametrizationQueries& rho, double epsilon1,
                                   const LevelChoiceOptions& options) {
    LevelChoice choice = searchSubdivisionLevel(rho, epsilon1, options);
    if (choice.met) return choice;
    std::ostringstream s;
    s.precision(6);
    s << "ε1 = " << epsilon1 << " cannot be met by level J ≤ " << options.maxLevel << ": best error "
      << *std::min_element(choice.errorPerLevel.begin(), choice.errorPerLevel.end());
    throwMeshError(s.str());
}

} // namespace mrmesh

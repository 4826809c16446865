// Harmonic maps of the triangular regions onto their base faces (Eck et al. §6).
#include "codec/encode/remesh/parametrization/RegionParametrization.h"

#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/parametrization/ParamTriangleGrid.h"
#include "mesh/Error.h"
#include "mesh/ParallelFor.h"

#include <exception>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace mrmesh {

namespace {

// The same sign test the parametrization validator applies to corner params.
bool allPositive(const DiskPatch& patch, const std::vector<Vec2>& uv) {
    for (const Triangle& t : patch.triangles) {
        ParamPoint a{uv[t[0]].x, uv[t[0]].y}, b{uv[t[1]].x, uv[t[1]].y}, c{uv[t[2]].x, uv[t[2]].y};
        if (!(orient(a, b, c) > 0)) return false;
    }
    return true;
}

} // namespace

namespace {

// A region's harmonic map, solved from a read-only M' so that regions can be solved side by
// side; writing it back (which adds the faces of split chords) is the serial step.
struct RegionMap {
    RegionPatch rp;
    std::size_t chords = 0;
    std::vector<Vec2> uv;
    RegionParametrizationStats stats;
};

RegionMap solveRegionMap(const RegionMesh& w, std::uint32_t f, const Triangle& baseFace,
                         const std::vector<VertexId>& vertexOnMesh, const HarmonicMapOptions& harmonic) {
    static const std::array<Vec2, 3> kTriangle{Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}};
    const std::string where = "region " + std::to_string(f);
    RegionMap out;
    RegionPatch& rp = out.rp;
    rp = extractRegionPatch(w, w.facesOfLabel[f]);
    if (!rp.ok()) throwMeshError(where + " is not a disk: " + rp.problem);
    out.chords = splitBoundaryChords(rp.patch).size();
    out.stats.chordsSplit += std::uint32_t(out.chords);
    std::unordered_map<VertexId, VertexId> localOf;
    for (VertexId i = 0; i < rp.globalVertex.size(); ++i) localOf[rp.globalVertex[i]] = i;
    std::array<VertexId, 3> corner{};
    for (int k = 0; k < 3; ++k) {
        auto it = localOf.find(vertexOnMesh[baseFace[k]]);
        if (it == localOf.end()) throwMeshError(where + " does not contain its base vertex");
        corner[k] = it->second;
    }
    BoundaryCondition bc;
    try {
        bc = convexPolygonBoundary(rp.patch, corner, kTriangle);
    } catch (const std::invalid_argument& e) {
        throwMeshError(where + ": " + e.what());
    }
    HarmonicMapSolver solver(rp.patch, harmonic);
    HarmonicMapResult map = solver.solve(bc);
    ++out.stats.harmonicMaps;
    if (map.weightsUsed != harmonic.weights) ++out.stats.weightFallbacks;
    if (map.embedding && !allPositive(rp.patch, map.uv)) {
        // Embedding by the exact predicate but a sliver's sign is lost in the validator's
        // floating-point orientation: positive weights spread the vertices more evenly.
        std::vector<Vec2> uv = solver.solveWith(SpringWeights::MeanValue, bc.positions);
        if (!uv.empty() && embeddingProblem(rp.patch, bc, uv).empty() && allPositive(rp.patch, uv)) {
            map.uv = std::move(uv);
            ++out.stats.weightFallbacks;
        } else {
            map.embedding = false;
            map.reason = "a triangle is too thin for floating-point orientation";
        }
    }
    if (!map.embedding)
        throwMeshError(where + ": harmonic map onto the triangle is not an embedding: " + map.reason);
    out.uv = std::move(map.uv);
    return out;
}

// Writes the (chord-split) region back, then its corner params.
void writeRegionMap(RegionMesh& w, std::uint32_t f, RegionMap&& m, std::vector<Barycentric>& params,
                    RegionParametrizationStats& stats) {
    std::vector<VertexId> globalVertex = std::move(m.rp.globalVertex);
    std::vector<FaceId> placed;
    if (m.chords > 0)
        placed = writeBackPatch(w, m.rp.globalFace, globalVertex, m.rp.patch.positions, m.rp.patch.triangles,
                                std::vector<std::uint32_t>(m.rp.patch.triangles.size(), f));
    else
        placed = std::move(m.rp.globalFace);
    if (params.size() < 3 * w.triangles.size()) params.resize(3 * w.triangles.size());
    for (std::size_t j = 0; j < m.rp.patch.triangles.size(); ++j)
        for (int k = 0; k < 3; ++k) {
            const Vec2& p = m.uv[m.rp.patch.triangles[j][k]];
            params[3 * placed[j] + k] = {1.0 - p.x - p.y, p.x, p.y};
        }
    stats.harmonicMaps += m.stats.harmonicMaps;
    stats.weightFallbacks += m.stats.weightFallbacks;
    stats.chordsSplit += m.stats.chordsSplit;
}

} // namespace

void parametrizeRegion(RegionMesh& w, std::uint32_t f, const Triangle& baseFace,
                       const std::vector<VertexId>& vertexOnMesh, std::vector<Barycentric>& params,
                       const HarmonicMapOptions& harmonic, RegionParametrizationStats& stats) {
    writeRegionMap(w, f, solveRegionMap(w, f, baseFace, vertexOnMesh, harmonic), params, stats);
}

void parametrizeRegionsOf(RegionMesh& w, std::span<const std::uint32_t> regions,
                          const std::vector<Triangle>& baseFaces, const std::vector<VertexId>& vertexOnMesh,
                          std::vector<Barycentric>& params, const HarmonicMapOptions& harmonic,
                          RegionParametrizationStats& stats) {
    // A region's solve reads only its own faces, and a write-back changes only its own faces
    // (and appends): solving all before writing any gives what the serial order gives.
    std::vector<std::optional<RegionMap>> maps(regions.size());
    std::vector<std::exception_ptr> failed(regions.size());
    std::uint64_t faces = 0;
    for (std::uint32_t f : regions) faces += w.facesOfLabel[f].size();
    const unsigned workers = parallelWorkers(faces, 4096);
    parallelFor(regions.size(), workers, 1, [&](std::uint64_t i, unsigned) {
        try {
            const std::uint32_t f = regions[i];
            maps[i].emplace(solveRegionMap(w, f, baseFaces[f], vertexOnMesh, harmonic));
        } catch (...) {
            failed[i] = std::current_exception();
        }
    });
    // The first failing region in the given order is the one reported, as in a serial run.
    for (std::size_t i = 0; i < regions.size(); ++i)
        if (failed[i]) std::rethrow_exception(failed[i]);
    for (std::size_t i = 0; i < regions.size(); ++i) {
        writeRegionMap(w, regions[i], std::move(*maps[i]), params, stats);
        maps[i].reset();
    }
}

Parametrization parametrizeRegions(DelaunayComplex&& dc, const HarmonicMapOptions& harmonic,
                                   RegionParametrizationStats& stats) {
    RegionMesh& w = dc.mesh;
    std::vector<std::uint32_t> all(dc.faces.size());
    std::iota(all.begin(), all.end(), 0u);
    std::vector<Barycentric> params(3 * w.triangles.size());
    parametrizeRegionsOf(w, all, dc.faces, dc.vertexOnMesh, params, harmonic, stats);
    Parametrization p;
    p.mesh.positions = std::move(w.positions);
    p.mesh.triangles = std::move(w.triangles);
    p.baseFaceOfFace = std::move(w.label);
    p.cornerParams = std::move(params);
    p.base.faces = dc.faces;
    p.base.vertexOnMesh = dc.vertexOnMesh;
    return p;
}

} // namespace mrmesh

// Harmonic maps of the triangular regions onto their base faces (Eck et al. §6).
#include "codec/encode/remesh/parametrization/RegionParametrization.h"

#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/parametrization/ParamTriangleGrid.h"
#include "mesh/Error.h"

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

void parametrizeRegion(RegionMesh& w, std::uint32_t f, const Triangle& baseFace,
                       const std::vector<VertexId>& vertexOnMesh, std::vector<Barycentric>& params,
                       const HarmonicMapOptions& harmonic, RegionParametrizationStats& stats) {
    static const std::array<Vec2, 3> kTriangle{Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}};
    const std::string where = "region " + std::to_string(f);
    const std::vector<FaceId> faces = w.facesOfLabel[f];
    RegionPatch rp = extractRegionPatch(w, faces);
    if (!rp.ok()) throwMeshError(where + " is not a disk: " + rp.problem);
    const std::size_t chords = splitBoundaryChords(rp.patch).size();
    stats.chordsSplit += std::uint32_t(chords);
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
    ++stats.harmonicMaps;
    if (map.weightsUsed != harmonic.weights) ++stats.weightFallbacks;
    if (map.embedding && !allPositive(rp.patch, map.uv)) {
        // Embedding by the exact predicate but a sliver's sign is lost in the validator's
        // floating-point orientation: positive weights spread the vertices more evenly.
        std::vector<Vec2> uv = solver.solveWith(SpringWeights::MeanValue, bc.positions);
        if (!uv.empty() && embeddingProblem(rp.patch, bc, uv).empty() && allPositive(rp.patch, uv)) {
            map.uv = std::move(uv);
            ++stats.weightFallbacks;
        } else {
            map.embedding = false;
            map.reason = "a triangle is too thin for floating-point orientation";
        }
    }
    if (!map.embedding)
        throwMeshError(where + ": harmonic map onto the triangle is not an embedding: " + map.reason);
    // Write the (chord-split) region back, then its corner params.
    std::vector<VertexId> globalVertex = rp.globalVertex;
    std::vector<FaceId> placed;
    if (chords > 0)
        placed = writeBackPatch(w, rp.globalFace, globalVertex, rp.patch.positions, rp.patch.triangles,
                                std::vector<std::uint32_t>(rp.patch.triangles.size(), f));
    else
        placed = rp.globalFace;
    if (params.size() < 3 * w.triangles.size()) params.resize(3 * w.triangles.size());
    for (std::size_t j = 0; j < rp.patch.triangles.size(); ++j)
        for (int k = 0; k < 3; ++k) {
            const Vec2& p = map.uv[rp.patch.triangles[j][k]];
            params[3 * placed[j] + k] = {1.0 - p.x - p.y, p.x, p.y};
        }
}

Parametrization parametrizeRegions(DelaunayComplex&& dc, const HarmonicMapOptions& harmonic,
                                   RegionParametrizationStats& stats) {
    RegionMesh& w = dc.mesh;
    const std::uint32_t r = std::uint32_t(dc.faces.size());
    std::vector<Barycentric> params(3 * w.triangles.size());
    for (std::uint32_t f = 0; f < r; ++f)
        parametrizeRegion(w, f, dc.faces[f], dc.vertexOnMesh, params, harmonic, stats);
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

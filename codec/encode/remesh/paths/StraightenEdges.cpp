// Straightening of the Delaunay edges over quadrilateral harmonic maps (Eck et al. §5.2).
#include "codec/encode/remesh/paths/StraightenEdges.h"

#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/paths/CutParts.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace mrmesh {

namespace {

// The vertex of base face f that is not on edge {a, b}.
std::uint32_t thirdVertex(const Triangle& f, std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t v : f)
        if (v != a && v != b) return v;
    return kInvalidId;
}

// One straightening; returns why it was not done, or empty.
std::string straightenEdge(DelaunayComplex& dc, std::uint32_t edgeIndex, const StraightenOptions& options,
                           StraightenStats& stats) {
    DelaunayEdge& e = dc.edges[edgeIndex];
    const std::uint32_t fa = e.faces[0], fb = e.faces[1];
    RegionMesh& w = dc.mesh;
    std::vector<FaceId> faces = w.facesOfLabel[fa];
    faces.insert(faces.end(), w.facesOfLabel[fb].begin(), w.facesOfLabel[fb].end());
    RegionPatch rp = extractRegionPatch(w, faces);
    if (!rp.ok()) return "the two regions are not a disk: " + rp.problem;
    stats.chordsSplit += std::uint32_t(splitBoundaryChords(rp.patch).size());
    std::unordered_map<VertexId, VertexId> localOf;
    for (VertexId i = 0; i < rp.globalVertex.size(); ++i) localOf[rp.globalVertex[i]] = i;
    const std::uint32_t baseA = thirdVertex(dc.faces[fa], e.from, e.to),
                        baseB = thirdVertex(dc.faces[fb], e.from, e.to);
    const std::array<std::uint32_t, 4> quad{e.from, baseB, e.to,
                                            baseA}; // counter-clockwise: T_b is right of from->to
    std::array<VertexId, 4> corner{};
    for (int k = 0; k < 4; ++k) {
        auto it = localOf.find(dc.vertexOnMesh[quad[k]]);
        if (it == localOf.end()) return "a quadrilateral corner is not in the two regions";
        corner[k] = it->second;
    }
    BoundaryCondition bc;
    try {
        bc = circleBoundary(rp.patch, corner);
    } catch (const std::invalid_argument& ex) {
        return std::string("quadrilateral boundary: ") + ex.what();
    }
    HarmonicMapSolver solver(rp.patch, options.harmonic);
    HarmonicMapResult map = solver.solve(bc);
    ++stats.harmonicMaps;
    if (map.weightsUsed != options.harmonic.weights) ++stats.weightFallbacks;
    if (!map.embedding) return "the quadrilateral map is not an embedding: " + map.reason;
    const PlanarLine diagonal{map.uv[corner[0]], map.uv[corner[2]]};
    PathInsertion ins = insertPlanarLines(rp.patch, map.uv, std::span(&diagonal, 1), options.paths);
    if (!ins.ok()) {
        PathInsertionOptions exact = options.paths;
        exact.snapFraction = 0;
        ins = insertPlanarLines(rp.patch, map.uv, std::span(&diagonal, 1), exact);
        if (!ins.ok()) return "cutting the diagonal into M failed: " + ins.problem;
    }
    stats.snappedCrossings += ins.snapped;
    // The new path splits the quadrilateral in two; T_a is the part at baseA.
    const std::vector<VertexId>& path = ins.paths[0];
    std::unordered_set<std::uint64_t> cut;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) cut.insert(undirectedEdgeKey(path[i], path[i + 1]));
    const FaceParts cutParts = facePartsApartFrom(ins.triangles, cut);
    const std::vector<std::uint32_t>& part = cutParts.partOfFace;
    const std::uint32_t parts = cutParts.count;
    if (parts != 2) return "the new path cuts the quadrilateral into " + std::to_string(parts) + " parts";
    std::uint32_t partA = kInvalidId;
    for (FaceId f = 0; f < ins.triangles.size() && partA == kInvalidId; ++f)
        for (VertexId v : ins.triangles[f])
            if (v == corner[3]) partA = part[f];
    std::vector<std::uint32_t> labels(ins.triangles.size());
    for (FaceId f = 0; f < ins.triangles.size(); ++f) labels[f] = part[f] == partA ? fa : fb;

    // Commit on a copy of the touched data so that a bad result can be undone.
    const std::size_t oldPositions = w.positions.size(), oldFaces = w.triangles.size();
    std::vector<Triangle> savedTriangles;
    std::vector<std::uint32_t> savedLabels;
    for (FaceId f : rp.globalFace) {
        savedTriangles.push_back(w.triangles[f]);
        savedLabels.push_back(w.label[f]);
    }
    const std::vector<FaceId> savedA = w.facesOfLabel[fa], savedB = w.facesOfLabel[fb];
    const std::vector<VertexId> oldPath = e.path;
    std::vector<VertexId> globalVertex = rp.globalVertex;
    writeBackPatch(w, rp.globalFace, globalVertex, ins.positions, ins.triangles, labels);
    e.path.clear();
    for (VertexId v : path) e.path.push_back(globalVertex[v]);
    std::string problem = regionProblem(dc, fa);
    if (problem.empty()) problem = regionProblem(dc, fb);
    if (problem.empty()) return {};
    for (std::size_t i = 0; i < rp.globalFace.size(); ++i) {
        w.triangles[rp.globalFace[i]] = savedTriangles[i];
        w.label[rp.globalFace[i]] = savedLabels[i];
    }
    w.triangles.resize(oldFaces);
    w.label.resize(oldFaces);
    w.positions.resize(oldPositions);
    w.facesOfLabel[fa] = savedA;
    w.facesOfLabel[fb] = savedB;
    e.path = oldPath;
    return "the straightened regions are not triangles: " + problem;
}

} // namespace

StraightenStats straightenDelaunayEdges(DelaunayComplex& dc, const StraightenOptions& options) {
    StraightenStats stats;
    for (std::uint32_t pass = 0; pass < options.passes; ++pass)
        for (std::uint32_t i = 0; i < dc.edges.size(); ++i) {
            if (dc.edges[i].onBoundary) continue;
            std::string why = straightenEdge(dc, i, options, stats);
            if (why.empty()) {
                ++stats.straightened;
            } else {
                ++stats.skipped;
                if (stats.skipReasons.size() < 8)
                    stats.skipReasons.push_back("edge " + std::to_string(i) + ": " + why);
            }
        }
    return stats;
}

} // namespace mrmesh

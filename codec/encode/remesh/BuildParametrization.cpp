// The remeshing front end, Eck et al. §5-6 (see the header for the stages and fallbacks).
#include "codec/encode/remesh/BuildParametrization.h"

#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "codec/encode/remesh/parametrization/RegionParametrization.h"
#include "mesh/Error.h"
#include "mesh/Topology.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <new>

namespace mrmesh {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<std::vector<Vec3>> polylines(const DelaunayComplex& dc) {
    std::vector<std::vector<Vec3>> out;
    for (const DelaunayEdge& e : dc.edges) {
        std::vector<Vec3> line;
        for (VertexId v : e.path) line.push_back(dc.mesh.positions[v]);
        out.push_back(std::move(line));
    }
    return out;
}

// χ and boundary loops of the base complex against M's, per component (as multisets: the
// components are numbered differently).
void checkBaseTopology(const TriangleMesh& base, const TriangleMesh& mesh) {
    const MeshTopology b = analyzeTopology(base), m = analyzeTopology(mesh);
    if (!b.manifold() || !b.orientable) throwMeshError("the base complex is not an orientable manifold");
    auto types = [](const MeshTopology& t) {
        std::vector<std::pair<std::int64_t, std::uint64_t>> v;
        for (const ComponentTopology& c : t.components)
            v.emplace_back(c.eulerCharacteristic, c.boundaryLoops);
        std::sort(v.begin(), v.end());
        return v;
    };
    if (types(b) != types(m))
        throwMeshError("the base complex has Euler characteristic " + std::to_string(b.eulerCharacteristic) +
                       ", " + std::to_string(b.boundaryLoops) + " boundary loops and " +
                       std::to_string(b.components.size()) + " components; M has " +
                       std::to_string(m.eulerCharacteristic) + ", " + std::to_string(m.boundaryLoops) +
                       " and " + std::to_string(m.components.size()));
}

} // namespace

BaseComplexBuild buildParametrization(const TriangleMesh& cleaned, const BaseComplexOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    BaseComplexBuild out;
    BaseComplexStats& s = out.stats;
    auto trivial = [&](const std::string& why) {
        if (!options.fallbackToTrivial) throwMeshError(why);
        s.usedTrivial = true;
        s.fallbackReason = why;
        out.parametrization = trivialParametrization(cleaned);
        out.baseEdges.clear();
        out.baseMesh = cleaned;
        s.baseFaces = std::uint32_t(cleaned.faceCount());
        s.baseVertices = std::uint32_t(cleaned.vertexCount());
    };

    auto t0 = std::chrono::steady_clock::now();
    out.tiling = tileWithRefinement(cleaned, options.voronoi, options.refinement);
    s.secondsTiling = secondsSince(t0);
    s.refinementLevels = out.tiling.levels;
    s.tilingAttempts = out.tiling.attempts;
    out.tileOfFace = out.tiling.tiling.tileOfFace;
    s.tiles = out.tiling.tiling.tileCount();
    if (out.tiling.useOriginalAsBase) {
        trivial("no Voronoi tiling: " + out.tiling.tiling.reason);
        s.secondsTotal = secondsSince(start);
        return out;
    }
    try {
        t0 = std::chrono::steady_clock::now();
        const HalfedgeMesh he(out.tiling.mesh);
        DelaunayOptions delaunay = options.delaunay;
        DelaunayComplex dc = buildInitialDelaunayComplex(out.tiling.mesh, he, out.tiling.tiling, delaunay);
        s.secondsInitialPaths = secondsSince(t0);
        s.harmonicMaps += dc.stats.harmonicMaps;
        s.weightFallbacks += dc.stats.weightFallbacks;
        s.chordsSplit += dc.stats.chordsSplit;
        s.snappedCrossings += dc.stats.snappedCrossings;
        s.snappedMidpoints = dc.stats.snappedMidpoints;
        s.unsnappedRetries = dc.stats.unsnappedRetries;
        out.initialPaths = polylines(dc);

        t0 = std::chrono::steady_clock::now();
        if (options.straighten) {
            StraightenOptions so;
            so.paths = delaunay.paths;
            so.harmonic = delaunay.harmonic;
            so.passes = options.straightenPasses;
            StraightenStats ss = straightenDelaunayEdges(dc, so);
            s.straightened = ss.straightened;
            s.straighteningSkipped = ss.skipped;
            s.straighteningSkipReasons = ss.skipReasons;
            s.harmonicMaps += ss.harmonicMaps;
            s.weightFallbacks += ss.weightFallbacks;
            s.chordsSplit += ss.chordsSplit;
            s.snappedCrossings += ss.snappedCrossings;
        }
        out.straightenedPaths = polylines(dc);
        s.secondsStraightening = secondsSince(t0);

        s.baseVertices = std::uint32_t(dc.vertexOnMesh.size());
        s.baseFaces = std::uint32_t(dc.faces.size());
        s.baseEdges = std::uint32_t(dc.edges.size());
        for (const DelaunayEdge& e : dc.edges) s.boundaryBaseEdges += e.onBoundary;
        out.baseMesh.triangles = dc.faces;
        for (VertexId v : dc.vertexOnMesh) out.baseMesh.positions.push_back(dc.mesh.positions[v]);
        checkBaseTopology(out.baseMesh, out.tiling.mesh);
        out.baseEdges = dc.edges;

        t0 = std::chrono::steady_clock::now();
        RegionParametrizationStats rs;
        out.parametrization = parametrizeRegions(std::move(dc), options.harmonic, rs);
        s.harmonicMaps += rs.harmonicMaps;
        s.weightFallbacks += rs.weightFallbacks;
        s.chordsSplit += rs.chordsSplit;
        s.secondsParametrization = secondsSince(t0);

        t0 = std::chrono::steady_clock::now();
        if (options.validate) validateParametrization(out.parametrization);
        s.secondsValidation = secondsSince(t0);
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        // Error(Mesh) from a stage, or a library precondition: the input is still encodable
        // over K⁰ = M.
        trivial(std::string("base complex construction failed: ") + e.what());
    }
    // A coarse input (a tetrahedron, a few CAD triangles) is a better base complex than any
    // tiling of its refinement: its J = 0 remesh is exact, while a harmonic chart across its
    // sharp cones and boundary corners converges slowly under subdivision.
    if (!s.usedTrivial && options.preferInputWhenCoarser && cleaned.faceCount() <= s.baseFaces)
        trivial("the input has no more faces (" + std::to_string(cleaned.faceCount()) +
                ") than the tiled base complex (" + std::to_string(s.baseFaces) +
                "): it is its own base complex");
    s.meshVertices = out.parametrization.mesh.vertexCount();
    s.meshFaces = out.parametrization.mesh.faceCount();
    s.secondsTotal = secondsSince(start);
    return out;
}

} // namespace mrmesh

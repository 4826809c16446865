// The remeshing front end, Eck et al. §5-6 (see the header for the stages and fallbacks).
#include "codec/encode/remesh/BuildParametrization.h"

#include "codec/encode/remesh/creases/CreaseGlue.h"
#include "codec/encode/remesh/creases/SheetPolygon.h"

#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "codec/encode/remesh/parametrization/RegionParametrization.h"
#include "mesh/Error.h"
#include "mesh/HalfedgeMesh.h"
#include "mesh/Topology.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <new>
#include <optional>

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
    if (!b.manifold() || !b.orientable)
        throwMeshError("the base complex is not an orientable manifold (" +
                       std::to_string(b.nonManifoldEdges) + " non-manifold edges, " +
                       std::to_string(b.nonManifoldVertices) + " non-manifold vertices, " +
                       std::to_string(b.misorientedEdges) + " misoriented edges)");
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

// The counts and times of a tiled sheet's build, added to the whole's.
void addSheetStats(const BaseComplexStats& sheet, BaseComplexStats& s) {
    s.tiles += sheet.tiles;
    s.refinementLevels = std::max(s.refinementLevels, sheet.refinementLevels);
    s.tilingAttempts += sheet.tilingAttempts;
    s.harmonicMaps += sheet.harmonicMaps;
    s.weightFallbacks += sheet.weightFallbacks;
    s.chordsSplit += sheet.chordsSplit;
    s.snappedCrossings += sheet.snappedCrossings;
    s.snappedMidpoints += sheet.snappedMidpoints;
    s.unsnappedRetries += sheet.unsnappedRetries;
    s.straightened += sheet.straightened;
    s.straighteningSkipped += sheet.straighteningSkipped;
    s.secondsTiling += sheet.secondsTiling;
    s.secondsInitialPaths += sheet.secondsInitialPaths;
    s.secondsStraightening += sheet.secondsStraightening;
    s.secondsParametrization += sheet.secondsParametrization;
}

struct SheetBuild {
    Parametrization parametrization;
    std::vector<std::uint32_t> tileOfFace; // per face of the cut mesh
    std::uint32_t sheets = 0, trivialSheets = 0, polygonSheets = 0;
};

// The sheets of the cut mesh (its components) one by one, so that a sheet the tiling cannot
// serve, or one coarser than its tiles (a facet of a few triangles), is its own base complex
// without the others being so; their parametrizations joined over the cut mesh's vertex ids
// (M' vertices past them appended).
SheetBuild buildSheets(const TriangleMesh& cutMesh, const std::vector<VertexId>& corners,
                       const BaseComplexOptions& onCut, BaseComplexStats& s) {
    SheetBuild out;
    Parametrization& all = out.parametrization;
    all.mesh.positions = cutMesh.positions;
    out.tileOfFace.assign(cutMesh.faceCount(), kInvalidId);
    const HalfedgeMesh he(cutMesh);
    const std::vector<std::uint32_t>& componentOfFace = he.faceComponents();
    std::vector<std::vector<FaceId>> facesOf(he.componentCount());
    for (FaceId f = 0; f < cutMesh.faceCount(); ++f) facesOf[componentOfFace[f]].push_back(f);
    std::vector<VertexId> local(cutMesh.vertexCount(), kInvalidId);
    std::vector<std::uint8_t> isCorner(cutMesh.vertexCount(), 0);
    for (VertexId v : corners) isCorner[v] = 1;
    SheetPolygonOptions polygonOptions;
    polygonOptions.harmonic = onCut.harmonic;
    std::uint32_t tileOffset = 0;
    for (const std::vector<FaceId>& faces : facesOf) {
        TriangleMesh sheet;
        std::vector<VertexId> global;
        for (FaceId f : faces) {
            Triangle t = cutMesh.triangles[f];
            for (VertexId& v : t) {
                if (local[v] == kInvalidId) {
                    local[v] = VertexId(global.size());
                    global.push_back(v);
                    sheet.positions.push_back(cutMesh.positions[v]);
                }
                v = local[v];
            }
            sheet.triangles.push_back(t);
        }
        for (VertexId v : global) local[v] = kInvalidId;
        ++out.sheets;
        std::vector<std::uint8_t> cornerOfSheetVertex(global.size());
        for (VertexId v = 0; v < global.size(); ++v) cornerOfSheetVertex[v] = isCorner[global[v]];
        // A disk takes its corner polygon, or itself when that is no coarser; anything else is
        // tiled (and is itself when the tiling fails or is no coarser).
        std::string why;
        std::optional<Parametrization> polygon =
            polygonParametrization(sheet, cornerOfSheetVertex, polygonOptions, why);
        BaseComplexBuild b;
        bool ownTile = true; // one tile for the debug stages
        if (polygon && polygon->base.faces.size() < sheet.faceCount()) {
            b.parametrization = std::move(*polygon);
            ++out.polygonSheets;
        } else if (polygon) {
            b.parametrization = trivialParametrization(sheet);
            ++out.trivialSheets;
        } else {
            b = buildParametrization(sheet, onCut);
            addSheetStats(b.stats, s);
            out.trivialSheets += b.stats.usedTrivial;
            ownTile = b.stats.usedTrivial;
        }
        if (ownTile) {
            for (FaceId f : faces) out.tileOfFace[f] = tileOffset;
            ++tileOffset;
        } else {
            const RefinedTiling& rt = b.tiling;
            for (FaceId f = 0; f < rt.originalFace.size(); ++f)
                out.tileOfFace[faces[rt.originalFace[f]]] = tileOffset + rt.tiling.tileOfFace[f];
            tileOffset += rt.tiling.tileCount();
        }

        const Parametrization& p = b.parametrization;
        std::vector<VertexId> toAll(p.mesh.vertexCount());
        for (VertexId v = 0; v < toAll.size(); ++v) {
            if (v < global.size()) {
                toAll[v] = global[v];
            } else {
                toAll[v] = VertexId(all.mesh.positions.size());
                all.mesh.positions.push_back(p.mesh.positions[v]);
            }
        }
        const std::uint32_t baseFaceOffset = std::uint32_t(all.base.faces.size());
        const VertexId baseVertexOffset = VertexId(all.base.vertexOnMesh.size());
        for (const Triangle& t : p.mesh.triangles)
            all.mesh.triangles.push_back({toAll[t[0]], toAll[t[1]], toAll[t[2]]});
        for (std::uint32_t bf : p.baseFaceOfFace) all.baseFaceOfFace.push_back(bf + baseFaceOffset);
        all.cornerParams.insert(all.cornerParams.end(), p.cornerParams.begin(), p.cornerParams.end());
        for (VertexId v : p.base.vertexOnMesh) all.base.vertexOnMesh.push_back(toAll[v]);
        for (const Triangle& t : p.base.faces)
            all.base.faces.push_back(
                {t[0] + baseVertexOffset, t[1] + baseVertexOffset, t[2] + baseVertexOffset});
    }
    return out;
}

// §5–6 on M cut along its creases, sheet by sheet, glued back; empty when there is no crease
// to cut. Throws what the glue throws.
std::optional<BaseComplexBuild> buildAlongCreases(const TriangleMesh& cleaned,
                                                  const BaseComplexOptions& options, BaseComplexStats& s) {
    const CreaseCut cut = cutAlongCreases(cleaned, options.creaseAngle, options.creaseSeams);
    s.creaseEdges = cut.creaseEdges;
    s.creaseEdgesPruned = cut.prunedEdges;
    s.creaseSeamEdges = cut.seamEdges;
    s.creaseCorners = std::uint32_t(cut.corners.size());
    if (cut.empty()) return std::nullopt;
    BaseComplexOptions onCut = options;
    onCut.creaseAngle = 0;
    onCut.validate = false;
    BaseComplexBuild b;
    BaseComplexStats& bs = b.stats;
    bs.creaseEdges = s.creaseEdges;
    bs.creaseEdgesPruned = s.creaseEdgesPruned;
    bs.creaseSeamEdges = s.creaseSeamEdges;
    bs.creaseCorners = s.creaseCorners;
    SheetBuild sheets = buildSheets(cut.mesh, cut.corners, onCut, bs);
    bs.creasePolygonSheets = sheets.polygonSheets;
    bs.creaseSheets = sheets.sheets;
    bs.creaseTrivialSheets = sheets.trivialSheets;
    CreaseGlueStats gs;
    b.parametrization = glueAlongCreases(sheets.parametrization, cut, options.harmonic, gs);
    b.tiling.mesh = cut.mesh;
    b.tileOfFace = std::move(sheets.tileOfFace);
    const Parametrization& p = b.parametrization;
    b.baseMesh.triangles = p.base.faces;
    for (VertexId v : p.base.vertexOnMesh) b.baseMesh.positions.push_back(p.mesh.positions[v]);
    checkBaseTopology(b.baseMesh, cleaned);
    bs.creasePointsInserted = gs.pointsInserted;
    bs.creaseBaseVerticesAdded = gs.baseVerticesAdded;
    bs.creasesAligned = true;
    bs.harmonicMaps += gs.refinement.regionsRemapped;
    bs.weightFallbacks += gs.refinement.weightFallbacks;
    bs.chordsSplit += gs.refinement.chordsSplit;
    bs.baseVertices = std::uint32_t(p.base.vertexOnMesh.size());
    bs.baseFaces = std::uint32_t(p.base.faces.size());
    const HalfedgeMesh base(b.baseMesh);
    for (HalfedgeId h = 0; h < base.halfedgeCount(); ++h) {
        const bool boundary = base.isBoundaryHalfedge(h);
        bs.boundaryBaseEdges += boundary;
        bs.baseEdges += boundary || base.opposite(h) > h;
    }
    return b;
}

} // namespace

BaseComplexBuild buildParametrization(const TriangleMesh& cleaned, const BaseComplexOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    BaseComplexBuild out;
    BaseComplexStats& s = out.stats;
    if (options.creaseAngle > 0) {
        try {
            std::optional<BaseComplexBuild> aligned = buildAlongCreases(cleaned, options, s);
            if (aligned) {
                out = std::move(*aligned);
                auto t0 = std::chrono::steady_clock::now();
                if (options.validate) validateParametrization(out.parametrization);
                s.secondsValidation += secondsSince(t0);
                if (options.preferInputWhenCoarser && cleaned.faceCount() <= s.baseFaces) {
                    out = BaseComplexBuild{};
                    s.creaseFallbackReason =
                        "the input has no more faces than the crease-aligned base complex";
                } else {
                    s.meshVertices = out.parametrization.mesh.vertexCount();
                    s.meshFaces = out.parametrization.mesh.faceCount();
                    s.secondsTotal = secondsSince(start);
                    return out;
                }
            }
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& e) {
            const BaseComplexStats kept = s;
            out = BaseComplexBuild{};
            s = kept;
            s.creasesAligned = false;
            s.creaseFallbackReason = e.what();
        }
    }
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

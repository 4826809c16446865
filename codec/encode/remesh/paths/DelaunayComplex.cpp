// Initial Delaunay paths and the base complex's combinatorics (Eck et al. §5.2).
#include "codec/encode/remesh/paths/DelaunayComplex.h"

#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/paths/CutParts.h"
#include "codec/encode/remesh/paths/FaceRetriangulation.h"
#include "mesh/Error.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace mrmesh {

namespace {

// Area centroid of a convex polygon (the paper's "centroid of P_i").
Vec2 polygonCentroid(const std::vector<Vec2>& p) {
    double area = 0;
    Vec2 c{0, 0};
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
        const double w = cross(a, b);
        area += w;
        c += (a + b) * w;
    }
    if (!(std::abs(area) > 0)) {
        Vec2 mean{0, 0};
        for (const Vec2& q : p) mean += q;
        return mean / double(p.size());
    }
    return c / (3 * area);
}

// Makes the arc-length midpoint of every cut with an interior path a vertex (§5.2: the line
// L_ij ends at the midpoint of e_ij, which is then the same point of M for both tiles).
std::vector<VertexId> insertCutMidpoints(RegionMesh& w, const HalfedgeMesh& he, const VoronoiTiling& tiling,
                                         const std::vector<char>& interiorPath, double snapFraction,
                                         DelaunayStats& stats) {
    std::vector<VertexId> midpoint(tiling.cuts.size(), kInvalidId);
    std::unordered_map<FaceId, std::vector<FramePoint>> splits; // per face, points on its edges
    for (std::uint32_t c = 0; c < tiling.cuts.size(); ++c) {
        if (!interiorPath[c]) continue;
        const TileCut& cut = tiling.cuts[c];
        double total = 0;
        for (HalfedgeId h : cut.halfedges) total += distance(w.positions[he.from(h)], w.positions[he.to(h)]);
        const double half = total / 2;
        double acc = 0;
        HalfedgeId at = cut.halfedges.back();
        double t = 0.5;
        for (HalfedgeId h : cut.halfedges) {
            const double len = distance(w.positions[he.from(h)], w.positions[he.to(h)]);
            if (acc + len >= half || h == cut.halfedges.back()) {
                at = h;
                t = len > 0 ? std::clamp((half - acc) / len, 0.0, 1.0) : 0.5;
                break;
            }
            acc += len;
        }
        const VertexId a = he.from(at), b = he.to(at);
        auto isCorner = [&](VertexId v) { return v == cut.startCorner || v == cut.endCorner; };
        if (t < snapFraction && !isCorner(a)) {
            midpoint[c] = a;
            ++stats.snappedMidpoints;
            continue;
        }
        if (t > 1 - snapFraction && !isCorner(b)) {
            midpoint[c] = b;
            ++stats.snappedMidpoints;
            continue;
        }
        t = dyadicEdgeParameter(t);
        const VertexId id = VertexId(w.positions.size());
        w.positions.push_back(w.positions[a] * (1 - t) + w.positions[b] * t);
        midpoint[c] = id;
        auto xy = edgeFramePoint(int(at % 3), t);
        splits[HalfedgeMesh::face(at)].push_back({id, xy[0], xy[1]});
        const HalfedgeId o = he.opposite(at);
        if (o == kInvalidId) throwMeshError("cut " + std::to_string(c) + " runs along the mesh boundary");
        xy = edgeFramePoint(int(o % 3), 1 - t);
        splits[HalfedgeMesh::face(o)].push_back({id, xy[0], xy[1]});
    }
    std::vector<FaceId> faces;
    for (const auto& [f, pts] : splits) faces.push_back(f);
    std::sort(faces.begin(), faces.end()); // deterministic order of appended faces
    for (FaceId f : faces) {
        const Triangle t = w.triangles[f];
        FaceRetriangulation r = retriangulateFace({t[0], t[1], t[2]}, splits[f], {});
        if (!r.ok())
            throwMeshError("splitting face " + std::to_string(f) + " at cut midpoints: " + r.problem);
        w.triangles[f] = r.triangles[0];
        for (std::size_t i = 1; i < r.triangles.size(); ++i) {
            w.triangles.push_back(r.triangles[i]);
            w.label.push_back(w.label[f]);
        }
    }
    return midpoint;
}

// The boundary vertices from `from` to `to` through `via`, along the mesh boundary.
std::vector<VertexId> boundaryChain(const HalfedgeMesh& he, const std::vector<HalfedgeId>& outOf,
                                    const std::vector<HalfedgeId>& into, VertexId via, VertexId from,
                                    VertexId to) {
    auto walk = [&](bool forward) {
        std::vector<VertexId> chain{via};
        VertexId v = via;
        for (std::uint32_t steps = 0; steps < he.vertexCount(); ++steps) {
            if (v != via && (v == from || v == to)) return chain;
            HalfedgeId h = forward ? outOf[v] : into[v];
            if (h == kInvalidId) break;
            v = forward ? he.to(h) : he.from(h);
            chain.push_back(v);
        }
        throwMeshError("the boundary walk from corner " + std::to_string(via) + " meets no site vertex");
    };
    std::vector<VertexId> ahead = walk(true), behind = walk(false);
    if (!((ahead.back() == to && behind.back() == from) || (ahead.back() == from && behind.back() == to)))
        throwMeshError("boundary corner " + std::to_string(via) +
                       " is not between the site vertices of its tiles");
    // behind reversed ends at via; ahead starts at via.
    std::vector<VertexId> chain(behind.rbegin(), behind.rend());
    chain.insert(chain.end(), ahead.begin() + 1, ahead.end());
    if (chain.front() != from) std::reverse(chain.begin(), chain.end());
    return chain;
}

} // namespace

namespace {

// Per vertex of the region mesh: whether it is a base vertex (K⁰ vertex on M).
std::vector<bool> baseVertexMarks(const DelaunayComplex& complex) {
    std::vector<bool> mark(complex.mesh.positions.size(), false);
    for (VertexId v : complex.vertexOnMesh)
        if (v < mark.size()) mark[v] = true;
    return mark;
}

// regionProblem with the base vertices marked once for all faces: scanning every base vertex
// for every face was O(faces × vertices); the region's own boundary is scanned instead.
std::string regionProblem(const DelaunayComplex& complex, std::uint32_t face,
                          const std::vector<bool>& isBase) {
    RegionPatch rp = extractRegionPatch(complex.mesh, complex.mesh.facesOfLabel[face]);
    if (!rp.ok()) return "region " + std::to_string(face) + " is not a disk: " + rp.problem;
    std::unordered_map<VertexId, std::uint32_t> loopOf;
    for (std::uint32_t i = 0; i < rp.patch.boundary.size(); ++i)
        loopOf[rp.globalVertex[rp.patch.boundary[i]]] = i;
    std::array<std::uint32_t, 3> at{};
    for (int k = 0; k < 3; ++k) {
        auto it = loopOf.find(complex.vertexOnMesh[complex.faces[face][k]]);
        if (it == loopOf.end())
            return "base vertex " + std::to_string(complex.faces[face][k]) +
                   " is not on the boundary of region " + std::to_string(face);
        at[k] = it->second;
    }
    int descents = 0;
    for (int k = 0; k < 3; ++k) descents += at[(k + 1) % 3] < at[k];
    if (descents != 1) return "region " + std::to_string(face) + " has its corners in the wrong order";
    std::unordered_set<VertexId> mine{complex.vertexOnMesh[complex.faces[face][0]],
                                      complex.vertexOnMesh[complex.faces[face][1]],
                                      complex.vertexOnMesh[complex.faces[face][2]]};
    for (const auto& [v, i] : loopOf)
        if (v < isBase.size() && isBase[v] && !mine.count(v))
            return "region " + std::to_string(face) + " has a fourth base vertex on its boundary";
    return {};
}

} // namespace

std::string regionProblem(const DelaunayComplex& complex, std::uint32_t face) {
    return regionProblem(complex, face, baseVertexMarks(complex));
}

DelaunayComplex buildInitialDelaunayComplex(const TriangleMesh& mesh, const HalfedgeMesh& he,
                                            const VoronoiTiling& tiling, const DelaunayOptions& options) {
    if (!tiling.satisfied)
        throwMeshError("the Voronoi tiling is not dual to a triangulation: " + tiling.reason);
    const std::uint32_t tileCount = tiling.tileCount();
    DelaunayComplex dc;
    DelaunayStats& stats = dc.stats;
    RegionMesh& w = dc.mesh;
    w.positions = mesh.positions;
    w.triangles = mesh.triangles;
    w.label = tiling.tileOfFace;

    // Cuts between real tiles: an interior path unless the cut ends on the mesh boundary.
    std::vector<char> real(tiling.cuts.size(), 0), interiorPath(tiling.cuts.size(), 0);
    for (std::uint32_t c = 0; c < tiling.cuts.size(); ++c) {
        const TileCut& cut = tiling.cuts[c];
        if (cut.tileB == kOutsideTile) continue;
        real[c] = 1;
        const bool startOut = he.isBoundaryVertex(cut.startCorner),
                   endOut = he.isBoundaryVertex(cut.endCorner);
        if (startOut && endOut) throwMeshError("cut " + std::to_string(c) + " joins two boundary corners");
        interiorPath[c] = !startOut && !endOut;
    }
    const std::vector<VertexId> midpoint =
        insertCutMidpoints(w, he, tiling, interiorPath, options.midpointSnapFraction, stats);
    w.rebuildLabelLists(tileCount);

    // Per tile: harmonic map onto the circle polygon and the lines to the cut midpoints.
    dc.vertexOnMesh.assign(tileCount, kInvalidId);
    std::vector<std::array<std::vector<VertexId>, 2>> halfPath(tiling.cuts.size());
    for (std::uint32_t t = 0; t < tileCount; ++t) {
        const std::string where = "tile " + std::to_string(t);
        RegionPatch rp = extractRegionPatch(w, w.facesOfLabel[t]);
        if (!rp.ok()) throwMeshError(where + " is not a disk: " + rp.problem);
        stats.chordsSplit += std::uint32_t(splitBoundaryChords(rp.patch).size());
        std::unordered_map<VertexId, VertexId> localOf;
        for (VertexId i = 0; i < rp.globalVertex.size(); ++i) localOf[rp.globalVertex[i]] = i;
        auto local = [&](VertexId g) {
            auto it = localOf.find(g);
            if (it == localOf.end()) throwMeshError(where + " does not contain vertex " + std::to_string(g));
            return it->second;
        };
        std::vector<VertexId> corners;
        for (VertexId c : tiling.tileCorners[t]) corners.push_back(local(c));
        BoundaryCondition bc;
        try {
            bc = circleBoundary(rp.patch, corners);
        } catch (const std::invalid_argument& e) {
            throwMeshError(where + ": " + e.what());
        }
        HarmonicMapSolver solver(rp.patch, options.harmonic);
        HarmonicMapResult map = solver.solve(bc);
        ++stats.harmonicMaps;
        if (map.weightsUsed != options.harmonic.weights) ++stats.weightFallbacks;
        if (!map.embedding) throwMeshError(where + ": harmonic map is not an embedding: " + map.reason);

        const bool boundaryTile = tiling.isBoundaryTile(t);
        const Vec2 start =
            boundaryTile ? map.uv[local(tiling.boundarySiteVertex[t])] : polygonCentroid(bc.polygon());
        std::vector<PlanarLine> lines;
        std::vector<std::uint32_t> lineCut;
        for (std::uint32_t c : tiling.tileCuts[t])
            if (interiorPath[c]) {
                lines.push_back({start, map.uv[local(midpoint[c])]});
                lineCut.push_back(c);
            }
        if (lines.empty()) {
            if (!boundaryTile) throwMeshError(where + " is interior but has no cut to draw a path to");
            dc.vertexOnMesh[t] = tiling.boundarySiteVertex[t];
            continue;
        }
        PathInsertion ins = insertPlanarLines(rp.patch, map.uv, lines, options.paths);
        if (!ins.ok()) {
            // Snapping is only an improvement; without it the paths are exactly the preimages.
            PathInsertionOptions exact = options.paths;
            exact.snapFraction = 0;
            ins = insertPlanarLines(rp.patch, map.uv, lines, exact);
            ++stats.unsnappedRetries;
            if (!ins.ok()) throwMeshError(where + ": cutting its paths into M failed: " + ins.problem);
        }
        stats.snappedCrossings += ins.snapped;
        std::vector<VertexId> globalVertex = rp.globalVertex;
        writeBackPatch(w, rp.globalFace, globalVertex, ins.positions, ins.triangles,
                       std::vector<std::uint32_t>(ins.triangles.size(), t));
        for (std::size_t l = 0; l < lines.size(); ++l) {
            std::vector<VertexId> chain;
            for (VertexId v : ins.paths[l]) chain.push_back(globalVertex[v]);
            const TileCut& cut = tiling.cuts[lineCut[l]];
            halfPath[lineCut[l]][cut.tileA == t ? 0 : 1] = std::move(chain);
        }
        dc.vertexOnMesh[t] = globalVertex[ins.paths[0].front()];
    }

    // Base edges with their paths.
    std::vector<HalfedgeId> outOf(he.vertexCount(), kInvalidId), into(he.vertexCount(), kInvalidId);
    for (HalfedgeId h = 0; h < he.halfedgeCount(); ++h)
        if (he.isBoundaryHalfedge(h)) {
            outOf[he.from(h)] = h;
            into[he.to(h)] = h;
        }
    std::map<std::uint64_t, std::uint32_t> edgeOfTiles;
    for (std::uint32_t c = 0; c < tiling.cuts.size(); ++c) {
        if (!real[c]) continue;
        const TileCut& cut = tiling.cuts[c];
        DelaunayEdge e;
        e.cut = c;
        e.from = cut.tileA;
        e.to = cut.tileB;
        e.onBoundary = !interiorPath[c];
        if (e.onBoundary) {
            const VertexId via = he.isBoundaryVertex(cut.startCorner) ? cut.startCorner : cut.endCorner;
            e.path = boundaryChain(he, outOf, into, via, dc.vertexOnMesh[e.from], dc.vertexOnMesh[e.to]);
        } else {
            const auto& [a, b] = halfPath[c];
            if (a.empty() || b.empty() || a.back() != b.back())
                throwMeshError("the two halves of the path across cut " + std::to_string(c) + " do not meet");
            e.path = a;
            e.path.insert(e.path.end(), b.rbegin() + 1, b.rend());
        }
        if (!edgeOfTiles.emplace(undirectedEdgeKey(e.from, e.to), std::uint32_t(dc.edges.size())).second)
            throwMeshError("two cuts join tiles " + std::to_string(e.from) + " and " + std::to_string(e.to));
        dc.edges.push_back(std::move(e));
    }

    // Base faces: corners of three real tiles, counter-clockwise like the tiles around them.
    for (const TileCorner& c : tiling.corners) {
        if (c.touchesOutside()) continue;
        dc.faces.push_back({c.tiles[0], c.tiles[1], c.tiles[2]});
        dc.cornerVertex.push_back(c.vertex);
    }
    const std::uint32_t faceCount = std::uint32_t(dc.faces.size());
    for (std::uint32_t f = 0; f < faceCount; ++f)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = dc.faces[f][k], b = dc.faces[f][(k + 1) % 3];
            auto it = edgeOfTiles.find(undirectedEdgeKey(a, b));
            if (it == edgeOfTiles.end())
                throwMeshError("base face " + std::to_string(f) + " has no cut between tiles " +
                               std::to_string(a) + " and " + std::to_string(b));
            DelaunayEdge& e = dc.edges[it->second];
            std::uint32_t& slot = e.faces[e.from == a ? 0 : 1];
            if (slot != kInvalidId)
                throwMeshError("base edge " + std::to_string(it->second) + " has two faces on one side");
            slot = f;
        }
    for (std::uint32_t i = 0; i < dc.edges.size(); ++i) {
        const DelaunayEdge& e = dc.edges[i];
        const int sides = (e.faces[0] != kInvalidId) + (e.faces[1] != kInvalidId);
        if (sides != (e.onBoundary ? 1 : 2))
            throwMeshError("base edge " + std::to_string(i) + " has " + std::to_string(sides) + " faces");
    }

    // Regions: faces of M' between the paths; each holds the corner of exactly one base face.
    const HalfedgeMesh hw(w.toTriangleMesh());
    std::unordered_set<std::uint64_t> pathEdges;
    for (const DelaunayEdge& e : dc.edges)
        for (std::size_t i = 0; i + 1 < e.path.size(); ++i)
            pathEdges.insert(undirectedEdgeKey(e.path[i], e.path[i + 1]));
    const FaceParts parts = facePartsApartFrom(hw, pathEdges);
    const std::vector<std::uint32_t>& region = parts.partOfFace;
    const std::uint32_t regionCount = parts.count;
    if (regionCount != faceCount)
        throwMeshError("the Delaunay paths cut M into " + std::to_string(regionCount) +
                       " regions instead of " + std::to_string(faceCount));
    std::vector<std::uint32_t> faceOfRegion(regionCount, kInvalidId);
    for (std::uint32_t f = 0; f < faceCount; ++f) {
        const VertexId c = dc.cornerVertex[f];
        std::uint32_t r = kInvalidId;
        bool split = false;
        hw.forEachOutgoing(c, [&](HalfedgeId h) {
            std::uint32_t rf = region[HalfedgeMesh::face(h)];
            if (r == kInvalidId)
                r = rf;
            else
                split |= rf != r;
        });
        if (r == kInvalidId || split)
            throwMeshError("a Delaunay path passes through tile corner " + std::to_string(c));
        if (faceOfRegion[r] != kInvalidId)
            throwMeshError("one region holds the corners of base faces " + std::to_string(faceOfRegion[r]) +
                           " and " + std::to_string(f));
        faceOfRegion[r] = f;
    }
    for (FaceId f = 0; f < w.triangles.size(); ++f) w.label[f] = faceOfRegion[region[f]];
    w.rebuildLabelLists(faceCount);
    const std::vector<bool> isBase = baseVertexMarks(dc);
    for (std::uint32_t f = 0; f < faceCount; ++f) {
        std::string problem = regionProblem(dc, f, isBase);
        if (!problem.empty()) throwMeshError(problem);
    }
    return dc;
}

} // namespace mrmesh

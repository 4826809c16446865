// A disk sheet's base complex from its corners (see the header).
#include "codec/encode/remesh/creases/SheetPolygon.h"

#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/parametrization/RegionParametrization.h"
#include "codec/encode/remesh/paths/CutParts.h"
#include "codec/encode/remesh/paths/PathInsertion.h"
#include "codec/encode/remesh/paths/RegionMesh.h"
#include "mesh/HalfedgeMesh.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <numeric>

namespace mrmesh {

namespace {

double smallestAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
    auto angle = [](const Vec3& p, const Vec3& q, const Vec3& r) { return angleBetween(q - p, r - p); };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

// Triangles (indices into points, counter-clockwise like them) of the convex polygon 0..n-1
// whose smallest angle in space is largest.
std::vector<std::array<std::uint32_t, 3>> maxMinAngleTriangulation(const std::vector<Vec3>& points) {
    const std::size_t n = points.size();
    std::vector<double> best(n * n, std::numeric_limits<double>::infinity());
    std::vector<std::uint32_t> split(n * n, 0);
    for (std::size_t gap = 2; gap < n; ++gap)
        for (std::size_t i = 0; i + gap < n; ++i) {
            const std::size_t j = i + gap;
            double value = -1;
            for (std::size_t k = i + 1; k < j; ++k) {
                const double v = std::min(
                    {best[i * n + k], best[k * n + j], smallestAngle(points[i], points[k], points[j])});
                if (v > value) value = v, split[i * n + j] = std::uint32_t(k);
            }
            best[i * n + j] = value;
        }
    std::vector<std::array<std::uint32_t, 3>> out;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
    while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        if (j < i + 2) continue;
        const std::size_t k = split[i * n + j];
        out.push_back({std::uint32_t(i), std::uint32_t(k), std::uint32_t(j)});
        stack.emplace_back(i, k);
        stack.emplace_back(k, j);
    }
    return out;
}

// Loop positions of the polygon's corners: the sheet's corners, completed to three by the
// loop vertices nearest the middle of the longest arcs between them.
std::vector<std::uint32_t> polygonCorners(const DiskPatch& patch,
                                          const std::vector<std::uint8_t>& cornerOfLocal) {
    const std::vector<VertexId>& loop = patch.boundary;
    std::vector<std::uint32_t> chosen;
    for (std::uint32_t i = 0; i < loop.size(); ++i)
        if (cornerOfLocal[loop[i]]) chosen.push_back(i);
    if (chosen.size() >= 3 || loop.size() < 3) return chosen;
    const std::vector<double> arc = patch.boundaryArcLengths();
    const double total = arc.back();
    if (chosen.empty()) chosen.push_back(0);
    while (chosen.size() < 3) {
        // The longest arc from chosen[g] to the next one (cyclically).
        std::size_t g = 0;
        double longest = -1;
        for (std::size_t i = 0; i < chosen.size(); ++i) {
            const double from = arc[chosen[i]];
            const double to = i + 1 < chosen.size() ? arc[chosen[i + 1]] : arc[chosen[0]] + total;
            if (to - from > longest) longest = to - from, g = i;
        }
        const double middle = arc[chosen[g]] + 0.5 * longest;
        std::uint32_t pick = chosen[g];
        double nearest = std::numeric_limits<double>::infinity();
        for (std::uint32_t i = 0; i < loop.size(); ++i) {
            if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) continue;
            const double a = arc[i] < arc[chosen[g]] ? arc[i] + total : arc[i];
            if (std::abs(a - middle) < nearest) nearest = std::abs(a - middle), pick = i;
        }
        if (pick == chosen[g]) break;
        chosen.push_back(pick);
        std::sort(chosen.begin(), chosen.end());
    }
    return chosen;
}

} // namespace

std::optional<Parametrization> polygonParametrization(const TriangleMesh& sheet,
                                                      const std::vector<std::uint8_t>& isCorner,
                                                      const SheetPolygonOptions& options, std::string& why) {
    const HalfedgeMesh he(sheet);
    std::vector<FaceId> faces(sheet.faceCount());
    std::iota(faces.begin(), faces.end(), FaceId(0));
    DiskPatchExtraction ext = tryExtractDiskPatch(he, sheet.positions, faces);
    if (!ext.ok()) {
        why = "not a disk: " + ext.problem;
        return std::nullopt;
    }
    DiskPatch& patch = ext.patch;
    const std::size_t sheetVertices = ext.globalVertex.size();
    splitBoundaryChords(patch); // appends vertices past the sheet's
    std::vector<std::uint8_t> cornerOfLocal(patch.vertexCount(), 0);
    for (VertexId v = 0; v < sheetVertices; ++v) cornerOfLocal[v] = isCorner[ext.globalVertex[v]];
    const std::vector<std::uint32_t> corners = polygonCorners(patch, cornerOfLocal);
    if (corners.size() < 3) {
        why = "a boundary of fewer than three vertices";
        return std::nullopt;
    }
    if (corners.size() > options.maxCorners) {
        why = std::to_string(corners.size()) + " corners";
        return std::nullopt;
    }
    std::vector<VertexId> cornerVertex;
    for (std::uint32_t i : corners) cornerVertex.push_back(patch.boundary[i]);
    BoundaryCondition bc;
    try {
        bc = circleBoundary(patch, cornerVertex);
    } catch (const std::exception& e) {
        why = e.what();
        return std::nullopt;
    }
    HarmonicMapSolver solver(patch, options.harmonic);
    const HarmonicMapResult map = solver.solve(bc);
    if (!map.embedding) {
        why = "the polygon map does not embed: " + map.reason;
        return std::nullopt;
    }

    std::vector<Vec3> points;
    for (VertexId v : cornerVertex) points.push_back(patch.positions[v]);
    const std::vector<std::array<std::uint32_t, 3>> triangles = maxMinAngleTriangulation(points);
    const std::vector<Vec2> polygon = bc.polygon();
    std::vector<PlanarLine> lines;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            // Each diagonal once, from its lower corner; polygon sides are the boundary.
            if (a < b && b - a != 1 && !(a == 0 && b == corners.size() - 1))
                lines.push_back({polygon[a], polygon[b]});
        }
    const PathInsertion ins = insertPlanarLines(patch, map.uv, lines);
    if (!ins.ok()) {
        why = "diagonal insertion: " + ins.problem;
        return std::nullopt;
    }
    std::unordered_set<std::uint64_t> cut;
    for (const std::vector<VertexId>& path : ins.paths)
        for (std::size_t i = 0; i + 1 < path.size(); ++i) cut.insert(undirectedEdgeKey(path[i], path[i + 1]));
    const FaceParts parts = facePartsApartFrom(ins.triangles, cut);
    if (parts.count != triangles.size()) {
        why = "the diagonals cut the sheet into " + std::to_string(parts.count) + " parts, not " +
              std::to_string(triangles.size());
        return std::nullopt;
    }
    // Each part is the triangle whose three corners it touches.
    std::map<std::array<VertexId, 3>, std::uint32_t> triangleOfCorners;
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        std::array<VertexId, 3> key{cornerVertex[triangles[i][0]], cornerVertex[triangles[i][1]],
                                    cornerVertex[triangles[i][2]]};
        std::sort(key.begin(), key.end());
        triangleOfCorners[key] = i;
    }
    std::vector<std::vector<VertexId>> cornersOfPart(parts.count);
    for (FaceId f = 0; f < ins.triangles.size(); ++f)
        for (VertexId v : ins.triangles[f])
            if (v < cornerOfLocal.size() &&
                std::find(cornerVertex.begin(), cornerVertex.end(), v) != cornerVertex.end())
                cornersOfPart[parts.partOfFace[f]].push_back(v);
    std::vector<std::uint32_t> triangleOfPart(parts.count);
    for (std::uint32_t part = 0; part < parts.count; ++part) {
        std::vector<VertexId>& c = cornersOfPart[part];
        std::sort(c.begin(), c.end());
        c.erase(std::unique(c.begin(), c.end()), c.end());
        auto it = c.size() == 3 ? triangleOfCorners.find({c[0], c[1], c[2]}) : triangleOfCorners.end();
        if (it == triangleOfCorners.end()) {
            why = "a part of the sheet touches " + std::to_string(c.size()) + " corners";
            return std::nullopt;
        }
        triangleOfPart[part] = it->second;
    }

    // M' over the sheet's vertex ids, new vertices after them.
    std::vector<VertexId> toSheet(ins.positions.size());
    RegionMesh w;
    w.positions = sheet.positions;
    for (VertexId v = 0; v < toSheet.size(); ++v) {
        if (v < sheetVertices) {
            toSheet[v] = ext.globalVertex[v];
        } else {
            toSheet[v] = VertexId(w.positions.size());
            w.positions.push_back(ins.positions[v]);
        }
    }
    for (FaceId f = 0; f < ins.triangles.size(); ++f) {
        const Triangle& t = ins.triangles[f];
        w.triangles.push_back({toSheet[t[0]], toSheet[t[1]], toSheet[t[2]]});
        w.label.push_back(triangleOfPart[parts.partOfFace[f]]);
    }
    const std::uint32_t regions = std::uint32_t(triangles.size());
    w.rebuildLabelLists(regions);
    Parametrization p;
    for (VertexId v : cornerVertex) p.base.vertexOnMesh.push_back(toSheet[v]);
    for (const auto& t : triangles) p.base.faces.push_back({t[0], t[1], t[2]});
    std::vector<std::uint32_t> all(regions);
    std::iota(all.begin(), all.end(), 0u);
    RegionParametrizationStats rs;
    try {
        parametrizeRegionsOf(w, all, p.base.faces, p.base.vertexOnMesh, p.cornerParams, options.harmonic, rs);
    } catch (const std::exception& e) {
        why = e.what();
        return std::nullopt;
    }
    p.mesh.positions = std::move(w.positions);
    p.mesh.triangles = std::move(w.triangles);
    p.baseFaceOfFace = std::move(w.label);
    p.cornerParams.resize(3 * p.mesh.triangles.size());
    return p;
}

} // namespace mrmesh

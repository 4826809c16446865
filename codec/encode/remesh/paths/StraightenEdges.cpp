// Straightening of the Delaunay edges over quadrilateral harmonic maps (Eck et al. §5.2).
#include "codec/encode/remesh/paths/StraightenEdges.h"

#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/paths/CutParts.h"

#include "mesh/ParallelFor.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <unordered_set>

namespace mrmesh {

namespace {

// Below this many interior edges the helper thread costs more than it saves.
constexpr std::uint64_t kMinEdgesForHelper = 32;
// How far past the next commit the helper may compute.
constexpr std::size_t kLookahead = 64;

// The vertex of base face f that is not on edge {a, b}.
std::uint32_t thirdVertex(const Triangle& f, std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t v : f)
        if (v != a && v != b) return v;
    return kInvalidId;
}

// The expensive half of one straightening, from a copy of the two regions: the new
// triangulation of the quadrilateral, its labels and the new path, or why there is none.
struct Straightening {
    std::string why; // empty: commit it
    RegionPatch rp;
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
    std::vector<std::uint32_t> labels;
    std::vector<VertexId> path; // patch-local
    StraightenStats stats;      // this edge's counters only
    std::exception_ptr error;   // rethrown where the serial loop would have thrown it
};

// Reads dc.mesh only while holding meshLock shared (a commit may be appending to it).
Straightening computeStraightening(const DelaunayComplex& dc, std::uint32_t edgeIndex,
                                   const StraightenOptions& options, std::shared_mutex& meshLock) {
    Straightening out;
    StraightenStats& stats = out.stats;
    const DelaunayEdge& e = dc.edges[edgeIndex];
    const std::uint32_t fa = e.faces[0], fb = e.faces[1];
    const RegionMesh& w = dc.mesh;
    {
        std::shared_lock lock(meshLock);
        std::vector<FaceId> faces = w.facesOfLabel[fa];
        faces.insert(faces.end(), w.facesOfLabel[fb].begin(), w.facesOfLabel[fb].end());
        out.rp = extractRegionPatch(w, faces);
    }
    RegionPatch& rp = out.rp;
    auto fail = [&](std::string why) {
        out.why = std::move(why);
        return std::move(out);
    };
    if (!rp.ok()) return fail("the two regions are not a disk: " + rp.problem);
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
        if (it == localOf.end()) return fail("a quadrilateral corner is not in the two regions");
        corner[k] = it->second;
    }
    BoundaryCondition bc;
    try {
        bc = circleBoundary(rp.patch, corner);
    } catch (const std::invalid_argument& ex) {
        return fail(std::string("quadrilateral boundary: ") + ex.what());
    }
    HarmonicMapSolver solver(rp.patch, options.harmonic);
    HarmonicMapResult map = solver.solve(bc);
    ++stats.harmonicMaps;
    if (map.weightsUsed != options.harmonic.weights) ++stats.weightFallbacks;
    if (!map.embedding) return fail("the quadrilateral map is not an embedding: " + map.reason);
    const PlanarLine diagonal{map.uv[corner[0]], map.uv[corner[2]]};
    PathInsertion ins = insertPlanarLines(rp.patch, map.uv, std::span(&diagonal, 1), options.paths);
    if (!ins.ok()) {
        PathInsertionOptions exact = options.paths;
        exact.snapFraction = 0;
        ins = insertPlanarLines(rp.patch, map.uv, std::span(&diagonal, 1), exact);
        if (!ins.ok()) return fail("cutting the diagonal into M failed: " + ins.problem);
    }
    stats.snappedCrossings += ins.snapped;
    // The new path splits the quadrilateral in two; T_a is the part at baseA.
    const std::vector<VertexId>& path = ins.paths[0];
    std::unordered_set<std::uint64_t> cut;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) cut.insert(undirectedEdgeKey(path[i], path[i + 1]));
    const FaceParts cutParts = facePartsApartFrom(ins.triangles, cut);
    const std::vector<std::uint32_t>& part = cutParts.partOfFace;
    const std::uint32_t parts = cutParts.count;
    if (parts != 2)
        return fail("the new path cuts the quadrilateral into " + std::to_string(parts) + " parts");
    std::uint32_t partA = kInvalidId;
    for (FaceId f = 0; f < ins.triangles.size() && partA == kInvalidId; ++f)
        for (VertexId v : ins.triangles[f])
            if (v == corner[3]) partA = part[f];
    out.labels.resize(ins.triangles.size());
    for (FaceId f = 0; f < ins.triangles.size(); ++f) out.labels[f] = part[f] == partA ? fa : fb;
    out.path = ins.paths[0];
    out.positions = std::move(ins.positions);
    out.triangles = std::move(ins.triangles);
    return out;
}

// The cheap half, in edge order: writes the quadrilateral back, or undoes it when the regions
// it leaves are not triangles. Returns why the edge keeps its old path, or empty.
std::string commitStraightening(DelaunayComplex& dc, std::uint32_t edgeIndex, Straightening& s) {
    if (!s.why.empty()) return s.why;
    DelaunayEdge& e = dc.edges[edgeIndex];
    const std::uint32_t fa = e.faces[0], fb = e.faces[1];
    RegionMesh& w = dc.mesh;
    const RegionPatch& rp = s.rp;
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
    writeBackPatch(w, rp.globalFace, globalVertex, s.positions, s.triangles, s.labels);
    e.path.clear();
    for (VertexId v : s.path) e.path.push_back(globalVertex[v]);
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
    std::vector<std::uint32_t> order; // the interior edges, in index order
    for (std::uint32_t i = 0; i < dc.edges.size(); ++i)
        if (!dc.edges[i].onBoundary) order.push_back(i);
    // An edge reads the two regions beside it, which only the earlier edges of those two base
    // faces change: once they are committed, its expensive half may run beside the commits of
    // others. Commits stay in index order, so the result is the serial one, byte for byte.
    std::vector<std::int64_t> lastDependency(order.size(), -1);
    {
        std::vector<std::int64_t> lastOfFace(dc.faces.size(), -1);
        for (std::size_t p = 0; p < order.size(); ++p)
            for (std::uint32_t f : dc.edges[order[p]].faces) {
                lastDependency[p] = std::max(lastDependency[p], lastOfFace[f]);
                lastOfFace[f] = std::int64_t(p);
            }
    }
    auto record = [&](std::uint32_t edge, Straightening& s, const std::string& why) {
        stats.harmonicMaps += s.stats.harmonicMaps;
        stats.weightFallbacks += s.stats.weightFallbacks;
        stats.chordsSplit += s.stats.chordsSplit;
        stats.snappedCrossings += s.stats.snappedCrossings;
        if (why.empty()) {
            ++stats.straightened;
        } else {
            ++stats.skipped;
            if (stats.skipReasons.size() < 8)
                stats.skipReasons.push_back("edge " + std::to_string(edge) + ": " + why);
        }
    };
    std::shared_mutex meshLock;
    auto compute = [&](std::size_t p) {
        Straightening s;
        try {
            s = computeStraightening(dc, order[p], options, meshLock);
        } catch (...) {
            s.error = std::current_exception();
        }
        return s;
    };
    const bool helper = options.computeAhead && parallelWorkers(order.size(), kMinEdgesForHelper) > 1;
    for (std::uint32_t pass = 0; pass < options.passes; ++pass) {
        if (!helper) {
            for (std::size_t p = 0; p < order.size(); ++p) {
                Straightening s = compute(p);
                if (s.error) std::rethrow_exception(s.error);
                record(order[p], s, commitStraightening(dc, order[p], s));
            }
            continue;
        }
        std::mutex m;
        std::condition_variable changed;
        std::vector<std::optional<Straightening>> ready(order.size());
        std::vector<char> taken(order.size(), 0);
        std::size_t committed = 0;
        bool stop = false;
        // One helper computes ahead, in a window past the next commit, the first edge whose
        // dependencies are committed; the caller's thread computes what it finds untaken.
        std::thread ahead([&] {
            std::unique_lock lock(m);
            while (!stop && committed < order.size()) {
                std::size_t pick = order.size();
                const std::size_t end = std::min(order.size(), committed + kLookahead);
                for (std::size_t q = committed; q < end; ++q)
                    if (!taken[q] && lastDependency[q] < std::int64_t(committed)) {
                        pick = q;
                        break;
                    }
                if (pick == order.size()) {
                    changed.wait(lock);
                    continue;
                }
                taken[pick] = 1;
                lock.unlock();
                Straightening s = compute(pick);
                lock.lock();
                ready[pick] = std::move(s);
                changed.notify_all();
            }
        });
        auto finish = [&] {
            {
                std::lock_guard lock(m);
                stop = true;
            }
            changed.notify_all();
            ahead.join();
        };
        for (std::size_t p = 0; p < order.size(); ++p) {
            Straightening s;
            {
                std::unique_lock lock(m);
                if (!taken[p]) {
                    taken[p] = 1;
                    lock.unlock();
                    s = compute(p);
                } else {
                    changed.wait(lock, [&] { return ready[p].has_value(); });
                    s = std::move(*ready[p]);
                    ready[p].reset();
                }
            }
            if (s.error) {
                finish();
                std::rethrow_exception(s.error);
            }
            std::string why;
            {
                std::unique_lock write(meshLock);
                why = commitStraightening(dc, order[p], s);
            }
            record(order[p], s, why);
            {
                std::lock_guard lock(m);
                committed = p + 1;
            }
            changed.notify_all();
        }
        finish();
    }
    return stats;
}

} // namespace mrmesh

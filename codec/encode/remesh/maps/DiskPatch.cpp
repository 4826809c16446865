// Cutting a topological disk out of a mesh (Eck et al. §4: the domain D of a harmonic map).
#include "codec/encode/remesh/maps/DiskPatch.h"

#include "mesh/Error.h"

#include <numeric>
#include <string>
#include <unordered_map>

namespace mrmesh {

std::vector<std::uint32_t> DiskPatch::boundaryIndices() const {
    std::vector<std::uint32_t> index(positions.size(), kInvalidId);
    for (std::size_t i = 0; i < boundary.size(); ++i) index[boundary[i]] = std::uint32_t(i);
    return index;
}

std::vector<double> DiskPatch::boundaryArcLengths() const {
    std::vector<double> arc(boundary.size() + 1, 0.0);
    for (std::size_t i = 0; i < boundary.size(); ++i)
        arc[i + 1] =
            arc[i] + distance(positions[boundary[i]], positions[boundary[(i + 1) % boundary.size()]]);
    return arc;
}

namespace {

DiskPatchExtraction failure(std::string problem) {
    DiskPatchExtraction e;
    e.problem = std::move(problem);
    return e;
}

} // namespace

DiskPatchExtraction tryExtractDiskPatch(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                                        std::span<const FaceId> faces) {
    if (faces.empty()) return failure("no faces");
    if (positions.size() < mesh.vertexCount()) return failure("fewer positions than mesh vertices");

    std::unordered_map<FaceId, FaceId> localFace;
    localFace.reserve(faces.size() * 2);
    for (FaceId f : faces) {
        if (f >= mesh.faceCount()) return failure("face " + std::to_string(f) + " is not in the mesh");
        if (!localFace.emplace(f, FaceId(localFace.size())).second)
            return failure("face " + std::to_string(f) + " is listed twice");
    }
    auto inPatch = [&](HalfedgeId h) {
        return h != kInvalidId && localFace.count(HalfedgeMesh::face(h)) != 0;
    };

    DiskPatchExtraction e;
    std::unordered_map<VertexId, VertexId> localVertex;
    localVertex.reserve(faces.size() * 2);
    e.patch.triangles.reserve(faces.size());
    for (FaceId f : faces) {
        Triangle t;
        for (int k = 0; k < 3; ++k) {
            VertexId g = mesh.triangles()[f][k];
            auto [it, added] = localVertex.emplace(g, VertexId(e.globalVertex.size()));
            if (added) {
                e.globalVertex.push_back(g);
                e.patch.positions.push_back(positions[g]);
            }
            t[k] = it->second;
        }
        e.patch.triangles.push_back(t);
    }
    e.globalFace.assign(faces.begin(), faces.end());

    // Patch-boundary halfedges: their opposite is missing or outside the patch. A vertex with
    // two of them is a pinch (two fans), which no disk has.
    std::vector<HalfedgeId> boundaryOut(e.globalVertex.size(), kInvalidId);
    std::size_t boundaryHalfedges = 0, interiorHalfedges = 0;
    for (FaceId f : faces)
        for (int k = 0; k < 3; ++k) {
            HalfedgeId h = HalfedgeMesh::faceHalfedge(f, k);
            if (inPatch(mesh.opposite(h))) {
                ++interiorHalfedges;
                continue;
            }
            ++boundaryHalfedges;
            VertexId a = localVertex.at(mesh.from(h));
            if (boundaryOut[a] != kInvalidId)
                return failure("vertex " + std::to_string(mesh.from(h)) +
                               " is on the patch boundary twice (the faces touch at a vertex)");
            boundaryOut[a] = h;
        }
    if (boundaryHalfedges == 0) return failure("the faces form a closed surface, not a disk");

    // Connectivity through shared edges.
    {
        std::vector<char> seen(faces.size(), 0);
        std::vector<FaceId> stack{0};
        seen[0] = 1;
        std::size_t reached = 1;
        while (!stack.empty()) {
            FaceId lf = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                HalfedgeId o = mesh.opposite(HalfedgeMesh::faceHalfedge(faces[lf], k));
                if (!inPatch(o)) continue;
                FaceId n = localFace.at(HalfedgeMesh::face(o));
                if (!seen[n]) {
                    seen[n] = 1;
                    ++reached;
                    stack.push_back(n);
                }
            }
        }
        if (reached != faces.size()) return failure("the faces are not connected through edges");
    }

    // One loop through every boundary halfedge.
    VertexId start = kInvalidId;
    for (VertexId v = 0; v < boundaryOut.size() && start == kInvalidId; ++v)
        if (boundaryOut[v] != kInvalidId) start = v;
    VertexId v = start;
    do {
        e.patch.boundary.push_back(v);
        if (e.patch.boundary.size() > boundaryHalfedges) break;
        v = localVertex.at(mesh.to(boundaryOut[v]));
    } while (v != start);
    if (e.patch.boundary.size() != boundaryHalfedges)
        return failure("the patch has more than one boundary loop (it has holes)");

    const std::int64_t V = std::int64_t(e.globalVertex.size());
    const std::int64_t E = std::int64_t(boundaryHalfedges + interiorHalfedges / 2);
    const std::int64_t F = std::int64_t(faces.size());
    if (V - E + F != 1)
        return failure("Euler characteristic " + std::to_string(V - E + F) +
                       " instead of 1 (the patch has handles)");
    return e;
}

DiskPatchExtraction extractDiskPatch(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                                     std::span<const FaceId> faces) {
    DiskPatchExtraction e = tryExtractDiskPatch(mesh, positions, faces);
    if (!e.ok()) throwMeshError("faces are not a disk: " + e.problem);
    return e;
}

DiskPatch diskPatchFromMesh(const TriangleMesh& mesh) {
    HalfedgeMesh he(mesh);
    std::vector<FaceId> all(mesh.faceCount());
    std::iota(all.begin(), all.end(), FaceId(0));
    DiskPatchExtraction e = extractDiskPatch(he, mesh.positions, all);
    if (e.globalVertex.size() != mesh.vertexCount()) throwMeshError("mesh has unreferenced vertices");
    // Keep the mesh's own vertex numbering, so callers can index patch results by mesh vertex.
    DiskPatch p;
    p.positions = mesh.positions;
    p.triangles = mesh.triangles;
    for (VertexId b : e.patch.boundary) p.boundary.push_back(e.globalVertex[b]);
    return p;
}

} // namespace mrmesh

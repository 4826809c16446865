// Cutting regions of M' out and writing refined regions back (Eck et al. §5.2 and §6).
#include "codec/encode/remesh/paths/RegionMesh.h"

#include "mesh/Error.h"
#include "mesh/HalfedgeMesh.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace mrmesh {

void RegionMesh::rebuildLabelLists(std::uint32_t labelCount) {
    facesOfLabel.assign(labelCount, {});
    for (FaceId f = 0; f < triangles.size(); ++f)
        if (label[f] < labelCount) facesOfLabel[label[f]].push_back(f);
}

RegionPatch extractRegionPatch(const RegionMesh& mesh, std::span<const FaceId> faces) {
    RegionPatch out;
    if (faces.empty()) {
        out.problem = "the region has no faces";
        return out;
    }
    // A compact copy of the region, so that the halfedge structure is as small as the region.
    TriangleMesh local;
    std::unordered_map<VertexId, VertexId> localOf;
    localOf.reserve(faces.size() * 2);
    std::vector<VertexId> compactToGlobal;
    local.triangles.reserve(faces.size());
    for (FaceId f : faces) {
        Triangle t;
        for (int k = 0; k < 3; ++k) {
            auto [it, added] = localOf.emplace(mesh.triangles[f][k], VertexId(compactToGlobal.size()));
            if (added) {
                compactToGlobal.push_back(mesh.triangles[f][k]);
                local.positions.push_back(mesh.positions[mesh.triangles[f][k]]);
            }
            t[k] = it->second;
        }
        local.triangles.push_back(t);
    }
    HalfedgeMesh he;
    try {
        he = HalfedgeMesh(local);
    } catch (const Error& e) {
        out.problem = e.what();
        return out;
    }
    std::vector<FaceId> all(local.faceCount());
    std::iota(all.begin(), all.end(), FaceId(0));
    DiskPatchExtraction e = tryExtractDiskPatch(he, local.positions, all);
    if (!e.ok()) {
        out.problem = e.problem;
        return out;
    }
    out.patch = std::move(e.patch);
    out.globalVertex.resize(e.globalVertex.size());
    for (std::size_t i = 0; i < e.globalVertex.size(); ++i)
        out.globalVertex[i] = compactToGlobal[e.globalVertex[i]];
    out.globalFace.resize(e.globalFace.size());
    for (std::size_t i = 0; i < e.globalFace.size(); ++i) out.globalFace[i] = faces[e.globalFace[i]];
    return out;
}

std::vector<FaceId> writeBackPatch(RegionMesh& mesh, std::span<const FaceId> oldFaces,
                                   std::vector<VertexId>& globalVertex, const std::vector<Vec3>& positions,
                                   const std::vector<Triangle>& triangles,
                                   const std::vector<std::uint32_t>& labels) {
    if (triangles.size() < oldFaces.size()) throwMeshError("a region refinement would remove faces");
    for (std::size_t i = globalVertex.size(); i < positions.size(); ++i) {
        globalVertex.push_back(VertexId(mesh.positions.size()));
        mesh.positions.push_back(positions[i]);
    }
    std::vector<std::uint32_t> touched;
    for (FaceId f : oldFaces) touched.push_back(mesh.label[f]);
    std::vector<FaceId> slots(oldFaces.begin(), oldFaces.end());
    std::sort(slots.begin(), slots.end());
    std::vector<FaceId> placed;
    placed.reserve(triangles.size());
    for (std::size_t j = 0; j < triangles.size(); ++j) {
        Triangle t{globalVertex[triangles[j][0]], globalVertex[triangles[j][1]],
                   globalVertex[triangles[j][2]]};
        FaceId f;
        if (j < slots.size()) {
            f = slots[j];
            mesh.triangles[f] = t;
            mesh.label[f] = labels[j];
        } else {
            f = FaceId(mesh.triangles.size());
            mesh.triangles.push_back(t);
            mesh.label.push_back(labels[j]);
        }
        placed.push_back(f);
    }
    // The lists of the old faces' labels lose the old faces; the new faces join their labels.
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (std::uint32_t l : touched) {
        if (l >= mesh.facesOfLabel.size()) continue;
        std::vector<FaceId>& list = mesh.facesOfLabel[l];
        list.erase(
            std::remove_if(list.begin(), list.end(),
                           [&](FaceId f) { return std::binary_search(slots.begin(), slots.end(), f); }),
            list.end());
    }
    for (std::size_t j = 0; j < placed.size(); ++j)
        if (labels[j] < mesh.facesOfLabel.size()) mesh.facesOfLabel[labels[j]].push_back(placed[j]);
    return placed;
}

} // namespace mrmesh

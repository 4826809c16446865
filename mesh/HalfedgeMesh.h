// Halfedge adjacency over a manifold, consistently oriented triangle mesh: O(1) neighbour
// queries for the encoder (tiles, harmonic maps, parametrization).
//
// Halfedges are implicit: halfedge 3f+k runs from corner k of face f to corner k+1, so
// next/prev/face need no storage; only the opposite of each halfedge and one outgoing
// halfedge per vertex are stored. A boundary halfedge has no opposite (kInvalidId).
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

using HalfedgeId = std::uint32_t;

class HalfedgeMesh {
  public:
    HalfedgeMesh() = default;
    // Throws Error(Mesh) when the mesh is not a manifold oriented triangle mesh, naming the
    // first offending edge or vertex. Unreferenced vertices are allowed (they have no halfedge).
    explicit HalfedgeMesh(const TriangleMesh& mesh);

    std::uint32_t vertexCount() const { return std::uint32_t(vertexHalfedge_.size()); }
    std::uint32_t faceCount() const { return std::uint32_t(triangles_.size()); }
    std::uint32_t halfedgeCount() const { return std::uint32_t(opposite_.size()); }
    const std::vector<Triangle>& triangles() const { return triangles_; }

    static HalfedgeId next(HalfedgeId h) { return h % 3 == 2 ? h - 2 : h + 1; }
    static HalfedgeId prev(HalfedgeId h) { return h % 3 == 0 ? h + 2 : h - 1; }
    static FaceId face(HalfedgeId h) { return h / 3; }
    static HalfedgeId faceHalfedge(FaceId f, int corner) { return 3 * f + HalfedgeId(corner); }
    HalfedgeId opposite(HalfedgeId h) const { return opposite_[h]; }
    VertexId from(HalfedgeId h) const { return triangles_[h / 3][h % 3]; }
    VertexId to(HalfedgeId h) const { return triangles_[h / 3][(h % 3 + 1) % 3]; }
    bool isBoundaryHalfedge(HalfedgeId h) const { return opposite_[h] == kInvalidId; }

    // An outgoing halfedge of v; on the boundary, the one with no opposite, so that turning
    // counter-clockwise from it (ccwOutgoing) visits every face around v exactly once.
    HalfedgeId vertexHalfedge(VertexId v) const { return vertexHalfedge_[v]; }
    bool isIsolated(VertexId v) const { return vertexHalfedge_[v] == kInvalidId; }
    bool isBoundaryVertex(VertexId v) const {
        return !isIsolated(v) && isBoundaryHalfedge(vertexHalfedge_[v]);
    }
    // The next outgoing halfedge of from(h) counter-clockwise, or kInvalidId past the boundary.
    HalfedgeId ccwOutgoing(HalfedgeId h) const { return opposite_[prev(h)]; }
    // Number of edges at v (faces + 1 on the boundary).
    std::uint32_t valence(VertexId v) const;

    template <class F> void forEachOutgoing(VertexId v, F&& f) const {
        HalfedgeId start = vertexHalfedge_[v];
        if (start == kInvalidId) return;
        HalfedgeId h = start;
        do {
            f(h);
            h = ccwOutgoing(h);
        } while (h != kInvalidId && h != start);
    }

    // The boundary halfedge that continues the boundary loop after h (h must be a boundary halfedge).
    HalfedgeId nextBoundaryHalfedge(HalfedgeId h) const;
    // Every boundary loop as its halfedges in order; loops start at their lowest halfedge id.
    std::vector<std::vector<HalfedgeId>> boundaryLoops() const;

    // Component of each face (faces joined through shared edges), numbered by lowest face.
    const std::vector<std::uint32_t>& faceComponents() const { return faceComponent_; }
    std::uint32_t componentCount() const { return componentCount_; }

  private:
    std::vector<Triangle> triangles_;
    std::vector<HalfedgeId> opposite_;
    std::vector<HalfedgeId> vertexHalfedge_;
    std::vector<std::uint32_t> faceComponent_;
    std::uint32_t componentCount_ = 0;
};

} // namespace mrmesh

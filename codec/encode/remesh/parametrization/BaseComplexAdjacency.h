// Adjacency of the base complex K⁰ and the identification of points shared by base faces.
//
// Eck et al. §3/§6 embed K⁰ in R^m with base vertex i at the i-th basis vector, so a point of
// K⁰ is the vector of its weights on the base vertices, whatever face it is written in. A
// BasePoint on a base edge or vertex therefore has one meaning in every face containing it:
// the weights of the same base vertices. This assumes K⁰ is a simplicial complex (no two
// edges with the same endpoints), which the tiling of §5 guarantees.
#pragma once

#include "codec/encode/remesh/parametrization/Parametrization.h"

#include <optional>
#include <span>
#include <vector>

namespace mrmesh {

class BaseComplexAdjacency {
  public:
    BaseComplexAdjacency() = default;
    // Throws Error(Mesh) when an edge of K⁰ has more than two faces or a face repeats a vertex.
    explicit BaseComplexAdjacency(const BaseComplex& base);

    std::uint32_t faceCount() const { return std::uint32_t(faces_.size()); }
    const Triangle& face(std::uint32_t f) const { return faces_[f]; }
    // Edge k of face f runs from corner k to corner k+1. Its other side as 3g + l (the
    // edge from corner l of face g), or kInvalidId on the boundary of K⁰.
    std::uint32_t oppositeEdge(std::uint32_t f, int k) const { return opposite_[3 * f + k]; }
    // Faces around base vertex v, ascending.
    std::span<const std::uint32_t> facesOfVertex(VertexId v) const {
        return {vertexFaces_.data() + vertexStart_[v], vertexStart_[v + 1] - vertexStart_[v]};
    }

    // Weights below `tolerance` count as zero: that is how a point is recognised as lying on
    // a base edge or vertex.
    static constexpr double kSupportTolerance = 1e-12;

    // p's coordinates in base face g, or nothing when g does not contain p. Coordinates of
    // corners p does not touch are exactly 0 (tiny weights are dropped and the rest
    // renormalised), so the result lies exactly on g's edge; other weights are copied exactly.
    std::optional<Barycentric> expressIn(const BasePoint& p, std::uint32_t g) const;
    // p written in the lowest-numbered base face containing it. Evaluating ρ always in that
    // face makes a point shared by two faces map to bit-identical 3D positions.
    BasePoint canonical(const BasePoint& p) const;

  private:
    std::vector<Triangle> faces_;
    std::vector<std::uint32_t> opposite_;
    std::vector<std::uint32_t> vertexStart_, vertexFaces_;
};

} // namespace mrmesh

// Piecewise linear harmonic maps h : D -> P of a disk onto a convex polygon (Eck et al. §4):
// the minimiser of the spring energy (1) with the boundary fixed by g.
//
// Eq. (1)'s cotangent springs can be negative, and then the linear map may fold (the paper
// met it 3 times in 1000 maps and fell back to uniform springs). We fall back to Floater's
// mean-value weights instead: positive, so by Tutte/Floater the map is an embedding for a
// convex boundary - unless an interior edge joins two vertices of one polygon side, where no
// linear map embeds; that case is reported (splitBoundaryChords removes it).
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/maps/Vec2.h"

#include <Eigen/SparseCore>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace mrmesh {

enum class SpringWeights {
    Cotangent, // eq. (1): kappa_ij = sum over the faces at {i,j} of (L_ik^2 + L_jk^2 - L_ij^2) / Area_ijk
    MeanValue, // Floater 2003: w_ij = (tan(alpha/2) + tan(beta/2)) / L_ij, angles at i; not symmetric
    Uniform,   // kappa_ij = 1 (Kent et al.; the paper's fallback)
};

const char* springWeightsName(SpringWeights weights);

struct HarmonicMapOptions {
    SpringWeights weights = SpringWeights::Cotangent;
    // When the map with `weights` is not an embedding, retry with mean-value weights (and with
    // uniform ones if mean-value weights are undefined on degenerate triangles).
    bool fallbackToMeanValue = true;
};

struct HarmonicMapResult {
    std::vector<Vec2> uv; // image of every patch vertex
    SpringWeights weightsUsed = SpringWeights::Cotangent;
    bool embedding = false;
    std::string reason;         // why the result is not an embedding; empty when it is
    std::string fallbackReason; // why the requested weights were abandoned; empty if they were not
};

// W(i, j) = weight of neighbour j in vertex i's equation sum_j W(i,j) (h(i) - h(j)) = 0,
// over all patch vertices (zero where there is no edge). Symmetric except for MeanValue.
Eigen::SparseMatrix<double, Eigen::RowMajor> springWeightMatrix(const DiskPatch& patch,
                                                                SpringWeights weights);

// Combinatorial obstruction to any linear embedding with this boundary: an interior edge
// whose endpoints lie on one polygon side, or a triangle with all three there. Empty if none.
std::string linearEmbeddingObstruction(const DiskPatch& patch, const BoundaryCondition& boundary);

// Whether uv embeds the patch: boundary condition valid (boundaryConditionProblem), no
// obstruction, and every image triangle strictly counter-clockwise by an exact predicate
// (with a convex boundary this means every point of P is covered exactly once).
std::string embeddingProblem(const DiskPatch& patch, const BoundaryCondition& boundary,
                             const std::vector<Vec2>& uv);

// Factorises the interior system once per weight kind for a patch's connectivity and geometry,
// then maps any number of boundary conditions by back-substitution. The system is
// L_II h_I = W_IB g (both coordinates at once), L = diag(row sums of W) - W; Cotangent and
// Uniform are symmetric positive definite (SimplicialLDLT), MeanValue is not (SparseLU).
class HarmonicMapSolver {
  public:
    explicit HarmonicMapSolver(DiskPatch patch, HarmonicMapOptions options = {});
    ~HarmonicMapSolver();
    HarmonicMapSolver(HarmonicMapSolver&&) noexcept;
    HarmonicMapSolver& operator=(HarmonicMapSolver&&) noexcept;

    const DiskPatch& patch() const { return patch_; }
    const HarmonicMapOptions& options() const { return options_; }

    // boundary.positions follow patch().boundary. Applies the fallback of the options.
    HarmonicMapResult solve(const BoundaryCondition& boundary);
    // The linear map with these weights, unchecked; empty when the system cannot be
    // factorised (degenerate triangles make the weights undefined).
    std::vector<Vec2> solveWith(SpringWeights weights, const std::vector<Vec2>& boundaryPositions);

  private:
    struct System;
    System& system(SpringWeights weights);

    DiskPatch patch_;
    HarmonicMapOptions options_;
    std::vector<std::uint32_t> interiorIndex_; // patch vertex -> interior unknown, kInvalidId on the boundary
    std::vector<VertexId> interiorVertices_;
    std::vector<std::uint32_t> boundaryIndex_; // patch vertex -> loop index
    std::array<std::unique_ptr<System>, 3> systems_;
};

// One-call form of HarmonicMapSolver(patch, options).solve(boundary).
HarmonicMapResult computeHarmonicMap(const DiskPatch& patch, const BoundaryCondition& boundary,
                                     HarmonicMapOptions options = {});

} // namespace mrmesh

// Queries on the parametrization ρ: K⁰ → M of Eck et al. §6: checking that stored data is a
// parametrization, evaluating ρ and ρ⁻¹, and the trivial parametrization K⁰ = M.
#pragma once

#include "codec/encode/remesh/parametrization/BaseComplexAdjacency.h"
#include "codec/encode/remesh/parametrization/ParamTriangleGrid.h"
#include "codec/encode/remesh/parametrization/Parametrization.h"

#include <string>
#include <vector>

namespace mrmesh {

// Every face of M is its own base face (corner params are unit barycentrics). The fallback
// when tiling fails; also the exact J = 0 reference of §7.2 (M^0 = M, error 0).
Parametrization trivialParametrization(const TriangleMesh& mesh);

struct ParametrizationCheckOptions {
    double areaTolerance = 1e-9;  // relative: |Σ param areas − base face area| / base face area
    double pointTolerance = 1e-9; // barycentric distance between two writings of one point
};

// A description of the first violated property, or empty when `p` is a parametrization:
// sizes agree; every M' face has positively oriented corner params inside its base face;
// the params of each base face's M' faces sum to the base face's area (with positive
// orientation this means they tile it); every writing of one M' vertex (its corners, in
// whichever base faces) is the same point of K⁰; and each base vertex's M' vertex is the
// only one mapped to that base vertex.
std::string parametrizationProblem(const Parametrization& p, const ParametrizationCheckOptions& options = {});
// Throws Error(Mesh) with parametrizationProblem's description.
void validateParametrization(const Parametrization& p, const ParametrizationCheckOptions& options = {});

// Point location and evaluation over a parametrization, which must outlive this object.
// Construction is O(|M'|); every query is O(1) expected.
class ParametrizationQueries {
  public:
    explicit ParametrizationQueries(const Parametrization& p);

    const Parametrization& parametrization() const { return *p_; }
    const BaseComplexAdjacency& adjacency() const { return adjacency_; }
    std::uint32_t baseFaceCount() const { return adjacency_.faceCount(); }
    // The M' faces in base face f, ascending, and their param triangles (same order).
    const std::vector<FaceId>& facesOfBaseFace(std::uint32_t f) const { return facesOfBase_[f]; }
    const ParamTriangleGrid& gridOfBaseFace(std::uint32_t f) const { return grids_[f]; }
    ParamTriangle paramTriangle(FaceId f) const;
    // 3D area of M' face f per unit of param area (in the frame of ParamTriangleGrid.h):
    // ρ is affine on the face, so every part of it is stretched by the same factor.
    double areaDensity(FaceId f) const { return density_[f]; }

    // ρ: the point of M' a point of K⁰ maps to. A point shared by several base faces is
    // located in the lowest-numbered one, so all its writings give identical results.
    MeshPoint locate(const BasePoint& x) const;
    Vec3 evaluate(const BasePoint& x) const { return position(locate(x)); }
    // ρ restricted to base face x.baseFace, without moving x to its canonical face.
    MeshPoint locateInFace(const BasePoint& x) const;
    Vec3 position(const MeshPoint& y) const;
    // ρ⁻¹: linear on each face of M'.
    BasePoint inverse(const MeshPoint& y) const;

  private:
    const Parametrization* p_;
    BaseComplexAdjacency adjacency_;
    std::vector<std::vector<FaceId>> facesOfBase_;
    std::vector<ParamTriangleGrid> grids_;
    std::vector<double> density_;
};

} // namespace mrmesh

// The parametrization ρ: K⁰ → M of §6 (Eck et al.), stored as data.
//
// §5.2 refines M into M' so that every base edge is a chain of edges of M' (the surface is
// unchanged: M' only adds vertices on M's edges and faces). Every face of M' then lies in
// exactly one base face F, and ρ⁻¹ is linear on it: its corners have barycentric
// coordinates in F. ρ⁻¹ is therefore given by those corner coordinates, and ρ by locating
// a point of F among the images of F's faces and interpolating in 3D.
#pragma once

#include "mesh/TriangleMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mrmesh {

using Barycentric = std::array<double, 3>;

// The base complex K⁰: one vertex per node of the triangulation T₁…T_r, one face per region.
struct BaseComplex {
    std::vector<Triangle> faces;        // oriented like M
    std::vector<VertexId> vertexOnMesh; // the M' vertex each base vertex sits on
    std::size_t vertexCount() const { return vertexOnMesh.size(); }
};

struct Parametrization {
    TriangleMesh mesh; // M': M refined to contain the base edges; same surface as M
    BaseComplex base;
    std::vector<std::uint32_t> baseFaceOfFace; // per face of M': the base face containing it
    // Barycentric coordinates, with respect to base.faces[baseFaceOfFace[f]], of corner k of
    // face f of M': cornerParams[3 * f + k]. Images of the faces of one base face tile it
    // without overlap, positively oriented; corners on a base edge agree between the two
    // base faces (they are the same fraction along the edge).
    std::vector<Barycentric> cornerParams;
};

// A point of K⁰ and a point of M'.
struct BasePoint {
    std::uint32_t baseFace = kInvalidId;
    Barycentric bary{};
};
struct MeshPoint {
    FaceId face = kInvalidId;
    Barycentric bary{};
};

} // namespace mrmesh

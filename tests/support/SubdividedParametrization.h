// Parametrizations known exactly, for the tests of §6-7.2: a coarse mesh is the base complex
// K⁰, each base face is split s times 4-to-1 (the regular lattice of 2^s steps per edge),
// and M' is that lattice mapped onto a surface by a smooth function.
#pragma once

#include "codec/encode/remesh/parametrization/Parametrization.h"

#include <functional>
#include <string>
#include <vector>

namespace mrmesh::test {

struct SubdividedParametrizationOptions {
    int splits = 2;
    // Params of the fine vertices moved inside their base face by a projective map (weights
    // per base vertex, so both sides of a base edge agree): parametric and geometric
    // sampling then differ. Without it, the params are the lattice points themselves.
    bool warp = false;
    // Where a point of the coarse mesh goes on the surface; identity when empty.
    std::function<Vec3(const Vec3&)> shape;
};

// base must be a manifold oriented mesh without unreferenced vertices; base vertex v of the
// result is coarse vertex v.
Parametrization subdividedParametrization(const TriangleMesh& base,
                                          const SubdividedParametrizationOptions& options);

// The lattice weight of base vertex v in the warp (for tests that need the exact map).
double warpWeight(VertexId v);

TriangleMesh octahedron(); // closed, genus 0, outward, centred at the origin

// The coarse bases the tests run on, each with a smooth shape function: octahedron and
// icosahedron pushed onto a sphere (the latter with a bump), a tetrahedron on a sphere, a
// disk of six triangles with a bump, an 8x4 torus, and two components (tetrahedron + cube).
struct CoarseCase {
    std::string name;
    TriangleMesh base;
    std::function<Vec3(const Vec3&)> shape;
};
std::vector<CoarseCase> coarseCases();

} // namespace mrmesh::test

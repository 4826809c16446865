// Disk patches for the harmonic-map tests: planar, curved and deliberately awkward ones.
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"
#include "mesh/HalfedgeMesh.h"
#include "support/Shapes.h"

#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace mrmesh::test {

// The faces of a mesh whose centroid satisfies keep, as a disk patch.
inline DiskPatch patchWhere(const TriangleMesh& mesh, const std::function<bool(const Vec3&)>& keep) {
    HalfedgeMesh he(mesh);
    std::vector<FaceId> faces;
    for (FaceId f = 0; f < mesh.faceCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        Vec3 c = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
        if (keep(c)) faces.push_back(f);
    }
    return extractDiskPatch(he, mesh.positions, faces).patch;
}

inline DiskPatch icosphereCap() {
    return patchWhere(icosphere(3), [](const Vec3& c) { return c.z > 0.2; });
}

// Outer upper quarter of a torus: half the ring and the top of the tube.
inline DiskPatch torusPiece() {
    return patchWhere(torus(32, 16), [](const Vec3& c) { return c.x > 0.05 && c.z > 0.02; });
}

// Unit square grid with interior vertices jittered in the plane and boundary vertices
// jittered along their side, so the boundary stays the square (corners fixed).
inline TriangleMesh jitteredGrid(int n, double amount, unsigned seed) {
    TriangleMesh g = grid(n, n);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-amount / n, amount / n);
    for (Vec3& p : g.positions) {
        const bool onX = p.x == 0 || p.x == 1, onY = p.y == 0 || p.y == 1;
        if (!onX) p.x += u(rng);
        if (!onY) p.y += u(rng);
    }
    return g;
}

// A bumpy height field over a jittered grid, with noise.
inline TriangleMesh bumpySurface(int n, unsigned seed) {
    TriangleMesh g = jitteredGrid(n, 0.2, seed);
    std::mt19937 rng(seed + 1);
    std::uniform_real_distribution<double> noise(-0.01, 0.01);
    for (Vec3& p : g.positions) p.z = 0.15 * std::sin(4 * p.x) * std::cos(3 * p.y) + noise(rng);
    return g;
}

} // namespace mrmesh::test

// Built shapes with known topology for the tests.
#pragma once

#include "mesh/TriangleMesh.h"

namespace mrmesh::test {

TriangleMesh tetrahedron(); // closed, genus 0, outward
TriangleMesh cube();        // 8 vertices, 12 triangles, outward
TriangleMesh torus(int ringSegments, int tubeSegments, double R = 1.0, double r = 0.3); // genus 1
TriangleMesh disk(int rings, int segments);                    // planar unit disk in z = 0, one boundary loop
TriangleMesh grid(int nx, int ny, double size = 1.0);          // planar square [0,size]^2 in z = 0, normal +z
TriangleMesh icosphere(int subdivisions, double radius = 1.0); // closed, genus 0
TriangleMesh twoComponents();                                  // a tetrahedron and a translated cube
TriangleMesh pinchedTetrahedra();                              // two tetrahedra sharing one vertex
// A fan of `segments` triangles around the apex (0,0,1) over the unit circle in z = 0: one
// vertex of valence `segments`. Open, it is a disk; closed, a second fan under it (another hub).
TriangleMesh cone(int segments, bool closed);
TriangleMesh translated(TriangleMesh mesh, const Vec3& offset);
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b);

} // namespace mrmesh::test

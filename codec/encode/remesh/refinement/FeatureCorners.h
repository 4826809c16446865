// Sharp corners of a mesh: the points where a harmonic chart is singular unless a base vertex
// sits there (Eck et al. §6 maps each base face's sides to straight lines; a corner inside a
// side or a face leaves ρ^J converging as h^(θ/π) instead of h²).
//
// Feature edges are the boundary edges and the interior edges whose dihedral angle (between
// the two face normals) exceeds the feature angle. A vertex is a corner when
//  - one or at least three feature edges meet there (a crease ends, or creases and the
//    boundary meet),
//  - two feature edges meet there at a turn sharper than the feature angle (a kink in a crease
//    or in the boundary).
// Angle deficits alone do not make corners: on low-poly shapes nearly every vertex has a large
// one, and making them all base vertices multiplied the base faces without lowering the error
// (cat_head: 95 base faces instead of 23 at ε1 = 0.5%).
#pragma once

#include "mesh/TriangleMesh.h"

#include <vector>

namespace mrmesh {

struct FeatureCorner {
    VertexId vertex = kInvalidId;
    double sharpness = 0; // radians: the largest of the angles that made it a corner (π for a crease end)
};

// featureAngle in radians, in (0, π). Sharpest first. Zero-area faces make no feature edge.
std::vector<FeatureCorner> sharpCorners(const TriangleMesh& mesh, double featureAngle);

} // namespace mrmesh

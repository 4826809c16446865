// --feature-angle for the commands that remesh: the dihedral (and turning) angle above which
// an edge is a crease and a vertex a corner the refinement of K⁰ makes a base vertex
// (codec/encode/remesh/refinement/FeatureCorners.h). Degrees, or "off"; parsed by
// parseFeatureAngle (api/OptionText.h).
#pragma once

namespace mrmesh::cli {

inline constexpr const char* kFeatureAngleHelp =
    "Dihedral/turning angle in degrees above which a vertex is a sharp corner that the base complex "
    "may get a vertex at when refined where the error is; 'off' (the default) disables";

// --knots (codec/encode/remesh/resampling/KnotFitting.h).
inline constexpr const char* kKnotsHelp =
    "Vertices of the remesh: 'fit' (the default) moves those of a level that misses eps1 by less than "
    "2 times off the surface where that lowers the exact error, so that a coarser level meets eps1; "
    "'interpolate' keeps every vertex on the input surface (Eck et al. section 7)";

// --crease-angle (codec/encode/remesh/creases/): experimental, off by default.
inline constexpr const char* kCreaseAngleHelp =
    "Experimental: dihedral angle in degrees above which the mesh is cut open along its creases "
    "before tiling and glued back, so that base edges run along every crease; when that fails, "
    "the mesh is remeshed uncut. 'off' (the default) disables";

} // namespace mrmesh::cli

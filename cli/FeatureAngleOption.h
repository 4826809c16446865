// --feature-angle for the commands that remesh: the dihedral (and turning) angle above which
// an edge is a crease and a vertex a corner the refinement of K⁰ makes a base vertex
// (codec/encode/remesh/refinement/FeatureCorners.h). Degrees, or "off".
#pragma once

#include "mesh/Error.h"

#include <charconv>
#include <numbers>
#include <string>

namespace mrmesh::cli {

inline constexpr const char* kFeatureAngleHelp =
    "Dihedral/turning angle in degrees above which a vertex is a sharp corner that the base complex "
    "may get a vertex at when refined where the error is; 'off' (the default) disables";

// Radians; 0 for "off".
inline double parseFeatureAngle(const std::string& s) {
    if (s == "off") return 0;
    double degrees = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), degrees);
    if (ec != std::errc() || end != s.data() + s.size() || !(degrees > 0 && degrees < 180))
        throw Error(ErrorKind::Usage,
                    "--feature-angle: '" + s + "' is not 'off' or a number of degrees in (0, 180)");
    return degrees * std::numbers::pi / 180;
}

} // namespace mrmesh::cli

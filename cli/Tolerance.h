// Lengths given on the command line: "0.5%" is a fraction of the bounding-box diagonal,
// a plain number an absolute length in the mesh's units.
#pragma once

#include <string>

namespace mrmesh::cli {

struct Tolerance {
    double value = 0;
    bool relative = false; // value is a percentage of the diagonal
    double absolute(double diagonal) const { return relative ? value / 100.0 * diagonal : value; }
};

// Throws Error(Usage) for anything but a finite non-negative number with an optional '%'.
Tolerance parseTolerance(const std::string& text, const std::string& optionName);

} // namespace mrmesh::cli

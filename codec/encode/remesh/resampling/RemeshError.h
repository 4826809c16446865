// The exact remeshing error max_{x ∈ K⁰} ‖ρ(x) − ρ^J(x)‖ and the choice of J (Eck et al. §7.2).
#pragma once

#include "codec/encode/remesh/resampling/Resampling.h"

#include <cstdint>
#include <vector>

namespace mrmesh {

struct RemeshErrorReport {
    double maxError = 0;
    Vec3 where{};         // ρ(x) at the worst point x
    BasePoint whereParam; // the worst point x
    std::uint64_t pointsEvaluated = 0;
    std::uint64_t meshVertices = 0;           // M' vertices evaluated (once per base face they are in)
    std::uint64_t knots = 0;                  // knots evaluated (once per base face they are in)
    std::uint64_t crossings = 0;              // crossings of an M' edge with a K^J edge
    std::vector<double> maxErrorOfBaseFace;   // the same maximum within each base face
    std::vector<Barycentric> whereInBaseFace; // and where in the face it is
};

// E = ρ − ρ^J is affine on every cell of the overlay π ∪ K^J, so ‖E‖ is convex there and its
// maximum is at an overlay vertex: an M' vertex, a knot, or a crossing of an M' edge with a
// K^J edge. All of them are evaluated, per base face, in O(|M'| + |K^J| + crossings) expected
// time (edges are bucketed into the cells of a uniform grid they pass through).
RemeshErrorReport remeshError(const ParametrizationQueries& rho, const Remesh& remesh);

struct LevelChoiceOptions {
    int minLevel = 0;
    int maxLevel = 8;
    ResamplingOptions resampling;
};

struct LevelChoice {
    Remesh remesh; // at the chosen level
    RemeshErrorReport error;
    std::vector<double> errorPerLevel; // index j - minLevel
};

// The smallest J in [minLevel, maxLevel] with remesh error ≤ epsilon1 (an absolute length).
// Throws Error(Mesh) naming the best error reached when maxLevel does not suffice.
LevelChoice chooseSubdivisionLevel(const ParametrizationQueries& rho, double epsilon1,
                                   const LevelChoiceOptions& options = {});

} // namespace mrmesh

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

// A K^J vertex's share of the error samples around it: Σ φ(x)·(ρ(x) − ρ^J(x)) and Σ φ(x) over
// the overlay vertices x of its star, φ its hat function (KnotFitting.h moves it by their ratio).
struct KnotResidual {
    VertexId vertex = kInvalidId;
    Vec3 weightedResidual{};
    double weight = 0;
};

// E = ρ − ρ^J is affine on every cell of the overlay π ∪ K^J, so ‖E‖ is convex there and its
// maximum is at an overlay vertex: an M' vertex, a knot, or a crossing of an M' edge with a
// K^J edge. All of them are evaluated, per base face, in O(|M'| + |K^J| + crossings) expected
// time (edges are bucketed into the cells of a uniform grid they pass through).
// With residualsOfBaseFace, each base face's samples are also summed per K^J vertex (sorted by
// vertex), so that a caller merging them in face order gets the same sums on any thread count.
RemeshErrorReport remeshError(const ParametrizationQueries& rho, const Remesh& remesh,
                              std::vector<std::vector<KnotResidual>>* residualsOfBaseFace = nullptr);

// KnotFitting.h: how far the knots of a level that misses ε1 may be moved off ρ.
struct KnotFittingOptions {
    int maxRounds = 2; // 0 keeps the interpolating positions of Eck et al. §7
    // A round is kept only when it lowers the L∞ error by at least this fraction.
    double minGain = 0.01;
    // chooseSubdivisionLevel fits a level only when its interpolating error is within this
    // factor of ε1: centring a one-sided error halves it at best (on the shared meshes fitting
    // gained from a few percent to 1.6 times), so a level further off is not worth evaluating.
    double withinFactor = 2;
};

struct LevelChoiceOptions {
    int minLevel = 0;
    int maxLevel = 8;
    ResamplingOptions resampling;
    KnotFittingOptions fitting; // a level that misses ε1 interpolating is fitted before J goes up
};

struct LevelChoice {
    Remesh remesh; // at the chosen level
    RemeshErrorReport error;
    std::vector<double> errorPerLevel; // index j - minLevel (fitted where fitted)
    int fittingRounds = 0;             // knot fitting rounds kept at the chosen level
    bool met = false;                  // the remesh meets ε1 (always, from chooseSubdivisionLevel)
};

// The smallest J in [minLevel, maxLevel] with remesh error ≤ epsilon1 (an absolute length).
// Throws Error(Mesh) naming the best error reached when maxLevel does not suffice.
LevelChoice chooseSubdivisionLevel(const ParametrizationQueries& rho, double epsilon1,
                                   const LevelChoiceOptions& options = {});
// The same without the throw: met = false and the remesh of maxLevel when no level meets ε1.
LevelChoice searchSubdivisionLevel(const ParametrizationQueries& rho, double epsilon1,
                                   const LevelChoiceOptions& options = {});

} // namespace mrmesh

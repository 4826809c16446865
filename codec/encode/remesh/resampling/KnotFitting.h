// Fitting M^J to M instead of interpolating it: the knots' positions move off ρ(x_i^J) so that
// the exact error max‖ρ − ρ^J‖ (§7.2) gets smaller, which a coarser J or fewer base faces then
// turn into fewer bytes.
//
// Eck et al. §7 place each vertex of M^J at ρ(x_i^J). Piecewise-linear interpolation of a
// curved or creased surface errs on one side only (every chord lies under a convex patch, every
// face across a crease cuts its corner), so the interpolant's error ranges over [0, e]; moving
// the vertices towards the surface's side by about e/2 centres it to [−e/2, e/2]. Each round
// moves every vertex by the φ-weighted mean of the residuals ρ(x) − ρ^J(x) over the overlay
// vertices x of its star (a Jacobi step of a least-squares fit with the hat functions φ, which
// sum to one, so a constant offset is removed exactly), and keeps the round only if the exact
// L∞ error, evaluated again, went down. The bound stays exact: it is always that of the
// positions returned.
#pragma once

#include "codec/encode/remesh/resampling/RemeshError.h"

namespace mrmesh {

struct KnotFittingReport {
    int roundsKept = 0;
    double errorBefore = 0, errorAfter = 0;
};

// Moves remesh.mesh.positions (every vertex of K^J, those of coarser levels too, so the prefix
// of level j < J is no longer ρ at its knots) and returns the
// error report of the positions it leaves there. `error` and `residuals` must be those of
// remeshError(rho, remesh, &residuals) at the positions given. With target > 0, fitting stops
// once the target is out of reach (it is not a tolerance: the caller compares).
RemeshErrorReport fitKnotPositions(const ParametrizationQueries& rho, Remesh& remesh, RemeshErrorReport error,
                                   std::vector<std::vector<KnotResidual>> residuals,
                                   const KnotFittingOptions& options, double target = 0,
                                   KnotFittingReport* report = nullptr);
// The same, evaluating the error and residuals of the positions given first.
RemeshErrorReport fitKnotPositions(const ParametrizationQueries& rho, Remesh& remesh,
                                   const KnotFittingOptions& options = {},
                                   KnotFittingReport* report = nullptr, double target = 0);

} // namespace mrmesh

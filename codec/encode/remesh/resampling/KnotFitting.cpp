// Knot fitting: see KnotFitting.h.
#include "codec/encode/remesh/resampling/KnotFitting.h"

namespace mrmesh {

RemeshErrorReport fitKnotPositions(const ParametrizationQueries& rho, Remesh& remesh, RemeshErrorReport error,
                                   std::vector<std::vector<KnotResidual>> residuals,
                                   const KnotFittingOptions& options, double target,
                                   KnotFittingReport* report) {
    KnotFittingReport local;
    local.errorBefore = local.errorAfter = error.maxError;
    std::vector<Vec3>& positions = remesh.mesh.positions;
    std::vector<Vec3> sum, previous;
    std::vector<double> weight;
    double lastGain = 1;
    for (int round = 0; round < options.maxRounds && error.maxError > 0; ++round) {
        // Each round gains less than the one before it (measured): one that cannot reach the
        // target even at the last round's rate is not run.
        if (target > 0 && error.maxError * (1 - lastGain) > target) break;
        sum.assign(positions.size(), Vec3{});
        weight.assign(positions.size(), 0.0);
        // In base face order, whatever thread evaluated which face: the same sums every run.
        for (const std::vector<KnotResidual>& face : residuals)
            for (const KnotResidual& r : face) {
                sum[r.vertex] = sum[r.vertex] + r.weightedResidual;
                weight[r.vertex] += r.weight;
            }
        previous = positions;
        for (std::size_t v = 0; v < positions.size(); ++v)
            if (weight[v] > 0) positions[v] = positions[v] + (1.0 / weight[v]) * sum[v];
        std::vector<std::vector<KnotResidual>> trialResiduals;
        RemeshErrorReport trial = remeshError(rho, remesh, &trialResiduals);
        if (!(trial.maxError <= (1 - options.minGain) * error.maxError)) {
            positions.swap(previous);
            break;
        }
        lastGain = 1 - trial.maxError / error.maxError;
        error = std::move(trial);
        residuals = std::move(trialResiduals);
        ++local.roundsKept;
    }
    local.errorAfter = error.maxError;
    if (report) *report = local;
    return error;
}

RemeshErrorReport fitKnotPositions(const ParametrizationQueries& rho, Remesh& remesh,
                                   const KnotFittingOptions& options, KnotFittingReport* report,
                                   double target) {
    std::vector<std::vector<KnotResidual>> residuals;
    RemeshErrorReport error = remeshError(rho, remesh, &residuals);
    return fitKnotPositions(rho, remesh, std::move(error), std::move(residuals), options, target, report);
}

} // namespace mrmesh

// The remeshing half of Eck et al. (§3-7) as one call: a cleaned manifold mesh M becomes a
// base complex K⁰, a parametrization ρ: K⁰ → M and the remesh M^J with subdivision
// connectivity, J the smallest level whose exact L∞ error (§7.2) is within ε1.
#pragma once

#include "codec/encode/remesh/BuildParametrization.h"
#include "codec/encode/remesh/RemeshError.h"

#include <functional>
#include <map>
#include <string>

namespace mrmesh {

struct RemeshOptions {
    double epsilon1 = 0;                       // absolute length; must be > 0
    int maxLevel = 7;                          // J beyond this fails with Error(Mesh) when ε1 is not met
    std::uint64_t maxRemeshFaces = 40'000'000; // r·4^J above this stops as "cannot meet ε1"
    ResamplingOptions resampling;              // strategy: hybrid by default (§7)
    BaseComplexOptions base;
};

struct RemeshResult {
    BaseComplexBuild base;   // K⁰, ρ, tiles and the debug stages
    Remesh remesh;           // K^J, its knots and M^J
    RemeshErrorReport error; // the exact L∞ error of M^J (§7.2)
    std::vector<double> errorPerLevel;
    double diagonal = 0;                   // of M's bounding box
    std::map<std::string, double> seconds; // per stage, plus "total"
};

// Throws Error(Mesh) when ε1 cannot be met within maxLevel / maxRemeshFaces, naming the best
// error reached. `onStage` is told each stage's name as it starts (for progress display).
RemeshResult remeshMesh(const TriangleMesh& cleaned, const RemeshOptions& options,
                        const std::function<void(const std::string&)>& onStage = {});

} // namespace mrmesh

// The remeshing half of Eck et al. (§3-7) as one call: a cleaned manifold mesh M becomes a
// base complex K⁰, a parametrization ρ: K⁰ → M and the remesh M^J with subdivision
// connectivity, J the smallest level whose exact L∞ error (§7.2) is within ε1.
#pragma once

#include "codec/encode/remesh/BuildParametrization.h"
#include "codec/encode/remesh/refinement/BaseRefinement.h"
#include "codec/encode/remesh/resampling/RemeshError.h"

#include <functional>
#include <map>
#include <string>

namespace mrmesh {

// When no J ≤ maxLevel meets ε1 on the tiled K⁰, K⁰ is refined where the error is
// (BaseRefinement.h): at a target level J*, the longest edge of every base face whose error
// exceeds ε1 is bisected and the changed charts re-mapped, round after round, until every
// face meets ε1 at J*; J is then the smallest level that meets it. J* leaves room for the
// refinement within the face budget: r·4^(J*+1) ≤ the budget for the tiled K⁰'s r.
struct BaseRefinementRule {
    bool enabled = true;
    // A failing base face whose worst point is near a sharp corner (FeatureCorners.h) gets
    // that corner as a new base vertex instead of a split towards its worst point. Radians; 0
    // (the default) turns corners off: on the shared meshes they helped a finely triangulated
    // cube (0.37% instead of 0.47% at J = 6) but cost the Fox 154 base faces instead of 114
    // and made a 1,744-face car fail at 0.5%, where splits alone meet it (bench/remesh).
    double featureAngle = 0;
    std::uint32_t maxRounds = 40;
    // Base faces may grow to this many times the input's faces before the remesher gives up.
    double maxBaseFacesPerInputFace = 1.0;
    // When even the refinement cannot meet ε1, an input of at most this many faces becomes its
    // own base complex (exact at J = 0); a larger one fails with Error(Mesh) and the reason.
    std::uint64_t maxTrivialFaces = 400;
};

struct RemeshOptions {
    double epsilon1 = 0;                       // absolute length; must be > 0
    int maxLevel = 7;                          // J beyond this fails with Error(Mesh) when ε1 is not met
    std::uint64_t maxRemeshFaces = 40'000'000; // r·4^J above this stops as "cannot meet ε1"
    // r·4^J is also kept within this many times the input's faces (0: no such limit), so a
    // small input gets more base faces rather than millions of remesh faces.
    double maxRemeshFacesPerInputFace = 100;
    ResamplingOptions resampling; // strategy: hybrid by default (§7)
    BaseComplexOptions base;
    BaseRefinementRule refinement;
};

struct RemeshRefinementReport {
    bool used = false;
    int targetLevel = 0;      // J*
    std::uint32_t rounds = 0; // bisection rounds
    std::uint32_t baseFacesBefore = 0;
    BaseRefinementStats stats;
    std::vector<double> worstErrorPerRound; // at J*, before each round
};

struct RemeshResult {
    BaseComplexBuild base;   // K⁰, ρ, tiles and the debug stages
    Remesh remesh;           // K^J, its knots and M^J
    RemeshErrorReport error; // the exact L∞ error of M^J (§7.2)
    std::vector<double> errorPerLevel;
    RemeshRefinementReport refinement;
    double diagonal = 0;                   // of M's bounding box
    std::map<std::string, double> seconds; // per stage, plus "total"
};

// Throws Error(Mesh) when ε1 cannot be met within maxLevel / maxRemeshFaces, naming the best
// error reached. `onStage` is told each stage's name as it starts (for progress display).
RemeshResult remeshMesh(const TriangleMesh& cleaned, const RemeshOptions& options,
                        const std::function<void(const std::string&)>& onStage = {});

} // namespace mrmesh

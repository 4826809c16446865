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
// exceeds ε1 is bisected and the changed charts re-mapped,
// round after round, until every face meets ε1 at J*; J is then the smallest level that meets
// it. J* starts one level below the budget's, r·4^(J*+1) ≤ the budget for the tiled K⁰'s r, to
// leave room for the refinement; it goes down when the budget is reached and up (once) when
// K⁰ would pass preferredBaseFacesPerInputFace.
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
    // On an input above maxTrivialFaces, a refinement that would take K⁰ past this many base
    // faces per input face raises J* by one instead, once, where the face budget allows it (on a
    // smaller input only where K⁰ would pass maxBaseFacesPerInputFace, before failing): a
    // base complex far smaller than M (the format's first bytes, and every LOD's floor) is
    // worth a larger remesh. Measured on the coarse CAD meshes, whose error falls as h.
    double preferredBaseFacesPerInputFace = 0.25;
    // Fit the knots (KnotFitting.h) of each round's remesh before choosing the faces to split.
    // Off: it stops the refinement with fewer base faces (tray_bottom 892 instead of 1,014,
    // drc_car 458 instead of 563), but the files of the default encode grew on four of the six
    // shared meshes it changed (suzanne +9%, the Fox +4%; featuretype 21.6 KB instead of 19.1).
    bool fitKnots = false;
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
    KnotFittingOptions fitting;   // a level that misses ε1 interpolating is fitted (KnotFitting.h)
    BaseComplexOptions base;
    BaseRefinementRule refinement;
};

struct RemeshRefinementReport {
    bool used = false;
    int targetLevel = 0;       // J*
    bool targetRaised = false; // J* went up once rather than K⁰ past its preferred size
    std::uint32_t rounds = 0;  // bisection rounds
    std::uint32_t baseFacesBefore = 0;
    BaseRefinementStats stats;
    std::vector<double> worstErrorPerRound; // at J* as it then was, before each round and change of J*
};

struct RemeshResult {
    BaseComplexBuild base;   // K⁰, ρ, tiles and the debug stages
    Remesh remesh;           // K^J, its knots and M^J
    RemeshErrorReport error; // the exact L∞ error of M^J (§7.2)
    std::vector<double> errorPerLevel;
    int knotFittingRounds = 0; // rounds of KnotFitting.h kept in M^J (0: ρ interpolated)
    RemeshRefinementReport refinement;
    double diagonal = 0;                   // of M's bounding box
    std::map<std::string, double> seconds; // per stage, plus "total"
};

// Throws Error(Mesh) when ε1 cannot be met within maxLevel / maxRemeshFaces, naming the best
// error reached. `onStage` is told each stage's name as it starts (for progress display).
RemeshResult remeshMesh(const TriangleMesh& cleaned, const RemeshOptions& options,
                        const std::function<void(const std::string&)>& onStage = {});

} // namespace mrmesh

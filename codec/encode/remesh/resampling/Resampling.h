// Resampling ρ on K^J into the remesh M^J (Eck et al. §7) with parametrically uniform,
// geometrically uniform (§7.1) or hybrid placement of the knots.
#pragma once

#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"
#include "codec/encode/remesh/resampling/SubdivisionConnectivity.h"

#include <vector>

namespace mrmesh {

enum class SamplingStrategy {
    Parametric, // knot = midpoint of its parents in K⁰
    Geometric,  // knot splits its parents' edge so that both halves of Figure 5 have equal area on M
    Hybrid,     // geometric for the first levels, parametric after (the paper's best, §7)
};

struct ResamplingOptions {
    SamplingStrategy strategy = SamplingStrategy::Hybrid;
    int geometricLevels = 3; // Hybrid: levels 1..geometricLevels are geometric (the paper's choice)
    // Geometric split parameters are kept in [minSplit, 1 - minSplit]: an unconstrained
    // split chases area into ever thinner triangles where M is strongly stretched, and
    // slivers in K^J make later levels and the wavelet fit ill-conditioned. 0.1 bounds the
    // ratio of a child edge to its sibling by 9 per level.
    double minSplit = 0.1;
    // The λ search stops when its bracket is below splitTolerance (below the rounding of K⁰
    // points) or after bisectionSteps steps, which plain bisection would need for 2^-48.
    double splitTolerance = 0x1p-46;
    int bisectionSteps = 48;
};

struct Remesh {
    SubdivisionConnectivity connectivity;
    // x_i^J: each vertex's knot, in the lowest-numbered base face containing it (kInvalidId
    // base face for a base vertex without faces).
    std::vector<BasePoint> knots;
    std::vector<double>
        splitParameter; // λ of each new vertex along parents[0] → parents[1]; 0 for base vertices
    TriangleMesh
        mesh; // M^J: positions ρ(x_i^J) (moved off them where KnotFitting.h fitted them), faces of level J

    int level() const { return connectivity.levels(); }
};

Remesh resample(const ParametrizationQueries& rho, int levels, const ResamplingOptions& options = {});
// Adds level J+1 (knots of level ≤ J are unchanged, so M^j for j ≤ J is a prefix).
void refineRemesh(Remesh& remesh, const ParametrizationQueries& rho, const ResamplingOptions& options = {});

// M^j for j ≤ J: vertices 0..vertexCountAtLevel[j]-1 and the faces of level j.
TriangleMesh remeshAtLevel(const Remesh& remesh, int level);
// The knots of face t of level j, written in its base face t >> 2j.
std::array<Barycentric, 3> faceKnots(const Remesh& remesh, const ParametrizationQueries& rho, int level,
                                     FaceId t);

// 3D area of ρ(triangle) for a triangle of base face `baseFace` given by its corner coords,
// computed exactly by clipping the param triangles of M' against it (ρ is affine on each).
double mappedArea(const ParametrizationQueries& rho, std::uint32_t baseFace,
                  const std::array<Barycentric, 3>& corners);

// Spread of the triangle areas of a mesh relative to their mean (how uniform §7.1 made M^J).
struct AreaSpread {
    double min = 0, max = 0, stddev = 0; // min/mean, max/mean, standard deviation/mean
};
AreaSpread triangleAreaSpread(const TriangleMesh& mesh);

} // namespace mrmesh

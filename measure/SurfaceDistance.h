// Distance between two triangle-mesh surfaces, the measurement behind `mrmesh compare`.
//
// Each surface is sampled (area-uniform random points plus its vertices) and every sample's
// distance to the other surface is computed exactly (DistanceToSurface: the true minimum over
// all triangles, not a distance to the other surface's samples). The farthest samples are then
// refined by a local search to the nearby maximum. Hence every reported maximum is attained by
// a real point and is a lower bound of the true one-sided Hausdorff distance; the means and
// RMS are Monte Carlo estimates of the area-weighted ones.
//
// Results are a deterministic function of the meshes, the sample count and the seed:
// the thread count does not change a single bit.
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>

namespace mrmesh {

struct SurfaceDistanceOptions {
    // Area samples per surface, in addition to the vertices. A million puts the Monte Carlo
    // error of the mean at 0.1% of the distances' spread; a query costs 1-4 us per core (4k
    // to 260k target triangles), so a comparison takes seconds, not minutes.
    std::uint64_t samplesPerSurface = 1'000'000;
    std::uint64_t seed = 1;
    // Vertices are where most meshes' extreme deviations sit (and where a simplified mesh
    // is often exact), so they are measured in addition to the random samples.
    bool includeVertices = true;
    // The farthest samples of each direction from which a local search climbs to the nearby
    // maximum of the distance (SurfaceDistance.cpp): it makes the Hausdorff distance of two
    // seeds agree to rounding wherever both sample the basin of the same maximum. 0: the
    // plain sampled maximum.
    std::size_t refinementStarts = 32;
    int threads = 0; // 0: std::thread::hardware_concurrency()
};

// Distances from the samples of one surface to the other surface.
struct DirectedSurfaceDistance {
    double hausdorff = 0;        // max over samples and the refined maxima
    double sampledHausdorff = 0; // max over the samples alone
    double mean = 0;             // mean over samples
    double rms = 0;              // sqrt of the mean of squared distances
    std::uint64_t samples = 0;   // area samples + vertex samples
    Vec3 worstSample;            // the point at the max: the first sample there (vertices first, then
                                 // area samples), or the refined point when the refinement went further
};

struct SurfaceDistance {
    DirectedSurfaceDistance aToB; // samples of A measured against B
    DirectedSurfaceDistance bToA;
    // Symmetric values: hausdorff is the max of both directions; mean is the average of both
    // directions' means and rms the sqrt of the average of both mean squares, so that each
    // surface weighs the same whatever its sample count.
    double hausdorff = 0;
    double mean = 0;
    double rms = 0;
    // surfaceBoundingBox(A).diagonal(), the scale every other stage states its bounds in (it
    // also counts vertices of zero-area triangles); the scale of every fraction below.
    double diagonal = 0;
    double hausdorffFraction = 0;
    double meanFraction = 0;
    double rmsFraction = 0;
    double psnr = 0; // 20 log10(diagonal / rms) in dB; +infinity when rms == 0
};

// Throws Error(Mesh) when a mesh has no triangle with nonzero area (e.g. is empty), a
// triangle references a missing vertex or a position is not finite (see
// measuredSurfaceFaces), and Error(Usage) when the options give a surface no sample.
SurfaceDistance measureSurfaceDistance(const TriangleMesh& a, const TriangleMesh& b,
                                       const SurfaceDistanceOptions& options = {});

} // namespace mrmesh

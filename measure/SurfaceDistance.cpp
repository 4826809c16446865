#include "measure/SurfaceDistance.h"

#include "measure/DistanceToSurface.h"
#include "mesh/Error.h"
#include "mesh/ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace mrmesh {

namespace {

// Samples are processed in chunks of fixed size whatever the thread count, each with its own
// random stream and partial sums, and the chunks are combined in index order: this is what
// makes the result independent of the number of threads.
constexpr std::uint64_t kChunkSamples = 4096;

std::uint64_t splitMix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// std::uniform_real_distribution is implementation-defined; this is the same on every platform.
double unitInterval(std::mt19937_64& rng) {
    return double(rng() >> 11) * 0x1.0p-53;
}

// A point of a face, p = a + (b - a) u + (c - a) v with u, v >= 0 and u + v <= 1.
struct SurfacePoint {
    Vec3 position;
    FaceId face = 0;
    double u = 0, v = 0;
};

SurfacePoint surfacePoint(const TriangleMesh& mesh, FaceId f, double u, double v) {
    const Triangle& t = mesh.triangles[f];
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    // Offsets from a corner rather than a weighted sum of the three corners: a coordinate
    // shared by all three corners (an axis-aligned face) is then reproduced exactly, and the
    // corners themselves (u, v in {0, 1}) exactly too.
    return {a + (b - a) * u + (c - a) * v, f, u, v};
}

// Area-uniform points on a surface: a triangle by binary search in the cumulative areas,
// then a uniform point in it by the square-root trick.
class AreaSampler {
  public:
    AreaSampler(const TriangleMesh& mesh, const std::vector<FaceId>& faces) : mesh_(mesh) {
        double total = 0;
        for (FaceId f : faces) {
            const Triangle& t = mesh.triangles[f];
            const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
            const double area = 0.5 * norm(cross(b - a, c - a));
            // A sliver whose area rounds to zero could never be drawn anyway; leaving it out
            // keeps every entry of the table strictly increasing.
            if (!(area > 0)) continue;
            total += area;
            faces_.push_back(f);
            cumulative_.push_back(total);
        }
    }

    bool usable() const { return !faces_.empty() && std::isfinite(cumulative_.back()); }

    SurfacePoint sample(std::mt19937_64& rng) const {
        const double target = unitInterval(rng) * cumulative_.back();
        std::size_t i = std::size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), target) -
                                    cumulative_.begin());
        i = std::min(i, faces_.size() - 1); // target can round up to the total
        const double s = std::sqrt(unitInterval(rng)), r = unitInterval(rng);
        return surfacePoint(mesh_, faces_[i], s * (1 - r), s * r);
    }

  private:
    const TriangleMesh& mesh_;
    std::vector<FaceId> faces_;
    std::vector<double> cumulative_;
};

// A sample among the farthest, where the refinement of the maximum starts.
struct Candidate {
    double squared = -1;
    std::uint64_t index = 0; // the sample's index: ties go to the earlier sample
    SurfacePoint point;
};

bool fartherFirst(const Candidate& x, const Candidate& y) {
    return x.squared > y.squared || (x.squared == y.squared && x.index < y.index);
}

// Keeps the `capacity` farthest candidates offered, in fartherFirst order.
void offer(std::vector<Candidate>& best, std::size_t capacity, const Candidate& c) {
    if (capacity == 0 || (best.size() == capacity && !fartherFirst(c, best.back()))) return;
    if (best.size() == capacity) best.pop_back();
    best.insert(std::upper_bound(best.begin(), best.end(), c, fartherFirst), c);
}

struct ChunkResult {
    double maxSquared = -1;
    Vec3 worst;
    double sum = 0;
    double sumSquared = 0;
    std::vector<Candidate> farthest;
};

// The distance to the other surface is continuous on a face, so the largest sampled distance
// can sit a sample spacing away from a local maximum and two seeds disagree by that spacing
// (about 1/sqrt(samples) of the face, several percent at a million samples on a scan). From
// each of the farthest samples, a pattern search in the face's barycentric coordinates climbs
// to the local maximum: six directions, the step halved when none improves. Every point it
// reports is still a real point of the surface, so the maximum stays a lower bound of the
// true one-sided Hausdorff distance, now within rounding of a local maximum.
Candidate climbToLocalMaximum(const TriangleMesh& from, const DistanceToSurface& to, Candidate c) {
    static constexpr double kDirections[6][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -1}, {-1, 1}};
    constexpr int kMaxEvaluations = 400;
    double step = 0.125;
    for (int evaluations = 0; step > 1e-10 && evaluations < kMaxEvaluations;) {
        bool improved = false;
        for (const auto& d : kDirections) {
            double u = std::max(0.0, c.point.u + step * d[0]), v = std::max(0.0, c.point.v + step * d[1]);
            if (u + v > 1) {
                const double excess = 0.5 * (u + v - 1);
                u = std::clamp(u - excess, 0.0, 1.0);
                v = 1 - u;
            }
            if (u == c.point.u && v == c.point.v) continue;
            const SurfacePoint p = surfacePoint(from, c.point.face, u, v);
            const double squared = to.squaredDistance(p.position);
            ++evaluations;
            // A relative margin: rounding noise along a plateau of equal distances (a far edge
            // parallel to the other surface) is not an improvement.
            if (squared > c.squared * (1 + 1e-12) && squared > 0) {
                c.squared = squared;
                c.point = p;
                improved = true;
                break;
            }
        }
        if (!improved) step *= 0.5;
    }
    return c;
}

int threadCount(int requested) {
    if (requested > 0) return requested;
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

DirectedSurfaceDistance measureDirected(const TriangleMesh& from, const std::vector<FaceId>& fromFaces,
                                        const std::string& fromName, const DistanceToSurface& to,
                                        std::uint64_t streamSeed, const SurfaceDistanceOptions& options) {
    // Each vertex as a corner of the first measured face that has it, so that a refinement
    // starting there has a face to climb in.
    std::vector<SurfacePoint> vertexSamples;
    if (options.includeVertices) {
        std::vector<std::pair<VertexId, SurfacePoint>> corners;
        static constexpr double kCorner[3][2] = {{0, 0}, {1, 0}, {0, 1}};
        for (FaceId f : fromFaces)
            for (int k = 0; k < 3; ++k)
                corners.push_back(
                    {from.triangles[f][k], surfacePoint(from, f, kCorner[k][0], kCorner[k][1])});
        std::stable_sort(corners.begin(), corners.end(),
                         [](const auto& x, const auto& y) { return x.first < y.first; });
        for (std::size_t i = 0; i < corners.size(); ++i)
            if (i == 0 || corners[i].first != corners[i - 1].first) {
                SurfacePoint p = corners[i].second;
                p.position = from.positions[corners[i].first]; // exactly the vertex
                vertexSamples.push_back(p);
            }
    }
    const AreaSampler sampler(from, fromFaces);
    const std::uint64_t areaSamples = options.samplesPerSurface;
    if (areaSamples > 0 && !sampler.usable())
        throwMeshError(fromName + ": the surface area is zero or not finite, so it cannot be sampled");
    const std::uint64_t total = vertexSamples.size() + areaSamples;
    if (total == 0)
        throw Error(ErrorKind::Usage, "no samples: give a positive sample count or include vertices");

    const std::uint64_t chunkCount = (total + kChunkSamples - 1) / kChunkSamples;
    std::vector<ChunkResult> chunks(chunkCount);
    auto runChunk = [&](std::uint64_t c) {
        ChunkResult r;
        const std::uint64_t begin = c * kChunkSamples, end = std::min(total, begin + kChunkSamples);
        std::mt19937_64 rng(splitMix(streamSeed ^ splitMix(c)));
        for (std::uint64_t i = begin; i < end; ++i) {
            const SurfacePoint p = i < vertexSamples.size() ? vertexSamples[i] : sampler.sample(rng);
            const double squared = to.squaredDistance(p.position);
            if (squared > r.maxSquared) {
                r.maxSquared = squared;
                r.worst = p.position;
            }
            offer(r.farthest, options.refinementStarts, {squared, i, p});
            r.sum += std::sqrt(squared);
            r.sumSquared += squared;
        }
        chunks[c] = r;
    };

    const unsigned workers = unsigned(std::min<std::uint64_t>(std::uint64_t(threadCount(options.threads)),
                                                              std::max<std::uint64_t>(1, chunkCount)));
    parallelFor(chunkCount, workers, 1, [&](std::uint64_t c, unsigned) { runChunk(c); });

    DirectedSurfaceDistance result;
    double maxSquared = -1, sum = 0, sumSquared = 0;
    std::vector<Candidate> farthest;
    for (const ChunkResult& r : chunks) {
        if (r.maxSquared > maxSquared) {
            maxSquared = r.maxSquared;
            result.worstSample = r.worst;
        }
        sum += r.sum;
        sumSquared += r.sumSquared;
        for (const Candidate& c : r.farthest) offer(farthest, options.refinementStarts, c);
    }
    result.sampledHausdorff = std::sqrt(maxSquared);
    // Serial and in a fixed order: the refined maximum, like everything else, does not depend
    // on the thread count. A few hundred distance queries per start.
    for (const Candidate& start : farthest) {
        const Candidate top = climbToLocalMaximum(from, to, start);
        if (top.squared > maxSquared) {
            maxSquared = top.squared;
            result.worstSample = top.point.position;
        }
    }
    result.samples = total;
    result.hausdorff = std::sqrt(maxSquared);
    result.mean = sum / double(total);
    result.rms = std::sqrt(sumSquared / double(total));
    return result;
}

} // namespace

SurfaceDistance measureSurfaceDistance(const TriangleMesh& a, const TriangleMesh& b,
                                       const SurfaceDistanceOptions& options) {
    if (options.threads < 0) throw Error(ErrorKind::Usage, "the thread count must not be negative");
    const std::string nameA = "mesh A", nameB = "mesh B";
    const DistanceToSurface surfaceA(a, nameA), surfaceB(b, nameB);

    // Distinct streams per direction, so A's samples do not mirror B's when A and B coincide.
    const std::uint64_t base = splitMix(options.seed);
    SurfaceDistance d;
    d.aToB = measureDirected(a, surfaceA.faces(), nameA, surfaceB, splitMix(base ^ 1), options);
    d.bToA = measureDirected(b, surfaceB.faces(), nameB, surfaceA, splitMix(base ^ 2), options);

    d.hausdorff = std::max(d.aToB.hausdorff, d.bToA.hausdorff);
    d.mean = 0.5 * (d.aToB.mean + d.bToA.mean);
    d.rms = std::sqrt(0.5 * (d.aToB.rms * d.aToB.rms + d.bToA.rms * d.bToA.rms));
    d.diagonal = surfaceBoundingBox(a).diagonal();
    d.hausdorffFraction = d.hausdorff / d.diagonal;
    d.meanFraction = d.mean / d.diagonal;
    d.rmsFraction = d.rms / d.diagonal;
    d.psnr = d.rms > 0 ? 20 * std::log10(d.diagonal / d.rms) : std::numeric_limits<double>::infinity();
    return d;
}

} // namespace mrmesh

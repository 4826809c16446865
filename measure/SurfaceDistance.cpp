#include "measure/SurfaceDistance.h"

#include "measure/DistanceToSurface.h"
#include "mesh/Error.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <string>
#include <thread>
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

    Vec3 sample(std::mt19937_64& rng) const {
        const double target = unitInterval(rng) * cumulative_.back();
        std::size_t i = std::size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), target) -
                                    cumulative_.begin());
        i = std::min(i, faces_.size() - 1); // target can round up to the total
        const Triangle& t = mesh_.triangles[faces_[i]];
        const Vec3 &a = mesh_.positions[t[0]], &b = mesh_.positions[t[1]], &c = mesh_.positions[t[2]];
        const double s = std::sqrt(unitInterval(rng)), r = unitInterval(rng);
        // Offsets from a corner rather than a weighted sum of the three corners: a coordinate
        // shared by all three corners (an axis-aligned face) is then reproduced exactly.
        return a + (b - a) * (s * (1 - r)) + (c - a) * (s * r);
    }

  private:
    const TriangleMesh& mesh_;
    std::vector<FaceId> faces_;
    std::vector<double> cumulative_;
};

struct ChunkResult {
    double maxSquared = -1;
    Vec3 worst;
    double sum = 0;
    double sumSquared = 0;
};

int threadCount(int requested) {
    if (requested > 0) return requested;
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

DirectedSurfaceDistance measureDirected(const TriangleMesh& from, const std::vector<FaceId>& fromFaces,
                                        const std::string& fromName, const DistanceToSurface& to,
                                        std::uint64_t streamSeed, const SurfaceDistanceOptions& options) {
    std::vector<Vec3> vertexSamples;
    if (options.includeVertices) {
        std::vector<VertexId> ids;
        for (FaceId f : fromFaces) ids.insert(ids.end(), from.triangles[f].begin(), from.triangles[f].end());
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        for (VertexId v : ids) vertexSamples.push_back(from.positions[v]);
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
            const Vec3 p = i < vertexSamples.size() ? vertexSamples[i] : sampler.sample(rng);
            const double squared = to.squaredDistance(p);
            if (squared > r.maxSquared) {
                r.maxSquared = squared;
                r.worst = p;
            }
            r.sum += std::sqrt(squared);
            r.sumSquared += squared;
        }
        chunks[c] = r;
    };

    const int workers = int(std::min<std::uint64_t>(std::uint64_t(threadCount(options.threads)), chunkCount));
    std::atomic<std::uint64_t> next{0};
    std::vector<std::exception_ptr> failures(workers);
    auto work = [&](int w) {
        try {
            for (std::uint64_t c; (c = next.fetch_add(1)) < chunkCount;) runChunk(c);
        } catch (...) {
            failures[w] = std::current_exception();
            next = chunkCount; // the others stop at their next chunk
        }
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : failures)
        if (e) std::rethrow_exception(e);

    DirectedSurfaceDistance result;
    double maxSquared = -1, sum = 0, sumSquared = 0;
    for (const ChunkResult& r : chunks) {
        if (r.maxSquared > maxSquared) {
            maxSquared = r.maxSquared;
            result.worstSample = r.worst;
        }
        sum += r.sum;
        sumSquared += r.sumSquared;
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

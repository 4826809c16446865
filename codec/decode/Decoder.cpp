// Spec §6 (which checkpoint), §5/§7 (dequantization), §10 (synthesis) and §11 (output). The
// MrmFile may come from anywhere, so every index and count used here is checked first: a bad
// struct gives Invalid, never a crash. All work happens into a local result that replaces
// the decoder's state only on success.
#include "codec/decode/Decoder.h"
#include "codec/decode/ChartCoordinates.h"
#include "codec/decode/IncrementalSynthesis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>

namespace mrmesh::decode {

namespace {

using format::Status;
using format::StatusCode;

std::string real(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", x);
    return buffer;
}
std::string num(std::uint64_t x) {
    return std::to_string(x);
}

Status fail(StatusCode code, std::string message) {
    return Status::failure(code, std::move(message));
}

bool finite(double x) {
    return std::isfinite(x);
}

bool isZero(const format::QuantizedVec& q) {
    return q[0] == 0 && q[1] == 0 && q[2] == 0;
}

struct Result {
    Buffer<Vec3d> positions;
    Buffer<Face> triangles; // empty when `parent` has the faces
    LeanLevel parent;       // a uniform K^J with J > 0: its faces are parent's children
    Buffer<Vec3d> normalSums;
    Buffer<std::uint32_t> chartFaces;
    Buffer<std::array<double, 2>> chartBarycentric;
    Buffer<Vec3d> morphFrom;
    std::uint32_t checkpoint = 0;
    double errorBound = 0;
    int level = 0;
};

// The unnormalized cross product is twice the face area times the unit normal, so the sum
// over a vertex's faces is the area-weighted normal. Accumulated in double: near-flat fans of
// a dense mesh cancel to small sums that float would lose. Every vertex sums its faces in
// output order, starting from +0.
inline void addFaceNormal(const Vec3d* p, const Face& t, Vec3d* n) {
    const Vec3d &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    const Vec3d u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const Vec3d x{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for (std::uint32_t i : t)
        for (int k = 0; k < 3; ++k) n[i][k] += x[k];
}

// Computed in prepare(), so that the write functions cannot fail. K^J's faces are made from
// K^{J-1}'s tables, in output order, as writeIndices() makes them.
void computeNormalSums(Result& r) {
    r.normalSums.assign(r.positions.size(), Vec3d{0, 0, 0});
    Vec3d* n = r.normalSums.data();
    const Vec3d* p = r.positions.data();
    if (r.triangles.empty() && r.parent.faceCount() > 0) {
        Face children[4];
        for (std::uint32_t t = 0; t < r.parent.faceCount(); ++t) {
            childFaces(r.parent, t, children);
            for (const Face& c : children) addFaceNormal(p, c, n);
        }
    } else
        for (const Face& t : r.triangles) addFaceNormal(p, t, n);
}

// The barycentric coordinates of a triangle's corners (hierarchy ids) in its base face.
Status chartCorners(const Buffer<BasePoint>& points, const Face& corners, const Face& baseFace,
                    std::array<double, 2>* out) {
    for (int i = 0; i < 3; ++i)
        if (!barycentricInFace(points[corners[i]], baseFace, out[i][0], out[i][1]))
            return fail(StatusCode::Invalid, "an output triangle leaves its base face");
    return Status::success();
}

// The parts of the file this decoder reads, checked so that the rest can index freely. The
// reader already enforces all of §13; this only guards against structs built by hand.
Status checkFile(const format::MrmFile& f) {
    const format::Header& hd = f.header;
    const int J = hd.levels;
    if (J < 0 || J > format::kMaxLevels) return fail(StatusCode::Invalid, "levels " + std::to_string(J));
    if (hd.wavelet != format::Wavelet::Lazy && hd.wavelet != format::Wavelet::Lifted)
        return fail(StatusCode::Invalid, "unknown wavelet");
    if (hd.levelStep.size() != std::size_t(J))
        return fail(StatusCode::Invalid, "levelStep has the wrong length");
    for (double s : hd.levelStep)
        if (!finite(s) || !(s > 0))
            return fail(StatusCode::Invalid, "a level step is not finite and positive");
    if (!finite(hd.baseStep) || !(hd.baseStep > 0))
        return fail(StatusCode::Invalid, "the base step is not finite and positive");
    for (double o : hd.origin)
        if (!finite(o)) return fail(StatusCode::Invalid, "the quantization origin is not finite");
    const std::size_t m = f.base.positions.size(), r = f.base.faces.size();
    if (m != hd.baseVertexCount || r != hd.baseFaceCount || m < 3 || r < 1 || m > format::kMaxBaseVertices ||
        r > format::kMaxBaseFaces)
        return fail(StatusCode::Invalid, "base counts disagree with HEAD or are out of range");
    if (f.checkpoints.size() != std::size_t(hd.segmentCount) + 1 || f.reachedCheckpoint > hd.segmentCount ||
        f.segments.size() < f.reachedCheckpoint)
        return fail(StatusCode::Invalid, "checkpoint table, segments and reached checkpoint disagree");
    int previous = 0;
    for (std::size_t k = 1; k < f.checkpoints.size(); ++k) {
        const int level = f.checkpoints[k].level;
        if (level >= J || level < previous)
            return fail(StatusCode::Invalid, "checkpoint " + num(k) + " has level " + std::to_string(level));
        if (!finite(f.checkpoints[k].errorBound) || f.checkpoints[k].errorBound < 0)
            return fail(StatusCode::Invalid, "checkpoint " + num(k) + " has no valid error bound");
        previous = level;
        if (k <= f.reachedCheckpoint) {
            const format::Segment& s = f.segments[k - 1];
            if (s.level != level)
                return fail(StatusCode::Invalid, "segment " + num(k) + " disagrees with CKPT");
            if (s.edges.size() != s.values.size())
                return fail(StatusCode::Invalid, "segment " + num(k) + " has unpaired edges and values");
            for (std::size_t i = 1; i < s.edges.size(); ++i)
                if (s.edges[i] <= s.edges[i - 1])
                    return fail(StatusCode::Invalid, "segment " + num(k) + " edges do not increase");
        }
    }
    return Status::success();
}

// The checkpoint a request asks for (spec §6: a reader stops only at checkpoints).
Status chooseCheckpoint(const format::MrmFile& f, const LodRequest& request, const DecodeOptions& options,
                        std::uint32_t& k) {
    const std::uint32_t reached = f.reachedCheckpoint;
    switch (request.mode) {
    case LodMode::Complete:
        k = reached;
        return Status::success();
    case LodMode::Checkpoint:
        if (request.checkpoint > reached)
            return fail(StatusCode::BadRequest, "checkpoint " + num(request.checkpoint) +
                                                    " is not reached; the data reaches checkpoint " +
                                                    num(reached));
        k = request.checkpoint;
        return Status::success();
    case LodMode::Level: {
        const int L = request.level, J = f.header.levels;
        if (L < 0 || L > J)
            return fail(StatusCode::BadRequest,
                        "level " + std::to_string(L) + " is outside 0.." + std::to_string(J));
        k = 0;
        for (std::uint32_t c = 1; c < f.checkpoints.size(); ++c)
            if (f.checkpoints[c].level == L - 1) k = c;
        if (L > 0 && k == 0)
            return fail(StatusCode::Invalid, "no checkpoint has level " + std::to_string(L - 1));
        // A partial level is not K^L "with every coefficient of the levels below".
        if (k > reached)
            return fail(StatusCode::BadRequest, "level " + std::to_string(L) + " needs checkpoint " + num(k) +
                                                    "; the data reaches checkpoint " + num(reached));
        return Status::success();
    }
    case LodMode::Tolerance: {
        std::uint32_t best = 0;
        for (std::uint32_t c = 0; c <= reached; ++c) {
            if (f.checkpoints[c].errorBound <= request.tolerance) {
                k = c;
                return Status::success();
            }
            if (f.checkpoints[c].errorBound < f.checkpoints[best].errorBound) best = c;
        }
        return fail(StatusCode::BadRequest, "no reached checkpoint meets tolerance " +
                                                real(request.tolerance) + "; the best bound is " +
                                                real(f.checkpoints[best].errorBound) + " (checkpoint " +
                                                num(best) + ")");
    }
    case LodMode::Faces: {
        // The budget is on what is output: the recorded adaptive count, or K^depth's r·4^depth
        // when the caller asked for uniform output.
        const std::uint64_t r = f.base.faces.size();
        int deepest = -1;
        bool found = false;
        std::uint64_t first = 0;
        for (std::uint32_t c = 0; c <= reached; ++c) {
            if (c > 0) {
                const format::Segment& s = f.segments[c - 1];
                for (const format::QuantizedVec& q : s.values)
                    if (!isZero(q)) {
                        deepest = std::max<int>(deepest, s.level);
                        break;
                    }
            }
            const std::uint64_t faces = options.adaptive ? f.checkpoints[c].faces : r << (2 * (deepest + 1));
            if (c == 0) first = faces;
            if (faces <= request.faces) {
                k = c;
                found = true;
            }
        }
        if (!found)
            return fail(StatusCode::BadRequest, "checkpoint 0 already has " + num(first) +
                                                    " faces, above the budget of " + num(request.faces));
        return Status::success();
    }
    }
    return fail(StatusCode::BadRequest, "unknown LOD mode");
}

// morphFrom: with a value ≤ the chosen checkpoint, also synthesize that checkpoint's
// coefficients over the same hierarchy into out.morphFrom.
// cache: moved to the checkpoint instead of synthesizing here (not with morphs or charts).
Status decode(const format::MrmFile& f, const LodRequest& request, const DecodeOptions& options, Result& out,
              std::optional<std::uint32_t> morphFrom, IncrementalSynthesis* cache) {
    if (Status s = checkFile(f); !s.ok()) return s;
    std::uint32_t k = 0;
    if (Status s = chooseCheckpoint(f, request, options, k); !s.ok()) return s;
    const format::Header& hd = f.header;
    const int J = hd.levels;

    int deepest = -1; // the deepest level with a non-zero coefficient in segments 1..k
    for (std::uint32_t c = 0; c < k; ++c)
        for (const format::QuantizedVec& q : f.segments[c].values)
            if (!isZero(q)) {
                deepest = std::max<int>(deepest, f.segments[c].level);
                break;
            }
    const bool uniform = request.mode == LodMode::Level || !options.adaptive;
    const int depth = request.mode == LodMode::Level ? request.level : deepest + 1;
    const std::uint64_t r = f.base.faces.size();
    if ((r << (2 * depth)) > options.maxFaces)
        return fail(StatusCode::LimitExceeded,
                    "checkpoint " + num(k) + " needs level " + std::to_string(depth) + " of the hierarchy, " +
                        num(r << (2 * depth)) + " faces, above the limit of " + num(options.maxFaces));

    format::Vector<Face> baseFaces(f.base.faces.begin(), f.base.faces.end());
    LeanHierarchy h;
    if (Status s =
            buildLeanHierarchy(baseFaces, std::uint32_t(f.base.positions.size()), depth, options.maxFaces, h);
        !s.ok())
        return s;
    const std::vector<std::uint64_t> edgeCounts = format::edgeCountsPerLevel(h.edgeCounts[0], r, J);
    if (morphFrom && *morphFrom > k)
        return fail(StatusCode::BadRequest, "a morph goes from a coarser checkpoint (" + num(*morphFrom) +
                                                ") to a finer one (" + num(k) + ")");
    format::Vector<format::Vector<std::uint32_t>> segmentsOfLevel(depth), morphSegmentsOfLevel(depth);
    for (std::uint32_t c = 0; c < k; ++c) {
        const format::Segment& s = f.segments[c];
        if (!s.edges.empty() && s.edges.back() >= edgeCounts[s.level])
            return fail(StatusCode::Invalid, "segment " + num(c + 1) + " names edge " + num(s.edges.back()) +
                                                 " of " + num(edgeCounts[s.level]) + " at level " +
                                                 std::to_string(s.level));
        if (s.level < depth) segmentsOfLevel[s.level].push_back(c);
        if (s.level < depth && morphFrom && c < *morphFrom) morphSegmentsOfLevel[s.level].push_back(c);
    }

    Buffer<Vec3d> c;
    c.reserve(h.vertexCounts[depth]); // exact: synthesis never reallocates
    c.resize(f.base.positions.size());
    for (std::size_t i = 0; i < c.size(); ++i)
        for (int a = 0; a < 3; ++a) c[i][a] = hd.origin[a] + hd.baseStep * double(f.base.positions[i][a]);
    Buffer<Vec3d> coarse;
    if (morphFrom) {
        coarse.reserve(h.vertexCounts[depth]);
        coarse.assign(c.begin(), c.end());
    }

    const bool useCache = cache && !morphFrom && !options.charts;
    format::Vector<format::Vector<std::uint8_t>> nonzero(uniform ? 0 : depth);
    format::Vector<SparseCoefficient> w;
    LiftingWeightCache weights(hd.wavelet);
    if (useCache) {
        if (Status s = cache->moveTo(f, k, depth, options.maxFaces); !s.ok()) return s;
        c.assign(cache->positions().begin(), cache->positions().begin() + h.vertexCounts[depth]);
        for (int j = 0; j < int(nonzero.size()); ++j) nonzero[j] = cache->flags()[j];
    }
    for (int j = 0; j < depth && !useCache; ++j) {
        if (Status s = gatherCoefficients(f, j, segmentsOfLevel[j], w); !s.ok()) return s;
        synthesizeLeanLevel(h, j, hd.wavelet, w, weights, c);
        if (morphFrom) {
            if (Status s = gatherCoefficients(f, j, morphSegmentsOfLevel[j], w); !s.ok()) return s;
            synthesizeLeanLevel(h, j, hd.wavelet, w, weights, coarse);
        }
        if (!uniform) {
            // Flags from q, as §7 says; a positive finite step times q ≠ 0 is never 0 anyway.
            nonzero[j].assign(h.edgeCounts[j], 0);
            for (std::uint32_t si : segmentsOfLevel[j]) {
                const format::Segment& s = f.segments[si];
                for (std::size_t i = 0; i < s.edges.size(); ++i)
                    nonzero[j][s.edges[i]] = !isZero(s.values[i]);
            }
        }
        if (j + 1 < depth) {
            refineLeanLevel(h);
            // A uniform decode never looks back: keep only the levels synthesis still needs.
            if (uniform && !options.charts) h.levels[j] = {};
        }
    }
    w = {};
    const LeanHierarchy& H = useCache ? cache->hierarchy() : h;

    out.checkpoint = k;
    out.errorBound = f.checkpoints[k].errorBound;
    out.level = depth;
    Buffer<BasePoint> basePoints;
    if (options.charts)
        if (Status s = computeBasePoints(H, depth, basePoints); !s.ok()) return s;
    if (uniform) {
        out.positions = std::move(c);
        out.morphFrom = std::move(coarse);
        if (depth == 0)
            out.triangles.assign(baseFaces.begin(), baseFaces.end());
        else if (useCache)
            out.parent = H.levels[depth - 1];
        else
            out.parent = std::move(h.levels[depth - 1]);
        if (options.charts) {
            // Triangle 4t + i of K^depth is child i of face t of K^{depth-1} (writeIndices).
            const std::uint64_t count = depth == 0 ? r : 4 * std::uint64_t(out.parent.faceCount());
            out.chartFaces.resize(count);
            out.chartBarycentric.resize(3 * count);
            Face children[4];
            for (std::uint64_t t = 0; t < count; ++t) {
                const Face* corners = &baseFaces[t];
                if (depth > 0) {
                    if (t % 4 == 0) childFaces(out.parent, std::uint32_t(t / 4), children);
                    corners = &children[t % 4];
                }
                const std::uint32_t face = ancestorFace(std::uint32_t(t), depth, 0);
                if (Status s =
                        chartCorners(basePoints, *corners, baseFaces[face], &out.chartBarycentric[3 * t]);
                    !s.ok())
                    return s;
                out.chartFaces[t] = face;
            }
        }
        return Status::success();
    }
    AdaptiveTriangulation at = buildAdaptiveTriangulation(H, hd.wavelet, nonzero);
    const format::Checkpoint& cp = f.checkpoints[k];
    if (at.triangles.size() != cp.faces || at.vertices.size() != cp.vertices)
        return fail(StatusCode::Invalid, "checkpoint " + num(k) + " records " + num(cp.faces) +
                                             " faces and " + num(cp.vertices) +
                                             " vertices; its coefficients give " + num(at.triangles.size()) +
                                             " and " + num(at.vertices.size()));
    format::Vector<std::uint32_t> compact(c.size(), kNone);
    out.positions.resize(at.vertices.size());
    if (morphFrom) out.morphFrom.resize(at.vertices.size());
    for (std::uint32_t i = 0; i < at.vertices.size(); ++i) {
        compact[at.vertices[i]] = i;
        out.positions[i] = c[at.vertices[i]];
        if (morphFrom) out.morphFrom[i] = coarse[at.vertices[i]];
    }
    out.triangles.resize(at.triangles.size());
    for (std::size_t t = 0; t < at.triangles.size(); ++t)
        for (int i = 0; i < 3; ++i) out.triangles[t][i] = compact[at.triangles[t][i]];
    if (options.charts) {
        out.chartFaces.assign(at.baseFaces.begin(), at.baseFaces.end());
        out.chartBarycentric.resize(3 * at.triangles.size());
        for (std::size_t t = 0; t < at.triangles.size(); ++t)
            if (Status s = chartCorners(basePoints, at.triangles[t], baseFaces[at.baseFaces[t]],
                                        &out.chartBarycentric[3 * t]);
                !s.ok())
                return s;
    }
    return Status::success();
}

} // namespace

format::Status LodDecoder::prepare(const format::MrmFile& file, const LodRequest& request,
                                   const DecodeOptions& options) {
    return run(file, request, options, std::nullopt, nullptr);
}

format::Status LodDecoder::prepare(const format::MrmFile& file, const LodRequest& request,
                                   const DecodeOptions& options, IncrementalSynthesis& cache) {
    return run(file, request, options, std::nullopt, &cache);
}

format::Status LodDecoder::prepareMorph(const format::MrmFile& file, std::uint32_t coarse, std::uint32_t fine,
                                        const DecodeOptions& options) {
    LodRequest request;
    request.mode = LodMode::Checkpoint;
    request.checkpoint = fine;
    return run(file, request, options, coarse, nullptr);
}

format::Status LodDecoder::run(const format::MrmFile& file, const LodRequest& request,
                               const DecodeOptions& options, std::optional<std::uint32_t> morphFrom,
                               IncrementalSynthesis* cache) {
    positions_ = {};
    triangles_ = {};
    parent_ = {};
    triangleCount_ = 0;
    normalSums_ = {};
    chartFaces_ = {};
    chartBarycentric_ = {};
    charts_ = false;
    morphFrom_ = {};
    checkpoint_ = 0;
    errorBound_ = 0;
    level_ = 0;
    Result result;
    Status status;
    try {
        status = decode(file, request, options, result, morphFrom, cache);
        if (status.ok()) computeNormalSums(result);
    } catch (const std::bad_alloc&) {
        return fail(StatusCode::LimitExceeded, "out of memory while decoding");
    } catch (const std::length_error&) {
        return fail(StatusCode::LimitExceeded, "out of memory while decoding");
    }
    if (!status.ok()) return status;
    positions_ = std::move(result.positions);
    triangleCount_ =
        result.triangles.empty() ? 4 * std::uint64_t(result.parent.faceCount()) : result.triangles.size();
    triangles_ = std::move(result.triangles);
    parent_ = std::move(result.parent);
    normalSums_ = std::move(result.normalSums);
    chartFaces_ = std::move(result.chartFaces);
    chartBarycentric_ = std::move(result.chartBarycentric);
    charts_ = options.charts;
    morphFrom_ = std::move(result.morphFrom);
    checkpoint_ = result.checkpoint;
    errorBound_ = result.errorBound;
    level_ = result.level;
    return status;
}

std::uint64_t LodDecoder::vertexCount() const {
    return positions_.size();
}
std::uint64_t LodDecoder::triangleCount() const {
    return triangleCount_;
}

void LodDecoder::writePositions(double* out) const {
    for (const Vec3d& p : positions_)
        for (double x : p) *out++ = x;
}

void LodDecoder::writePositions(float* out) const {
    for (const Vec3d& p : positions_)
        for (double x : p) *out++ = float(x);
}

void LodDecoder::writeIndices(std::uint32_t* out) const {
    if (triangles_.empty()) {
        Face children[4];
        for (std::uint32_t t = 0; t < parent_.faceCount(); ++t) {
            childFaces(parent_, t, children);
            for (const Face& c : children)
                for (std::uint32_t v : c) *out++ = v;
        }
        return;
    }
    for (const Face& t : triangles_)
        for (std::uint32_t v : t) *out++ = v;
}

void LodDecoder::writeNormals(float* out) const {
    for (const Vec3d& s : normalSums_) {
        const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        for (int k = 0; k < 3; ++k)
            *out++ = length > 0 && std::isfinite(length) ? float(s[k] / length) : 0.0f;
    }
}

bool LodDecoder::writeMorphPositions(double t, float* out) const {
    if (morphFrom_.size() != positions_.size() || positions_.empty()) return false;
    // The ends are the two surfaces exactly, also where a hostile file makes one of them
    // non-finite (0·∞ would turn the other end into NaN).
    const double s = 1 - t;
    for (std::size_t v = 0; v < positions_.size(); ++v)
        for (int a = 0; a < 3; ++a)
            *out++ = float(t == 1   ? positions_[v][a]
                           : t == 0 ? morphFrom_[v][a]
                                    : s * morphFrom_[v][a] + t * positions_[v][a]);
    return true;
}

bool LodDecoder::writeCharts(std::uint32_t* baseFaces, double* barycentric) const {
    if (!charts_) return false;
    std::copy(chartFaces_.begin(), chartFaces_.end(), baseFaces);
    for (const std::array<double, 2>& b : chartBarycentric_) {
        *barycentric++ = b[0];
        *barycentric++ = b[1];
    }
    return true;
}

} // namespace mrmesh::decode

// Resampling (Eck et al. §7) and geometrically uniform knot placement (§7.1).
//
// §7.1 equalises the areas on M of the half-regions R = Δ1 ∪ Δ3 and S = Δ2 ∪ Δ4 (Figure 5)
// by counting scattered samples; here both areas are computed exactly instead: ρ is affine
// on every M' face, so the 3D area of a region of a base face is the sum, over M' faces, of
// the param area of (region ∩ param triangle) times that face's density (3D area / param
// area). The split parameter λ is then found by a safeguarded false position, which is
// deterministic.
#include "codec/encode/remesh/resampling/Resampling.h"

#include "mesh/Error.h"
#include "mesh/ParallelFor.h"

#include <algorithm>
#include <cmath>

namespace mrmesh {

namespace {

// A convex polygon from clipping a triangle by at most four half-planes: at most 7 corners.
struct Polygon {
    std::array<ParamPoint, 8> p;
    int n = 0;
    int size() const { return n; }
    const ParamPoint& operator[](int i) const { return p[i]; }
    void push_back(ParamPoint q) { p[n++] = q; }
};

// Keeps the part of a convex polygon where value(q) ≥ 0, value affine.
template <class Value> Polygon clipHalfPlane(const Polygon& poly, Value&& value) {
    Polygon out;
    const int n = poly.size();
    if (n == 0) return out;
    double v[8];
    bool allIn = true;
    for (int i = 0; i < n; ++i) allIn &= (v[i] = value(poly[i])) >= 0;
    if (allIn) return poly;
    for (int i = 0; i < n && out.n < 7; ++i) {
        const ParamPoint& a = poly[i];
        const ParamPoint& b = poly[(i + 1) % n];
        double va = v[i], vb = v[(i + 1) % n];
        if (va >= 0) out.push_back(a);
        if ((va >= 0) != (vb >= 0) && out.n < 7) out.push_back(a + (va / (va - vb)) * (b - a));
    }
    return out;
}

double polygonArea(const Polygon& poly) {
    double twice = 0;
    for (int i = 0; i + 2 < poly.size(); ++i) twice += orient(poly[0], poly[i + 1], poly[i + 2]);
    return 0.5 * twice;
}

// The parts of M' param triangles inside a counter-clockwise triangle, with their densities.
struct ClippedPiece {
    Polygon polygon;
    double density;
};

std::vector<ClippedPiece> clipMeshTo(const ParametrizationQueries& rho, std::uint32_t baseFace,
                                     const ParamTriangle& tri) {
    std::vector<ClippedPiece> pieces;
    ParamPoint lo{std::min({tri[0].x, tri[1].x, tri[2].x}), std::min({tri[0].y, tri[1].y, tri[2].y})};
    ParamPoint hi{std::max({tri[0].x, tri[1].x, tri[2].x}), std::max({tri[0].y, tri[1].y, tri[2].y})};
    const ParamTriangleGrid& grid = rho.gridOfBaseFace(baseFace);
    const std::vector<FaceId>& faces = rho.facesOfBaseFace(baseFace);
    for (std::uint32_t i : grid.candidatesInBox(lo, hi)) {
        const ParamTriangle& t = grid.triangle(i);
        Polygon poly;
        for (const ParamPoint& q : t) poly.push_back(q);
        for (int e = 0; e < 3 && poly.size() > 0; ++e) {
            ParamPoint a = tri[e], b = tri[(e + 1) % 3];
            poly = clipHalfPlane(poly, [&](ParamPoint q) { return orient(a, b, q); });
        }
        if (poly.size() >= 3) pieces.push_back({poly, rho.areaDensity(faces[i])});
    }
    return pieces;
}

double weightedArea(const std::vector<ClippedPiece>& pieces) {
    double a = 0;
    for (const ClippedPiece& p : pieces) a += p.density * polygonArea(p.polygon);
    return a;
}

// One face of the previous level next to the split edge: its parents' knots p1, p2 and its
// third corner, all in the face's base face, and M' clipped to it.
struct SplitSide {
    ParamPoint p1, p2, apex;
    double sign; // orient(apex, x, p1) has this sign for every x strictly between p1 and p2
    std::vector<ClippedPiece> pieces;
};

// x = (1-λ) p1 + λ p2: the new knot on the side's edge.
ParamPoint splitPoint(const SplitSide& s, double lambda) {
    return s.p1 + lambda * (s.p2 - s.p1);
}

// Which side of the segment apex → x a piece lies on: +1 wholly on p1's side (in Δ1 or Δ3
// of Figure 5), -1 wholly on p2's side, 0 across.
int pieceSide(const SplitSide& s, const ClippedPiece& piece, ParamPoint x) {
    bool near = true, far = true;
    for (int i = 0; i < piece.polygon.size(); ++i) {
        double v = s.sign * orient(s.apex, x, piece.polygon[i]);
        near &= v >= 0;
        far &= v <= 0;
    }
    return near ? 1 : (far ? -1 : 0);
}

double nearSideArea(const SplitSide& s, const ClippedPiece& piece, ParamPoint x) {
    Polygon part = clipHalfPlane(piece.polygon, [&](ParamPoint q) { return s.sign * orient(s.apex, x, q); });
    return part.size() >= 3 ? piece.density * polygonArea(part) : 0.0;
}

Barycentric knotIn(const Remesh& r, const ParametrizationQueries& rho, VertexId v, std::uint32_t baseFace) {
    std::optional<Barycentric> b = rho.adjacency().expressIn(r.knots[v], baseFace);
    if (!b) throwMeshError("knot " + std::to_string(v) + " is not in base face " + std::to_string(baseFace));
    return *b;
}

double geometricSplit(const Remesh& r, const ParametrizationQueries& rho, VertexId v,
                      const ResamplingOptions& o) {
    const SubdivisionConnectivity& k = r.connectivity;
    const int coarseLevel = k.level[v] - 1;
    const std::vector<Triangle>& coarse = k.faces[coarseLevel];
    std::vector<SplitSide> sides;
    double total = 0;
    for (std::uint32_t side : k.parentEdgeSides[v]) {
        if (side == kInvalidId) continue;
        FaceId t = side / 3;
        int e = int(side % 3);
        std::uint32_t face = SubdivisionConnectivity::baseFaceOf(t, coarseLevel);
        // Corner e runs to corner e+1; parents[0] is the start of the first side's edge.
        VertexId from = coarse[t][e], to = coarse[t][(e + 1) % 3], apex = coarse[t][(e + 2) % 3];
        bool forward = from == k.parents[v][0];
        SplitSide s;
        s.p1 = paramPoint(knotIn(r, rho, forward ? from : to, face));
        s.p2 = paramPoint(knotIn(r, rho, forward ? to : from, face));
        s.apex = paramPoint(knotIn(r, rho, apex, face));
        s.sign = orient(s.apex, s.p2, s.p1) >= 0 ? 1.0 : -1.0;
        ParamTriangle tri{paramPoint(knotIn(r, rho, from, face)), paramPoint(knotIn(r, rho, to, face)),
                          s.apex};
        if (!(orient(tri[0], tri[1], tri[2]) > 0)) continue; // a degenerate face has no area to split
        s.pieces = clipMeshTo(rho, face, tri);
        total += weightedArea(s.pieces);
        sides.push_back(std::move(s));
    }
    if (!(total > 0)) return 0.5;
    // R(λ) grows with λ from 0 to the whole area, so R(λ) − total/2 changes sign once.
    // Pieces wholly in R at the bracket's low end stay in R, pieces wholly outside R at its
    // high end stay out: only those across the shrinking wedge are clipped again, so the
    // bisection costs little more than one pass over the pieces.
    std::vector<std::vector<const ClippedPiece*>> active(sides.size());
    double settled = 0; // area of pieces known to be in R for every λ in the bracket
    for (std::size_t i = 0; i < sides.size(); ++i)
        for (const ClippedPiece& p : sides[i].pieces) active[i].push_back(&p);
    auto prune = [&](double lo, double hi) {
        for (std::size_t i = 0; i < sides.size(); ++i) {
            ParamPoint xlo = splitPoint(sides[i], lo), xhi = splitPoint(sides[i], hi);
            std::vector<const ClippedPiece*> keep;
            for (const ClippedPiece* p : active[i]) {
                if (pieceSide(sides[i], *p, xlo) == 1)
                    settled += p->density * polygonArea(p->polygon);
                else if (pieceSide(sides[i], *p, xhi) != -1)
                    keep.push_back(p);
            }
            active[i] = std::move(keep);
        }
    };
    auto excess = [&](double lambda) {
        double a = settled;
        for (std::size_t i = 0; i < sides.size(); ++i) {
            ParamPoint x = splitPoint(sides[i], lambda);
            for (const ClippedPiece* p : active[i]) a += nearSideArea(sides[i], *p, x);
        }
        return a - 0.5 * total;
    };
    double lo = o.minSplit, hi = 1 - o.minSplit;
    double below = excess(lo), above = excess(hi);
    if (below >= 0) return lo;
    if (above <= 0) return hi;
    prune(lo, hi);
    // The Illinois variant of false position: R is smooth between the λ where the line
    // apex → x passes an M' vertex, so it converges superlinearly there, and halving the
    // value kept twice stops one end from sticking. A step that does not halve the bracket
    // is followed by a bisection, which bounds the steps by those of plain bisection.
    int kept = 0; // +1: hi was kept by the last step, -1: lo was
    bool bisectNext = false;
    for (int i = 0; i < o.bisectionSteps && hi - lo > o.splitTolerance; ++i) {
        const double width = hi - lo;
        double mid = bisectNext ? 0.5 * (lo + hi) : lo - below * (width / (above - below));
        if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
        const double value = excess(mid);
        if (value == 0) return mid;
        if (value < 0) {
            lo = mid, below = value;
            if (kept == 1) above *= 0.5;
            kept = 1;
        } else {
            hi = mid, above = value;
            if (kept == -1) below *= 0.5;
            kept = -1;
        }
        bisectNext = !bisectNext && hi - lo > 0.5 * width;
        prune(lo, hi);
    }
    return 0.5 * (lo + hi);
}

bool isGeometricLevel(int level, const ResamplingOptions& o) {
    switch (o.strategy) {
    case SamplingStrategy::Parametric:
        return false;
    case SamplingStrategy::Geometric:
        return true;
    case SamplingStrategy::Hybrid:
        return level <= o.geometricLevels;
    }
    return false;
}

} // namespace

Remesh resample(const ParametrizationQueries& rho, int levels, const ResamplingOptions& options) {
    const Parametrization& p = rho.parametrization();
    Remesh r;
    r.connectivity = subdivisionConnectivity(p.base, 0);
    const std::uint32_t m = r.connectivity.baseVertexCount;
    r.knots.resize(m);
    r.splitParameter.assign(m, 0.0);
    r.mesh.positions.resize(m);
    for (VertexId v = 0; v < m; ++v) {
        std::span<const std::uint32_t> faces = rho.adjacency().facesOfVertex(v);
        if (faces.empty()) {
            r.mesh.positions[v] = p.mesh.positions[p.base.vertexOnMesh[v]];
            continue;
        }
        const Triangle& f = p.base.faces[faces[0]];
        BasePoint x{faces[0], {0, 0, 0}};
        x.bary[std::find(f.begin(), f.end(), v) - f.begin()] = 1;
        r.knots[v] = x;
        // ρ maps base vertex v onto its M' vertex by definition: use it exactly.
        r.mesh.positions[v] = p.mesh.positions[p.base.vertexOnMesh[v]];
    }
    r.mesh.triangles = p.base.faces;
    for (int j = 0; j < levels; ++j) refineRemesh(r, rho, options);
    return r;
}

void refineRemesh(Remesh& r, const ParametrizationQueries& rho, const ResamplingOptions& options) {
    SubdivisionConnectivity& k = r.connectivity;
    addSubdivisionLevel(k);
    const int level = k.levels();
    const bool geometric = isGeometricLevel(level, options);
    const VertexId first = k.vertexCountAtLevel[level - 1], end = k.vertexCountAtLevel[level];
    r.knots.resize(end);
    r.splitParameter.resize(end);
    r.mesh.positions.resize(end);
    // Every new knot depends on knots of lower levels only, so the knots of a level are
    // independent: each is written by the one worker that computes it, whatever the order.
    const VertexId count = end - first;
    parallelFor(count, parallelWorkers(count, 256), 64, [&](std::uint64_t i, unsigned) {
        const VertexId v = first + VertexId(i);
        double lambda = geometric ? geometricSplit(r, rho, v, options) : 0.5;
        // Both parents lie in the closure of the first side's base face, so the knot is their
        // combination there; on a base edge this is the same edge fraction seen from either side.
        std::uint32_t side = k.parentEdgeSides[v][0];
        std::uint32_t face = SubdivisionConnectivity::baseFaceOf(side / 3, level - 1);
        Barycentric a = knotIn(r, rho, k.parents[v][0], face), b = knotIn(r, rho, k.parents[v][1], face);
        BasePoint x{face, {}};
        for (int c = 0; c < 3; ++c) x.bary[c] = (1 - lambda) * a[c] + lambda * b[c];
        r.knots[v] = rho.adjacency().canonical(x);
        r.splitParameter[v] = lambda;
        r.mesh.positions[v] = rho.evaluate(r.knots[v]);
    });
    r.mesh.triangles = k.faces[level];
}

TriangleMesh remeshAtLevel(const Remesh& r, int level) {
    TriangleMesh m;
    const std::vector<Vec3>& x = r.mesh.positions;
    m.positions.assign(x.begin(), x.begin() + r.connectivity.vertexCountAtLevel[level]);
    m.triangles = r.connectivity.faces[level];
    return m;
}

std::array<Barycentric, 3> faceKnots(const Remesh& r, const ParametrizationQueries& rho, int level,
                                     FaceId t) {
    std::uint32_t face = SubdivisionConnectivity::baseFaceOf(t, level);
    const Triangle& f = r.connectivity.faces[level][t];
    return {knotIn(r, rho, f[0], face), knotIn(r, rho, f[1], face), knotIn(r, rho, f[2], face)};
}

double mappedArea(const ParametrizationQueries& rho, std::uint32_t baseFace,
                  const std::array<Barycentric, 3>& c) {
    ParamTriangle tri{paramPoint(c[0]), paramPoint(c[1]), paramPoint(c[2])};
    if (orient(tri[0], tri[1], tri[2]) < 0) std::swap(tri[1], tri[2]);
    return weightedArea(clipMeshTo(rho, baseFace, tri));
}

AreaSpread triangleAreaSpread(const TriangleMesh& mesh) {
    AreaSpread s;
    if (mesh.triangles.empty()) return s;
    std::vector<double> areas;
    areas.reserve(mesh.faceCount());
    for (const Triangle& t : mesh.triangles) {
        const std::vector<Vec3>& x = mesh.positions;
        areas.push_back(0.5 * norm(cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]])));
    }
    double mean = 0;
    for (double a : areas) mean += a;
    mean /= double(areas.size());
    if (!(mean > 0)) return s;
    double var = 0;
    for (double a : areas) var += (a - mean) * (a - mean);
    s.min = *std::min_element(areas.begin(), areas.end()) / mean;
    s.max = *std::max_element(areas.begin(), areas.end()) / mean;
    s.stddev = std::sqrt(var / double(areas.size())) / mean;
    return s;
}

} // namespace mrmesh

// Harmonic maps of Eck et al. §4: spring energy (1), its sparse linear system, the embedding
// test and the fallback to positive (mean-value, Floater 2003) weights.
#include "codec/encode/remesh/maps/HarmonicMap.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <cmath>
#include <stdexcept>

namespace mrmesh {

const char* springWeightsName(SpringWeights weights) {
    switch (weights) {
    case SpringWeights::Cotangent:
        return "cotangent";
    case SpringWeights::MeanValue:
        return "mean-value";
    case SpringWeights::Uniform:
        return "uniform";
    }
    return "?";
}

Eigen::SparseMatrix<double, Eigen::RowMajor> springWeightMatrix(const DiskPatch& patch,
                                                                SpringWeights weights) {
    using Triplet = Eigen::Triplet<double>;
    std::vector<Triplet> triplets;
    triplets.reserve(patch.triangles.size() * 6);
    for (const Triangle& t : patch.triangles) {
        for (int k = 0; k < 3; ++k) {
            const VertexId i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
            const Vec3 &pi = patch.positions[i], &pj = patch.positions[j], &po = patch.positions[o];
            switch (weights) {
            case SpringWeights::Cotangent: {
                // The face's term for edge {i,j}, o the opposite corner; written as eq. (1) does,
                // which is 4 cot(angle at o).
                const double area = 0.5 * norm(cross(pj - pi, po - pi));
                const double term =
                    (squaredNorm(po - pi) + squaredNorm(po - pj) - squaredNorm(pj - pi)) / area;
                triplets.emplace_back(i, j, term);
                triplets.emplace_back(j, i, term);
                break;
            }
            case SpringWeights::MeanValue: {
                // Angle at i between edges i->j and i->o: tan(theta/2) = |a x b| / (|a||b| + a.b),
                // stable for all angles in (0, pi).
                const Vec3 a = pj - pi, b = po - pi;
                const double la = norm(a), lb = norm(b);
                const double tanHalf = norm(cross(a, b)) / (la * lb + dot(a, b));
                triplets.emplace_back(i, j, tanHalf / la);
                triplets.emplace_back(i, o, tanHalf / lb);
                break;
            }
            case SpringWeights::Uniform:
                triplets.emplace_back(i, j, 1.0);
                triplets.emplace_back(j, i, 1.0);
                break;
            }
        }
    }
    const Eigen::Index n = Eigen::Index(patch.positions.size());
    Eigen::SparseMatrix<double, Eigen::RowMajor> w(n, n);
    if (weights == SpringWeights::Uniform)
        w.setFromTriplets(triplets.begin(), triplets.end(), [](double a, double) { return a; });
    else
        w.setFromTriplets(triplets.begin(), triplets.end());
    return w;
}

namespace {

// The (one or two) polygon sides through a loop index.
std::array<std::uint32_t, 2> sidesOf(const BoundaryCondition& bc, const std::vector<std::uint32_t>& sideOf,
                                     std::uint32_t loopIndex) {
    const std::uint32_t n = std::uint32_t(bc.corners.size()), s = sideOf[loopIndex];
    return {s, bc.corners[s] == loopIndex ? (s + n - 1) % n : s};
}

bool onSide(const std::array<std::uint32_t, 2>& sides, std::uint32_t s) {
    return sides[0] == s || sides[1] == s;
}

std::string triangleProblem(const DiskPatch& patch, const std::vector<Vec2>& uv) {
    using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
    std::size_t bad = 0, first = 0;
    for (std::size_t f = 0; f < patch.triangles.size(); ++f) {
        const Triangle& t = patch.triangles[f];
        const Vec2 &a = uv[t[0]], &b = uv[t[1]], &c = uv[t[2]];
        if (!isFinite(a) || !isFinite(b) || !isFinite(c))
            return "the map is not finite at face " + std::to_string(f);
        if (CGAL::orientation(Point(a.x, a.y), Point(b.x, b.y), Point(c.x, c.y)) != CGAL::LEFT_TURN)
            if (bad++ == 0) first = f;
    }
    if (bad == 0) return {};
    return std::to_string(bad) + " image triangle(s) folded or degenerate, first face " +
           std::to_string(first);
}

} // namespace

std::string linearEmbeddingObstruction(const DiskPatch& patch, const BoundaryCondition& bc) {
    const std::vector<std::uint32_t> loop = patch.boundaryIndices();
    const std::vector<std::uint32_t> sideOf = bc.sideOfLoopIndex();
    const std::uint32_t nb = std::uint32_t(patch.boundary.size());
    for (std::size_t f = 0; f < patch.triangles.size(); ++f) {
        const Triangle& t = patch.triangles[f];
        const std::uint32_t la = loop[t[0]], lb = loop[t[1]], lc = loop[t[2]];
        if (la != kInvalidId && lb != kInvalidId && lc != kInvalidId) {
            const auto sa = sidesOf(bc, sideOf, la), sb = sidesOf(bc, sideOf, lb),
                       sc = sidesOf(bc, sideOf, lc);
            for (std::uint32_t s : sa)
                if (onSide(sb, s) && onSide(sc, s))
                    return "face " + std::to_string(f) + " has all three vertices on polygon side " +
                           std::to_string(s);
        }
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = loop[t[k]], j = loop[t[(k + 1) % 3]];
            if (i == kInvalidId || j == kInvalidId) continue;
            // Loop neighbours share a boundary edge; a manifold disk has no second edge between them.
            if ((i + 1) % nb == j || (j + 1) % nb == i) continue;
            if (bc.sharesSide(i, j, sideOf))
                return "interior edge " + std::to_string(t[k]) + "-" + std::to_string(t[(k + 1) % 3]) +
                       " joins two vertices of one polygon side";
        }
    }
    return {};
}

std::string embeddingProblem(const DiskPatch& patch, const BoundaryCondition& bc,
                             const std::vector<Vec2>& uv) {
    if (uv.size() != patch.positions.size()) return "the map has the wrong number of vertices";
    if (bc.positions.size() != patch.boundary.size()) return "the boundary condition has the wrong size";
    std::string problem = boundaryConditionProblem(bc);
    if (!problem.empty()) return problem;
    problem = linearEmbeddingObstruction(patch, bc);
    if (!problem.empty()) return "no linear map can embed: " + problem;
    return triangleProblem(patch, uv);
}

struct HarmonicMapSolver::System {
    bool ok = false;
    bool symmetric = true;
    Eigen::SparseMatrix<double> boundaryWeights; // interior unknowns x boundary loop (W_IB)
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
};

HarmonicMapSolver::HarmonicMapSolver(DiskPatch patch, HarmonicMapOptions options)
    : patch_(std::move(patch)), options_(options) {
    boundaryIndex_ = patch_.boundaryIndices();
    interiorIndex_.assign(patch_.positions.size(), kInvalidId);
    for (VertexId v = 0; v < patch_.positions.size(); ++v)
        if (boundaryIndex_[v] == kInvalidId) {
            interiorIndex_[v] = std::uint32_t(interiorVertices_.size());
            interiorVertices_.push_back(v);
        }
    system(options_.weights); // factorise the requested weights now; fallbacks only when needed
}

HarmonicMapSolver::~HarmonicMapSolver() = default;
HarmonicMapSolver::HarmonicMapSolver(HarmonicMapSolver&&) noexcept = default;
HarmonicMapSolver& HarmonicMapSolver::operator=(HarmonicMapSolver&&) noexcept = default;

HarmonicMapSolver::System& HarmonicMapSolver::system(SpringWeights weights) {
    std::unique_ptr<System>& slot = systems_[std::size_t(weights)];
    if (slot) return *slot;
    slot = std::make_unique<System>();
    System& s = *slot;
    s.symmetric = weights != SpringWeights::MeanValue;

    const Eigen::Index ni = Eigen::Index(interiorVertices_.size()), nb = Eigen::Index(patch_.boundary.size());
    const Eigen::SparseMatrix<double, Eigen::RowMajor> w = springWeightMatrix(patch_, weights);
    std::vector<Eigen::Triplet<double>> a, b;
    a.reserve(std::size_t(w.nonZeros()) + std::size_t(ni));
    for (Eigen::Index r = 0; r < ni; ++r) {
        const VertexId v = interiorVertices_[std::size_t(r)];
        double diagonal = 0;
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(w, v); it; ++it) {
            const double value = it.value();
            if (!std::isfinite(value)) return s; // degenerate triangle: weights undefined
            diagonal += value;
            const VertexId j = VertexId(it.col());
            if (interiorIndex_[j] != kInvalidId)
                a.emplace_back(r, interiorIndex_[j], -value);
            else
                b.emplace_back(r, boundaryIndex_[j], value);
        }
        a.emplace_back(r, r, diagonal);
    }
    Eigen::SparseMatrix<double> system(ni, ni);
    system.setFromTriplets(a.begin(), a.end());
    s.boundaryWeights.resize(ni, nb);
    s.boundaryWeights.setFromTriplets(b.begin(), b.end());
    if (ni == 0) {
        s.ok = true;
        return s;
    }
    if (s.symmetric) {
        s.ldlt.compute(system);
        s.ok = s.ldlt.info() == Eigen::Success;
    } else {
        system.makeCompressed();
        s.lu.compute(system);
        s.ok = s.lu.info() == Eigen::Success;
    }
    return s;
}

std::vector<Vec2> HarmonicMapSolver::solveWith(SpringWeights weights,
                                               const std::vector<Vec2>& boundaryPositions) {
    if (boundaryPositions.size() != patch_.boundary.size())
        throw std::invalid_argument("boundary positions do not match the boundary loop");
    System& s = system(weights);
    if (!s.ok) return {};
    std::vector<Vec2> uv(patch_.positions.size());
    Eigen::MatrixX2d g(Eigen::Index(boundaryPositions.size()), 2);
    for (std::size_t i = 0; i < boundaryPositions.size(); ++i) {
        g(Eigen::Index(i), 0) = boundaryPositions[i].x;
        g(Eigen::Index(i), 1) = boundaryPositions[i].y;
        uv[patch_.boundary[i]] = boundaryPositions[i];
    }
    if (!interiorVertices_.empty()) {
        const Eigen::MatrixX2d rhs = s.boundaryWeights * g;
        const Eigen::MatrixX2d x =
            s.symmetric ? Eigen::MatrixX2d(s.ldlt.solve(rhs)) : Eigen::MatrixX2d(s.lu.solve(rhs));
        for (std::size_t r = 0; r < interiorVertices_.size(); ++r)
            uv[interiorVertices_[r]] = {x(Eigen::Index(r), 0), x(Eigen::Index(r), 1)};
    }
    return uv;
}

HarmonicMapResult HarmonicMapSolver::solve(const BoundaryCondition& boundary) {
    HarmonicMapResult result;
    result.weightsUsed = options_.weights;
    result.uv = solveWith(options_.weights, boundary.positions);

    std::string problem = boundaryConditionProblem(boundary);
    if (problem.empty()) {
        std::string obstruction = linearEmbeddingObstruction(patch_, boundary);
        if (!obstruction.empty()) problem = "no linear map can embed: " + obstruction;
    }
    // Neither fallback can help a bad polygon or a same-side chord.
    if (!problem.empty()) {
        result.reason = problem;
        return result;
    }

    problem = result.uv.empty() ? std::string("the ") + springWeightsName(options_.weights) +
                                      " weights are undefined (degenerate triangles)"
                                : triangleProblem(patch_, result.uv);
    if (problem.empty()) {
        result.embedding = true;
        return result;
    }
    result.reason = problem;
    if (!options_.fallbackToMeanValue || options_.weights == SpringWeights::Uniform) return result;

    result.fallbackReason = std::string(springWeightsName(options_.weights)) + " map: " + problem;
    for (SpringWeights fallback : {SpringWeights::MeanValue, SpringWeights::Uniform}) {
        if (fallback == options_.weights) continue;
        std::vector<Vec2> uv = solveWith(fallback, boundary.positions);
        if (uv.empty()) continue;
        result.uv = std::move(uv);
        result.weightsUsed = fallback;
        result.reason = triangleProblem(patch_, result.uv);
        result.embedding = result.reason.empty();
        if (result.embedding) return result;
    }
    return result;
}

HarmonicMapResult computeHarmonicMap(const DiskPatch& patch, const BoundaryCondition& boundary,
                                     HarmonicMapOptions options) {
    return HarmonicMapSolver(patch, options).solve(boundary);
}

} // namespace mrmesh

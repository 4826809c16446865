#include "mesh/WeldVertices.h"

#include "mesh/OpenHashIndex.h"
#include "mesh/UnionFind.h"

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

namespace mrmesh {

namespace {

struct KeyHash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
        return std::size_t(mixBits(mixBits(mixBits(k[0]) ^ k[1]) ^ k[2]));
    }
};

using Key = std::array<std::uint64_t, 3>;

void remapTriangles(TriangleMesh& mesh, const std::vector<VertexId>& target) {
    for (Triangle& t : mesh.triangles)
        for (VertexId& v : t) v = target[v];
}

// |a - b| <= tolerance without rounding error: interval arithmetic settles almost every
// pair, rationals the rest (points whose distance is within an ulp of the tolerance).
bool withinTolerance(const Vec3& a, const Vec3& b, double tolerance) {
    using I = CGAL::Interval_nt<false>;
    {
        CGAL::Protect_FPU_rounding<true> protect;
        I d2 = 0;
        for (int i = 0; i < 3; ++i) {
            I d = I(a[i]) - I(b[i]);
            d2 += d * d;
        }
        I t2 = I(tolerance) * I(tolerance);
        if (d2.sup() < t2.inf()) return true;
        if (d2.inf() > t2.sup()) return false;
    }
    using Q = CGAL::Exact_rational;
    Q d2 = 0;
    for (int i = 0; i < 3; ++i) {
        Q d = Q(a[i]) - Q(b[i]);
        d2 += d * d;
    }
    return d2 <= Q(tolerance) * Q(tolerance);
}

} // namespace

std::uint64_t weldExactDuplicates(TriangleMesh& mesh, const std::vector<char>& referenced) {
    const std::size_t n = mesh.positions.size();
    std::vector<VertexId> target(n);
    std::vector<Key> keys(n);
    OpenHashIndex first(n);
    std::uint64_t merged = 0;
    for (VertexId v = 0; v < n; ++v) {
        target[v] = v;
        if (!referenced[v]) continue;
        const Vec3& p = mesh.positions[v];
        Key& key = keys[v];
        for (int i = 0; i < 3; ++i) key[i] = std::bit_cast<std::uint64_t>(p[i] == 0.0 ? 0.0 : p[i]);
        const VertexId rep =
            first.findOrInsert(KeyHash{}(key), v, [&](VertexId w) { return keys[w] == key; });
        if (rep != v) {
            target[v] = rep;
            ++merged;
        }
    }
    if (merged) remapTriangles(mesh, target);
    return merged;
}

std::uint64_t weldWithinTolerance(TriangleMesh& mesh, const std::vector<char>& referenced, double tolerance) {
    if (!(tolerance > 0)) return 0;
    const std::size_t n = mesh.positions.size();
    // A cell a hair wider than the tolerance: the rounded quotient p/cell could otherwise put
    // two points exactly `tolerance` apart two cells apart, out of each other's neighbourhood.
    const double cell = tolerance * (1.0 + 1e-9);
    // Clamping is monotone and never widens a gap, so far-out points stay correct (only slower).
    // Cells wrap around in unsigned arithmetic, which keeps neighbours adjacent.
    auto cellOf = [&](double x) {
        double c = std::floor(x / cell);
        c = std::fmin(std::fmax(c, -4.0e18), 4.0e18);
        return std::int64_t(c);
    };
    std::vector<Key> cellOfVertex(n);
    std::vector<VertexId> byCell; // referenced vertices grouped by cell, ids ascending within one
    for (VertexId v = 0; v < n; ++v) {
        if (!referenced[v]) continue;
        for (int i = 0; i < 3; ++i) cellOfVertex[v][i] = std::uint64_t(cellOf(mesh.positions[v][i]));
        byCell.push_back(v);
    }
    std::sort(byCell.begin(), byCell.end(), [&](VertexId a, VertexId b) {
        return cellOfVertex[a] != cellOfVertex[b] ? cellOfVertex[a] < cellOfVertex[b] : a < b;
    });
    // Each occupied cell is found through the position of its first vertex in byCell.
    OpenHashIndex cellStart(byCell.size());
    for (std::uint32_t k = 0; k < byCell.size(); ++k)
        if (k == 0 || cellOfVertex[byCell[k]] != cellOfVertex[byCell[k - 1]]) {
            const Key& c = cellOfVertex[byCell[k]];
            cellStart.findOrInsert(KeyHash{}(c), k,
                                   [&](std::uint32_t j) { return cellOfVertex[byCell[j]] == c; });
        }
    UnionFind sets(n);
    for (VertexId v = 0; v < n; ++v) {
        if (!referenced[v]) continue;
        const Key& c = cellOfVertex[v];
        for (std::uint64_t dx = -1; dx != 2; ++dx)
            for (std::uint64_t dy = -1; dy != 2; ++dy)
                for (std::uint64_t dz = -1; dz != 2; ++dz) {
                    const Key k{c[0] + dx, c[1] + dy, c[2] + dz};
                    const std::uint32_t start = cellStart.find(
                        KeyHash{}(k), [&](std::uint32_t j) { return cellOfVertex[byCell[j]] == k; });
                    if (start == OpenHashIndex::kNotFound) continue;
                    for (std::uint32_t j = start; j < byCell.size() && cellOfVertex[byCell[j]] == k; ++j) {
                        const VertexId w = byCell[j];
                        if (w >= v) break; // each pair once, from its larger id
                        if (sets.find(w) != sets.find(v) &&
                            withinTolerance(mesh.positions[v], mesh.positions[w], tolerance))
                            sets.unite(v, w);
                    }
                }
    }
    std::vector<VertexId> target(n);
    std::uint64_t merged = 0;
    for (VertexId v = 0; v < n; ++v) {
        target[v] = referenced[v] ? sets.find(v) : v;
        if (target[v] != v) ++merged;
    }
    if (merged) remapTriangles(mesh, target);
    return merged;
}

} // namespace mrmesh

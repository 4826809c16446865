#include "convert/UvAtlas.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace mrmesh {

namespace {

using Uv = std::array<double, 2>;

struct Chart {
    std::array<Uv, 3> corners; // in model units, longest side from (0, 0) to (width, 0)
    double width = 0, height = 0;
};

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return std::sqrt(x * x + y * y + z * z);
}

// The base face in the plane: corner k of its longest side k → k+1 at the origin, corner k+1
// on the positive u axis, the third corner above, which keeps the face's orientation.
Chart layOut(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
             const std::array<double, 3>& p2, double minimumAspect) {
    const double side[3] = {distance(p0, p1), distance(p1, p2), distance(p2, p0)};
    const int k = int(std::max_element(side, side + 3) - side);
    const double L = side[k], a = side[(k + 2) % 3], b = side[(k + 1) % 3]; // a: k+2 → k, b: k+1 → k+2
    Chart c;
    c.width = L;
    const double x = L > 0 ? std::clamp((a * a - b * b + L * L) / (2 * L), 0.0, L) : 0;
    c.height = std::max(std::sqrt(std::max(0.0, a * a - x * x)), minimumAspect * L);
    c.corners[k] = {0, 0};
    c.corners[(k + 1) % 3] = {L, 0};
    c.corners[(k + 2) % 3] = {x, c.height};
    return c;
}

// Next-fit shelves at scale s: whether everything fits in [0, 1]², and each chart's offset.
bool packShelves(const std::vector<Chart>& charts, const std::vector<std::uint32_t>& order, double s,
                 double g, std::vector<Uv>* offsets) {
    double x = g, y = g, shelf = 0;
    for (std::uint32_t i : order) {
        const double w = charts[i].width * s, h = charts[i].height * s;
        if (x + w + g > 1 && x > g) { // a new shelf
            y += shelf + g;
            x = g;
            shelf = 0;
        }
        if (x + w + g > 1 || y + h + g > 1) return false;
        if (offsets) (*offsets)[i] = {x, y};
        x += w + g;
        shelf = std::max(shelf, h);
    }
    return true;
}

} // namespace

UvAtlas packBaseFaceAtlas(std::span<const std::array<double, 3>> positions,
                          std::span<const std::array<std::uint32_t, 3>> faces,
                          const UvAtlasOptions& options) {
    UvAtlas atlas;
    if (faces.empty()) return atlas;
    std::vector<Chart> charts(faces.size());
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < faces.size(); ++f) {
        for (std::uint32_t v : faces[f])
            if (v >= positions.size()) throwMeshError("UV atlas: a base face names a missing vertex");
        charts[f] = layOut(positions[faces[f][0]], positions[faces[f][1]], positions[faces[f][2]],
                           options.minimumAspect);
        if (charts[f].width > 0 && std::isfinite(charts[f].width))
            smallest = std::min(smallest, charts[f].width);
    }
    // A base face whose corners coincide (possible in a hostile file) gets a small equilateral
    // chart rather than none: every triangle must land somewhere in the atlas.
    if (!std::isfinite(smallest)) smallest = 1;
    for (Chart& c : charts)
        if (!(c.width > 0) || !std::isfinite(c.width) || !std::isfinite(c.height)) {
            c.width = smallest;
            c.height = smallest * std::sqrt(0.75);
            c.corners = {Uv{0, 0}, Uv{smallest, 0}, Uv{smallest / 2, c.height}};
        }

    std::vector<std::uint32_t> order(charts.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return charts[a].height > charts[b].height; });
    double largest = 0;
    for (const Chart& c : charts) largest = std::max({largest, c.width, c.height});

    double chartArea = 0; // at scale 1
    for (const Chart& c : charts) chartArea += 0.5 * c.width * c.height;
    // The largest scale at which the charts fit with gutter g (0: none).
    auto largestScale = [&](double g) {
        if (!packShelves(charts, order, 1e-9 / largest, g, nullptr)) return 0.0;
        double lo = 1e-9 / largest, hi = (1 - 2 * g) / largest;
        if (packShelves(charts, order, hi, g, nullptr)) return hi;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (packShelves(charts, order, mid, g, nullptr) ? lo : hi) = mid;
        }
        return lo;
    };
    double g = options.gutter, scale = largestScale(g);
    // Many charts: the gutters would take most of the square. Halve them, down to 4 texels
    // of a 16384² texture, while the charts cover less than a quarter of the atlas.
    while (g > options.gutter / 16 && scale * scale * chartArea < 0.25) {
        const double s = largestScale(g / 2);
        if (!(s > scale)) break;
        g /= 2;
        scale = s;
    }
    // Too many charts for even that gutter: halve it until they fit at all.
    while (!(scale > 0) && g > 1e-12) {
        g /= 2;
        scale = largestScale(g);
    }
    std::vector<Uv> offsets(charts.size());
    if (!(scale > 0) || !packShelves(charts, order, scale, g, &offsets))
        throwMeshError("UV atlas: " + std::to_string(charts.size()) + " charts do not fit");
    const double lo = scale;

    atlas.gutter = g;
    atlas.corners.resize(charts.size());
    for (std::size_t f = 0; f < charts.size(); ++f)
        for (int k = 0; k < 3; ++k)
            atlas.corners[f][k] = {offsets[f][0] + lo * charts[f].corners[k][0],
                                   offsets[f][1] + lo * charts[f].corners[k][1]};
    atlas.coverage = lo * lo * chartArea;
    return atlas;
}

void applyUvAtlas(GltfLevel& level, std::span<const std::uint32_t> baseFaces,
                  std::span<const double> barycentric, const UvAtlas& atlas) {
    const std::size_t triangles = level.indices.size() / 3, vertices = level.positions.size() / 3;
    if (baseFaces.size() != triangles || barycentric.size() != 6 * triangles)
        throwMeshError("UV atlas: chart coordinates do not match the triangles");
    const bool normals = level.normals.size() == 3 * vertices;
    GltfLevel out;
    out.dracoBits = level.dracoBits;
    out.errorBound = level.errorBound;
    out.dracoError = level.dracoError;
    out.indices.resize(level.indices.size());
    // Most vertices lie in one chart: the first (vertex, chart) pair of each vertex is kept in
    // arrays, later charts of a seam vertex in a map.
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> firstChart(vertices, kNone), firstCopy(vertices, kNone);
    std::unordered_map<std::uint64_t, std::uint32_t> seamCopies;
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t f = baseFaces[t];
        if (f >= atlas.corners.size()) throwMeshError("UV atlas: a triangle names a missing base face");
        const auto& c = atlas.corners[f];
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t v = level.indices[3 * t + i];
            if (v >= vertices) throwMeshError("UV atlas: an index names a missing vertex");
            std::uint32_t* copy = nullptr;
            if (firstChart[v] == kNone) firstChart[v] = f;
            if (firstChart[v] == f)
                copy = &firstCopy[v];
            else
                copy = &seamCopies.try_emplace(std::uint64_t(v) << 32 | f, kNone).first->second;
            if (*copy == kNone) {
                *copy = std::uint32_t(out.positions.size() / 3);
                const double b1 = barycentric[6 * t + 2 * i], b2 = barycentric[6 * t + 2 * i + 1];
                for (int a = 0; a < 2; ++a)
                    out.texcoords.push_back(
                        float(c[0][a] + b1 * (c[1][a] - c[0][a]) + b2 * (c[2][a] - c[0][a])));
                out.positions.insert(out.positions.end(), &level.positions[3 * v],
                                     &level.positions[3 * v] + 3);
                if (normals)
                    out.normals.insert(out.normals.end(), &level.normals[3 * v], &level.normals[3 * v] + 3);
            }
            out.indices[3 * t + i] = *copy;
        }
    }
    level = std::move(out);
}

} // namespace mrmesh

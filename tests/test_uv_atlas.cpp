// `--uv param`: the base-face atlas (charts inside [0, 1]², apart by the gutter, shaped like
// their faces at one common scale) and the decoder's chart coordinates (exact barycentrics that
// reproduce the piecewise-linear positions, tiling each chart exactly once at every level),
// then the CLI's glTF with TEXCOORD_0, plain and Draco.
#include "GltfTestSupport.h"
#include "codec/decode/Decoder.h"
#include "convert/TinyGltf.h"
#include "convert/UvAtlas.h"
#include "support/DracoTool.h"
#include "support/MrmFixtures.h"
#include "support/RunCli.h"
#include "support/Shapes.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

using namespace mrmesh;
using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

using Uv = std::array<double, 2>;
using Tri = std::array<Uv, 3>;

double cross(const Uv& o, const Uv& a, const Uv& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
double area(const Tri& t) {
    return 0.5 * cross(t[0], t[1], t[2]);
}

double pointSegment(const Uv& p, const Uv& a, const Uv& b) {
    const double dx = b[0] - a[0], dy = b[1] - a[1], len = dx * dx + dy * dy;
    const double s = len > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len, 0.0, 1.0) : 0.0;
    return std::hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy);
}

bool inside(const Uv& p, const Tri& t) { // t counter-clockwise; boundary counts
    return cross(t[0], t[1], p) >= 0 && cross(t[1], t[2], p) >= 0 && cross(t[2], t[0], p) >= 0;
}

bool segmentsCross(const Uv& a, const Uv& b, const Uv& c, const Uv& d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

// The distance between two closed triangles (0 when they meet).
double triangleDistance(const Tri& s, const Tri& t) {
    for (const Uv& p : s)
        if (inside(p, t)) return 0;
    for (const Uv& p : t)
        if (inside(p, s)) return 0;
    double d = INFINITY;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
            if (segmentsCross(s[i], s[(i + 1) % 3], t[k], t[(k + 1) % 3])) return 0;
            d = std::min(
                {d, pointSegment(s[i], t[k], t[(k + 1) % 3]), pointSegment(t[k], s[i], s[(i + 1) % 3])});
        }
    return d;
}

// Every chart inside the square with the gutter to the border, counter-clockwise, and every
// pair of charts at least a gutter apart (pairs pruned by their boxes, sorted by u).
void checkSeparated(const UvAtlas& atlas) {
    const double g = atlas.gutter, slack = 1e-12;
    REQUIRE(g > 0);
    std::vector<std::pair<double, std::size_t>> byLeft;
    for (std::size_t f = 0; f < atlas.corners.size(); ++f) {
        const Tri& t = atlas.corners[f];
        CHECK(area(t) > 0);
        double lo = INFINITY;
        for (const Uv& p : t) {
            lo = std::min(lo, p[0]);
            for (double x : p) {
                CHECK(x >= g - slack);
                CHECK(x <= 1 - g + slack);
            }
        }
        byLeft.push_back({lo, f});
    }
    std::sort(byLeft.begin(), byLeft.end());
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < byLeft.size(); ++i) {
        const Tri& s = atlas.corners[byLeft[i].second];
        const double right = std::max({s[0][0], s[1][0], s[2][0]});
        for (std::size_t k = i + 1; k < byLeft.size() && byLeft[k].first < right + g; ++k) {
            ++pairs;
            const double d = triangleDistance(s, atlas.corners[byLeft[k].second]);
            if (d < g - slack)
                FAIL_CHECK("charts " << byLeft[i].second << " and " << byLeft[k].second << " are " << d
                                     << " apart");
        }
    }
    MESSAGE(atlas.corners.size() << " charts, " << pairs << " close pairs checked, coverage "
                                 << atlas.coverage);
}

double length(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace

TEST_CASE("atlasChartsAreInsideTheSquareAGutterApartAndSimilarToTheirFacesAtOneScale") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<std::array<double, 3>> positions;
    std::vector<std::array<std::uint32_t, 3>> faces;
    for (int f = 0; f < 300; ++f) {
        const double size = std::pow(10.0, 2 * (u(rng) + 1) / 2 - 1); // 0.1 .. 10
        const std::uint32_t v = std::uint32_t(positions.size());
        for (int k = 0; k < 3; ++k) positions.push_back({size * u(rng), size * u(rng), size * u(rng)});
        faces.push_back({v, v + 1, v + 2});
    }
    const UvAtlas atlas = packBaseFaceAtlas(positions, faces);
    CHECK(atlas.gutter == UvAtlasOptions{}.gutter);
    CHECK(atlas.coverage > 0.25);
    checkSeparated(atlas);
    // One scale for every chart that is not a widened sliver: texel density follows the base
    // complex, and each chart keeps its face's angles.
    double scale = 0;
    int similar = 0;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const Tri& t = atlas.corners[f];
        std::array<double, 3> ratio;
        for (int k = 0; k < 3; ++k)
            ratio[k] = std::hypot(t[(k + 1) % 3][0] - t[k][0], t[(k + 1) % 3][1] - t[k][1]) /
                       length(positions[faces[f][k]], positions[faces[f][(k + 1) % 3]]);
        const double spread =
            *std::max_element(ratio.begin(), ratio.end()) / *std::min_element(ratio.begin(), ratio.end());
        if (spread > 1 + 1e-9) continue; // a sliver given the minimum height
        if (scale == 0) scale = ratio[0];
        CHECK(ratio[0] == doctest::Approx(scale).epsilon(1e-9));
        ++similar;
    }
    CHECK(similar > 250);
}

TEST_CASE("atlasOfManyChartsShrinksTheGutterAndStillSeparatesThem") {
    std::vector<std::array<double, 3>> positions;
    std::vector<std::array<std::uint32_t, 3>> faces;
    for (std::uint32_t f = 0; f < 40000; ++f) {
        const double x = f % 200, y = f / 200;
        positions.push_back({x, y, 0});
        positions.push_back({x + 1, y, 0});
        positions.push_back({x + 0.3, y + 0.9, 0.2});
        faces.push_back({3 * f, 3 * f + 1, 3 * f + 2});
    }
    const UvAtlas atlas = packBaseFaceAtlas(positions, faces);
    CHECK(atlas.gutter < UvAtlasOptions{}.gutter);
    CHECK(atlas.gutter >= UvAtlasOptions{}.gutter / 16);
    CHECK(atlas.coverage > 0.1);
    checkSeparated(atlas);
}

TEST_CASE("atlasGivesDegenerateFacesARealChart") {
    const std::vector<std::array<double, 3>> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                                          {2, 2, 2}, {5, 5, 5}, {6, 6, 6}};
    const std::vector<std::array<std::uint32_t, 3>> faces = {
        {0, 1, 2}, {3, 3, 3}, {3, 4, 5}}; // a point, a segment
    const UvAtlas atlas = packBaseFaceAtlas(positions, faces);
    REQUIRE(atlas.corners.size() == 3);
    checkSeparated(atlas);
}

// A base complex with J = 3 and only zero coefficients: K^j is K⁰ subdivided with midpoints, so
// every decoded position is the barycentric combination of its base face's corners. The chart
// coordinates the decoder reports must reproduce it, be dyadic with j bits, and tile every base
// face exactly (positive areas summing to the face's).
namespace {

// K⁰ = mesh, J levels, one empty segment per level.
format::MrmFile zeroCoefficientFile(const TriangleMesh& mesh, int J) {
    format::MrmFile f = fileWithBase(mesh, J, format::Wavelet::Lifted);
    for (int j = 0; j < J; ++j) {
        format::Segment s;
        s.level = std::uint8_t(j);
        f.segments.push_back(s);
    }
    f.header.segmentCount = J;
    for (std::uint32_t k = 0; k <= std::uint32_t(J); ++k) {
        format::Checkpoint c;
        c.level = k > 0 ? std::uint8_t(k - 1) : 0;
        c.faces = f.base.faces.size();
        c.vertices = f.base.positions.size();
        c.endOffset = 1000 + k;
        c.errorBound = 1;
        f.checkpoints.push_back(c);
    }
    f.reachedCheckpoint = J;
    f.complete = true;
    return f;
}

} // namespace

TEST_CASE("chartCoordinatesReproduceThePiecewiseLinearPositionsAndTileEachBaseFace") {
    for (const TriangleMesh& mesh : {torus(8, 6), disk(3, 8)}) {
        const int J = 3;
        const format::MrmFile f = zeroCoefficientFile(mesh, J);
        std::vector<std::array<double, 3>> base(f.base.positions.size());
        for (std::size_t v = 0; v < base.size(); ++v)
            for (int a = 0; a < 3; ++a)
                base[v][a] = f.header.origin[a] + f.header.baseStep * double(f.base.positions[v][a]);

        for (int level = 0; level <= J; ++level) {
            CAPTURE(level);
            decode::LodDecoder d;
            decode::DecodeOptions options;
            options.charts = true;
            REQUIRE(d.prepare(f, {decode::LodMode::Level, level}, options).ok());
            const std::size_t T = d.triangleCount();
            std::vector<double> p(3 * d.vertexCount()), bary(6 * T);
            std::vector<std::uint32_t> idx(3 * T), face(T);
            d.writePositions(p.data());
            d.writeIndices(idx.data());
            REQUIRE(d.writeCharts(face.data(), bary.data()));
            std::vector<double> covered(f.base.faces.size(), 0);
            double worst = 0;
            for (std::size_t t = 0; t < T; ++t) {
                REQUIRE(face[t] < f.base.faces.size());
                const auto& bf = f.base.faces[face[t]];
                Tri b;
                for (int i = 0; i < 3; ++i) {
                    const double b1 = bary[6 * t + 2 * i], b2 = bary[6 * t + 2 * i + 1];
                    b[i] = {b1, b2};
                    CHECK(std::ldexp(b1, level) == std::round(std::ldexp(b1, level)));
                    CHECK(std::ldexp(b2, level) == std::round(std::ldexp(b2, level)));
                    CHECK(b1 >= 0);
                    CHECK(b2 >= 0);
                    CHECK(b1 + b2 <= 1);
                    for (int a = 0; a < 3; ++a) {
                        const double expected =
                            (1 - b1 - b2) * base[bf[0]][a] + b1 * base[bf[1]][a] + b2 * base[bf[2]][a];
                        worst = std::max(worst, std::abs(expected - p[3 * idx[3 * t + i] + a]));
                    }
                }
                CHECK(area(b) == doctest::Approx(0.5 / double(1u << (2 * level))));
                covered[face[t]] += area(b);
            }
            CHECK(worst < 1e-12);
            for (double c : covered) CHECK(c == doctest::Approx(0.5).epsilon(1e-12));
        }
    }
}

TEST_CASE("decodeWithoutChartsReportsNoChartCoordinates") {
    const format::MrmFile f = zeroCoefficientFile(cube(), 2);
    decode::LodDecoder d;
    REQUIRE(d.prepare(f, {decode::LodMode::Level, 2}).ok());
    std::vector<std::uint32_t> face(d.triangleCount());
    std::vector<double> bary(6 * d.triangleCount());
    CHECK_FALSE(d.writeCharts(face.data(), bary.data()));
}

namespace {

struct UvGltf {
    std::vector<float> positions, uvs;
    std::vector<std::uint32_t> indices;
};

// The one primitive of node `node`, through tinygltf (with Draco decoding).
UvGltf readUvPrimitive(const fs::path& path, int node = 0) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    const bool binary = path.extension() == ".glb";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
    INFO(path.string() << ": " << err);
    REQUIRE(ok);
    REQUIRE(node < int(model.nodes.size()));
    const tinygltf::Primitive& prim = model.meshes[model.nodes[node].mesh].primitives.at(0);
    auto floats = [&](const char* name, int components) {
        const tinygltf::Accessor& a = model.accessors[prim.attributes.at(name)];
        REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
        const tinygltf::BufferView& v = model.bufferViews[a.bufferView];
        const unsigned char* data = model.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset;
        const std::size_t stride = v.byteStride ? v.byteStride : components * sizeof(float);
        std::vector<float> out(components * a.count);
        for (std::size_t i = 0; i < a.count; ++i)
            std::memcpy(&out[components * i], data + i * stride, components * sizeof(float));
        return out;
    };
    UvGltf out;
    out.positions = floats("POSITION", 3);
    out.uvs = floats("TEXCOORD_0", 2);
    const tinygltf::Accessor& ia = model.accessors[prim.indices];
    const tinygltf::BufferView& iv = model.bufferViews[ia.bufferView];
    const unsigned char* data = model.buffers[iv.buffer].data.data() + iv.byteOffset + ia.byteOffset;
    for (std::size_t i = 0; i < ia.count; ++i)
        out.indices.push_back(ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                  ? reinterpret_cast<const std::uint16_t*>(data)[i]
                                  : reinterpret_cast<const std::uint32_t*>(data)[i]);
    return out;
}

// UV triangles that never overlap: positive area each (in the atlas's orientation), and
// none meets another except along shared edges or corners. Checked by an area count: every
// triangle lies inside [0, 1]², and rasterising all of them at texel centres on a fine grid
// marks no texel twice.
void checkUvsDoNotOverlap(const UvGltf& g) {
    const std::size_t T = g.indices.size() / 3;
    REQUIRE(T > 0);
    REQUIRE(g.uvs.size() * 3 == g.positions.size() * 2);
    const int N = 2048;
    std::vector<std::uint8_t> hits(std::size_t(N) * N, 0);
    std::size_t doubles = 0, flipped = 0;
    for (std::size_t t = 0; t < T; ++t) {
        Tri uv;
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t v = g.indices[3 * t + i];
            uv[i] = {g.uvs[2 * v], g.uvs[2 * v + 1]};
            CHECK(uv[i][0] >= 0);
            CHECK(uv[i][0] <= 1);
            CHECK(uv[i][1] >= 0);
            CHECK(uv[i][1] <= 1);
        }
        if (area(uv) <= 0) ++flipped;
        const double x0 = std::min({uv[0][0], uv[1][0], uv[2][0]}),
                     x1 = std::max({uv[0][0], uv[1][0], uv[2][0]});
        const double y0 = std::min({uv[0][1], uv[1][1], uv[2][1]}),
                     y1 = std::max({uv[0][1], uv[1][1], uv[2][1]});
        for (int y = std::max(0, int(y0 * N)); y <= std::min(N - 1, int(y1 * N)); ++y)
            for (int x = std::max(0, int(x0 * N)); x <= std::min(N - 1, int(x1 * N)); ++x) {
                const Uv c{(x + 0.5) / N, (y + 0.5) / N};
                // Half-open edges (strictly inside, or on a left/top edge) so that texels on a
                // shared edge count once.
                auto w = [&](const Uv& a, const Uv& b) {
                    const double e = cross(a, b, c);
                    if (e != 0) return e > 0;
                    return (b[1] < a[1]) || (b[1] == a[1] && b[0] > a[0]);
                };
                if (w(uv[0], uv[1]) && w(uv[1], uv[2]) && w(uv[2], uv[0]) && hits[std::size_t(y) * N + x]++)
                    ++doubles;
            }
    }
    CHECK(flipped == 0);
    CHECK(doubles == 0);
}

std::vector<Uv> objTexcoords(const fs::path& path) {
    std::ifstream in(path);
    std::vector<Uv> out;
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("vt ", 0) == 0) {
            std::istringstream s(line.substr(3));
            Uv uv;
            s >> uv[0] >> uv[1];
            out.push_back(uv);
        }
    return out;
}

} // namespace

TEST_CASE("decodeAndExportWithUvParamWriteNonOverlappingTexcoordsThatValidateOnEveryLevel") {
    const fs::path dir = scratchDir("uv_atlas");
    const fs::path mrm = dir / "spot.mrm";
    CliResult e =
        runCli({"encode", sample("spot.obj"), mrm.string(), "--eps1", "1%", "--eps2", "0.7%", "--quiet"});
    INFO(e.err);
    REQUIRE(e.exitCode == 0);

    for (const std::vector<std::string>& mode :
         {std::vector<std::string>{}, {"--uniform"}, {"--level", "0"}, {"--tolerance", "3%"}}) {
        const fs::path out = dir / "spot_uv.glb";
        std::vector<std::string> args = {"decode", mrm.string(), out.string(), "--uv", "param", "--quiet"};
        args.insert(args.end(), mode.begin(), mode.end());
        CliResult r = runCli(args);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const UvGltf g = readUvPrimitive(out);
        checkUvsDoNotOverlap(g);
        // Splitting at seams keeps the surface: the same triangles as without --uv.
        const fs::path plain = dir / "spot_plain.obj";
        std::vector<std::string> plainArgs = {"decode", mrm.string(), plain.string(), "--quiet"};
        plainArgs.insert(plainArgs.end(), mode.begin(), mode.end());
        REQUIRE(runCli(plainArgs).exitCode == 0);
        const TriangleMesh m = readMeshFile(plain.string()).mesh;
        CHECK(g.indices.size() == 3 * m.triangles.size());
        for (std::size_t t = 0; t < m.triangles.size(); ++t)
            for (int i = 0; i < 3; ++i)
                for (int a = 0; a < 3; ++a)
                    CHECK(g.positions[3 * g.indices[3 * t + i] + a] ==
                          float(m.positions[m.triangles[t][i]][a]));
    }

    // Draco quantizes UVs on 12 bits over their range (at most [0, 1]): draco_decoder, given
    // the primitive's Draco bitstream, returns every UV within 1/8190 of a plain one.
    const fs::path plain = dir / "spot_uv.gltf", draco = dir / "spot_uv_draco.glb";
    REQUIRE(runCli({"decode", mrm.string(), plain.string(), "--uv", "param", "--quiet"}).exitCode == 0);
    REQUIRE(
        runCli({"decode", mrm.string(), draco.string(), "--uv", "param", "--draco", "--quiet"}).exitCode ==
        0);
    if (dracoDecoderPath().empty()) {
        MESSAGE("MRMESH_SKIPPED: draco_decoder is not on PATH (Debian package draco); Draco UVs not checked");
    } else {
        const fs::path drc = dir / "spot_uv_primitive.drc", obj = dir / "spot_uv_primitive.obj";
        const auto streams = dracoBitstreams(draco.string());
        REQUIRE(streams.size() == 1);
        writeBytes(drc.string(), streams[0]);
        REQUIRE(runDracoDecoder(drc, obj) == 0);
        const std::vector<Uv> decoded = objTexcoords(obj);
        const UvGltf p = readUvPrimitive(plain);
        REQUIRE(decoded.size() >= p.uvs.size() / 2 / 2);
        std::set<std::pair<float, float>> plainUvs;
        for (std::size_t v = 0; v < p.uvs.size() / 2; ++v) plainUvs.insert({p.uvs[2 * v], p.uvs[2 * v + 1]});
        double worst = 0;
        for (const Uv& uv : decoded) {
            double best = INFINITY;
            for (const auto& q : plainUvs)
                best = std::min(best, std::max(std::abs(q.first - uv[0]), std::abs(q.second - uv[1])));
            worst = std::max(worst, best);
        }
        CHECK(worst <= 1.0 / 8190 + 1e-6); // + the 6 decimals of draco_decoder's OBJ
    }

    // export: every level has UVs in the same atlas.
    const fs::path lods = dir / "spot_lods_uv.glb";
    CliResult x = runCli({"export", mrm.string(), lods.string(), "--lods", "3", "--uv", "param", "--quiet"});
    INFO(x.err);
    REQUIRE(x.exitCode == 0);
    for (int node = 0; node < 3; ++node) checkUvsDoNotOverlap(readUvPrimitive(lods, node));
}

TEST_CASE("uvParamNeedsAGltfOutput") {
    const fs::path dir = scratchDir("uv_atlas");
    CliResult r = runCli({"decode", "whatever.mrm", (dir / "x.obj").string(), "--uv", "param"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("--uv param needs a .glb or .gltf output") != std::string::npos);
    CliResult bad = runCli({"decode", "whatever.mrm", (dir / "x.glb").string(), "--uv", "atlas"});
    CHECK(bad.exitCode == 2);
}

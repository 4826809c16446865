// The software renderer (render/) on scenes whose pictures are known in advance, the coloured
// PLY reading it relies on, and the `render` and `sheet` commands.
#include "convert/MeshIO.h"
#include "convert/MeshWriters.h"
#include "render/Camera.h"
#include "render/Image.h"
#include "render/Rasteriser.h"
#include "render/Renderer.h"
#include "render/Text.h"
#include "support/PngImage.h"
#include "support/RunCli.h"
#include "support/Shapes.h"
#include "support/TestFiles.h"

#include "mesh/Error.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>

using namespace mrmesh;
using namespace mrmesh::render;
using mrmesh::test::runCli;

namespace {

// A square [-1, 1]² in the plane z, normal +z, as two triangles sharing the diagonal.
TriangleMesh square(double z = 0) {
    TriangleMesh m;
    m.positions = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

// Lighting that shows the material unchanged: exact colours.
Lighting unlit() {
    Lighting l;
    l.ambient = 1;
    l.diffuse = 0;
    l.specular = 0;
    return l;
}

// A 100×100 orthographic head-on picture framing the unit sphere at the origin so that one
// unit is 40 pixels: x ∈ [-1, 1] covers pixels 10..89.
RenderOptions headOn() {
    RenderOptions o;
    o.width = o.height = 100;
    o.view = parseView("front");
    o.projection = Projection::Orthographic;
    o.fit = BoundingSphere{{0, 0, 0}, 1};
    o.fill = 0.8;
    return o;
}

Image draw(const TriangleMesh& m, const RenderOptions& o, std::span<const Color> colors = {}) {
    Scene s;
    s.mesh = &m;
    s.faceColors = colors;
    return renderScene(s, o);
}

struct Coverage {
    std::size_t count = 0;
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Coverage coverage(const Image& image, Color background) {
    Coverage c;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y) != background) {
                ++c.count;
                c.x0 = std::min(c.x0, x), c.y0 = std::min(c.y0, y);
                c.x1 = std::max(c.x1, x), c.y1 = std::max(c.y1, y);
            }
    return c;
}

// Centroid of the pixels of one colour.
std::array<double, 2> centroidOf(const Image& image, Color c) {
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y) == c) sx += x + 0.5, sy += y + 0.5, ++n;
    REQUIRE(n > 0);
    return {sx / n, sy / n};
}

using Png = test::PngImage;
Png readPng(const std::vector<std::uint8_t>& bytes) {
    Png p = test::decodePng(bytes);
    REQUIRE(p.width > 0);
    return p;
}
Png readPngFile(const std::filesystem::path& path) {
    return readPng(readFileBytes(path.string()));
}

std::filesystem::path scratch() {
    return mrmesh::test::scratchDir("render");
}

} // namespace

TEST_CASE("renderOrthoSquareHeadOnCoversThePredictedPixels") {
    const RenderOptions o = headOn();
    const Coverage c = coverage(draw(square(), o), o.background);
    CHECK(c.count == 80 * 80);
    CHECK(c.x0 == 10);
    CHECK(c.x1 == 89);
    CHECK(c.y0 == 10);
    CHECK(c.y1 == 89);
}

TEST_CASE("rasterTrianglesSharingAnEdgeCoverEveryPixelOnce") {
    // Pixel centres lie exactly on the square's sides and on its diagonal: the top-left rule
    // decides every one of them.
    auto p = [](double x, double y) { return ScreenPoint{x, y, 0, 1}; };
    const ScreenPoint a = p(10.5, 10.5), b = p(50.5, 10.5), c = p(50.5, 50.5), d = p(10.5, 50.5);
    for (bool flip : {false, true}) {
        std::vector<int> writes(64 * 64, 0);
        auto count = [&](const Fragment& f) { ++writes[std::size_t(f.y) * 64 + std::size_t(f.x)]; };
        if (flip) {
            rasterTriangle({a, c, b}, 64, 64, count);
            rasterTriangle({a, d, c}, 64, 64, count);
        } else {
            rasterTriangle({a, b, c}, 64, 64, count);
            rasterTriangle({c, d, a}, 64, 64, count);
        }
        int total = 0, twice = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const int w = writes[std::size_t(y) * 64 + std::size_t(x)];
                total += w;
                twice += w > 1;
                const bool inside = x >= 10 && x < 50 && y >= 10 && y < 50; // left and top sides only
                CHECK(w == (inside ? 1 : 0));
            }
        CHECK(total == 40 * 40);
        CHECK(twice == 0);
    }

    // A perturbed grid of triangles at arbitrary fractional coordinates: no pixel twice, and
    // no hole anywhere inside.
    const int n = 9;
    std::vector<ScreenPoint> v;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool border = i == 0 || j == 0 || i == n || j == n;
            const double jx = border ? 0 : 2.3 * std::sin(7.1 * i + 3.3 * j);
            const double jy = border ? 0 : 2.1 * std::cos(5.7 * i - 2.9 * j);
            v.push_back(p(5.13 + 10 * i + jx, 4.77 + 10 * j + jy));
        }
    std::vector<int> writes(100 * 100, 0);
    auto count = [&](const Fragment& f) { ++writes[std::size_t(f.y) * 100 + std::size_t(f.x)]; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const ScreenPoint &q00 = v[std::size_t(j * (n + 1) + i)],
                              &q10 = v[std::size_t(j * (n + 1) + i + 1)];
            const ScreenPoint &q01 = v[std::size_t((j + 1) * (n + 1) + i)],
                              &q11 = v[std::size_t((j + 1) * (n + 1) + i + 1)];
            rasterTriangle({q00, q10, q11}, 100, 100, count);
            rasterTriangle({q11, q01, q00}, 100, 100, count);
        }
    int holes = 0, doubles = 0;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            const int w = writes[std::size_t(y) * 100 + std::size_t(x)];
            doubles += w > 1;
            const double cx = x + 0.5, cy = y + 0.5;
            if (cx > 5.13 && cx < 95.13 && cy > 4.77 && cy < 94.77) holes += w == 0;
        }
    CHECK(doubles == 0);
    CHECK(holes == 0);
}

TEST_CASE("renderNearerTriangleOccludesFartherInEitherOrder") {
    const TriangleMesh far = square(0), nearer = test::translated(square(0.5), {0.2, 0, 0});
    const Color red{255, 0, 0}, green{0, 255, 0};
    for (Projection projection : {Projection::Orthographic, Projection::Perspective})
        for (bool nearFirst : {false, true}) {
            TriangleMesh both = nearFirst ? test::merged(nearer, far) : test::merged(far, nearer);
            std::vector<Color> colors = nearFirst ? std::vector<Color>{green, green, red, red}
                                                  : std::vector<Color>{red, red, green, green};
            RenderOptions o = headOn();
            o.projection = projection;
            o.lighting = unlit();
            o.fit = BoundingSphere{{0, 0, 0.25}, 1.5};
            const Image image = draw(both, o, colors);
            CHECK(image.at(50, 50) == green);
            CHECK(image.at(52, 30) == green);
            // Left of the nearer square only the farther one shows.
            const std::array<double, 2> r = centroidOf(image, red);
            CHECK(r[0] < 50);
        }
}

TEST_CASE("renderFlatShadingGivesThePredictedGrey") {
    // The face normal is +z; the light comes from 60° off it, so n·l = cos 60° = 1/2.
    RenderOptions o = headOn();
    o.shading = ShadingMode::Flat;
    o.lighting.ambient = 0.2;
    o.lighting.diffuse = 0.8;
    o.lighting.specular = 0;
    o.material = {200, 200, 200};
    const double angle = 60 * std::numbers::pi / 180;
    o.lightDirection = Vec3{std::sin(angle), 0, std::cos(angle)};
    const std::uint8_t expected = std::uint8_t(std::lround(200 * (0.2 + 0.8 * 0.5))); // 120
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Phong}) {
        o.shading = mode;
        const Image image = draw(square(), o);
        for (auto [x, y] : {std::pair{50, 50}, std::pair{12, 80}, std::pair{88, 15}})
            CHECK(image.at(x, y) == Color{expected, expected, expected});
    }
    // Light from 120° is behind the face as the camera sees it (normals are turned toward the
    // viewer): only the ambient term remains, 200 · 0.2.
    o.lightDirection = Vec3{std::sin(2 * angle), 0, std::cos(2 * angle)};
    o.shading = ShadingMode::Flat;
    CHECK(draw(square(), o).at(50, 50) == Color{40, 40, 40});
}

TEST_CASE("renderPerFaceColoursComeOutExactly") {
    RenderOptions o = headOn();
    o.lighting = unlit();
    const std::vector<Color> colors{{250, 10, 20}, {5, 60, 240}};
    const Image image = draw(square(), o, colors);
    std::map<Color, int> seen;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) ++seen[image.at(x, y)];
    CHECK(seen.size() == 3);
    CHECK(seen[colors[0]] + seen[colors[1]] == 6400);
    CHECK(seen[colors[0]] > 3000);
    CHECK(seen[colors[1]] > 3000);
    CHECK(seen[o.background] == 100 * 100 - 6400);
    // Triangle 0 (corners -1,-1; 1,-1; 1,1) is below the diagonal in the world: lower right in the picture.
    CHECK(image.at(80, 80) == colors[0]);
    CHECK(image.at(20, 20) == colors[1]);
}

TEST_CASE("renderNamedViewsPutTheAxisMarkersOnTheExpectedSide") {
    // A grey cube at the origin with a red cube on +x, a green one on +y and a blue one on +z
    // (and grey ones on -x, -y, -z).
    auto box = [](Vec3 c, double h) {
        TriangleMesh m = test::cube();
        for (Vec3& p : m.positions) p = c + (p - Vec3{0.5, 0.5, 0.5}) * (2 * h);
        return m;
    };
    const Color red{255, 0, 0}, green{0, 255, 0}, blue{0, 0, 255}, grey{128, 128, 128};
    TriangleMesh scene = box({0, 0, 0}, 0.3);
    std::vector<Color> colors(12, grey);
    for (auto [center, color] :
         {std::pair{Vec3{1, 0, 0}, red}, std::pair{Vec3{0, 1, 0}, green}, std::pair{Vec3{0, 0, 1}, blue}}) {
        scene = test::merged(scene, box(center, 0.15));
        colors.insert(colors.end(), 12, color);
        // A grey twin on the negative axis keeps the bounding box centred at the origin.
        scene = test::merged(scene, box(-center, 0.15));
        colors.insert(colors.end(), 12, grey);
    }
    struct Expect {
        const char* view;
        Color horizontal;
        int right; // +1: right of the centre, -1: left
        Color vertical;
        int down; // +1: below the centre, -1: above
    };
    const Expect cases[] = {
        {"front", red, +1, green, -1}, {"back", red, -1, green, -1},  {"right", blue, -1, green, -1},
        {"left", blue, +1, green, -1}, {"top", red, +1, blue, +1},    {"bottom", red, +1, blue, -1},
        {"iso", red, +1, green, -1},   {"90,0", blue, -1, green, -1}, {"iso", blue, -1, green, -1},
        {"180,30", red, -1, blue, -1},
    };
    for (Projection projection : {Projection::Orthographic, Projection::Perspective})
        for (const Expect& e : cases) {
            const std::string view = e.view;
            CAPTURE(view);
            CAPTURE(int(projection));
            RenderOptions o;
            o.width = 160, o.height = 120;
            o.view = parseView(e.view);
            o.projection = projection;
            o.lighting = unlit();
            const Image image = draw(scene, o, colors);
            const std::array<double, 2> h = centroidOf(image, e.horizontal),
                                        v = centroidOf(image, e.vertical);
            CHECK((h[0] - 80) * e.right > 10);
            CHECK((v[1] - 60) * e.down > 10);
        }
}

TEST_CASE("renderPngReadsBackAsTheSamePixels") {
    RenderOptions o;
    o.width = 123, o.height = 77;
    const TriangleMesh torus = test::torus(24, 12);
    const Image image = draw(torus, o);
    const Png back = readPng(encodePng(image));
    REQUIRE(back.width == 123);
    REQUIRE(back.height == 77);
    CHECK(back.rgb == image.pixels);
}

TEST_CASE("renderViewSizeAndShadingParsing") {
    CHECK(parseView("front").azimuth == 0);
    CHECK(parseView("right").azimuth == 90);
    CHECK(parseView("top").elevation == 90);
    const View v = parseView("-30.5, 12");
    CHECK(v.azimuth == -30.5);
    CHECK(v.elevation == 12);
    for (const char* bad : {"", "sideways", "10", "10,", ",10", "10,91", "nan,0", "1,2,3"})
        CHECK_THROWS_AS(parseView(bad), Error);
    CHECK(parseImageSize("800x600") == std::array<int, 2>{800, 600});
    CHECK(parseImageSize("800\u00d7600") == std::array<int, 2>{800, 600});
    CHECK(parseImageSize("1X1") == std::array<int, 2>{1, 1});
    for (const char* bad : {"", "800", "0x600", "800x0", "-1x5", "16385x10", "10x16385", "16384x16384",
                            "800x600x2", "x600", "800x", "1e3x10", " 800x600", "99999999999x1"})
        CHECK_THROWS_AS(parseImageSize(bad), Error);
    CHECK(parseProjection("ortho") == Projection::Orthographic);
    CHECK_THROWS_AS(parseProjection("fisheye"), Error);
    CHECK(parseShading("flat") == ShadingMode::Flat);
    CHECK_THROWS_AS(parseShading("gouraud"), Error);
}

TEST_CASE("renderTextDrawsInk") {
    Image image(200, 40, {255, 255, 255});
    const int w = drawText(image, 4, 4, "(a) input \u03b5\u2081", 20, {0, 0, 0});
    CHECK(w > 40);
    CHECK(w == textWidth("(a) input \u03b5\u2081", 20));
    const Coverage c = coverage(image, {255, 255, 255});
    CHECK(c.count > 50);
    CHECK(c.x0 >= 4);
    CHECK(c.y0 >= 4);
    CHECK(c.y1 < 4 + 24);

    // Without the font file: stb_easy_font's strokes, as tall as asked.
    Image builtin(200, 40, {255, 255, 255});
    CHECK(drawBuiltinText(builtin, 4, 4, "(a) input eps1", 20, {0, 0, 0}) > 40);
    const Coverage b = coverage(builtin, {255, 255, 255});
    CHECK(b.count > 50);
    CHECK(b.x0 >= 4);
    CHECK(b.y0 >= 4);
    CHECK(b.y1 < 4 + 24);
}

TEST_CASE("renderCliWritesAPictureOfTheRequestedSize") {
    const auto out = scratch() / "cat.png";
    test::CliResult r = runCli({"render", test::sample("cat_head.obj"), out.string(), "--size", "320x240"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    Png png = readPngFile(out);
    CHECK(png.width == 320);
    CHECK(png.height == 240);
    const Color background = RenderOptions{}.background;
    int ink = 0;
    for (int y = 0; y < png.height; ++y)
        for (int x = 0; x < png.width; ++x) ink += png.at(x, y) != background;
    CHECK(ink > 320 * 240 / 20);
    CHECK(png.at(0, 0) == background);

    // The Unicode ×, another view, flat shading, orthographic, wireframe.
    r = runCli({"render", test::sample("cat_head.obj"), out.string(), "--size", "64\u00d748", "--view", "top",
                "--shading", "flat", "--projection", "ortho", "--wireframe", "--quiet"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    png = readPngFile(out);
    CHECK(png.width == 64);
    CHECK(png.height == 48);
}

TEST_CASE("renderCliDrawsMrmFilesAndColouredDebugStages") {
    const auto dir = scratch();
    const std::string mrm = (dir / "cat.mrm").string();
    test::CliResult r =
        runCli({"encode", test::sample("cat_head.obj"), mrm, "--eps1", "1%", "--eps2", "0.5%", "--quiet"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    const Color background = RenderOptions{}.background;
    auto inkOf = [&](const std::filesystem::path& p) {
        const Png png = readPngFile(p);
        int ink = 0;
        for (int y = 0; y < png.height; ++y)
            for (int x = 0; x < png.width; ++x) ink += png.at(x, y) != background;
        return ink;
    };
    for (std::vector<std::string> extra :
         {std::vector<std::string>{}, {"--tolerance", "5%"}, {"--level", "1"}, {"--faces", "100"}}) {
        std::vector<std::string> args{"render", mrm, (dir / "mrm.png").string(), "--size", "200x150"};
        args.insert(args.end(), extra.begin(), extra.end());
        r = runCli(args);
        REQUIRE_MESSAGE(r.exitCode == 0, r.err);
        CHECK(inkOf(dir / "mrm.png") > 1000);
    }
    // A request the file cannot meet is a mesh error.
    r = runCli({"render", mrm, (dir / "mrm.png").string(), "--level", "40"});
    CHECK(r.exitCode == 1);

    r = runCli({"remesh", test::sample("cat_head.obj"), (dir / "remesh.obj").string(), "--eps1", "1%",
                "--debug-dir", (dir / "stages").string(), "--quiet"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    r = runCli({"render", (dir / "stages" / "1c_initial_paths.ply").string(), (dir / "tiles.png").string(),
                "--size", "300x300", "--quiet"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    const Png png = readPngFile(dir / "tiles.png");
    std::set<Color> colors;
    int dark = 0;
    for (int y = 0; y < png.height; ++y)
        for (int x = 0; x < png.width; ++x) {
            const Color c = png.at(x, y);
            colors.insert({std::uint8_t(c[0] / 32), std::uint8_t(c[1] / 32), std::uint8_t(c[2] / 32)});
            dark += c[0] < 40 && c[1] < 40 && c[2] < 40; // the paths
        }
    CHECK(colors.size() > 10); // tiles in several hues, not one grey
    CHECK(dark > 100);
}

TEST_CASE("renderCliRefusesBadArgumentsWithExitCode2") {
    const auto dir = scratch();
    const std::string in = test::sample("cat_head.obj"), out = (dir / "bad.png").string();
    struct Case {
        std::vector<std::string> args;
        const char* message;
    };
    const Case cases[] = {
        {{"render", in, out, "--size", "0x10"}, "--size"},
        {{"render", in, out, "--size", "100000x100000"}, "--size"},
        {{"render", in, out, "--size", "wide"}, "--size"},
        {{"render", in, out, "--view", "sideways"}, "--view"},
        {{"render", in, out, "--view", "0,100"}, "--view"},
        {{"render", in, out, "--projection", "fisheye"}, "--projection"},
        {{"render", in, out, "--shading", "toon"}, "--shading"},
        {{"render", (dir / "missing.obj").string(), out}, "missing.obj"},
        {{"render", in, (dir / "bad.jpg").string()}, ".png"},
        {{"render", in, out, "--tolerance", "1%"}, ".mrm"},
        {{"render", in, (dir / "no" / "such" / "dir.png").string()}, "dir.png"},
        {{"sheet", in, out, "--lods", "1%,2%"}, "--lods"},
        {{"sheet", in, out, "--size", "20000x10"}, "--size"},
        {{"sheet", in, (dir / "sheet.gif").string()}, ".png"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.args);
        const test::CliResult r = runCli(c.args);
        CHECK(r.exitCode == 2);
        CHECK(r.err.find(c.message) != std::string::npos);
    }
}

TEST_CASE("sheetCliWritesNineNonEmptyPanels") {
    const auto out = scratch() / "sheet.png";
    const test::CliResult r = runCli({"sheet", test::sample("cat_head.obj"), out.string(), "--eps1", "1%",
                                      "--eps2", "0.5%", "--size", "240x200", "--view", "front"});
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    const Png png = readPngFile(out);
    REQUIRE(png.width == 720);
    REQUIRE(png.height == 600);
    const Color background = RenderOptions{}.background;
    const int band = 200 / 8;
    for (int panel = 0; panel < 9; ++panel) {
        CAPTURE(panel);
        const int x0 = (panel % 3) * 240, y0 = (panel / 3) * 200;
        int ink = 0, caption = 0;
        for (int y = y0 + band; y < y0 + 200; ++y)
            for (int x = x0 + 1; x < x0 + 240; ++x) ink += png.at(x, y) != background;
        for (int y = y0 + 1; y < y0 + band; ++y)
            for (int x = x0 + 1; x < x0 + 240; ++x) caption += png.at(x, y) != Color{255, 255, 255};
        CHECK(ink > 1500);
        CHECK(caption > 50);
    }
}

TEST_CASE("renderCliRefusesNonFiniteCoordinatesWithExitCode1") {
    const auto dir = scratch();
    const auto in = dir / "nan.obj";
    {
        std::ofstream f(in);
        f << "v nan 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 2 4 3\nf 1 2 3\n";
    }
    const test::CliResult r = runCli({"render", in.string(), (dir / "nan.png").string()});
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("non-finite") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "nan.png"));
}

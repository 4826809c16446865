// Real glTF clients read what mrmesh writes (issue 5): the Khronos glTF-Validator reports no error
// on any export, and three.js's GLTFLoader (DRACOLoader for --draco) in headless Chromium renders
// every level of each file with the silhouette that a rasteriser written here computes from the
// same level decoded to OBJ. The node scripts live in tests/js (README there); the tests skip
// when node, tests/js/node_modules (scripts/setup.sh runs `npm ci`) or chromium is missing.
#include "support/RunCli.h"
#include "support/SharedMeshes.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace mrmesh::test;

namespace {

// Every output that the clients check: adding a case is one line. args are the CLI's, with
// {mrm} (data/spot.obj encoded at 0.5% + 0.5%), {obj} (data/spot.obj) and {out} (this file)
// substituted. levels, finest first as the file's levels are (node 0, then its MSFT_lod ids),
// gives for each level the decode options that give the same geometry for the reference, or
// {"{input}"} when the reference is data/spot.obj itself. With --draco the reference is decoded
// to .drc (the same quantization) and converted to OBJ. Options that leave the geometry alone
// need none for the reference (--uv param).
struct ClientCase {
    std::string file;
    std::vector<std::string> args;
    std::vector<std::vector<std::string>> levels;
};

const std::vector<ClientCase> kCases = {
    {"plain.glb", {"decode", "{mrm}", "{out}"}, {{}}},
    {"plain.gltf", {"decode", "{mrm}", "{out}"}, {{}}},
    {"draco.glb", {"decode", "{mrm}", "{out}", "--draco"}, {{"--draco"}}},
    {"draco.gltf", {"decode", "{mrm}", "{out}", "--draco"}, {{"--draco"}}},
    {"lod.glb",
     {"export", "{mrm}", "{out}", "--lods", "6%,2.5%,1%"},
     {{"--tolerance", "1%"}, {"--tolerance", "2.5%"}, {"--tolerance", "6%"}}},
    {"lod.gltf",
     {"export", "{mrm}", "{out}", "--lods", "6%,2.5%,1%"},
     {{"--tolerance", "1%"}, {"--tolerance", "2.5%"}, {"--tolerance", "6%"}}},
    {"lod_draco.glb",
     {"export", "{mrm}", "{out}", "--lods", "6%,2.5%,1%", "--draco"},
     {{"--tolerance", "1%", "--draco"},
      {"--tolerance", "2.5%", "--draco"},
      {"--tolerance", "6%", "--draco"}}},
    {"lod_draco.gltf",
     {"export", "{mrm}", "{out}", "--lods", "6%,2.5%,1%", "--draco"},
     {{"--tolerance", "1%", "--draco"},
      {"--tolerance", "2.5%", "--draco"},
      {"--tolerance", "6%", "--draco"}}},
    {"convert.glb", {"convert", "{obj}", "{out}"}, {{"{input}"}}},
    {"uv.glb", {"decode", "{mrm}", "{out}", "--uv", "param"}, {{}}},
    {"uv_draco.gltf", {"decode", "{mrm}", "{out}", "--uv", "param", "--draco"}, {{"--draco"}}},
    {"lod_uv.glb",
     {"export", "{mrm}", "{out}", "--lods", "6%,2.5%,1%", "--uv", "param"},
     {{"--tolerance", "1%"}, {"--tolerance", "2.5%"}, {"--tolerance", "6%"}}},
    {"lod_uv_draco.glb",
     {"export", "{mrm}", "{out}", "--lods", "6%,2.5%,1%", "--uv", "param", "--draco"},
     {{"--tolerance", "1%", "--draco"},
      {"--tolerance", "2.5%", "--draco"},
      {"--tolerance", "6%", "--draco"}}},
};

// Validator issues below error level that are expected, each with why it is no fault of mrmesh.
// Warnings: none are expected, and any warning fails the test until it is listed here with a
// justification. Infos (severity 2) are allowed only as explainedInfo() says, object by object.
const std::set<std::string> kAllowedWarnings = {};

// The JSON of a .gltf, or of a .glb's first chunk.
json gltfJson(const fs::path& p) {
    if (p.extension() != ".glb") return readJsonFile(p);
    std::ifstream f(p, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    REQUIRE(bytes.size() >= 20);
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    REQUIRE(bytes.size() >= 20 + std::size_t(length));
    return json::parse(bytes.substr(20, length));
}

// Whether an info of the validator is one that mrmesh's output is expected to give.
bool explainedInfo(const json& issue, const json& gltf) {
    std::string code = issue["code"].get<std::string>(), pointer = issue["pointer"].get<std::string>();
    std::string message = issue["message"].get<std::string>();
    if (code == "UNSUPPORTED_EXTENSION") {
        // The validator knows neither KHR_draco_mesh_compression nor MSFT_lod, so it says it
        // cannot check them (three.js decodes both in the render test below).
        return message.find("'KHR_draco_mesh_compression'") != std::string::npos ||
               message.find("'MSFT_lod'") != std::string::npos;
    }
    if (code != "UNUSED_OBJECT") return false;
    // The coarser MSFT_lod nodes are reached only through node 0's MSFT_lod ids.
    for (const json& id : gltf["nodes"][0]
                              .value("extensions", json::object())
                              .value("MSFT_lod", json::object())
                              .value("ids", json::array()))
        if (pointer == "/nodes/" + std::to_string(id.get<int>())) return true;
    // A Draco primitive's compressed bufferView is reached only through its extension.
    for (const json& mesh : gltf.value("meshes", json::array()))
        for (const json& prim : mesh["primitives"]) {
            const json ext = prim.value("extensions", json::object());
            if (ext.contains("KHR_draco_mesh_compression") &&
                pointer == "/bufferViews/" +
                               std::to_string(ext["KHR_draco_mesh_compression"]["bufferView"].get<int>()))
                return true;
        }
    // --uv param writes TEXCOORD_0 for a texture that the user bakes onto the atlas; mrmesh
    // writes no material that samples it.
    const std::string uv = "/attributes/TEXCOORD_0";
    return pointer.size() > uv.size() && pointer.compare(pointer.size() - uv.size(), uv.size(), uv) == 0;
}

std::string nodePath() {
    return MRMESH_NODE_PATH;
}
std::string chromiumPath() {
    return MRMESH_CHROMIUM_PATH;
}
fs::path jsDir() {
    return MRMESH_JS_DIR;
}

// Prints MRMESH_SKIPPED (ctest reports a skip) and returns false when a client is missing.
bool requireNodeModules(bool needChromium) {
    if (nodePath().empty() || !fs::exists(nodePath())) {
        MESSAGE("MRMESH_SKIPPED: node was not found when CMake configured the tests (scripts/setup.sh)");
        return false;
    }
    for (const char* m : {"gltf-validator", "three", "playwright-core"}) {
        if (!fs::exists(jsDir() / "node_modules" / m / "package.json")) {
            MESSAGE("MRMESH_SKIPPED: " << (jsDir() / "node_modules" / m).string()
                                       << " is missing; run `npm ci` in tests/js (scripts/setup.sh does)");
            return false;
        }
    }
    if (needChromium && (chromiumPath().empty() || !fs::exists(chromiumPath()))) {
        MESSAGE("MRMESH_SKIPPED: chromium was not found when CMake configured the tests (scripts/setup.sh)");
        return false;
    }
    return true;
}

// Runs `node SCRIPT ARGS...` and returns its JSON output; fails the test when it exits non-zero.
json runNode(const std::string& script, const std::vector<std::string>& args, const fs::path& dir) {
    std::string cmd = shellQuote(nodePath()) + " " + shellQuote((jsDir() / script).string());
    for (const std::string& a : args) cmd += " " + shellQuote(a);
    fs::path out = dir / (script + ".json"), err = dir / (script + ".err");
    cmd += " > " + shellQuote(out.string()) + " 2> " + shellQuote(err.string());
    int rc = std::system(cmd.c_str());
    INFO("command: " << cmd);
    INFO("stderr: " << readText(err));
    REQUIRE(rc == 0);
    return readJsonFile(out);
}

std::string substitute(const std::string& a, const fs::path& mrm, const fs::path& out) {
    if (a == "{mrm}") return mrm.string();
    if (a == "{obj}") return (sourceDir() / "data" / "spot.obj").string();
    if (a == "{out}") return out.string();
    return a;
}

// Encodes data/spot.obj and writes every case's output into dir (once per test process).
const fs::path& outputs() {
    static const fs::path dir = [] {
        fs::path d = scratchDir("js_clients");
        fs::path mrm = d / "spot.mrm";
        CliResult r = runCli({"-q", "encode", (sourceDir() / "data" / "spot.obj").string(), mrm.string(),
                              "--eps1", "0.5%", "--eps2", "0.5%"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        for (const ClientCase& c : kCases) {
            std::vector<std::string> args;
            for (const std::string& a : c.args) args.push_back(substitute(a, mrm, d / c.file));
            CliResult w = runCli(args);
            INFO(c.file << ": " << w.err);
            REQUIRE(w.exitCode == 0);
        }
        return d;
    }();
    return dir;
}

struct Mesh {
    std::vector<std::array<double, 3>> v;
    std::vector<std::array<int, 3>> f;
};

// A minimal OBJ reader for the reference: `v x y z` and `f a[/..] b[/..] c[/..] ...` (fans).
Mesh readObj(const fs::path& p) {
    Mesh m;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        if (tag == "v") {
            std::array<double, 3> x{};
            ls >> x[0] >> x[1] >> x[2];
            m.v.push_back(x);
        } else if (tag == "f") {
            std::vector<int> idx;
            std::string t;
            while (ls >> t) {
                int i = std::stoi(t.substr(0, t.find('/')));
                idx.push_back(i < 0 ? int(m.v.size()) + i : i - 1);
            }
            for (std::size_t k = 2; k < idx.size(); ++k) m.f.push_back({idx[0], idx[k - 1], idx[k]});
        }
    }
    return m;
}

// The geometry of one level, decoded by the CLI independently of the glTF writer and reader.
Mesh referenceMesh(const std::vector<std::string>& options, const fs::path& dir, const std::string& tag) {
    if (options.size() == 1 && options[0] == "{input}") return readObj(sourceDir() / "data" / "spot.obj");
    bool draco = std::find(options.begin(), options.end(), "--draco") != options.end();
    fs::path obj = dir / (tag + ".obj");
    fs::path decoded = draco ? dir / (tag + ".drc") : obj;
    std::vector<std::string> args = {"-q", "decode", (dir / "spot.mrm").string(), decoded.string()};
    args.insert(args.end(), options.begin(), options.end());
    CliResult r = runCli(args);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    if (draco) {
        CliResult c = runCli({"-q", "convert", decoded.string(), obj.string()});
        INFO(c.err);
        REQUIRE(c.exitCode == 0);
    }
    return readObj(obj);
}

// The orthographic view of render.mjs: camera at the origin looking down -z, x in [left, right]
// and y in [bottom, top] onto a width x height image, z in [-far, -near] visible.
struct View {
    double left, right, bottom, top, near, far;
    int width, height;
};

// Samples per pixel for the band: the centre, then 8 points at distance delta around it.
constexpr int kSamples = 9;

// Coverage of the pixel centres (and of the band's offset samples) by the projected triangles,
// exactly: a point counts when it lies inside or on the edge of any non-degenerate triangle.
struct Raster {
    std::vector<std::array<bool, kSamples>> covered; // per pixel, row-major from the top
    long centre = 0;                                 // pixels whose centre is covered: the reference count
    long any = 0;              // pixels with some sample covered: an upper bound of the band
    long all = 0;              // pixels with every sample covered: a lower bound of the band
    std::array<int, 4> bbox{}; // min x, min y, max x, max y of the pixels whose centre is covered
};

Raster rasterise(const Mesh& m, const View& view, double delta) {
    std::array<std::array<double, 2>, kSamples> offsets{};
    for (int k = 1; k < kSamples; ++k) {
        double a = (k - 1) * M_PI / 4;
        offsets[k] = {delta * std::cos(a), delta * std::sin(a)};
    }
    Raster r;
    r.covered.assign(std::size_t(view.width) * view.height, {});
    double sx = view.width / (view.right - view.left), sy = view.height / (view.top - view.bottom);
    bool inDepth = std::all_of(m.v.begin(), m.v.end(),
                               [&](const auto& v) { return -v[2] >= view.near && -v[2] <= view.far; });
    REQUIRE(inDepth); // every vertex is between the near and far planes
    for (const auto& t : m.f) {
        std::array<std::array<double, 2>, 3> p{};
        for (int i = 0; i < 3; ++i) {
            const auto& v = m.v[std::size_t(t[i])];
            p[i] = {(v[0] - view.left) * sx, (view.top - v[1]) * sy}; // image coordinates, y down
        }
        double area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
        if (area == 0) continue; // a GPU draws nothing for a degenerate triangle either
        double s = area > 0 ? 1 : -1;
        double x0 = std::min({p[0][0], p[1][0], p[2][0]}) - delta - 1,
               x1 = std::max({p[0][0], p[1][0], p[2][0]}) + delta + 1;
        double y0 = std::min({p[0][1], p[1][1], p[2][1]}) - delta - 1,
               y1 = std::max({p[0][1], p[1][1], p[2][1]}) + delta + 1;
        int i0 = std::max(0, int(std::floor(x0))), i1 = std::min(view.width - 1, int(std::ceil(x1)));
        int j0 = std::max(0, int(std::floor(y0))), j1 = std::min(view.height - 1, int(std::ceil(y1)));
        for (int j = j0; j <= j1; ++j) {
            for (int i = i0; i <= i1; ++i) {
                auto& cell = r.covered[std::size_t(j) * view.width + i];
                for (int k = 0; k < kSamples; ++k) {
                    if (cell[k]) continue;
                    double qx = i + 0.5 + offsets[k][0], qy = j + 0.5 + offsets[k][1];
                    bool in = true;
                    for (int e = 0; e < 3 && in; ++e) {
                        const auto& a = p[e];
                        const auto& b = p[(e + 1) % 3];
                        in = s * ((b[0] - a[0]) * (qy - a[1]) - (b[1] - a[1]) * (qx - a[0])) >= 0;
                    }
                    cell[k] = in;
                }
            }
        }
    }
    r.bbox = {view.width, view.height, -1, -1};
    for (std::size_t c = 0; c < r.covered.size(); ++c) {
        const auto& cell = r.covered[c];
        int n = int(std::count(cell.begin(), cell.end(), true));
        if (cell[0]) {
            int x = int(c % std::size_t(view.width)), y = int(c / std::size_t(view.width));
            r.bbox = {std::min(r.bbox[0], x), std::min(r.bbox[1], y), std::max(r.bbox[2], x),
                      std::max(r.bbox[3], y)};
        }
        r.centre += cell[0];
        r.any += n > 0;
        r.all += n == kSamples;
    }
    return r;
}

struct LevelInfo {
    std::string file;
    int node = 0;
    long pixels = 0;
    Raster ref;
};

} // namespace

TEST_CASE("gltfValidatorReportsNoErrorOnEveryGltfAndGlbThatMrmeshWrites" * doctest::test_suite("js")) {
    if (!requireNodeModules(false)) return;
    const fs::path& dir = outputs();
    std::vector<std::string> files;
    for (const ClientCase& c : kCases) files.push_back((dir / c.file).string());
    json report = runNode("validate.mjs", files, dir);
    MESSAGE("glTF-Validator " << report["validator"].get<std::string>());
    REQUIRE(report["files"].size() == kCases.size());
    for (const json& f : report["files"]) {
        INFO(f["file"].get<std::string>() << ": " << f["issues"].dump());
        json gltf = gltfJson(f["file"].get<std::string>());
        CHECK(f["errors"].get<int>() == 0);
        CHECK(f["hints"].get<int>() == 0);
        for (const json& issue : f["issues"]) {
            std::string code = issue["code"].get<std::string>();
            int severity = issue["severity"].get<int>();
            INFO(code << " at " << issue["pointer"].get<std::string>() << ": " << issue["message"]);
            if (severity == 1) CHECK(kAllowedWarnings.count(code) == 1);
            if (severity == 2) CHECK(explainedInfo(issue, gltf));
        }
    }
}

TEST_CASE("threeJsRendersEveryLevelOfEveryExportWithTheSilhouetteOfTheDecodedMesh" *
          doctest::test_suite("js")) {
    if (!requireNodeModules(true)) return;
    const fs::path& dir = outputs();

    // One view for every render: a square box around data/spot.obj's x-y extent with a margin,
    // and z wide open (every level lies within its error bound, far less than the diagonal).
    Mesh input = readObj(sourceDir() / "data" / "spot.obj");
    REQUIRE(!input.v.empty());
    std::array<double, 3> lo = input.v[0], hi = input.v[0];
    for (const auto& v : input.v)
        for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], v[i]), hi[i] = std::max(hi[i], v[i]);
    double cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2;
    double half = 0.55 * std::max(hi[0] - lo[0], hi[1] - lo[1]);
    double diag = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    View view{cx - half, cx + half, cy - half, cy + half, -hi[2] - diag, -lo[2] + diag, 512, 512};

    std::vector<std::string> args = {"--box", "", "--size", "512,512", "--chromium", chromiumPath()};
    std::ostringstream box;
    box.precision(17);
    box << view.left << ',' << view.right << ',' << view.bottom << ',' << view.top << ',' << view.near << ','
        << view.far;
    args[1] = box.str();
    for (const ClientCase& c : kCases) args.push_back((dir / c.file).string());
    json report = runNode("render.mjs", args, dir);
    MESSAGE("three.js r" << report["three"].get<std::string>() << " in Chromium "
                         << report["chromium"].get<std::string>() << ", WebGL "
                         << report["webgl"].get<std::string>());
    INFO("page log: " << report.value("log", json::array()).dump());
    CHECK_FALSE(report.contains("log")); // no error printed by the page
    REQUIRE(report["files"].size() == kCases.size());

    // The band. With antialiasing off a GPU covers a pixel when its centre is inside a triangle,
    // as the rasteriser above does; the two can disagree only at pixels whose centre lies within
    // the GPU's errors of the silhouette: vertex snapping to its subpixel grid (SUBPIXEL_BITS, 4
    // for SwiftShader: 1/16 pixel, so at most 1/32 pixel per coordinate, under 0.045 pixel of
    // edge), its float32 transform of float32 positions (~1e-4 pixel here) and fill-rule ties.
    // delta = 1/8 pixel is nearly three times that. The count must lie between the pixels whose 9
    // samples (the centre and 8 points at delta around it) are all covered and those with any
    // covered: a band about 2 * delta * perimeter wide (~0.25% of the model here), computed from
    // the geometry of each level. The box of the model's pixels must match within a pixel, which a
    // count alone would not check (a model drawn shifted has the same count).
    REQUIRE(report["subpixelBits"].get<int>() >= 4);
    const double delta = 0.125;
    std::map<std::string, std::vector<LevelInfo>> levels;
    for (std::size_t f = 0; f < kCases.size(); ++f) {
        const ClientCase& c = kCases[f];
        const json& file = report["files"][f];
        INFO(c.file);
        REQUIRE(file["levels"].size() == c.levels.size());
        for (std::size_t k = 0; k < c.levels.size(); ++k) {
            const json& l = file["levels"][k];
            INFO("level " << k << " (node " << l["node"] << "): " << l.dump());
            Mesh ref = referenceMesh(c.levels[k], dir, c.file + "-ref" + std::to_string(k));
            CHECK(l["triangles"].get<std::size_t>() == ref.f.size()); // three loaded that level
            CHECK(l["sceneNodes"].get<int>() == 1);                   // only node 0 in the scene
            REQUIRE(l["width"].get<int>() == view.width);
            REQUIRE(l["height"].get<int>() == view.height);
            LevelInfo info{c.file, l["node"].get<int>(), l["pixels"].get<long>(),
                           rasterise(ref, view, delta)};
            MESSAGE(c.file << " level " << k << ": " << info.pixels << " pixels; reference "
                           << info.ref.centre << " in [" << info.ref.all << ", " << info.ref.any << "]");
            CHECK(info.ref.centre > 0);
            CHECK(info.pixels > view.width * view.height / 20); // the model, not an empty image
            CHECK(info.pixels >= info.ref.all);
            CHECK(info.pixels <= info.ref.any);
            REQUIRE(l["bbox"].size() == 4);
            for (int i = 0; i < 4; ++i) CHECK(std::abs(l["bbox"][i].get<int>() - info.ref.bbox[i]) <= 1);
            levels[c.file].push_back(info);
        }
    }
    // Coarsest and finest levels of an MSFT_lod file: the same silhouette within the band
    // +-(perimeter in pixels), i.e. the silhouette moves by less than a pixel on average. The
    // finest level's perimeter is its band's width over 2 * delta. (Their error bounds allow
    // far more, tens of pixels here, so this checks that mrmesh's levels keep the shape.)
    for (const auto& [file, ls] : levels) {
        if (ls.size() < 2) continue;
        const LevelInfo &fine = ls.front(), &coarse = ls.back();
        double perimeter = double(fine.ref.any - fine.ref.all) / (2 * delta);
        INFO(file << ": finest " << fine.pixels << ", coarsest " << coarse.pixels << " pixels; perimeter "
                  << perimeter);
        CHECK(double(std::labs(coarse.pixels - fine.pixels)) <= perimeter);
    }
}

// Every Draco bitstream mrmesh writes decodes with Debian's draco_decoder, the reference
// client, and gives back the mesh mrmesh meant within the quantization it reported: .drc from
// `convert` and `decode` (float positions, exact), `decode --draco` (quantized), and the
// KHR_draco_mesh_compression primitives of `decode --draco` and `export --draco` glTFs.
#include "GltfTestSupport.h"
#include "convert/MeshIO.h"
#include "support/DracoTool.h"
#include "support/RunCli.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

using namespace mrmesh;
using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

// draco_decoder's output (binary float PLY) against the mesh mrmesh wrote without Draco:
// the same number of triangles, and every decoded vertex within `tolerance` of an expected
// one, and the reverse (Draco may reorder and de-duplicate points, never move them further).
void checkDecodesTo(const fs::path& drc, const TriangleMesh& expected, double tolerance) {
    const fs::path ply = fs::path(drc).replace_extension(".draco_decoder.ply");
    REQUIRE(runDracoDecoder(drc, ply) == 0);
    const TriangleMesh got = readMeshFile(ply.string()).mesh;
    CHECK(got.triangles.size() == expected.triangles.size());
    auto farthestNearest = [](const TriangleMesh& from, const TriangleMesh& to) {
        double worst = 0;
        for (const Vec3& p : from.positions) {
            double best = INFINITY;
            for (const Vec3& q : to.positions) best = std::min(best, norm(p - q));
            worst = std::max(worst, best);
        }
        return worst;
    };
    // Expected positions are doubles; Draco stores floats.
    const double slack = 1e-6 * (1 + tolerance);
    CHECK(farthestNearest(got, expected) <= tolerance + slack);
    CHECK(farthestNearest(expected, got) <= tolerance + slack);
}

bool haveDracoDecoder() {
    if (!dracoDecoderPath().empty()) return true;
    MESSAGE("MRMESH_SKIPPED: draco_decoder is not on PATH (Debian package draco)");
    return false;
}

const fs::path& encodedSpot() {
    static const fs::path mrm = [] {
        const fs::path p = scratchDir("draco_client") / "spot.mrm";
        CliResult r =
            runCli({"encode", sample("spot.obj"), p.string(), "--eps1", "1%", "--eps2", "0.7%", "--quiet"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        return p;
    }();
    return mrm;
}

// The number after `key` in the CLI's report (e.g. "quantization adds 0.00146").
double reported(const std::string& text, const std::string& key) {
    const std::size_t at = text.find(key);
    REQUIRE(at != std::string::npos);
    return std::stod(text.substr(at + key.size()));
}

} // namespace

TEST_CASE("draco_decoderReadsConvertedDrcWithExactFloatPositions") {
    if (!haveDracoDecoder()) return;
    const fs::path drc = scratchDir("draco_client") / "cat_head.drc";
    REQUIRE(runCli({"convert", sample("cat_head.obj"), drc.string(), "--quiet"}).exitCode == 0);
    TriangleMesh original = readMeshFile(sample("cat_head.obj")).mesh;
    for (Vec3& p : original.positions) p = {double(float(p.x)), double(float(p.y)), double(float(p.z))};
    checkDecodesTo(drc, original, 0);
}

TEST_CASE("draco_decoderReadsDecodedDrcExactlyAndDracoDrcWithinTheReportedQuantization") {
    if (!haveDracoDecoder()) return;
    const fs::path dir = scratchDir("draco_client");
    for (const std::string tolerance : {"5%", "2%"}) {
        CAPTURE(tolerance);
        const fs::path plainPly = dir / "lod.ply", plainDrc = dir / "lod.drc",
                       dracoDrc = dir / "lod_draco.drc";
        const std::string mrm = encodedSpot().string();
        REQUIRE(runCli({"decode", mrm, plainPly.string(), "--tolerance", tolerance, "--quiet"}).exitCode ==
                0);
        REQUIRE(runCli({"decode", mrm, plainDrc.string(), "--tolerance", tolerance, "--quiet"}).exitCode ==
                0);
        CliResult r = runCli({"decode", mrm, dracoDrc.string(), "--tolerance", tolerance, "--draco"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        TriangleMesh lod = readMeshFile(plainPly.string()).mesh;
        for (Vec3& p : lod.positions) p = {double(float(p.x)), double(float(p.y)), double(float(p.z))};
        checkDecodesTo(plainDrc, lod, 0);
        const double added = reported(r.err, "quantization adds ");
        CHECK(added > 0);
        checkDecodesTo(dracoDrc, lod, added);
    }
}

TEST_CASE("draco_decoderReadsEveryDracoPrimitiveOfDecodeAndExportGlbWithinItsReportedError") {
    if (!haveDracoDecoder()) return;
    const fs::path dir = scratchDir("draco_client");
    const std::string mrm = encodedSpot().string();

    const fs::path glb = dir / "lod_draco.glb", ply = dir / "lod_full.ply";
    CliResult r = runCli({"decode", mrm, glb.string(), "--draco"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    REQUIRE(runCli({"decode", mrm, ply.string(), "--quiet"}).exitCode == 0);
    const auto streams = dracoBitstreams(glb.string());
    REQUIRE(streams.size() == 1);
    writeBytes((dir / "lod_draco_primitive.drc").string(), streams[0]);
    TriangleMesh lod = readMeshFile(ply.string()).mesh;
    for (Vec3& p : lod.positions) p = {double(float(p.x)), double(float(p.y)), double(float(p.z))};
    checkDecodesTo(dir / "lod_draco_primitive.drc", lod, reported(r.err, "quantization adds "));

    // export --draco: every level's primitive, against the same level decoded plainly (the
    // tolerances export used are the levels' stored bounds, which pick the same checkpoints).
    const fs::path chain = dir / "chain_draco.glb";
    CliResult x = runCli({"export", mrm, chain.string(), "--lods", "6%,3%,1.8%", "--draco"});
    INFO(x.err);
    REQUIRE(x.exitCode == 0);
    const auto levels = dracoBitstreams(chain.string());
    REQUIRE(levels.size() == 3);
    const nlohmann::json doc = gltfJson(chain.string());
    for (std::size_t i = 0; i < levels.size(); ++i) {
        CAPTURE(i);
        // Mesh i's extras (full precision): the total bound and the Draco part of it.
        const nlohmann::json extras = doc["meshes"][i]["extras"]["mrmesh"];
        const double added = extras["draco_error"], stored = extras["error_bound"].get<double>() - added;
        const fs::path plain = dir / ("chain_" + std::to_string(i) + ".ply");
        char tol[64];
        std::snprintf(tol, sizeof tol, "%.17g", stored * (1 + 1e-9));
        REQUIRE(runCli({"decode", mrm, plain.string(), "--tolerance", tol, "--quiet"}).exitCode == 0);
        TriangleMesh level = readMeshFile(plain.string()).mesh;
        CHECK(3 * level.triangles.size() == std::size_t(extras["faces"].get<int>()) * 3);
        for (Vec3& p : level.positions) p = {double(float(p.x)), double(float(p.y)), double(float(p.z))};
        const fs::path drc = dir / ("chain_" + std::to_string(i) + ".drc");
        writeBytes(drc.string(), levels[i]);
        checkDecodesTo(drc, level, added);
    }
}

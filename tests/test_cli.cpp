// The `mrmesh` program as a user meets it: exit codes, messages, JSON.
#include "support/RunCli.h"
#include "support/SharedMeshes.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
    return scratchDir("cli");
}

std::string sample(const std::string& name) {
    return (sourceDir() / "data" / name).string();
}

std::string writeText(const std::string& name, const std::string& text) {
    fs::path p = tempDir() / name;
    std::ofstream(p) << text;
    return p.string();
}

} // namespace

TEST_CASE("cliVersionAndHelpExitZero") {
    CliResult v = runCli({"--version"});
    CHECK(v.exitCode == 0);
    CHECK(v.out.find("mrmesh") != std::string::npos);
    CHECK(runCli({"--help"}).exitCode == 0);
    CHECK(runCli({"check", "--help"}).exitCode == 0);
    CHECK(runCli({"compare", "--help"}).exitCode == 0);
}

TEST_CASE("cliUsageErrorsExitTwo") {
    CHECK(runCli({}).exitCode == 2);
    CHECK(runCli({"frobnicate"}).exitCode == 2);
    CHECK(runCli({"check"}).exitCode == 2);
    CHECK(runCli({"check", sample("spot.obj"), "--weld-tolerance", "abc"}).exitCode == 2);
}

TEST_CASE("cliMissingFileExitsTwoNamingTheFile") {
    CliResult r = runCli({"check", "/nonexistent/mesh.obj"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("/nonexistent/mesh.obj") != std::string::npos);
}

TEST_CASE("cliCheckSampleMeshReportsClosedGenusZero") {
    CliResult r = runCli({"check", sample("spot.obj"), "--json"});
    REQUIRE(r.exitCode == 0);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["vertices"] == 2930);
    CHECK(j["faces"] == 5856);
    CHECK(j["components"] == 1);
    CHECK(j["boundary_loops"] == 0);
    CHECK(j["genus"] == 0);
    CHECK(j["manifold"] == true);
    CHECK(j["diagonal"].get<double>() > 0);
    CHECK(j["repairs"].is_object());
}

TEST_CASE("cliCheckRefusesMoebiusStripWithExitOne") {
    // A strip of 6 quads whose ends are glued with a half twist.
    std::string obj;
    const int n = 6;
    for (int i = 0; i < n; ++i) {
        double a = 2 * M_PI * i / n;
        for (int s : {-1, 1}) {
            double w = 0.3 * s, tw = a / 2;
            obj += "v " + std::to_string((1 + w * std::cos(tw)) * std::cos(a)) + " " +
                   std::to_string((1 + w * std::cos(tw)) * std::sin(a)) + " " +
                   std::to_string(w * std::sin(tw)) + "\n";
        }
    }
    for (int i = 0; i < n; ++i) {
        int a0 = 2 * i + 1, a1 = 2 * i + 2;
        int b0 = 2 * ((i + 1) % n) + 1, b1 = 2 * ((i + 1) % n) + 2;
        if (i == n - 1) std::swap(b0, b1); // the half twist
        obj += "f " + std::to_string(a0) + " " + std::to_string(b0) + " " + std::to_string(b1) + " " +
               std::to_string(a1) + "\n";
    }
    CliResult r = runCli({"check", writeText("moebius.obj", obj), "--json"});
    CHECK(r.exitCode == 1);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["orientable"] == false);
    CHECK(r.err.find("orientable") != std::string::npos);
}

TEST_CASE("cliCheckRefusesNanCoordinates") {
    CliResult r = runCli({"check", writeText("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")});
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("finite") != std::string::npos);
}

TEST_CASE("cliCheckMalformedFileExitsTwo") {
    CliResult r =
        runCli({"check", writeText("bad.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\n")});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("bad.ply") != std::string::npos);
}

TEST_CASE("cliConvertRoundTripsThroughEveryWritableFormat") {
    for (std::string ext : {".obj", ".ply", ".off"}) {
        std::string out = (tempDir() / ("spot" + ext)).string();
        CliResult c = runCli({"convert", sample("spot.obj"), out, "--quiet"});
        REQUIRE(c.exitCode == 0);
        CliResult d = runCli({"compare", sample("spot.obj"), out, "--json", "--samples", "20000"});
        REQUIRE(d.exitCode == 0);
        auto j = nlohmann::json::parse(d.out);
        CHECK(j["hausdorff"].get<double>() <= 1e-6 * j["diagonal"].get<double>());
    }
    CHECK(runCli({"convert", sample("spot.obj"), (tempDir() / "x.unknown").string()}).exitCode == 2);
}

TEST_CASE("cliCompareMeshWithItselfIsZero") {
    CliResult r =
        runCli({"compare", sample("cat_head.obj"), sample("cat_head.obj"), "--json", "--samples", "10000"});
    REQUIRE(r.exitCode == 0);
    auto j = nlohmann::json::parse(r.out);
    // A curved mesh against itself: each sample is a rounded point, so ~1e-16, not exactly 0.
    CHECK(j["hausdorff"].get<double>() <= 1e-13 * j["diagonal"].get<double>());
    CHECK(j["rms"].get<double>() <= 1e-13 * j["diagonal"].get<double>());
}

namespace {

// The octahedron on the axes as two triangle strips with -1 restarts (tests/test_read_ply.cpp).
const char* const kTristripsPly =
    "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
    "property float z\nelement tristrips 2\nproperty list int int vertex_indices\n"
    "end_header\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
    "12 0 2 4 1 3 -1 1 2 5 0 3 4\n9 -1 3 1 5 -1 -1 4 3 -1\n";

} // namespace

TEST_CASE("cliCheckCountsTheTrianglesOfATristripsPly") {
    const std::string path = writeText("strips.ply", kTristripsPly);
    CliResult r = runCli({"check", path, "--json"});
    REQUIRE(r.exitCode == 0);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["vertices_read"] == 6);
    CHECK(j["faces_read"] == 8);
    CHECK(j["triangles_read"] == 8);
    CHECK(j["faces"] == 8);
    CHECK(j["manifold"] == true);
    CHECK(j["orientable"] == true);
    CHECK(j["boundary_loops"] == 0);
    CHECK(j["repairs"]["flipped_faces"] == 0);
    CHECK(j["ok"] == true);
    CliResult human = runCli({"check", path});
    CHECK(human.exitCode == 0);
    CHECK(human.out.find("6 vertices, 8 faces (8 triangles)") != std::string::npos);
}

TEST_CASE("cliPrintsReaderWarningsOnStderrUnlessQuiet") {
    const std::string path = writeText("blender.ply", "ply\nformat ascii 1.0\nCreated by Blender 247\n"
                                                      "element vertex 3\nproperty float x\nproperty float y\n"
                                                      "property float z\nelement face 1\n"
                                                      "property list uchar int vertex_indices\nend_header\n"
                                                      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const std::string warning =
        "mrmesh: warning: " + path +
        ": line 3: header line 'Created by Blender 247' is not a PLY keyword; skipped\n";
    CliResult r = runCli({"check", path, "--json"});
    CHECK(r.exitCode == 0);
    CHECK_MESSAGE(r.err.find(warning) != std::string::npos, r.err);
    auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["warnings"].size() == 1);
    CHECK(j["warnings"][0].get<std::string>().find("Created by Blender 247") != std::string::npos);
    CliResult converted = runCli({"convert", path, (tempDir() / "blender.obj").string()});
    CHECK(converted.exitCode == 0);
    CHECK_MESSAGE(converted.err.find(warning) != std::string::npos, converted.err);
    CliResult quiet = runCli({"--quiet", "convert", path, (tempDir() / "blender.obj").string()});
    CHECK(quiet.exitCode == 0);
    CHECK_MESSAGE(quiet.err.empty(), quiet.err);
}

TEST_CASE("cliRefusesAPlyWithoutFacesWithExitOneAsAnObjWithoutFaces") {
    CliResult ply =
        runCli({"check", writeText("points.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                                 "property float x\nproperty float y\n"
                                                 "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")});
    CHECK(ply.exitCode == 1);
    CHECK_MESSAGE(ply.err.find("points.ply: has no face or tristrips element") != std::string::npos, ply.err);
    CliResult obj = runCli({"check", writeText("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")});
    CHECK(obj.exitCode == 1);
    CHECK(obj.err.find("no faces left") != std::string::npos);
    CHECK(runCli({"encode",
                  writeText("points2.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                           "property float y\nproperty float z\nend_header\n0 0 0\n"),
                  (tempDir() / "points.mrm").string()})
              .exitCode == 1);
}

TEST_CASE("cliErrorsCarryNoRawControlCharactersFromTheInput") {
    CliResult r = runCli({"check", writeText("escape.obj", "v 0 0 0\nv 1 0 \x1b[2J\x9b\nf 1 2 3\n")});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find('\x1b') == std::string::npos);
    CHECK_MESSAGE(r.err.find("'\\x1b[2J\\x9b'") != std::string::npos, r.err);
}

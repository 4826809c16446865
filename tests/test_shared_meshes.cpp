// `mrmesh check --json` on every file of ../shared/meshes against the counts its README
// gives (found independently of this project), and the documented fate of each awkward file.
#include "support/RunCli.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <optional>

using namespace mrmesh::test;

namespace {

struct Expected {
    const char* file;
    int exitCode;                      // 0 accepted, 1 refused
    std::optional<long long> vertices; // after cleaning, when the README fixes it
    std::optional<long long> faces;    // after cleaning
    long long components;
    long long boundaryLoops;
    std::optional<long long> genus; // total
};

nlohmann::json check(const std::string& path, int expectedExit) {
    CliResult r = runCli({"check", path, "--json"});
    INFO(path << "\nstderr: " << r.err);
    REQUIRE(r.exitCode == expectedExit);
    return nlohmann::json::parse(r.out);
}

void verify(const Expected& e) {
    std::string path = requireSharedMesh(e.file);
    if (path.empty()) return;
    nlohmann::json j = check(path, e.exitCode);
    INFO(e.file << ": " << j.dump());
    if (e.vertices) CHECK(j["vertices"].get<long long>() == *e.vertices);
    if (e.faces) CHECK(j["faces"].get<long long>() == *e.faces);
    CHECK(j["components"].get<long long>() == e.components);
    CHECK(j["boundary_loops"].get<long long>() == e.boundaryLoops);
    if (e.genus) {
        REQUIRE(j["genus"].is_number_integer());
        CHECK(j["genus"].get<long long>() == *e.genus);
    }
    if (e.exitCode == 0) CHECK(j["manifold"] == true);
}

} // namespace

// Clean manifold files: every count after cleaning is the README's (vertices: as stored
// minus what the README lists as unreferenced; STL files: the README's welded count).
TEST_CASE("checkAgreesWithReadmeOnCleanManifoldFiles") {
    const Expected rows[] = {
        {"alligator.obj", 0, 3208, 5981, 1, 1, 0},
        {"amo.off", 0, 90112, 180220, 1, 0, 0},
        {"armadillo.obj", 0, 43243, 86482, 1, 0, 0},
        {"bunny.ply", 0, 35947 - 1113, 69451, 1, 5, 0},
        {"bunny_closed_pmp.off", 0, 34835, 69666, 1, 0, 0},
        {"bunny_npm_lowres.obj", 0, 1839, 3674, 1, 0, 0},
        {"camelhead.off", 0, 11381, 22704, 1, 1, 0},
        {"cat_head.obj", 0, 131, 248, 1, 1, 0},
        {"double_torus.obj", 0, 3070, 6144, 1, 0, 2},
        {"elephant_pmp.off", 0, 20007, 40022, 1, 0, 3},
        {"face.obj", 0, 25905, 51712, 1, 1, 0},
        {"featuretype.stl", 0, 2010, 3476, 1, 16, 1},
        {"fertility.off", 0, 4494, 9000, 1, 0, 4},
        {"gargoyle.obj", 0, 25953, 51902, 1, 0, 0},
        {"holes3.off", 0, 3596, 7200, 1, 0, 3},
        {"homer.obj", 0, 6002, 12000, 1, 0, 0},
        {"horse.ply", 0, 48485, 96966, 1, 0, 0},
        {"kitten.obj", 0, 9447, 18894, 1, 0, 1},
        {"max_planck_decimated.obj", 0, 5272, 10540, 1, 0, 0},
        {"plane_holes.obj", 0, 8519, 16747, 1, 27, 0},
        {"rocker_arm.obj", 0, 10044, 20088, 1, 0, 1},
        {"spot.obj", 0, 2930, 5856, 1, 0, 0},
        {"torus.obj", 0, 3840, 7680, 1, 0, 1},
        {"tray_bottom.stl", 0, 2216, 4520, 1, 0, 23},
        {"draco_isolated_triangles.obj", 0, 15, 5, 5, 5, 0},
        {"draco_multiple_tetrahedrons.obj", 0, 20, 20, 5, 0, 0},
        {"soup.stl", 0, 300, 100, 100, 100, 0},
    };
    for (const Expected& e : rows) verify(e);
}

TEST_CASE("checkReportsVerticesAsReadBeforeCleaning") {
    std::string path = requireSharedMesh("bunny.ply");
    if (path.empty()) return;
    nlohmann::json j = check(path, 0);
    CHECK(j["vertices_read"] == 35947);
    CHECK(j["faces_read"] == 69451);
    CHECK(j["repairs"]["unreferenced_vertices"] == 1113);
}

// Awkward files: what the documented cleaning rules (mesh/Clean.h) make of each. Where a
// count differs from the README's as-stored column, the comment says which repair explains it.
TEST_CASE("checkRepairsAwkwardFilesAsDocumented") {
    const Expected rows[] = {
        // 200 zero-area faces at the poles become repeated-index faces once the 250 seam
        // duplicates are welded; welding also closes the seam, so the one stored loop is gone.
        {"capsule_zero_area.obj", 0, 5002, 10000, 1, 0, 0},
        // The pinched vertex is split: the surface is a sphere.
        {"cow.obj", 0, 2904, 5804, 1, 0, 0},
        {"draco_deg_faces.obj", 0, 5, 3, 1, 1, 0},
        // Two non-manifold vertices split; 17 unreferenced dropped.
        {"draco_test_nm.obj", 0, 99, 170, 1, 3, 0},
        // The shared vertex of the two cones is split into two closed components.
        {"hourglass_ico.obj", 0, 24, 40, 2, 0, 0},
        // 403 seam duplicates welded, one pinched vertex split.
        {"teapot.obj", 0, 3242, 6320, 4, 6, 0},
        // The fin edge is split into one copy per consistent pair of faces (mesh/PairFacesAtEdges.h).
        {"draco_non_manifold_wrap.obj", 0, 12, 12, 2, 2, 0},
        // Welding its 2 duplicate vertices makes a duplicate face and one non-manifold edge.
        {"suzanne.obj", 0, 509, 967, 4, 5, 0},
        {"triple_vierbein.obj", 0, 97, 108, 3, 3, 0},
        // The duplicate face is dropped; the fin faces are cut from the closed tetrahedron.
        {"joined_tetrahedra.obj", 0, 8, 7, 2, 1, 0},
        // trimesh's dirty bunny: 87 duplicate faces, 125 non-manifold edges; 63 loose faces
        // are cut off, the bunny itself stays one orientable sheet.
        {"bunny_dirty_trimesh.ply", 0, 8340, 16214, 69, 73, 0},
    };
    for (const Expected& e : rows) verify(e);
}

TEST_CASE("checkRefusesWhatCannotBeEncoded") {
    {
        // One triangle whose corners weld into one point: nothing is left.
        std::string path = requireSharedMesh("draco_degenerate_mesh.obj");
        if (path.empty()) return;
        CliResult r = runCli({"check", path});
        CHECK(r.exitCode == 1);
        CHECK(r.err.find("no faces left") != std::string::npos);
    }
    {
        std::string path = requireSharedMesh("moebius.obj");
        CliResult r = runCli({"check", path, "--json"});
        CHECK(r.exitCode == 1);
        CHECK(r.err.find("non-orientable") != std::string::npos);
        auto j = nlohmann::json::parse(r.out);
        CHECK(j["orientable"] == false);
        CHECK(j["genus"].is_null());
    }
}

// glTF splits vertices at UV and normal seams: the README gives the welded counts.
TEST_CASE("checkAgreesWithReadmeOnGltfAndDracoFiles") {
    const Expected rows[] = {
        {"gltf_Box.glb", 0, 8, 12, 1, 0, 0},
        {"gltf_BoxTextured.glb", 0, 8, 12, 1, 0, 0},
        {"gltf_Box_draco/Box.gltf", 0, 8, 12, 1, 0, 0},
        {"gltf_Duck.glb", 0, 2108, 4212, 1, 0, 0},
        {"gltf_Duck_draco/Duck.gltf", 0, 2108, 4212, 1, 0, 0},
        {"gltf_Suzanne/Suzanne.gltf", 0, 2012, 3936, 3, 4, 0},
        {"gltf_Avocado/Avocado.gltf", 0, {}, 682, 2, 1, 0},
        {"gltf_Avocado_draco/Avocado.gltf", 0, {}, 682, 2, 1, 0},
        // Blender's Suzanne: head and two eyes; the 4 loops are the eye holes. Two pinched
        // vertices are split.
        {"gltf_monkey_blender.glb", 0, {}, 968, 3, 4, 0},
        {"gltf_Fox.glb", 0, {}, 576, 1, 0, 0},
        {"drc_bunny_gltf.drc", 0, 34834, 69451, 1, 5, 0},
        {"drc_cube_att.drc", 0, 8, 12, 1, 0, 0},
        {"drc_cube_att.obj.edgebreaker.cl10.2.2.drc", 0, 8, 12, 1, 0, 0},
        {"drc_cube_att.obj.sequential.cl3.2.2.drc", 0, 8, 12, 1, 0, 0},
        // The README's 9 welded components; splitting its 2 pinched vertices separates one more.
        {"drc_car.drc", 0, {}, 1744, 10, 10, 0},
        // Same surface as draco_test_nm.obj, from the old and the new bitstream.
        {"drc_test_nm.obj.edgebreaker.0.9.1.drc", 0, 99, 170, 1, 3, 0},
        {"drc_test_nm.obj.edgebreaker.cl10.2.2.drc", 0, 99, 170, 1, 3, 0},
        {"drc_test_nm.obj.sequential.0.9.1.drc", 0, 99, 170, 1, 3, 0},
    };
    for (const Expected& e : rows) verify(e);
}

TEST_CASE("checkRefusesDracoPointCloudWithExitOneAsAPlyOfPointsOnly") {
    std::string path = requireSharedMesh("drc_point_cloud_no_qp.drc");
    if (path.empty()) return;
    CliResult r = runCli({"check", path});
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("point cloud") != std::string::npos);
}

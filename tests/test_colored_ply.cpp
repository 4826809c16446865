#include "convert/MeshIO.h"
#include "convert/MeshWriters.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <set>

using namespace mrmesh;

TEST_CASE("coloredPlyReadsBackAsTheSameMesh") {
    ColoredMesh c;
    c.mesh = test::torus(8, 5);
    for (std::size_t f = 0; f < c.mesh.triangles.size(); ++f)
        c.faceColors.push_back(paletteColor(std::uint32_t(f % 7)));
    c.edges = {{0, 1}, {1, 2}};
    std::vector<std::uint8_t> bytes = encodeColoredPly(c);
    ImportedMesh back = readPly(bytes, "colored.ply");
    REQUIRE(back.mesh.triangles == c.mesh.triangles);
    REQUIRE(back.mesh.positions.size() == c.mesh.positions.size());
    for (std::size_t v = 0; v < c.mesh.positions.size(); ++v)
        for (int k = 0; k < 3; ++k) CHECK(back.mesh.positions[v][k] == double(float(c.mesh.positions[v][k])));
}

TEST_CASE("paletteColorsOfNeighbouringIdsDiffer") {
    std::set<Rgb> seen;
    for (std::uint32_t i = 0; i < 64; ++i) {
        Rgb a = paletteColor(i), b = paletteColor(i + 1);
        int diff = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
        CHECK(diff > 60);
        seen.insert(a);
    }
    CHECK(seen.size() == 64);
}

TEST_CASE("coloredPlyReadsBackItsFaceColoursAndEdges") {
    ColoredMesh c;
    c.mesh = test::cube();
    for (std::size_t f = 0; f < c.mesh.triangles.size(); ++f)
        c.faceColors.push_back(paletteColor(std::uint32_t(f)));
    c.edges = {{0, 1}, {6, 7}, {2, 5}};
    c.edgeColors = {{1, 2, 3}, {200, 100, 50}, {0, 0, 0}};
    const ImportedMesh back = readPly(encodeColoredPly(c), "colored.ply");
    CHECK(back.mesh.triangles == c.mesh.triangles);
    CHECK(back.faceColors == c.faceColors);
    CHECK(back.edges == c.edges);
    CHECK(back.edgeColors == c.edgeColors);

    // Plain PLY: nothing extra.
    const ImportedMesh plain = readPly(encodePly(c.mesh), "plain.ply");
    CHECK(plain.faceColors.empty());
    CHECK(plain.edges.empty());

    // ascii, a coloured quad (two fan triangles, both coloured), a float-coloured edge element
    // whose second edge names a vertex that does not exist.
    const std::string text = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                             "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                             "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
                             "property float red\nproperty float green\nproperty float blue\nend_header\n"
                             "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 10 20 30\n0 2 1 0.5 0\n1 9 0 0 0\n";
    const std::vector<std::uint8_t> bytes(text.begin(), text.end());
    const ImportedMesh ascii = readPly(bytes, "quad.ply");
    REQUIRE(ascii.mesh.triangles.size() == 2);
    CHECK(ascii.faceColors == std::vector<std::array<std::uint8_t, 3>>{{10, 20, 30}, {10, 20, 30}});
    CHECK(ascii.edges == std::vector<std::array<VertexId, 2>>{{0, 2}});
    CHECK(ascii.edgeColors == std::vector<std::array<std::uint8_t, 3>>{{255, 128, 0}});
}

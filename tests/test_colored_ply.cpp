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

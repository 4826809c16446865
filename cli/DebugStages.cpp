// The coloured debug stages shared by `remesh --debug-dir` and `sheet` (DebugStages.h).
#include "cli/DebugStages.h"

namespace mrmesh::cli {

namespace {

// A mesh plus polylines (each becomes a chain of extra vertices joined by coloured edges).
ColoredMesh withPolylines(const TriangleMesh& mesh, const std::vector<Rgb>& faceColors,
                          const std::vector<std::vector<Vec3>>& polylines) {
    ColoredMesh c;
    c.mesh = mesh;
    c.faceColors = faceColors;
    for (const auto& line : polylines) {
        VertexId first = VertexId(c.mesh.positions.size());
        c.mesh.positions.insert(c.mesh.positions.end(), line.begin(), line.end());
        for (std::size_t i = 1; i < line.size(); ++i) {
            c.edges.push_back({VertexId(first + i - 1), VertexId(first + i)});
            c.edgeColors.push_back({20, 20, 20});
        }
    }
    return c;
}

} // namespace

std::vector<DebugStage> debugStages(const RemeshResult& r) {
    std::vector<DebugStage> stages;
    const BaseComplexBuild& b = r.base;
    std::vector<Rgb> tileColors;
    for (std::uint32_t t : b.tileOfFace) tileColors.push_back(paletteColor(t));
    stages.push_back({"1b_tiles.ply", "Voronoi-like tiles", withPolylines(b.tiling.mesh, tileColors, {})});
    stages.push_back(
        {"1c_initial_paths.ply", "initial paths", withPolylines(b.tiling.mesh, tileColors, b.initialPaths)});
    const Parametrization& rho = b.parametrization;
    std::vector<Rgb> regionColors;
    for (std::uint32_t f : rho.baseFaceOfFace) regionColors.push_back(paletteColor(f));
    stages.push_back({"1d_straightened.ply", "straightened paths",
                      withPolylines(rho.mesh, regionColors, b.straightenedPaths)});
    std::vector<Rgb> baseColors;
    for (std::uint32_t f = 0; f < b.baseMesh.triangles.size(); ++f) baseColors.push_back(paletteColor(f));
    stages.push_back({"1e_base_mesh.ply", "base mesh", withPolylines(b.baseMesh, baseColors, {})});
    std::vector<Rgb> remeshColors;
    const int shift = 2 * r.remesh.level();
    for (std::size_t t = 0; t < r.remesh.mesh.triangles.size(); ++t)
        remeshColors.push_back(paletteColor(std::uint32_t(t >> shift)));
    stages.push_back({"1f_remesh.ply", "remesh", withPolylines(r.remesh.mesh, remeshColors, {})});
    return stages;
}

} // namespace mrmesh::cli

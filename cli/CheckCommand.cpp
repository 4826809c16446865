// mrmesh check IN [--json]: read, clean, and describe a mesh; exit 0 when the encoder can take it.
#include "api/OptionText.h"
#include "cli/Command.h"
#include "cli/Progress.h"
#include "cli/ReadInput.h"
#include "convert/MeshIO.h"
#include "mesh/Clean.h"
#include "mesh/Error.h"
#include "mesh/Topology.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace mrmesh::cli {

namespace {

struct CheckOptions {
    std::string input;
    bool json = false;
    std::string weldTolerance = "0";
    bool noRepair = false;
    bool keepOrientation = false;
};

nlohmann::json genusJson(const std::optional<std::int64_t>& g) {
    return g ? nlohmann::json(*g) : nlohmann::json(nullptr);
}

nlohmann::json repairsJson(const CleanReport& r) {
    return {{"welded_exact", r.weldedExact},
            {"welded_tolerance", r.weldedTolerance},
            {"unreferenced_vertices", r.unreferencedVertices},
            {"degenerate_faces", r.degenerateFaces},
            {"zero_area_faces", r.zeroAreaFaces},
            {"duplicate_faces", r.duplicateFaces},
            {"non_manifold_edges", r.nonManifoldEdges},
            {"detached_faces", r.detachedFaces},
            {"added_edges", r.addedEdges},
            {"non_manifold_vertices", r.nonManifoldVertices},
            {"added_vertices", r.addedVertices},
            {"isolated_faces", r.isolatedFaces},
            {"flipped_faces", r.flippedFaces},
            {"inverted_components", r.invertedComponents}};
}

std::string label(std::string key) {
    for (char& c : key)
        if (c == '_') c = ' ';
    return key;
}

void printHuman(const nlohmann::json& j) {
    auto yes = [](bool b) { return b ? "yes" : "no"; };
    std::printf("%s (%s)\n", j["file"].get<std::string>().c_str(), j["format"].get<std::string>().c_str());
    std::printf("  as read:        %llu vertices, %llu faces (%llu triangles)\n",
                (unsigned long long)j["vertices_read"], (unsigned long long)j["faces_read"],
                (unsigned long long)j["triangles_read"]);
    std::printf("  after cleaning: %llu vertices, %llu faces\n", (unsigned long long)j["vertices"],
                (unsigned long long)j["faces"]);
    bool any = false;
    for (auto& [name, count] : j["repairs"].items())
        if (count.get<std::uint64_t>() > 0) {
            std::printf("  %-15s %llu %s\n",
                        any ? "" : "repairs:", (unsigned long long)count.get<std::uint64_t>(),
                        label(name).c_str());
            any = true;
        }
    if (!any) std::printf("  repairs:        none\n");
    std::printf("  components:     %llu\n", (unsigned long long)j["components"]);
    std::printf("  boundary loops: %llu\n", (unsigned long long)j["boundary_loops"]);
    std::printf("  euler:          %lld\n", (long long)j["euler_characteristic"]);
    if (j["genus"].is_null())
        std::printf("  genus:          undefined\n");
    else
        std::printf("  genus:          %lld\n", (long long)j["genus"]);
    const auto& comps = j["component_details"];
    if (comps.size() > 1) {
        std::size_t shown = std::min<std::size_t>(comps.size(), 20);
        for (std::size_t i = 0; i < shown; ++i) {
            const auto& c = comps[i];
            std::printf("    component %zu: %llu vertices, %llu faces, %llu loops, genus %s\n", i,
                        (unsigned long long)c["vertices"], (unsigned long long)c["faces"],
                        (unsigned long long)c["boundary_loops"],
                        c["genus"].is_null() ? "undefined"
                                             : std::to_string(c["genus"].get<long long>()).c_str());
        }
        if (shown < comps.size()) std::printf("    ... %zu more components\n", comps.size() - shown);
    }
    std::printf("  manifold:       %s\n", yes(j["manifold"]));
    std::printf("  orientable:     %s\n", yes(j["orientable"]));
    std::printf("  diagonal:       %.9g\n", j["diagonal"].get<double>());
    if (j["ok"])
        std::printf("  result:         ok, the encoder can take this mesh\n");
    else
        std::printf("  result:         refused: %s\n", j["reason"].get<std::string>().c_str());
}

int runCheck(const CheckOptions& o, const Context& ctx) {
    Progress progress(ctx.quiet);
    progress.stage("reading " + o.input);
    ImportedMesh imported = readInputMesh(o.input, ctx.quiet, &progress);

    progress.stage("cleaning");
    CleanOptions cleanOptions;
    Tolerance weld = parseTolerance(o.weldTolerance, "--weld-tolerance");
    cleanOptions.weldTolerance = weld.absolute(surfaceBoundingBox(imported.mesh).diagonal());
    cleanOptions.repairNonManifold = !o.noRepair;
    cleanOptions.orientOutward = !o.keepOrientation;
    CleanReport report;
    TriangleMesh cleaned = cleanMesh(imported.mesh, cleanOptions, report);

    progress.stage("analysing topology");
    MeshTopology topo = analyzeTopology(cleaned);
    progress.done();

    std::string reason = report.refusal;
    if (reason.empty() && !topo.manifold()) reason = "the cleaned mesh is still not manifold";
    if (reason.empty() && !topo.orientable) reason = "the surface is not orientable";
    const bool ok = reason.empty();

    BoundingBox box = surfaceBoundingBox(cleaned);
    nlohmann::json j;
    j["file"] = o.input;
    j["format"] = imported.format;
    j["vertices_read"] = imported.verticesRead;
    j["faces_read"] = imported.facesRead;
    j["triangles_read"] = imported.mesh.triangles.size();
    j["vertices"] = cleaned.positions.size();
    j["faces"] = cleaned.triangles.size();
    j["components"] = topo.components.size();
    j["boundary_loops"] = topo.boundaryLoops;
    j["euler_characteristic"] = topo.eulerCharacteristic;
    j["genus"] = genusJson(topo.genus);
    j["manifold"] = topo.manifold();
    j["orientable"] = topo.orientable;
    j["diagonal"] = box.diagonal();
    j["bounding_box"] = box.empty() ? nlohmann::json(nullptr)
                                    : nlohmann::json{{"min", {box.min.x, box.min.y, box.min.z}},
                                                     {"max", {box.max.x, box.max.y, box.max.z}}};
    j["repairs"] = repairsJson(report);
    nlohmann::json comps = nlohmann::json::array();
    for (const ComponentTopology& c : topo.components)
        comps.push_back({{"vertices", c.vertices},
                         {"faces", c.faces},
                         {"boundary_loops", c.boundaryLoops},
                         {"euler_characteristic", c.eulerCharacteristic},
                         {"orientable", c.orientable},
                         {"genus", genusJson(c.genus)}});
    j["component_details"] = comps;
    j["notes"] = imported.notes;
    j["warnings"] = imported.warnings;
    j["ok"] = ok;
    j["reason"] = ok ? nlohmann::json(nullptr) : nlohmann::json(reason);

    if (o.json)
        // A file name need not be UTF-8, which JSON strings must be.
        std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    else if (!ctx.quiet)
        printHuman(j);
    if (!ok) std::fprintf(stderr, "mrmesh: %s: %s\n", o.input.c_str(), reason.c_str());
    return ok ? 0 : 1;
}

} // namespace

void addCheckCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        app.add_subcommand("check", "Read and clean a mesh, then report its topology.\n"
                                    "Exit 0 when the cleaned mesh is a manifold, orientable triangle "
                                    "mesh the encoder can take, 1 otherwise (reason on stderr).");
    cmd->add_option("input", o->input, "Mesh file (.obj .ply .off .stl .gltf .glb .drc)")->required();
    cmd->add_flag("--json", o->json, "Print one JSON object on stdout");
    cmd->add_option("--weld-tolerance", o->weldTolerance,
                    "Also weld vertices closer than this (absolute, or % of the diagonal)")
        ->default_str("0");
    cmd->add_flag("--no-repair", o->noRepair,
                  "Refuse non-manifold edges and vertices instead of repairing them");
    cmd->add_flag("--keep-orientation", o->keepOrientation,
                  "Do not flip closed components to face outward (consistency is still enforced)");
    cmd->callback([o, &ctx] { ctx.exitCode = runCheck(*o, ctx); });
}

} // namespace mrmesh::cli

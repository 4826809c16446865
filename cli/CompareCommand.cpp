// `mrmesh compare A B`: the surface distance between two meshes (measure/SurfaceDistance.h),
// as a report or as one JSON object. The meshes are measured as read: no cleaning, so the
// numbers describe the files themselves.
#include "cli/Command.h"
#include "cli/ReadInput.h"
#include "convert/MeshIO.h"
#include "measure/SurfaceDistance.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace mrmesh::cli {

namespace {

struct CompareArgs {
    std::string pathA, pathB;
    SurfaceDistanceOptions options;
    bool json = false;
};

nlohmann::json pointJson(const Vec3& p) {
    return nlohmann::json::array({p.x, p.y, p.z});
}

nlohmann::json toJson(const SurfaceDistance& d, std::uint64_t seed) {
    nlohmann::json j;
    j["hausdorff"] = d.hausdorff;
    j["hausdorff_a_to_b"] = d.aToB.hausdorff;
    j["hausdorff_b_to_a"] = d.bToA.hausdorff;
    j["mean"] = d.mean;
    j["rms"] = d.rms;
    j["mean_a_to_b"] = d.aToB.mean;
    j["mean_b_to_a"] = d.bToA.mean;
    j["rms_a_to_b"] = d.aToB.rms;
    j["rms_b_to_a"] = d.bToA.rms;
    j["diagonal"] = d.diagonal;
    j["hausdorff_fraction"] = d.hausdorffFraction;
    j["rms_fraction"] = d.rmsFraction;
    j["mean_fraction"] = d.meanFraction;
    // JSON has no infinity; null (identical surfaces) is unambiguous where a sentinel is not.
    j["psnr"] = std::isfinite(d.psnr) ? nlohmann::json(d.psnr) : nlohmann::json(nullptr);
    j["samples_a"] = d.aToB.samples;
    j["samples_b"] = d.bToA.samples;
    j["seed"] = seed;
    j["worst_a_to_b"] = pointJson(d.aToB.worstSample);
    j["worst_b_to_a"] = pointJson(d.bToA.worstSample);
    return j;
}

void printReport(const CompareArgs& args, const TriangleMesh& a, const TriangleMesh& b,
                 const SurfaceDistance& d) {
    std::printf("A: %s (%zu vertices, %zu triangles)\n", args.pathA.c_str(), a.vertexCount(), a.faceCount());
    std::printf("B: %s (%zu vertices, %zu triangles)\n", args.pathB.c_str(), b.vertexCount(), b.faceCount());
    std::printf("samples: %llu on A, %llu on B (seed %llu)\n", (unsigned long long)d.aToB.samples,
                (unsigned long long)d.bToA.samples, (unsigned long long)args.options.seed);
    std::printf("%-10s %14s %14s %14s\n", "", "Hausdorff", "mean", "RMS");
    std::printf("%-10s %14.6e %14.6e %14.6e\n", "A -> B", d.aToB.hausdorff, d.aToB.mean, d.aToB.rms);
    std::printf("%-10s %14.6e %14.6e %14.6e\n", "B -> A", d.bToA.hausdorff, d.bToA.mean, d.bToA.rms);
    std::printf("%-10s %14.6e %14.6e %14.6e\n", "symmetric", d.hausdorff, d.mean, d.rms);
    std::printf("%-10s %14.6e %14.6e %14.6e  (of A's diagonal %.6e)\n", "fraction", d.hausdorffFraction,
                d.meanFraction, d.rmsFraction, d.diagonal);
    if (std::isfinite(d.psnr))
        std::printf("PSNR: %.2f dB\n", d.psnr);
    else
        std::printf("PSNR: infinite (no distance)\n");
    const Vec3 &wa = d.aToB.worstSample, &wb = d.bToA.worstSample;
    std::printf("worst A -> B sample: (%.9g, %.9g, %.9g)\n", wa.x, wa.y, wa.z);
    std::printf("worst B -> A sample: (%.9g, %.9g, %.9g)\n", wb.x, wb.y, wb.z);
}

} // namespace

void addCompareCommand(CLI::App& app, Context& ctx) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Measure the surface distance between meshes A and B (Hausdorff, mean, RMS, PSNR)");
    cmd->add_option("A", args->pathA, "First mesh; fractions and PSNR are relative to its diagonal")
        ->required();
    cmd->add_option("B", args->pathB, "Second mesh")->required();
    cmd->add_option("--samples", args->options.samplesPerSurface,
                    "Random area samples per surface, measured in addition to the vertices")
        ->capture_default_str();
    cmd->add_option("--seed", args->options.seed, "Seed of the sampling")->capture_default_str();
    cmd->add_option("--threads", args->options.threads, "Threads, 0 for all cores (never changes results)")
        ->check(CLI::Range(0, 4096))
        ->capture_default_str();
    cmd->add_flag("--json", args->json,
                  "Print one JSON object instead of the report (printed even with --quiet; psnr is null "
                  "when infinite)");
    cmd->callback([args, &ctx] {
        const ImportedMesh a = readInputMesh(args->pathA, ctx.quiet);
        const ImportedMesh b = readInputMesh(args->pathB, ctx.quiet);
        const SurfaceDistance d = measureSurfaceDistance(a.mesh, b.mesh, args->options);
        if (args->json)
            std::cout << toJson(d, args->options.seed).dump() << "\n";
        else if (!ctx.quiet)
            printReport(*args, a.mesh, b.mesh, d);
    });
}

} // namespace mrmesh::cli

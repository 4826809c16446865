#!/usr/bin/env python3
"""Remesher benchmark (issue: Eck et al. §3-7). Run by hand from the repository root:

    python3 bench/remesh/run.py [--mrmesh build/mrmesh] [--meshes ../shared/meshes] [--out bench/remesh]

For each mesh it runs `mrmesh remesh` with --stats, checks the remesh against the input with
the independent `mrmesh compare`, and writes RESULTS.md (and results.json) beside this file:
the paper's Table 2 columns plus time per stage, peak memory, the Hausdorff distance measured
independently, and the spread of triangle areas per sampling strategy.
"""
import argparse, json, os, platform, subprocess, sys, tempfile, time

CASES = [  # (file, eps1) — the paper's Table 2 settings where it has them
    ("bunny.ply", "0.5%"),
    ("holes3.off", "0.5%"),
    ("cat_head.obj", "1%"),
    ("fertility.off", "0.5%"),
    ("armadillo.obj", "0.5%"),
    ("horse.ply", "0.5%"),
    ("amo.off", "0.5%"),
]
SCALING = ["cat_head.obj", "spot.obj", "camelhead.off", "face.obj", "bunny.ply", "armadillo.obj", "horse.ply", "amo.off"]
# One surface at growing resolution: the bunny split 4-to-1 at edge midpoints (the same surface
# and tolerance; the tiling still gets more tiles on the finer meshes), for time against n.
SIZE_SERIES = ("bunny.ply", 3)


def stage_seconds(sec):
    """The per-stage seconds of a --stats file as one table cell."""
    return " / ".join(f"{sec.get(k, 0):.2f}" for k in ["tiles", "delaunay_paths", "straightening", "parametrization", "resampling", "total"])


def midpoint_subdivided_obj(mrmesh, mesh, times, tmp):
    """The mesh as OBJ after `times` exact 4-to-1 midpoint splits; None if conversion fails."""
    src = os.path.join(tmp, "series0.obj")
    p, _ = run([mrmesh, "convert", mesh, src, "--quiet"])
    if p.returncode != 0:
        return None
    v, f = [], []
    for line in open(src):
        if line.startswith("v "):
            v.append(tuple(float(x) for x in line.split()[1:4]))
        elif line.startswith("f "):
            f.append(tuple(int(t.split("/")[0]) - 1 for t in line.split()[1:4]))
    for _ in range(times):
        mid, g = {}, []
        def m(a, b):
            k = (min(a, b), max(a, b))
            if k not in mid:
                mid[k] = len(v)
                v.append(tuple((v[a][i] + v[b][i]) / 2 for i in range(3)))
            return mid[k]
        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            g += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        f = g
    out = os.path.join(tmp, f"series{times}.obj")
    with open(out, "w") as o:
        o.write("".join("v %.17g %.17g %.17g\n" % p for p in v))
        o.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in f))
    return out


def run(cmd):
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p, time.perf_counter() - t


def remesh(mrmesh, mesh, eps1, sampling, tmp):
    out = os.path.join(tmp, "remesh.ply")
    stats = os.path.join(tmp, "stats.json")
    p, wall = run([mrmesh, "remesh", mesh, out, "--eps1", eps1, "--sampling", sampling, "--stats", stats, "--quiet"])
    if p.returncode != 0:
        return {"error": p.stderr.strip(), "exit": p.returncode}
    s = json.load(open(stats))
    s["wall_seconds"] = wall
    c, _ = run([mrmesh, "compare", mesh, out, "--json", "--samples", "300000"])
    if c.returncode == 0:
        d = json.loads(c.stdout)
        s["hausdorff_measured"] = d["hausdorff"]
        s["hausdorff_remesh_to_input"] = d["hausdorff_b_to_a"]
    return s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mrmesh", default="build/mrmesh")
    ap.add_argument("--meshes", default="../shared/meshes")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    args = ap.parse_args()
    results = {"machine": f"{platform.machine()} {os.cpu_count()} cores, {platform.platform()}", "cases": [], "scaling": []}
    with tempfile.TemporaryDirectory() as tmp:
        for name, eps1 in CASES:
            path = os.path.join(args.meshes, name)
            if not os.path.exists(path):
                continue
            for sampling in ["hybrid", "param", "geom"]:
                s = remesh(args.mrmesh, path, eps1, sampling, tmp)
                s.update({"mesh": name, "eps1": eps1, "sampling_strategy": sampling})
                results["cases"].append(s)
                print(name, sampling, s.get("level"), s.get("base_faces"), s.get("wall_seconds"), file=sys.stderr)
        for name in SCALING:
            path = os.path.join(args.meshes, name)
            if os.path.exists(path):
                s = remesh(args.mrmesh, path, "0.5%", "hybrid", tmp)
                s["mesh"] = name
                results["scaling"].append(s)
        results["size_series"] = []
        name, steps = SIZE_SERIES
        path = os.path.join(args.meshes, name)
        for times in range(steps) if os.path.exists(path) else []:
            series = midpoint_subdivided_obj(args.mrmesh, path, times, tmp)
            if series is None:
                break
            s = remesh(args.mrmesh, series, "0.5%", "hybrid", tmp)
            s["mesh"] = f"{name} split {times}x"
            results["size_series"].append(s)
            print(s["mesh"], s.get("input_faces"), s.get("wall_seconds"), file=sys.stderr)
    json.dump(results, open(os.path.join(args.out, "results.json"), "w"), indent=1)

    lines = ["# Remesher benchmark", "", f"Machine: {results['machine']}. Generated by `bench/remesh/run.py`.", "",
             "Paper (Table 2, SGI Onyx, 1995): bunny 69,473 faces → 88 tiles, 162 base triangles, J = 5 at ε1 = 0.5%, 33.5 min; "
             "holes3 11,776 faces → 31 tiles, 70 base triangles, J = 4 at 0.5%; cat 698 faces → 7 tiles, 9 triangles, J = 6 at 1%.", "",
             "| mesh | faces | ε1 | sampling | tiles | base faces | J | remesh faces | ε1 achieved / requested | measured Hausdorff / ε1 | area spread (std/mean) | seconds (tiles / paths / straighten / param / resample / total) | wall s | peak MB |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in results["cases"]:
        if "error" in s:
            lines.append(f"| {s['mesh']} | | {s['eps1']} | {s['sampling_strategy']} | failed: {s['error'][:120]} |||||||||")
            continue
        sec = s["seconds"]
        stages = stage_seconds(sec)
        lines.append(f"| {s['mesh']} | {s['input_faces']} | {s['eps1']} | {s['sampling_strategy']} | {s['tiles']} | {s['base_faces']} | {s['level']} | "
                     f"{s['remesh_faces']} | {s['eps1_achieved'] / s['eps1_requested']:.3f} | "
                     f"{s.get('hausdorff_measured', float('nan')) / s['eps1_requested']:.3f} | {s['area_spread']['stddev_over_mean']:.2f} | {stages} | {s['wall_seconds']:.2f} | {s['peak_memory_bytes'] / 2**20:.0f} |")
    lines += ["", "## Time against input size (hybrid, ε1 = 0.5%)", "", "| mesh | faces | base faces | J | total s | s per 1k faces |", "|---|---|---|---|---|---|"]
    for s in results["scaling"]:
        if "error" in s:
            lines.append(f"| {s['mesh']} | failed: {s['error'][:120]} |||||")
            continue
        tot = s["seconds"]["total"]
        lines.append(f"| {s['mesh']} | {s['input_faces']} | {s['base_faces']} | {s['level']} | {tot:.2f} | {1000 * tot / s['input_faces']:.3f} |")
    lines += ["", f"## One surface at growing resolution ({SIZE_SERIES[0]} split 4-to-1, hybrid, ε1 = 0.5%)", "",
              "The same surface and tolerance at 1, 4 and 16 times the faces. Time per face stays flat or grows slowly when the work is O(n log n). The finer meshes get more tiles (site selection works on faces, not on the surface), and so a larger K⁰ at a lower J.", "",
              "| mesh | faces | base faces | J | seconds (tiles / paths / straighten / param / resample / total) | s per 1k faces | peak MB |",
              "|---|---|---|---|---|---|---|"]
    for s in results.get("size_series", []):
        if "error" in s:
            lines.append(f"| {s['mesh']} | failed: {s['error'][:120]} ||||||")
            continue
        sec = s["seconds"]
        stages = stage_seconds(sec)
        lines.append(f"| {s['mesh']} | {s['input_faces']} | {s['base_faces']} | {s['level']} | {stages} | "
                     f"{1000 * sec['total'] / s['input_faces']:.3f} | {s['peak_memory_bytes'] / 2**20:.0f} |")
    open(os.path.join(args.out, "RESULTS.md"), "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

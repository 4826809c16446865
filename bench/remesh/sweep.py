#!/usr/bin/env python3
"""Remesher sweep over every mesh of ../shared/meshes (and the synthetic hard cases of
bench/remesh/make_hard.py when their folder is given). Run by hand from the repository root:

    python3 bench/remesh/sweep.py --label after [--mrmesh build/mrmesh] [--meshes ../shared/meshes]
        [--extra bench/remesh/hard] [--timeout 300] [--only NAME ...]

For each mesh `mrmesh check` decides whether it is manifold after cleaning; those are remeshed
at the issue's tolerance (scans and smooth shapes at eps1 = 0.25%, CAD, hard-surface and game
assets at 0.5%) with --stats, and the remesh is measured against the input with the
independent `mrmesh compare`. Then the default `mrmesh encode IN OUT.mrm` runs on it. Results
go to sweep-LABEL.json beside this file and a table to SWEEP.md (one section per label).
"""
import argparse, json, os, platform, subprocess, sys, tempfile, time

SMOOTH = {  # scans and smooth organic shapes: eps1 0.25%
    "alligator.obj", "amo.off", "armadillo.obj", "bunny.ply", "bunny_closed_pmp.off", "bunny_dirty_trimesh.ply",
    "bunny_npm_lowres.obj", "camelhead.off", "cat_head.obj", "cow.obj", "double_torus.obj", "elephant_pmp.off",
    "face.obj", "fertility.off", "gargoyle.obj", "holes3.off", "homer.obj", "horse.ply", "kitten.obj",
    "max_planck_decimated.obj", "rocker_arm.obj", "spot.obj", "torus.obj", "drc_bunny_gltf.drc",
}
MESH_EXT = (".obj", ".ply", ".off", ".stl", ".glb", ".gltf", ".drc")


def inputs(folder):
    out = []
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        if os.path.isdir(path):
            for sub in sorted(os.listdir(path)):
                if sub.endswith((".gltf", ".glb")):
                    out.append((name + "/" + sub, os.path.join(path, sub)))
        elif name.endswith(MESH_EXT):
            out.append((name, path))
    return out


def run(cmd, timeout):
    t = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return p, time.perf_counter() - t
    except subprocess.TimeoutExpired:
        return None, time.perf_counter() - t


def one(mrmesh, name, path, timeout, tmp):
    row = {"mesh": name}
    p, _ = run([mrmesh, "check", path, "--json"], 120)
    if p is None or not p.stdout.strip():
        row["status"] = "check failed: " + (p.stderr.strip()[-200:] if p else "timeout")
        return row
    c = json.loads(p.stdout)
    row["faces"] = c.get("faces")
    row["components"] = c.get("components")
    row["genus"] = c.get("genus")
    if p.returncode != 0:
        row["status"] = "refused by check: " + (p.stderr.strip() or "(no message)")[-160:]
        return row
    base = os.path.basename(name)
    eps1 = "0.25%" if base in SMOOTH else "0.5%"
    row["eps1"] = eps1
    out = os.path.join(tmp, "remesh.ply")
    stats = os.path.join(tmp, "stats.json")
    if os.path.exists(stats):
        os.remove(stats)
    r, wall = run([mrmesh, "remesh", path, out, "--eps1", eps1, "--stats", stats, "--quiet"], timeout)
    row["remesh_seconds"] = round(wall, 2)
    if r is None:
        row["status"] = f"remesh timeout > {timeout} s"
    elif r.returncode != 0:
        row["status"] = "remesh exit %d: %s" % (r.returncode, (r.stderr.strip() or "(no message)")[-300:])
    else:
        s = json.load(open(stats))
        for k in ("tiles", "base_faces", "level", "remesh_faces", "eps1_requested", "eps1_achieved", "diagonal",
                  "used_trivial_base", "fallback_reason", "peak_memory_bytes", "refinement"):
            if k in s:
                row[k] = s[k]
        m, _ = run([mrmesh, "compare", path, out, "--json", "--samples", "200000"], 600)
        if m is not None and m.returncode == 0:
            row["hausdorff_measured"] = json.loads(m.stdout)["hausdorff"]
        row["status"] = "ok"
    e, ewall = run([mrmesh, "encode", path, os.path.join(tmp, "out.mrm"), "--quiet"], timeout)
    row["encode_seconds"] = round(ewall, 2)
    row["encode"] = "timeout" if e is None else ("ok" if e.returncode == 0 else
                                                 "exit %d: %s" % (e.returncode, e.stderr.strip()[-200:]))
    return row


def cell(row):
    f = row.get("faces") or 0
    b = row.get("base_faces")
    ok = row.get("status") == "ok"
    ach = row.get("eps1_achieved")
    req = row.get("eps1_requested")
    meas = row.get("hausdorff_measured")
    flags = []
    if ok:
        if row.get("used_trivial_base"):
            flags.append("K0=M")
        if f > 400 and b and b * 4 > f:
            flags.append("base>F/4")
        if row.get("remesh_faces", 0) > 100 * f:
            flags.append(">100F")
        if (row.get("level") or 0) > 7:
            flags.append("J>7")
        if meas is not None and ach is not None and meas > ach * (1 + 1e-6) + 1e-9 * (row.get("diagonal") or 0):
            flags.append("BOUND EXCEEDED")
    cols = [row["mesh"], str(f), str(row.get("components", "")), str(row.get("genus", "")), row.get("eps1", ""),
            str(row.get("tiles", "")), str(b if b is not None else ""), str(row.get("level", "")),
            str(row.get("remesh_faces", "")),
            "%.3f" % (ach / req) if ok and req else "",
            "%.3f" % (meas / ach) if ok and meas is not None and ach else "",
            str(row.get("remesh_seconds", "")),
            "%.0f" % (row["peak_memory_bytes"] / 2**20) if "peak_memory_bytes" in row else "",
            row.get("encode", ""), (" ".join(flags) if ok else row.get("status", ""))]
    return "| " + " | ".join(c.replace("|", "/") for c in cols) + " |"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--label")
    ap.add_argument("--table-only", action="store_true", help="only rewrite SWEEP.md from the json files")
    ap.add_argument("--mrmesh", default="build/mrmesh")
    ap.add_argument("--meshes", default="../shared/meshes")
    ap.add_argument("--extra", default=None)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--note", default="", help="a paragraph printed under the label's heading in SWEEP.md")
    args = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    if args.table_only:
        write_table(here)
        return
    if not args.label:
        ap.error("--label is required")
    items = inputs(args.meshes)
    if args.extra and os.path.isdir(args.extra):
        items += inputs(args.extra)
    if args.only:
        items = [i for i in items if any(o in i[0] for o in args.only)]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, path in items:
            row = one(args.mrmesh, name, path, args.timeout, tmp)
            print(cell(row), flush=True)
            rows.append(row)
    machine = f"{platform.machine()} {os.cpu_count()} cores"
    json.dump({"label": args.label, "machine": machine, "note": args.note, "rows": rows},
              open(os.path.join(here, f"sweep-{args.label}.json"), "w"), indent=1)
    write_table(here)


def write_table(here):
    """SWEEP.md: every label's table, from the json files beside this script."""
    sections = []
    files = [fn for fn in os.listdir(here) if fn.startswith("sweep-") and fn.endswith(".json")]
    runs = [json.load(open(os.path.join(here, fn))) for fn in sorted(files)]
    # A run's optional "sequence" puts it first (newest first); the others keep the file order.
    for d in sorted(runs, key=lambda d: -d.get("sequence", 0)):
        head = ("| mesh | faces | comps | genus | ε1 | tiles | base faces | J | remesh faces | achieved/ε1 | "
                "measured/achieved | remesh s | peak MB | default encode | notes |\n" + "|---" * 15 + "|")
        note = d.get("note", "") + "\n\n" if d.get("note") else ""
        sections.append(f"## {d['label']} ({d['machine']})\n\n{note}{head}\n" + "\n".join(cell(r) for r in d["rows"]))
    open(os.path.join(here, "SWEEP.md"), "w").write(
        "# Remesher sweep over the shared meshes\n\nGenerated by `bench/remesh/sweep.py` (see its docstring). "
        "Notes flag what the issue's targets forbid: K0=M (one-level file), base>F/4 (base complex above a quarter "
        "of the input's faces, inputs over 400 faces), >100F (remesh above 100 times the input), and a measured "
        "Hausdorff distance above the stored bound.\n\n" + "\n\n".join(sections) + "\n")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Codec benchmark (Eck et al. Appendix A, Table 3). Run by hand from the repository root:

    python3 bench/codec/run.py [--mrmesh build/mrmesh] [--meshes ../shared/meshes] [--out bench/codec]

1. Table 3: bunny.ply at eps1 = 0.5% and eps2 = 0.07%, 0.7%, 1.5%, both wavelet families: kept
   coefficients, faces of the adaptive decode, bytes, stored bound, encode time.
2. Bound honesty: for several shared meshes, every checkpoint is decoded from its byte prefix
   (`mrmesh decode --bytes`) and measured against the original input with the independent
   `mrmesh compare`; measured / stored bound must be <= 1.
3. Decoder speed, with build/bench/decode-speed (full-resolution synthesis, one thread, and
   Draco's decoder on the same mesh).
Writes RESULTS.md and results.json beside this file.
"""
import argparse, json, os, platform, subprocess, sys, tempfile, time

# The paper's Table 1 (cat, eps1 = 1%): (coefficients, triangles) per eps2 and strategy.
TABLE1_PAPER = {"0.5%": {"geom": (2679, 5422), "hybrid": (1768, 3562), "param": (2224, 4502)},
                "1%": {"geom": (1100, 2180), "hybrid": (795, 1591), "param": (1044, 2079)},
                "2%": {"geom": (416, 809), "hybrid": (385, 758), "param": (455, 881)},
                "5%": {"geom": (112, 223), "hybrid": (130, 245), "param": (143, 302)}}
PAPER = {"0.07%": (18636, 37598), "0.7%": (2268, 4639), "1.5%": (952, 1921)}
HONESTY = [("bunny.ply", "0.5%"), ("holes3.off", "0.5%"), ("cat_head.obj", "1%"), ("fertility.off", "0.5%"),
           ("horse.ply", "0.5%"), ("spot.obj", "0.5%")]


def run(cmd):
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p, time.perf_counter() - t


def encode(mrmesh, mesh, eps1, eps2, wavelet, tmp, sampling="hybrid"):
    out = os.path.join(tmp, "m.mrm")
    stats = os.path.join(tmp, "stats.json")
    p, wall = run([mrmesh, "encode", mesh, out, "--eps1", eps1, "--eps2", eps2, "--wavelet", wavelet, "--sampling", sampling,
                   "--stats", stats, "--quiet"])
    if p.returncode != 0:
        return None, {"error": p.stderr.strip()}
    s = json.load(open(stats))
    s["wall_seconds"] = wall
    return out, s


def honesty(mrmesh, mesh, mrm, stats, tmp, samples):
    rows = []
    for k, c in enumerate(stats["checkpoints"]):
        dec = os.path.join(tmp, f"cp{k}.ply")
        p, _ = run([mrmesh, "decode", mrm, dec, "--bytes", str(c["bytes"]), "--quiet"])
        if p.returncode != 0:
            rows.append({"checkpoint": k, "error": p.stderr.strip()})
            continue
        q, _ = run([mrmesh, "compare", mesh, dec, "--json", "--samples", str(samples)])
        d = json.loads(q.stdout)
        rows.append({"checkpoint": k, "faces": c["faces"], "coefficients": c["coefficients"], "bytes": c["bytes"],
                     "bound": c["error_bound"], "measured": d["hausdorff"], "ratio": d["hausdorff"] / c["error_bound"]})
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mrmesh", default="build/mrmesh")
    ap.add_argument("--speed", default="build/bench/decode-speed")
    ap.add_argument("--meshes", default="../shared/meshes")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--samples", type=int, default=200000)
    args = ap.parse_args()
    res = {"machine": f"{platform.machine()} {os.cpu_count()} cores, {platform.platform()}", "table1": [], "table3": [], "honesty": [], "speed": []}
    bunny = os.path.join(args.meshes, "bunny.ply")
    with tempfile.TemporaryDirectory() as tmp:
        for wavelet in ["lifted", "lazy"]:
            for eps2 in ["0.07%", "0.7%", "1.5%"]:
                mrm, s = encode(args.mrmesh, bunny, "0.5%", eps2, wavelet, tmp)
                s.update({"wavelet": wavelet, "eps2_setting": eps2})
                res["table3"].append(s)
                print("table3", wavelet, eps2, s.get("coefficients"), s.get("faces"), s.get("bytes"), file=sys.stderr)
                if mrm and wavelet == "lifted" and os.path.exists(args.speed):
                    p, _ = run([args.speed, mrm])
                    if p.returncode == 0:
                        r = json.loads(p.stdout)
                        r["eps2_setting"] = eps2
                        res["speed"].append(r)
        cat = os.path.join(args.meshes, "cat_head.obj")
        if not os.path.exists(cat):
            cat = os.path.join("data", "cat_head.obj")
        for eps2 in TABLE1_PAPER:
            for sampling in ["geom", "hybrid", "param"]:
                _, s = encode(args.mrmesh, cat, "1%", eps2, "lifted", tmp, sampling)
                s.update({"eps2_setting": eps2, "sampling_setting": sampling})
                res["table1"].append(s)
                print("table1", eps2, sampling, s.get("coefficients"), s.get("faces"), file=sys.stderr)
        for name, eps1 in HONESTY:
            path = os.path.join(args.meshes, name)
            if not os.path.exists(path):
                path = os.path.join("data", name)
                if not os.path.exists(path):
                    continue
            mrm, s = encode(args.mrmesh, path, eps1, "0.7%", "lifted", tmp)
            if not mrm:
                res["honesty"].append({"mesh": name, "error": s["error"]})
                continue
            rows = honesty(args.mrmesh, path, mrm, s, tmp, args.samples)
            res["honesty"].append({"mesh": name, "eps1": eps1, "eps2": "0.7%", "diagonal": s["diagonal"], "rows": rows})
            print("honesty", name, max(r.get("ratio", 0) for r in rows), file=sys.stderr)
    json.dump(res, open(os.path.join(args.out, "results.json"), "w"), indent=1)

    L = ["# Codec benchmark", "", f"Machine: {res['machine']}. Generated by `bench/codec/run.py`.", "",
         "## Table 3: bunny, ε1 = 0.5%", "",
         "Paper (Table 3; remesh of 165,888 faces): ε2 = 0.07% → 18,636 coefficients / 37,598 faces; 0.7% → 2,268 / 4,639; 1.5% → 952 / 1,921.", "",
         "| wavelet | ε2 | base faces | J | remesh faces | coefficients (paper) | faces (paper) | faces / coefficient | bytes | bytes / coefficient | bound (% diag) | ε2 achieved / requested | quantization step (% diag) | encode s (analysis + compression + checkpoints) | wall s |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in res["table3"]:
        if "error" in s:
            L.append(f"| {s['wavelet']} | {s['eps2_setting']} | failed: {s['error'][:100]} |||||||||||||")
            continue
        pc, pf = PAPER[s["eps2_setting"]]
        sec = s["seconds"]
        codec = sec.get("analysis", 0) + sec.get("compression", 0) + sec.get("checkpoints", 0) + sec.get("entropy_coding", 0)
        L.append(f"| {s['wavelet']} | {s['eps2_setting']} | {s['base_faces']} | {s['level']} | {s['remesh_faces']} | {s['coefficients']} ({pc}) | {s['faces']} ({pf}) | "
                 f"{s['faces'] / max(s['coefficients'], 1):.2f} | {s['bytes']} | {8 * s['bytes'] / max(s['coefficients'], 1):.1f} bits | {100 * s['eps_bound'] / s['diagonal']:.3f}% | "
                 f"{s['eps2_achieved'] / s['eps2']:.3f} | {100 * s['quantization_step'] / s['diagonal']:.4f}% | {codec:.2f} | {s['wall_seconds']:.1f} |")
    L += ["", "## Table 1: sampling strategies on the cat (cat_head.obj, ε1 = 1%, lifted wavelets)", "",
          "(coefficients) [faces of the adaptive decode]; the paper's numbers after the slash. Our bounds are percentages of the bounding-box diagonal.", "",
          "| ε2 | geometric | hybrid | parametric | J (geom / hybrid / param) |", "|---|---|---|---|---|"]
    for eps2 in TABLE1_PAPER:
        cells, levels = [], []
        for sampling in ["geom", "hybrid", "param"]:
            s = next(x for x in res["table1"] if x["eps2_setting"] == eps2 and x["sampling_setting"] == sampling)
            pc, pf = TABLE1_PAPER[eps2][sampling]
            if "error" in s:
                cells.append("failed")
                levels.append("-")
            else:
                cells.append(f"({s['coefficients']}) [{s['faces']}] / ({pc}) [{pf}]")
                levels.append(str(s["level"]))
        L.append(f"| {eps2} | " + " | ".join(cells) + f" | {' / '.join(levels)} |")
    L += ["", "## Bound honesty (ε2 = 0.7%, lifted): measured Hausdorff / stored bound at every checkpoint", "",
          "Each checkpoint decoded from its byte prefix and measured against the original input by `mrmesh compare` "
          f"({args.samples} area samples per surface plus all vertices).", "",
          "| mesh | ε1 | checkpoints | max ratio | min ratio | final bound (% diag) | final measured (% diag) | final faces | final bytes |", "|---|---|---|---|---|---|---|---|---|"]
    for h in res["honesty"]:
        if "error" in h:
            L.append(f"| {h['mesh']} | failed: {h['error'][:100]} ||||||||")
            continue
        rows = [r for r in h["rows"] if "ratio" in r]
        last = rows[-1]
        L.append(f"| {h['mesh']} | {h['eps1']} | {len(rows)} | {max(r['ratio'] for r in rows):.3f} | {min(r['ratio'] for r in rows):.3f} | "
                 f"{100 * last['bound'] / h['diagonal']:.3f}% | {100 * last['measured'] / h['diagonal']:.3f}% | {last['faces']} | {last['bytes']} |")
    if res["speed"]:
        L += ["", "## Decoder speed (one thread)", "",
              "| ε2 | output | triangles | mrmesh ms | mrmesh Mtri/s | Draco ms (same mesh, qp 14) | Draco Mtri/s |", "|---|---|---|---|---|---|---|"]
        for r in res["speed"]:
            for mode in r["modes"]:
                L.append(f"| {r['eps2_setting']} | {mode['name']} | {mode['triangles']} | {mode['ms']:.3f} | {mode['mtri_per_s']:.1f} | "
                         f"{mode.get('draco_ms', float('nan')):.3f} | {mode.get('draco_mtri_per_s', float('nan')):.1f} |")
    open(os.path.join(args.out, "RESULTS.md"), "w").write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()

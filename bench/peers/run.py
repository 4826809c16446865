#!/usr/bin/python3
"""Comparisons with peer codecs (issue 7). Run by hand from the repository root, with Debian's
python3 (/usr/bin/python3: python3-matplotlib; see scripts/setup-bench.sh):

    /usr/bin/python3 bench/peers/run.py [MESH ...] [--quick] [--shared DIR] [--report-only]

With no MESH it runs DEFAULT_MESHES from --shared (default ../shared/meshes). For every mesh:

1. mrmesh at a sweep of eps1 (small eps2): every checkpoint's byte prefix of the one progressive
   file is a rate point (`mrmesh decode --bytes`).
2. Draco alone: draco_encoder -cl 10 -qp 5..14 of the original (as float32 PLY).
3. meshoptimizer simplification (gltfpack -si R) followed by Draco at a few qp.
4. meshoptimizer simplification followed by meshopt compression (gltfpack -si R -cc -vp N).

Every output is decoded by its own decoder and measured against the ORIGINAL mesh file with
`mrmesh compare` at two seeds (Hausdorff: the larger of the two, since each sampled maximum is
a lower bound of the true one; RMS: the mean), and timed (encode once; decode best of 3 CLI
runs, plus an in-process decode: build/bench/peer-decode for .mrm and .drc, the meshopt
decoder inside node for gltfpack's files). Results are merged per mesh into results.json;
RESULTS.md and the plots docs/images/rd-<mesh>-{psnr,hausdorff}.png are written from it.
"""
import argparse, json, math, os, platform, shutil, struct, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_MESHES = ["bunny.ply", "fertility.off", "spot.obj", "horse.ply"]
TARGET_PSNR = [50, 55, 60, 65]
LARGE = 10000  # triangles: outputs this large enter the median decode speeds

# Sweeps: (full, --quick). eps2 is small against eps1, so that the checkpoints reach the remesh's
# own error; the coarser --mrmesh-only curves (see bench/peers/RESULTS.md) trade that for bytes.
SWEEPS = {
    "eps1": (["1%", "0.5%", "0.25%"], ["0.5%"]),
    "eps2": ("0.05%", "0.05%"),
    "draco_qp": (list(range(5, 15)), [6, 8, 10, 12, 14]),
    "ratios": ([0.5, 0.25, 0.1, 0.05, 0.025, 0.01], [0.25, 0.05, 0.01]),
    "simplify_draco_qp": ([11, 14], [12]),
    # meshopt also at ratio 1 (no simplification): its best quality point.
    "meshopt_ratios": ([1.0, 0.5, 0.25, 0.1, 0.05, 0.025, 0.01], [1.0, 0.25, 0.05, 0.01]),
    "meshopt_vp": ([14, 16], [14]),
}


def fail(message):
    print(f"bench/peers: {message}", file=sys.stderr)
    sys.exit(1)


def progress(message):
    print(f"[{time.strftime('%H:%M:%S')}] {message}", file=sys.stderr, flush=True)


def run(cmd, what=None):
    """Runs cmd, returns (stdout, wall seconds); exits with the tool's message on failure when
    `what` names the step, else returns (None, error text)."""
    t = time.perf_counter()
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    wall = time.perf_counter() - t
    if p.returncode != 0:
        message = (p.stderr.strip() or p.stdout.strip())[-400:]
        if what:
            fail(f"{what} failed ({' '.join(map(str, cmd))}): {message}")
        return None, message
    return p.stdout, wall


def best_wall(cmd, repetitions=3):
    """Best wall time of repeated runs: the machine is shared, so the minimum is the least noisy."""
    return min(run(cmd, "decode")[1] for _ in range(repetitions))


class Tools:
    def __init__(self, args):
        self.mrmesh = os.path.abspath(args.mrmesh)
        self.peer_decode = os.path.abspath(args.peer_decode)
        self.decode_speed = os.path.join(os.path.dirname(self.peer_decode), "decode-speed")
        self.gltfpack = os.path.join(HERE, "node_modules", ".bin", "gltfpack")
        self.meshopt_decode = os.path.join(HERE, "meshopt-decode.mjs")
        for path, hint in [(self.mrmesh, "build mrmesh (cmake --build build)"),
                           (self.peer_decode, "build bench/peer-decode (cmake --build build)"),
                           (self.decode_speed, "build bench/decode-speed (cmake --build build)"),
                           (self.gltfpack, "run scripts/setup-bench.sh (npm ci in bench/peers)")]:
            if not os.access(path, os.X_OK):
                fail(f"{path} not found: {hint}")
        for tool in ["draco_encoder", "draco_decoder", "node"]:
            if not shutil.which(tool):
                fail(f"{tool} not on PATH: run scripts/setup-bench.sh (Debian packages draco, nodejs)")
        self.samples, self.threads = args.samples, args.threads

    def compare(self, original, decoded):
        """Distances at seeds 1 and 2. Returns the measured point and the seed disagreement."""
        d = []
        for seed in (1, 2):
            out, _ = run([self.mrmesh, "compare", original, decoded, "--json", "--samples", self.samples,
                          "--seed", seed, "--threads", self.threads], "mrmesh compare")
            d.append(json.loads(out))
        h = max(x["hausdorff_fraction"] for x in d)
        rms = sum(x["rms_fraction"] for x in d) / 2
        spread = lambda k: abs(d[0][k] - d[1][k]) / max(d[0][k], d[1][k], 1e-300)
        return {"hausdorff_fraction": h, "rms_fraction": rms, "psnr": 20 * math.log10(1 / rms) if rms > 0 else None,
                "seed_spread_hausdorff": spread("hausdorff_fraction"), "seed_spread_rms": spread("rms_fraction"),
                "diagonal": d[0]["diagonal"]}

    def peer_decode_ms(self, path, prefix=None):
        out, _ = run([self.peer_decode, path, 5] + ([prefix] if prefix else []), "peer-decode")
        return json.loads(out)


# --- inputs ------------------------------------------------------------------------------------

def read_mrmesh_ply(path):
    """Positions and faces of the binary PLY `mrmesh convert` writes (double xyz, uchar/uint lists)."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    nv = int(next(l for l in header if l.startswith("element vertex")).split()[2])
    nf = int(next(l for l in header if l.startswith("element face")).split()[2])
    if "property double x" not in header or "property list uchar uint vertex_indices" not in header:
        fail(f"{path}: unexpected PLY layout from mrmesh convert")
    xyz = struct.unpack_from(f"<{3 * nv}d", data, end)
    faces, at = [], end + 24 * nv
    for _ in range(nf):
        n = data[at]
        faces.append(struct.unpack_from(f"<{n}I", data, at + 1))
        at += 1 + 4 * n
    return xyz, faces


def prepare_inputs(tools, original, work):
    """The original as float32 PLY (what draco_encoder reads) and as OBJ with 9 significant digits
    (what gltfpack reads; mrmesh convert's glTF would carry computed normals, which would cost
    the peers bytes for an attribute the others do not store). Every measurement is against the
    original file itself; the conversion error is recorded as `input_psnr`."""
    double_ply = os.path.join(work, "original-double.ply")
    run([tools.mrmesh, "convert", original, double_ply, "--quiet"], "mrmesh convert")
    xyz, faces = read_mrmesh_ply(double_ply)
    nv = len(xyz) // 3
    ply, obj = os.path.join(work, "original.ply"), os.path.join(work, "original.obj")
    with open(ply, "wb") as f:
        f.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\n"
                f"property float z\nelement face {len(faces)}\nproperty list uchar uint vertex_indices\nend_header\n".encode())
        f.write(struct.pack(f"<{3 * nv}f", *xyz))
        for face in faces:
            f.write(struct.pack(f"<B{len(face)}I", len(face), *face))
    with open(obj, "w") as f:
        f.writelines(f"v {xyz[3 * i]:.9g} {xyz[3 * i + 1]:.9g} {xyz[3 * i + 2]:.9g}\n" for i in range(nv))
        f.writelines("f " + " ".join(str(i + 1) for i in face) + "\n" for face in faces)
    return ply, obj, len(faces)


def ply_faces(path):
    with open(path, "rb") as f:
        for line in f:
            if line.startswith(b"element face"):
                return int(line.split()[2])
            if line.startswith(b"end_header"):
                return 0


# --- methods: each returns a list of measured points -------------------------------------------

def point(method, curve, params, nbytes, faces, dist, encode_s, decode_cli_s, decode_inproc_ms, **extra):
    p = {"method": method, "curve": curve, "params": params, "bytes": nbytes, "faces": faces, **dist,
         "encode_s": encode_s, "decode_cli_s": decode_cli_s, "decode_inproc_ms": decode_inproc_ms}
    p.update(extra)
    return p


def mrmesh_points(tools, original, work, eps1, eps2):
    """One progressive file per eps1; each checkpoint's byte prefix is a point of the same file."""
    mrm, stats = os.path.join(work, "m.mrm"), os.path.join(work, "m.json")
    out, wall = run([tools.mrmesh, "encode", original, mrm, "--eps1", eps1, "--eps2", eps2, "--stats", stats, "--quiet"])
    if out is None:
        progress(f"  mrmesh eps1 {eps1}: encode failed: {wall}")
        return [], {"eps1": eps1, "eps2": eps2, "error": wall}
    s = json.load(open(stats))
    points = []
    for k, c in enumerate(s["checkpoints"]):
        dec = os.path.join(work, "m.ply")
        cmd = [tools.mrmesh, "decode", mrm, dec, "--bytes", c["bytes"], "--quiet"]
        decode_s = best_wall(cmd)
        inproc = tools.peer_decode_ms(mrm, c["bytes"])
        curve = f"mrmesh ε1 {eps1}" + (f", ε2 {eps2}" if eps2 != SWEEPS["eps2"][0] else "")
        points.append(point("mrmesh", curve, {"eps1": eps1, "eps2": eps2, "checkpoint": k},
                            c["bytes"], ply_faces(dec), tools.compare(original, dec), wall, decode_s, inproc["ms"],
                            bound_fraction=c["error_bound"] / s["diagonal"], file_bytes=s["bytes"]))
    progress(f"  mrmesh eps1 {eps1}: {len(points)} checkpoints, {s['bytes']} bytes, best PSNR "
             f"{max(p['psnr'] for p in points):.1f} dB, encode {wall:.1f} s")
    info = {"eps1": eps1, "eps2": eps2, "level": s["level"], "base_faces": s["base_faces"], "bytes": s["bytes"],
            "encode_s": wall, "peak_memory_bytes": s.get("peak_memory_bytes")}
    return points, info


def draco_point(tools, original, ply, work, qp, method, curve, params, pre_encode_s=0.0):
    """draco_encoder -cl 10 of a float32 PLY, decoded by draco_decoder, measured against the original."""
    drc, dec = os.path.join(work, "d.drc"), os.path.join(work, "d.ply")
    _, enc = run(["draco_encoder", "-i", ply, "-o", drc, "-cl", 10, "-qp", qp], "draco_encoder")
    decode_s = best_wall(["draco_decoder", "-i", drc, "-o", dec])
    inproc = tools.peer_decode_ms(drc)
    return point(method, curve, {**params, "qp": qp}, os.path.getsize(drc), ply_faces(dec),
                 tools.compare(original, dec), pre_encode_s + enc, decode_s, inproc["ms"])


def draco_points(tools, original, ply, work, qps):
    pts = [draco_point(tools, original, ply, work, q, "draco", "Draco -cl 10", {}) for q in qps]
    progress(f"  Draco qp {qps[0]}..{qps[-1]}: {pts[0]['bytes']}..{pts[-1]['bytes']} bytes")
    return pts


def meshopt_decode(tools, glb, out_ply):
    """The node decoder: wall time (with node start-up) and its in-process decode time."""
    cmd = ["node", tools.meshopt_decode, glb, out_ply, 5]
    out, _ = run(cmd, "meshopt-decode.mjs")
    return best_wall(cmd), json.loads(out)


def gltfpack(tools, obj, glb, ratio, flags):
    # -se 1 lifts gltfpack's default 1% error limit so that the ratio is what is reached.
    cmd = [tools.gltfpack, "-i", obj, "-o", glb] + (["-si", ratio, "-se", 1] if ratio < 1 else []) + flags
    return run(cmd, "gltfpack")[1]


def simplify_draco_points(tools, original, obj, work, ratios, qps):
    """Simplification without quantization (-noq keeps float positions and no extensions), then
    Draco at each qp; the simplification time is part of every point's encode time."""
    pts = []
    for r in ratios:
        glb, ply = os.path.join(work, "s.glb"), os.path.join(work, "s.ply")
        enc = gltfpack(tools, obj, glb, r, ["-noq"])
        meshopt_decode(tools, glb, ply)
        for q in qps:
            pts.append(draco_point(tools, original, ply, work, q, "simplify+draco", "meshopt simplify + Draco",
                                   {"ratio": r}, enc))
        progress(f"  simplify {r} + Draco: {pts[-1]['faces']} faces, {pts[-1]['bytes']} bytes at qp {qps[-1]}")
    return pts


def simplify_meshopt_points(tools, original, obj, work, ratios, vps):
    pts = []
    for vp in vps:
        for r in ratios:
            glb, ply = os.path.join(work, "c.glb"), os.path.join(work, "c.ply")
            enc = gltfpack(tools, obj, glb, r, ["-cc", "-vp", vp])
            decode_s, d = meshopt_decode(tools, glb, ply)
            pts.append(point("simplify+meshopt", f"meshopt simplify + compress (-vp {vp})", {"ratio": r, "vp": vp},
                             os.path.getsize(glb), d["triangles"], tools.compare(original, ply), enc, decode_s,
                             d["decode_ms"]))
        progress(f"  simplify + meshopt -vp {vp}: {pts[-len(ratios)]['bytes']}..{pts[-1]['bytes']} bytes")
    return pts


def bench_mesh(tools, path, sweeps):
    name = os.path.basename(path)
    progress(f"{name}")
    with tempfile.TemporaryDirectory() as work:
        ply, obj, faces = prepare_inputs(tools, path, work)
        entry = {"mesh": name, "path": path, "faces": faces, "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                 "input_psnr_float32": tools.compare(path, ply)["psnr"], "mrmesh_files": [], "points": []}
        for eps1 in sweeps["eps1"]:
            pts, info = mrmesh_points(tools, path, work, eps1, sweeps["eps2"])
            entry["points"] += pts
            entry["mrmesh_files"].append(info)
        entry["points"] += draco_points(tools, path, ply, work, sweeps["draco_qp"])
        entry["points"] += simplify_draco_points(tools, path, obj, work, sweeps["ratios"], sweeps["simplify_draco_qp"])
        entry["points"] += simplify_meshopt_points(tools, path, obj, work, sweeps["meshopt_ratios"], sweeps["meshopt_vp"])
    return entry


def speed_pass(tools, path, repetitions):
    """Decode speed with more repetitions than the sweep affords, on three files of one mesh:
    mrmesh's whole file at eps1 0.5% (eps2 0.01%), Draco qp 14 of the original, and meshopt
    (-cc -vp 14, no simplification); plus build/bench/decode-speed, which times Draco on the very
    mesh mrmesh decodes (same triangles, so per-triangle speeds compare like with like)."""
    with tempfile.TemporaryDirectory() as work:
        ply, obj, _ = prepare_inputs(tools, path, work)
        mrm, drc, glb = (os.path.join(work, f) for f in ("m.mrm", "d.drc", "c.glb"))
        run([tools.mrmesh, "encode", path, mrm, "--eps1", "0.5%", "--eps2", SWEEPS["eps2"][0], "--quiet"], "mrmesh encode")
        run(["draco_encoder", "-i", ply, "-o", drc, "-cl", 10, "-qp", 14], "draco_encoder")
        gltfpack(tools, obj, glb, 1.0, ["-cc", "-vp", 14])
        out = os.path.join(work, "out.ply")
        rows = []
        for name, f, cli in [("mrmesh ε1 0.5%", mrm, [tools.mrmesh, "decode", mrm, out, "--quiet"]),
                             ("Draco qp 14", drc, ["draco_decoder", "-i", drc, "-o", out]),
                             ("meshopt -vp 14", glb, ["node", tools.meshopt_decode, glb, out, repetitions])]:
            cli_s = best_wall(cli, max(3, repetitions // 2))
            if f == glb:
                d = json.loads(run(cli, "meshopt-decode.mjs")[0])
                tri, ms = d["triangles"], d["decode_ms"]
            else:
                d = json.loads(run([tools.peer_decode, f, repetitions], "peer-decode")[0])
                tri, ms = d["triangles"], d["ms"]
            rows.append({"file": name, "bytes": os.path.getsize(f), "triangles": tri, "cli_ms": 1e3 * cli_s,
                         "cli_ns_per_tri": 1e9 * cli_s / tri, "inproc_ms": ms, "inproc_ns_per_tri": 1e6 * ms / tri})
        same = json.loads(run([tools.decode_speed, mrm, repetitions], "decode-speed")[0])
        adaptive = next(m for m in same["modes"] if m["name"].startswith("adaptive"))
    progress(f"  speed: " + "; ".join(f"{r['file']} {r['inproc_ns_per_tri']:.0f} ns/tri" for r in rows))
    return {"repetitions": repetitions, "rows": rows, "same_mesh": adaptive}


# --- analysis ----------------------------------------------------------------------------------

METHODS = ["mrmesh", "draco", "simplify+draco", "simplify+meshopt"]
LABELS = {"mrmesh": "mrmesh", "draco": "Draco", "simplify+draco": "simplify + Draco",
          "simplify+meshopt": "simplify + meshopt"}


def pareto(points, key="psnr", higher_better=True):
    """Points no smaller point beats, by increasing bytes."""
    front, best = [], None
    for p in sorted((p for p in points if p.get(key) is not None), key=lambda p: p["bytes"]):
        v = p[key] if higher_better else -p[key]
        if best is None or v > best:
            front.append(p)
            best = v
    return front


def bytes_at_psnr(points, target):
    """Bytes of the method's Pareto front at `target` dB, log-linear between measured points;
    None where the method never reaches it. When even its smallest point exceeds the target,
    that point's bytes (an upper bound: no extrapolation)."""
    front = pareto(points)
    for i, p in enumerate(front):
        if p["psnr"] >= target:
            if i == 0:
                return p["bytes"], True
            q = front[i - 1]
            t = (target - q["psnr"]) / (p["psnr"] - q["psnr"])
            return math.exp(math.log(q["bytes"]) + t * (math.log(p["bytes"]) - math.log(q["bytes"]))), False
    return None, False


def summary(entry):
    rows = []
    for target in TARGET_PSNR:
        row = {"psnr": target}
        for m in METHODS:
            row[m] = bytes_at_psnr([p for p in entry["points"] if p["method"] == m], target)
        peers = [row[m][0] for m in METHODS[1:] if row[m][0] is not None]
        row["best_peer"] = min(peers) if peers else None
        row["ratio"] = row["mrmesh"][0] / row["best_peer"] if row["mrmesh"][0] and row["best_peer"] else None
        # A bound on either side (no extrapolation below a method's smallest output) makes the ratio one too.
        peer_bound = any(row[m][0] == row["best_peer"] and row[m][1] for m in METHODS[1:])
        row["ratio_is"] = "≥" if peer_bound and not row["mrmesh"][1] else "≤" if row["mrmesh"][1] and not peer_bound else \
            "~" if row["mrmesh"][1] else ""
        rows.append(row)
    return rows


def decode_speed(entry):
    """Per method, the output with the most triangles (the largest file among equals): decode ns
    per triangle (CLI to .ply and in-process).
    Also the median ns per triangle over the method's outputs of at least LARGE triangles, where
    fixed costs (process start, headers) no longer dominate: less exposed to one noisy run."""
    rows = []
    median = lambda v: sorted(v)[len(v) // 2] if v else None
    for m in METHODS:
        pts = [p for p in entry["points"] if p["method"] == m]
        if pts:
            p = max(pts, key=lambda p: (p["faces"], p["bytes"]))  # the finest setting
            large = [q for q in pts if q["faces"] >= LARGE]
            rows.append({"method": m, "params": p["params"], "faces": p["faces"], "bytes": p["bytes"],
                         "cli_ms": 1e3 * p["decode_cli_s"], "cli_ns_per_tri": 1e9 * p["decode_cli_s"] / p["faces"],
                         "inproc_ms": p["decode_inproc_ms"], "inproc_ns_per_tri": 1e6 * p["decode_inproc_ms"] / p["faces"],
                         "large_outputs": len(large),
                         "median_cli_ns_per_tri": median([1e9 * q["decode_cli_s"] / q["faces"] for q in large]),
                         "median_inproc_ns_per_tri": median([1e6 * q["decode_inproc_ms"] / q["faces"] for q in large])})
    return rows


# --- outputs -----------------------------------------------------------------------------------

STYLE = {"draco": ("tab:orange", "s"), "simplify+draco": ("tab:green", "^"), "simplify+meshopt": ("tab:red", "D")}
MRMESH_COLOURS = ["tab:blue", "tab:purple", "tab:cyan", "black", "tab:olive", "tab:brown"]


def plot(entry, images):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    stem = os.path.splitext(entry["mesh"])[0]
    for key, ylabel, fname in [("psnr", "PSNR (dB, 20·log10(diagonal / RMS))", "psnr"),
                               ("hausdorff_pct", "Hausdorff distance (% of bounding-box diagonal)", "hausdorff")]:
        fig, ax = plt.subplots(figsize=(8, 5.5), dpi=110)
        value = (lambda p: p["psnr"]) if key == "psnr" else (lambda p: 100 * p["hausdorff_fraction"])
        curves = []
        for p in sorted(entry["points"], key=lambda p: p["method"] != "mrmesh"):  # mrmesh's curves first
            if p["curve"] not in curves:
                curves.append(p["curve"])
        k = 0
        for c in curves:
            pts = sorted((p for p in entry["points"] if p["curve"] == c), key=lambda p: p["bytes"])
            m = pts[0]["method"]
            xs, ys = [p["bytes"] for p in pts], [value(p) for p in pts]
            if m == "mrmesh":  # prefixes of one file: a line through its checkpoints
                ax.plot(xs, ys, "o-", color=MRMESH_COLOURS[k % len(MRMESH_COLOURS)], ms=4, lw=1.6, label=f"{c} (prefixes of one file)")
                k += 1
            elif m == "draco":
                ax.plot(xs, ys, "s-", color=STYLE[m][0], ms=4, lw=1.2, label=f"{c}, qp {pts[0]['params']['qp']}–{pts[-1]['params']['qp']}")
            else:  # a cloud of (ratio, precision) settings and its Pareto front
                colour, marker = STYLE[m]
                alpha = 1.0 if "16" in c or m == "simplify+draco" else 0.55
                ax.scatter(xs, ys, marker=marker, color=colour, s=18, alpha=alpha, label=c)
        for m in ["simplify+draco", "simplify+meshopt"]:
            pts = [p for p in entry["points"] if p["method"] == m]
            front = pareto([dict(p, v=value(p)) for p in pts], "v", key == "psnr")
            if front:
                ax.plot([p["bytes"] for p in front], [p["v"] for p in front], "--", color=STYLE[m][0], lw=1,
                        label=f"{LABELS[m]}: Pareto front")
        ax.set_xscale("log")
        if key == "psnr":
            for t in TARGET_PSNR:
                ax.axhline(t, color="grey", lw=0.5, ls=":")
        else:
            ax.set_yscale("log")
        ax.set_xlabel("bytes")
        ax.set_ylabel(ylabel)
        ax.set_title(f"{entry['mesh']} ({entry['faces']:,} faces): rate–distortion")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=7.5, loc="upper left" if key == "psnr" else "lower left")
        fig.tight_layout()
        fig.savefig(os.path.join(images, f"rd-{stem}-{fname}.png"))
        plt.close(fig)


def fmt_bytes(v):
    if v is None or v[0] is None:
        return "—"
    return ("≤ " if v[1] else "") + f"{v[0]:,.0f}"


def versions(tools):
    lock = json.load(open(os.path.join(HERE, "package-lock.json")))["packages"]
    npm = ", ".join(f"{k.split('/')[-1]} {v['version']}" for k, v in lock.items() if k)
    draco = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "draco"], capture_output=True, text=True).stdout
    node = subprocess.run(["node", "--version"], capture_output=True, text=True).stdout.strip()
    return f"draco (Debian) {draco}; npm: {npm}; node {node}"


def write_results_md(res, path):
    L = ["# Comparisons with peer codecs (issue 7)", "",
         f"Machine: {res['machine']}. Generated by `bench/peers/run.py`{' --quick' if res.get('quick') else ''}. "
         f"Peers: {res['versions']}.", "",
         f"Distances: `mrmesh compare ORIGINAL DECODED --samples {res['samples']}` at seeds 1 and 2 for every output; "
         "Hausdorff is the larger of the two (each sampled maximum is a lower bound), RMS their mean, as fractions of "
         "the original's bounding-box diagonal; PSNR = 20·log10(diagonal / RMS). Times: encode once (wall, whole "
         "file); CLI decode best of 3 wall runs to .ply; in-process decode best of 5 (`build/bench/peer-decode` for "
         ".mrm and .drc, the meshopt decoder inside node for .glb). The 2 cores are shared with another build: "
         "times are best-of-N and noisy.", "",
         f"mrmesh curves at ε2 ≠ {SWEEPS['eps2'][0]} come from `--mrmesh-only EPS1:EPS2`, added to the sweep's points.", "",
         f"Largest seed disagreement over all {sum(len(e['points']) for e in res['meshes'].values())} outputs: "
         f"Hausdorff {100 * res['max_spread_hausdorff']:.2f}% (median {100 * res['median_spread_hausdorff']:.2f}%), "
         f"RMS {100 * res['max_spread_rms']:.2f}%.", ""]
    for name, e in res["meshes"].items():
        stem = os.path.splitext(name)[0]
        L += [f"## {name} ({e['faces']:,} faces, run {e['date']})", "",
              f"![PSNR](../../docs/images/rd-{stem}-psnr.png)", "", f"![Hausdorff](../../docs/images/rd-{stem}-hausdorff.png)", "",
              f"Float32 PLY of the input given to Draco: {e['input_psnr_float32'] or float('inf'):.1f} dB against the original.", "",
              "mrmesh files: " + "; ".join(
                  f"ε1 {f['eps1']}, ε2 {f.get('eps2', '?')}: " + (f"failed ({f['error'][:80]})" if "error" in f else
                                         f"J = {f['level']}, {f['base_faces']} base faces, {f['bytes']:,} bytes, encode {f['encode_s']:.1f} s")
                  for f in e["mrmesh_files"]) + ".", "",
              "Bytes at equal PSNR (Pareto front of each method, log-linear between measured points; ≤: the method's "
              "smallest output already exceeds it):", "",
              "| PSNR | " + " | ".join(LABELS[m] for m in METHODS) + " | mrmesh / best peer |",
              "|---|" + "---|" * (len(METHODS) + 1)]
        for row in summary(e):
            ratio = f"{row['ratio_is']} {row['ratio']:.2f}".strip() if row["ratio"] else "—"
            L.append(f"| {row['psnr']} dB | " + " | ".join(fmt_bytes(row[m]) for m in METHODS) + f" | {ratio} |")
        L += ["", f"Decode speed: the output with the most triangles per method, and the median over the method's outputs "
              f"of at least {LARGE:,} triangles:", "",
              "| method | finest setting | triangles | bytes | CLI ms | CLI ns/tri | in-process ms | in-process ns/tri | "
              f"outputs ≥ {LARGE:,} tri | median CLI ns/tri | median in-process ns/tri |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        opt = lambda v: f"{v:.0f}" if v is not None else "—"
        for r in decode_speed(e):
            setting = ", ".join(f"{k} {v}" for k, v in r["params"].items())
            L.append(f"| {LABELS[r['method']]} | {setting} | {r['faces']:,} | {r['bytes']:,} | {r['cli_ms']:.1f} | "
                     f"{r['cli_ns_per_tri']:.0f} | {r['inproc_ms']:.2f} | {r['inproc_ns_per_tri']:.0f} | {r['large_outputs']} | "
                     f"{opt(r['median_cli_ns_per_tri'])} | {opt(r['median_inproc_ns_per_tri'])} |")
        L += ["", "Every point:", "",
              "| curve | setting | bytes | faces | Hausdorff (% diag) | RMS (% diag) | PSNR dB | bound (% diag) | encode s | decode CLI ms | decode in-process ms |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        for p in e["points"]:
            setting = ", ".join(f"{k} {v}" for k, v in p["params"].items())
            bound = f"{100 * p['bound_fraction']:.4f}" if "bound_fraction" in p else ""
            L.append(f"| {p['curve']} | {setting} | {p['bytes']:,} | {p['faces']:,} | {100 * p['hausdorff_fraction']:.4f} | "
                     f"{100 * p['rms_fraction']:.5f} | {p['psnr']:.2f} | {bound} | {p['encode_s']:.2f} | "
                     f"{1e3 * p['decode_cli_s']:.1f} | {p['decode_inproc_ms']:.2f} |")
        L.append("")
    L += speed_table(res)
    open(path, "w").write("\n".join(L) + "\n")


def docs_tables(res):
    """The summary tables of docs/benchmarks.md, regenerated with every run."""
    L = ["| mesh | PSNR | " + " | ".join(LABELS[m] for m in METHODS) + " | best peer | mrmesh / best peer | ≤ ½ (target) |",
         "|---|---|" + "---|" * (len(METHODS) + 3)]
    for name, e in res["meshes"].items():
        for row in e["summary"]:
            peer = min((m for m in METHODS[1:] if row[m][0] is not None), key=lambda m: row[m][0], default=None)
            ratio = f"{row['ratio_is']} {row['ratio']:.2f}".strip() if row["ratio"] else "—"
            met = "—" if not row["ratio"] else ("yes" if row["ratio"] <= 0.5 else "no")
            L.append(f"| {name} | {row['psnr']} dB | " + " | ".join(fmt_bytes(row[m]) for m in METHODS) +
                     f" | {LABELS[peer] if peer else '—'} | {ratio} | {met} |")
    L += ["", "Decode time per triangle of each method's finest output (most triangles; the largest file among equals), "
          "CLI wall time to .ply (best of 3, process start included) and in-process (best of 5):", "",
          "| mesh | method | finest setting | triangles | CLI ns/tri | in-process ns/tri |", "|---|---|---|---|---|---|"]
    for name, e in res["meshes"].items():
        for r in e["decode_speed"]:
            setting = ", ".join(f"{k} {v}" for k, v in r["params"].items() if k != "eps2")
            L.append(f"| {name} | {LABELS[r['method']]} | {setting} | {r['faces']:,} | {r['cli_ns_per_tri']:.0f} | "
                     f"{r['inproc_ns_per_tri']:.0f} |")
    L += [""] + speed_table(res)
    return "\n".join(L)


def speed_table(res):
    if not res.get("speed"):
        return []
    reps = next(iter(res["speed"].values()))["repetitions"]
    L = [f"Decode speed pass: in-process best of {reps}, CLI (to .ply, process start included) best of "
         f"{max(3, reps // 2)}. The last row per mesh is build/bench/decode-speed: mrmesh's whole file (with normals) "
         "against Draco (qp 14) decoding the very mesh mrmesh decodes to.", "",
         "| mesh | file | bytes | triangles | CLI ms | CLI ns/tri | in-process ms | in-process ns/tri |", "|---|---|---|---|---|---|---|---|"]
    for name, sp in res["speed"].items():
        for r in sp["rows"]:
            L.append(f"| {name} | {r['file']} | {r['bytes']:,} | {r['triangles']:,} | {r['cli_ms']:.1f} | {r['cli_ns_per_tri']:.0f} | "
                     f"{r['inproc_ms']:.2f} | {r['inproc_ns_per_tri']:.0f} |")
        a = sp["same_mesh"]
        L.append(f"| {name} | mrmesh / Draco on the same mesh (decode-speed) | | {a['triangles']:,} | | | "
                 f"{a['ms']:.2f} / {a['draco_ms']:.2f} | {1e6 * a['ms'] / a['triangles']:.0f} / {1e6 * a['draco_ms'] / a['triangles']:.0f} |")
    return L


def update_docs(res):
    """Replaces the text between the markers of docs/benchmarks.md, when the file has them."""
    path = os.path.join(ROOT, "docs", "benchmarks.md")
    begin, end = "<!-- bench/peers/run.py: begin -->", "<!-- bench/peers/run.py: end -->"
    if not os.path.exists(path):
        return
    text = open(path).read()
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        open(path, "w").write(head + begin + "\n" + docs_tables(res) + "\n" + end + rest.split(end, 1)[1])


def finish(res, out):
    spreads = sorted(p["seed_spread_hausdorff"] for e in res["meshes"].values() for p in e["points"])
    res["max_spread_hausdorff"] = spreads[-1] if spreads else 0
    res["median_spread_hausdorff"] = spreads[len(spreads) // 2] if spreads else 0
    res["max_spread_rms"] = max((p["seed_spread_rms"] for e in res["meshes"].values() for p in e["points"]), default=0)
    for e in res["meshes"].values():
        e["summary"] = summary(e)
        e["decode_speed"] = decode_speed(e)
    json.dump(res, open(os.path.join(out, "results.json"), "w"), indent=1)
    # The plots go to docs/ only from the real results; a scratch --out keeps its own.
    images = os.path.join(ROOT, "docs", "images") if out == HERE else out
    os.makedirs(images, exist_ok=True)
    for e in res["meshes"].values():
        plot(e, images)
    write_results_md(res, os.path.join(out, "RESULTS.md"))
    if out == HERE:
        update_docs(res)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("meshes", nargs="*", help="mesh paths (default: DEFAULT_MESHES from --shared)")
    ap.add_argument("--shared", default=os.path.join(ROOT, "..", "shared", "meshes"))
    ap.add_argument("--quick", action="store_true", help="smaller sweeps")
    ap.add_argument("--mrmesh", default=os.path.join(ROOT, "build", "mrmesh"))
    ap.add_argument("--peer-decode", default=os.path.join(ROOT, "build", "bench", "peer-decode"))
    ap.add_argument("--samples", type=int, default=1000000, help="compare samples per surface")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--fresh", action="store_true", help="drop the meshes already in results.json")
    ap.add_argument("--report-only", action="store_true", help="rewrite RESULTS.md and the plots from results.json")
    ap.add_argument("--speed-only", action="store_true",
                    help="only the decode-speed pass (more repetitions) on the meshes given or already in results.json")
    ap.add_argument("--speed-repetitions", type=int, default=20)
    ap.add_argument("--mrmesh-only", metavar="EPS1:EPS2", action="append", default=[],
                    help="only add this mrmesh file's curve to the meshes (kept with their other points)")
    args = ap.parse_args()
    try:
        import matplotlib  # noqa: F401  (fail before hours of measuring, not after)
    except ImportError:
        fail("matplotlib missing: run with /usr/bin/python3 after scripts/setup-bench.sh")
    results_path = os.path.join(args.out, "results.json")
    res = json.load(open(results_path)) if os.path.exists(results_path) and not args.fresh else {"meshes": {}}
    tools = Tools(args)
    res.update({"machine": f"{platform.machine()} {os.cpu_count()} cores, {platform.platform()}",
                "versions": versions(tools), "samples": args.samples})
    if args.speed_only:
        paths = args.meshes or [e["path"] for e in res["meshes"].values()]
        for path in paths:
            progress(os.path.basename(path))
            res.setdefault("speed", {})[os.path.basename(path)] = speed_pass(tools, os.path.abspath(path),
                                                                              args.speed_repetitions)
    elif args.mrmesh_only:
        # A larger eps2 drops the smallest coefficients of every level: another trade-off of the
        # same codec, measured as one more curve beside the sweep's.
        paths = args.meshes or [e["path"] for e in res["meshes"].values()]
        for path in paths:
            entry = res["meshes"][os.path.basename(path)]
            for spec in args.mrmesh_only:
                eps1, eps2 = spec.split(":")
                progress(f"{os.path.basename(path)}: mrmesh ε1 {eps1}, ε2 {eps2}")
                with tempfile.TemporaryDirectory() as work:
                    pts, info = mrmesh_points(tools, os.path.abspath(path), work, eps1, eps2)
                entry["points"] = [p for p in entry["points"] if p["curve"] not in {q["curve"] for q in pts}] + pts
                entry["mrmesh_files"] = [f for f in entry["mrmesh_files"] if (f["eps1"], f.get("eps2")) != (eps1, eps2)] + [info]
            finish(res, args.out)
    elif not args.report_only:
        res["quick"] = args.quick
        sweeps = {k: v[1 if args.quick else 0] for k, v in SWEEPS.items()}
        paths = args.meshes or [os.path.join(args.shared, m) for m in DEFAULT_MESHES]
        for path in paths:
            if not os.path.exists(path):
                fail(f"{path}: no such mesh")
        for path in paths:
            res["meshes"][os.path.basename(path)] = bench_mesh(tools, os.path.abspath(path), sweeps)
            finish(res, args.out)  # after every mesh, so an interrupted run keeps what it measured
        for path in paths:
            res.setdefault("speed", {})[os.path.basename(path)] = speed_pass(tools, os.path.abspath(path),
                                                                              args.speed_repetitions)
    finish(res, args.out)
    progress(f"wrote {results_path}, RESULTS.md and docs/images/rd-*.png")


if __name__ == "__main__":
    main()

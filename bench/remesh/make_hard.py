#!/usr/bin/env python3
"""Synthetic hard cases for the remesher sweep (bench/remesh/sweep.py --extra DIR):

    python3 bench/remesh/make_hard.py DIR [--big]

- cad_plate_holes.obj: a 3D plate (a box) with four square through-holes, every face finely
  triangulated: sharp creases, corners of three creases, genus 4.
- cube_fine.obj: a cube with each face a 16 x 16 grid: creases and corners only.
- l_sheet.obj: a flat L-shaped sheet: boundary corners (five convex, one reflex).
- slivers.obj: a wavy height field whose grid cells are split at a point 1e-7 of a cell from their
  diagonal (in 3D), so that a quarter of its triangles are slivers that cleaning keeps.
- genus20.obj: a voxel slab with 4 x 5 through-holes, faces subdivided: a genus-20 solid.
- multi_scan_1m.obj (with --big): ten noisy spheres of about 100k faces each, several with
  holes cut out: a million faces in ten components with boundary loops.
- scan_fragments_850k.obj (with --big): a scan as scanners leave it, shaped like the issue's
  871k-face case: one noisy 800k-face blob (a cube-sphere grid: valence 6 or less, as a scan's
  triangulation) with 230 small holes, six 5k-face pieces with six
  holes each, 140 small fragments of scan debris floating near the surface, and non-manifold
  fins and duplicated faces that cleaning must repair (about 150 components and 400 boundary
  loops after cleaning).
- latlong_holes_800k.obj (with --big): the same blob as a latitude-longitude grid, whose
  poles are hubs of 840 faces, with the same 230 holes.
"""
import math, os, random, sys


class Mesh:
    def __init__(self):
        self.v, self.f, self.index = [], [], {}

    def vid(self, p):
        k = tuple(round(c, 9) for c in p)
        if k not in self.index:
            self.index[k] = len(self.v)
            self.v.append(p)
        return self.index[k]

    def quad(self, a, b, c, d, n):
        """Quad a b c d (counter-clockwise seen from outside) as an n x n grid of triangles."""
        def at(i, j):
            s, t = i / n, j / n
            return self.vid(tuple((1 - s) * (1 - t) * a[k] + s * (1 - t) * b[k] + s * t * c[k] + (1 - s) * t * d[k]
                                  for k in range(3)))
        for i in range(n):
            for j in range(n):
                p, q, r, w = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
                self.f += [(p, q, r), (p, r, w)]

    def write(self, path):
        with open(path, "w") as out:
            out.write("".join("v %.17g %.17g %.17g\n" % p for p in self.v))
            out.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in self.f))


def voxel_solid(filled, n, scale=1.0):
    """The boundary of a set of unit voxels, each voxel face an n x n grid."""
    m = Mesh()
    for (x, y, z) in filled:
        for axis in range(3):
            for side in (0, 1):
                nb = [x, y, z]
                nb[axis] += 1 if side else -1
                if tuple(nb) in filled:
                    continue
                u, w = (axis + 1) % 3, (axis + 2) % 3
                def corner(a, b):
                    p = [x, y, z]
                    p[axis] += side
                    p[u] += a
                    p[w] += b
                    return tuple(c * scale for c in p)
                a, b, c, d = corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)
                if side:
                    m.quad(a, b, c, d, n)
                else:
                    m.quad(a, d, c, b, n)
    return m


def main():
    out = sys.argv[1]
    big = "--big" in sys.argv
    os.makedirs(out, exist_ok=True)
    rnd = random.Random(1)

    # A plate 12 x 12 x 2 voxels with four 2 x 2 holes.
    holes = {(x, y) for hx in (2, 8) for hy in (2, 8) for x in (hx, hx + 1) for y in (hy, hy + 1)}
    plate = {(x, y, z) for x in range(12) for y in range(12) for z in range(2) if (x, y) not in holes}
    voxel_solid(plate, 3, 1 / 12).write(os.path.join(out, "cad_plate_holes.obj"))

    voxel_solid({(0, 0, 0)}, 16).write(os.path.join(out, "cube_fine.obj"))

    m = Mesh()
    n = 24
    for i in range(n):
        for j in range(n):
            if i >= n // 2 and j >= n // 2:
                continue
            m.quad((i / n, j / n, 0), ((i + 1) / n, j / n, 0), ((i + 1) / n, (j + 1) / n, 0), (i / n, (j + 1) / n, 0), 1)
    m.write(os.path.join(out, "l_sheet.obj"))

    # Slivers: each cell's lower triangle split at a point just off the cell's diagonal.
    m = Mesh()
    n = 60
    h = lambda x, y: 0.08 * math.sin(5 * x) * math.cos(4 * y)
    P = lambda x, y: (x, y, h(x, y))
    for i in range(n):
        for j in range(n):
            x0, x1, y0, y1 = i / n, (i + 1) / n, j / n, (j + 1) / n
            a, b, c, d = m.vid(P(x0, y0)), m.vid(P(x1, y0)), m.vid(P(x1, y1)), m.vid(P(x0, y1))
            # e is 1e-7 of a cell off the 3D segment a-c, towards b: (c, a, e) is a sliver.
            t = 0.3 + 0.4 * rnd.random()
            pa, pb, pc = P(x0, y0), P(x1, y0), P(x1, y1)
            q = tuple(pa[k] + t * (pc[k] - pa[k]) for k in range(3))
            w = tuple(pb[k] - q[k] for k in range(3))
            lw = math.sqrt(sum(x * x for x in w))
            e = m.vid(tuple(q[k] + w[k] * 1e-7 / (n * lw) for k in range(3)))
            m.f += [(a, b, e), (b, c, e), (c, a, e), (a, c, d)]
    m.write(os.path.join(out, "slivers.obj"))

    # Genus 20: a slab of 17 x 21 x 2 voxels with 4 x 5 holes of one voxel, three voxels apart.
    holes = {(2 + 4 * i, 2 + 4 * j) for i in range(4) for j in range(5)}
    slab = {(x, y, z) for x in range(17) for y in range(21) for z in range(2) if (x, y) not in holes}
    voxel_solid(slab, 2, 1 / 19).write(os.path.join(out, "genus20.obj"))

    if big:
        m = Mesh()
        for s in range(10):
            cx, cy, cz = (s % 5) * 2.5, (s // 5) * 2.5, 0
            lat, lon = 224, 224  # about 100k faces
            ring = []
            for i in range(1, lat):
                th = math.pi * i / lat
                row = []
                for j in range(lon):
                    ph = 2 * math.pi * j / lon
                    r = 1 + 0.01 * rnd.random() + 0.05 * math.sin(3 * th) * math.cos(2 * ph + s)
                    row.append(m.vid((cx + r * math.sin(th) * math.cos(ph), cy + r * math.sin(th) * math.sin(ph),
                                      cz + r * math.cos(th))))
                ring.append(row)
            top, bottom = m.vid((cx, cy, cz + 1)), m.vid((cx, cy, cz - 1))
            hole = s % 3 == 0  # a scan with a hole: no cap at the bottom
            for j in range(lon):
                k = (j + 1) % lon
                m.f.append((top, ring[0][j], ring[0][k]))
                if not hole:
                    m.f.append((bottom, ring[-1][k], ring[-1][j]))
                for i in range(lat - 2):
                    a, b, c, d = ring[i][j], ring[i + 1][j], ring[i + 1][k], ring[i][k]
                    m.f += [(a, b, c), (a, c, d)]
        m.write(os.path.join(out, "multi_scan_1m.obj"))
        scan_fragments(random.Random(7)).write(os.path.join(out, "scan_fragments_850k.obj"))
        m = Mesh()
        noisy_grid_sphere(m, random.Random(7), (0, 0, 0), 1.0, 480, 840, 230, 0.004)
        m.write(os.path.join(out, "latlong_holes_800k.obj"))


def noisy_cube_sphere(m, rnd, center, radius, n, holes, noise):
    """A cube whose six faces are n x n grids, projected onto a sphere, with scanner noise and
    bumps, and `holes` rectangular blocks of cells removed (apart from each other and from the
    cube's edges, so each leaves one boundary loop). Returns the number of faces."""
    phase = rnd.random() * 6.28
    index = {}

    def vertex(p):
        k = tuple(round(c, 9) for c in p)  # the cube's edges are shared by two grids
        if k not in index:
            x, y, z = p
            l = math.sqrt(x * x + y * y + z * z)
            th, ph = math.acos(max(-1.0, min(1.0, z / l))), math.atan2(y, x)
            r = radius * (1 + noise * (rnd.random() - 0.5) + 0.06 * math.sin(3 * th + phase) * math.cos(2 * ph)
                          + 0.02 * math.sin(7 * th) * math.sin(5 * ph + phase))
            index[k] = len(m.v)
            m.v.append((center[0] + r * x / l, center[1] + r * y / l, center[2] + r * z / l))
        return index[k]

    per_side = [holes // 6 + (1 if s < holes % 6 else 0) for s in range(6)]
    for side in range(6):
        axis, sign = side // 2, 1 if side % 2 else -1
        u, w = (axis + 1) % 3, (axis + 2) % 3
        if sign < 0:
            u, w = w, u  # keeps every side counter-clockwise from outside
        removed, blocks = set(), []
        while len(blocks) < per_side[side]:
            h = rnd.randint(0, 2)
            i, j = rnd.randint(2, n - 3 - h), rnd.randint(2, n - 3 - h)
            if any(abs(i - bi) <= bh + h + 3 and abs(j - bj) <= bh + h + 3 for bi, bj, bh in blocks):
                continue
            blocks.append((i, j, h))
            removed |= {(i + di, j + dj) for di in range(h + 1) for dj in range(h + 1)}

        def at(i, j):
            p = [0.0, 0.0, 0.0]
            p[axis], p[u], p[w] = float(sign), -1 + 2 * i / n, -1 + 2 * j / n
            return vertex(tuple(p))

        for i in range(n):
            for j in range(n):
                if (i, j) in removed:
                    continue
                a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
                m.f += [(a, b, c), (a, c, d)]


def noisy_grid_sphere(m, rnd, center, radius, lat, lon, holes, noise):
    """A latitude-longitude sphere with scanner noise and bumps, with `holes` rectangular
    blocks of grid cells removed (blocks kept apart, so each leaves one boundary loop).
    Returns the vertex ids of its grid, row by row."""
    phase = rnd.random() * 6.28
    rows = []
    for i in range(1, lat):
        th = math.pi * i / lat
        row = []
        for j in range(lon):
            ph = 2 * math.pi * j / lon
            r = radius * (1 + noise * (rnd.random() - 0.5) + 0.06 * math.sin(3 * th + phase) * math.cos(2 * ph)
                          + 0.02 * math.sin(7 * th) * math.sin(5 * ph + phase))
            row.append(len(m.v))
            m.v.append((center[0] + r * math.sin(th) * math.cos(ph), center[1] + r * math.sin(th) * math.sin(ph),
                        center[2] + r * math.cos(th)))
        rows.append(row)
    top, bottom = len(m.v), len(m.v) + 1
    m.v += [(center[0], center[1], center[2] + radius), (center[0], center[1], center[2] - radius)]
    removed, blocks = set(), []
    while len(blocks) < holes:
        h = rnd.randint(0, 2)
        i, j = rnd.randint(3, lat - 6 - h), rnd.randint(0, lon - 1)
        # Three clear cells between blocks: their loops share no vertex.
        if any(abs(i - bi) <= bh + h + 3 and min(abs(j - bj), lon - abs(j - bj)) <= bh + h + 3 for bi, bj, bh in blocks):
            continue
        blocks.append((i, j, h))
        for di in range(h + 1):
            for dj in range(h + 1):
                removed.add((i + di, (j + dj) % lon))
    for j in range(lon):
        k = (j + 1) % lon
        m.f.append((top, rows[0][j], rows[0][k]))
        m.f.append((bottom, rows[-1][k], rows[-1][j]))
        for i in range(lat - 2):
            if (i, j) in removed:
                continue
            a, b, c, d = rows[i][j], rows[i + 1][j], rows[i + 1][k], rows[i][k]
            m.f += [(a, b, c), (a, c, d)]
    return rows


def scan_fragments(rnd):
    m = Mesh()
    noisy_cube_sphere(m, rnd, (0, 0, 0), 1.0, 258, 230, 0.004)
    body_faces = len(m.f)
    for s in range(6):
        a = 2 * math.pi * s / 6
        noisy_grid_sphere(m, rnd, (1.6 * math.cos(a), 1.6 * math.sin(a), 0.3), 0.22, 40, 70, 6, 0.01)
    # Debris: small noisy curved patches of 1 x 1 to 10 x 10 cells just off the surface.
    for _ in range(140):
        n = rnd.randint(1, 10)
        th0, ph0 = rnd.uniform(0.3, 2.8), rnd.uniform(0, 2 * math.pi)
        r0 = 1.1 + 0.1 * rnd.random()
        step = 0.004
        ids = {}
        for i in range(n + 1):
            for j in range(n + 1):
                th, ph = th0 + step * i, ph0 + step * j
                r = r0 * (1 + 0.002 * (rnd.random() - 0.5))
                ids[i, j] = len(m.v)
                m.v.append((r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph), r * math.cos(th)))
        for i in range(n):
            for j in range(n):
                a, b, c, d = ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1]
                m.f += [(a, b, c), (a, c, d)]
    # Defects of a scan as distributed: fins on body edges (an edge of three faces) and
    # duplicated faces.
    for _ in range(4):
        a, b, _c = m.f[rnd.randrange(body_faces)]
        pa, pb = m.v[a], m.v[b]
        m.v.append(tuple(0.5 * (pa[k] + pb[k]) * 1.01 for k in range(3)))
        m.f.append((a, b, len(m.v) - 1))
    for _ in range(10):
        m.f.append(m.f[rnd.randrange(len(m.f))])
    return m


if __name__ == "__main__":
    main()

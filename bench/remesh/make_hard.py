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


if __name__ == "__main__":
    main()
